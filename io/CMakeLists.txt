# Qt-free file I/O shared by the CLI, the engine's tests and the app.
if(PLASTICFIT_FUZZ)
  # Coverage for libFuzzer: our parsers are what the fuzz targets explore (fuzz/).
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()
add_library(pf_io_common STATIC file_error.cpp atomic_file.cpp isolated_read.cpp)
target_include_directories(pf_io_common PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(pf_io_common PRIVATE pf_warnings)

add_subdirectory(volume)   # ITK/GDCM: NIfTI and DICOM
add_subdirectory(mesh)     # VTK's IO modules and our own parsers
add_subdirectory(markers)  # Slicer markups, .fcsv, CSV
add_subdirectory(fit_case) # fit cases and their reports
add_subdirectory(project)  # projects and their autosave journal
