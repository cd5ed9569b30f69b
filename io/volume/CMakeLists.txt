# ITK's use file registers the IO factories and is directory-scoped: keep it here only.
include(${ITK_USE_FILE})
find_package(ZLIB REQUIRED)
# GDCM itself (the library ITK uses) for reading header tags without ITK: a lighter include.
find_package(GDCM REQUIRED CONFIG)
add_library(pf_io_volume STATIC
  volume_reader.cpp
  volume_writer.cpp
  volume_in_child.cpp
  nifti_header.cpp
  slice_stack.cpp
  dicom_series.cpp
  itk_image_io.cpp
)
target_include_directories(pf_io_volume PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(pf_io_volume PUBLIC pf_core pf_io_common
  PRIVATE ${ITK_LIBRARIES} gdcmMSFF ZLIB::ZLIB pf_warnings)
if(CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  # Debian's ITK headers detect GCC only (see cmake/clang-itk/itk_compiler_detection_for_clang.h).
  set_source_files_properties(itk_image_io.cpp PROPERTIES COMPILE_OPTIONS
    "-include;${PROJECT_SOURCE_DIR}/cmake/clang-itk/itk_compiler_detection_for_clang.h;-Wno-builtin-macro-redefined")
endif()
