# ITK's use file registers the IO factories and is directory-scoped: keep it here only.
include(${ITK_USE_FILE})
add_library(pf_io_volume STATIC
  volume_reader.cpp
)
target_include_directories(pf_io_volume PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(pf_io_volume PUBLIC pf_core pf_io_common PRIVATE ${ITK_LIBRARIES} pf_warnings)
