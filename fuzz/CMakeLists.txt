# libFuzzer targets, one per kind of file the app reads (PLASTICFIT_FUZZ, clang only). Each
# writes its input to a scratch file, reads it with our reader and accepts only success or a
# FileError naming that file. Our parsers (io/) are built with coverage and explored; VTK, ITK
# and GDCM are not instrumented and run in a child process (io/isolated_read.h): they are fuzzed
# as black boxes whose crashes must come back as FileErrors.
#
# Seeds: corpus/<target>/ (small files from tests/data and the tests). `ctest -L fuzz` runs
# every target for PLASTICFIT_FUZZ_SECONDS from its seeds; by hand, e.g.
#   build/sanitize/fuzz/fuzz_obj -max_total_time=600 /tmp/obj-corpus fuzz/corpus/fuzz_obj
# or, for a campaign over several targets with CI's flags: fuzz/run_campaign.sh.
set(PLASTICFIT_FUZZ_SECONDS 10 CACHE STRING "Seconds each fuzz target runs under ctest")

add_library(pf_fuzz_input STATIC fuzz_input.cpp)
target_include_directories(pf_fuzz_input PUBLIC ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(pf_fuzz_input PUBLIC pf_io_common PRIVATE pf_warnings)
target_compile_options(pf_fuzz_input PRIVATE -fsanitize=fuzzer-no-link)

function(pf_add_fuzzer name source extension)
  add_executable(${name} ${source})
  target_compile_definitions(${name} PRIVATE PF_FUZZ_EXTENSION="${extension}")
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  target_link_libraries(${name} PRIVATE pf_fuzz_input ${ARGN} pf_warnings)
  add_test(NAME ${name}
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run_fuzzer.sh $<TARGET_FILE:${name}>
      ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name} ${CMAKE_CURRENT_BINARY_DIR}/runs/${name}
      ${PLASTICFIT_FUZZ_SECONDS})
  set_tests_properties(${name} PROPERTIES LABELS fuzz)
endfunction()

pf_add_fuzzer(fuzz_nifti fuzz_volume.cpp ".nii" pf_io_volume)
pf_add_fuzzer(fuzz_dicom_file fuzz_volume.cpp ".dcm" pf_io_volume)
pf_add_fuzzer(fuzz_dicom_folder fuzz_dicom_folder.cpp "" pf_io_volume)
pf_add_fuzzer(fuzz_obj fuzz_mesh.cpp ".obj" pf_io_mesh)
pf_add_fuzzer(fuzz_stl fuzz_mesh.cpp ".stl" pf_io_mesh)
pf_add_fuzzer(fuzz_ply fuzz_mesh.cpp ".ply" pf_io_mesh)
pf_add_fuzzer(fuzz_vtk fuzz_mesh.cpp ".vtk" pf_io_mesh)
pf_add_fuzzer(fuzz_vtp fuzz_mesh.cpp ".vtp" pf_io_mesh)
pf_add_fuzzer(fuzz_vtu fuzz_mesh.cpp ".vtu" pf_io_mesh)
pf_add_fuzzer(fuzz_veg fuzz_mesh.cpp ".veg" pf_io_mesh)
pf_add_fuzzer(fuzz_tetgen fuzz_tetgen.cpp "" pf_io_mesh)
pf_add_fuzzer(fuzz_markups_json fuzz_markers.cpp ".mrk.json" pf_io_markers)
pf_add_fuzzer(fuzz_fcsv fuzz_markers.cpp ".fcsv" pf_io_markers)
pf_add_fuzzer(fuzz_marker_csv fuzz_markers.cpp ".csv" pf_io_markers)
pf_add_fuzzer(fuzz_fit_case fuzz_fit_case.cpp "" pf_io_case)
pf_add_fuzzer(fuzz_project fuzz_project.cpp "" pf_io_project)
