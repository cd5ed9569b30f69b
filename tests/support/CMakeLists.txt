# Support shared by the tests: runs of the built plasticfit-cli, each test's own output folder
# and its files, the pf::FileError a test expects, and closed surfaces built in code.
add_library(pf_test_support STATIC
  cli_run.cpp test_files.cpp file_errors.cpp test_surfaces.cpp obj_text.cpp random_matrix.cpp)
target_include_directories(pf_test_support PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(pf_test_support
  PUBLIC GTest::gtest Eigen3::Eigen pf_io_common PRIVATE pf_warnings)
target_compile_definitions(pf_test_support PRIVATE
  PLASTICFIT_TEST_OUTPUT="${PLASTICFIT_TEST_OUTPUT}"
  PLASTICFIT_TEST_DATA="${PLASTICFIT_TEST_DATA}"
  PLASTICFIT_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  PLASTICFIT_CLI="$<TARGET_FILE:plasticfit-cli>")
add_dependencies(pf_test_support plasticfit-cli)

# Closed surfaces nobody tuned the meshing for (issue 15): tests/meshing and bench_meshing.
add_library(pf_test_battery STATIC battery_shapes.cpp)
target_link_libraries(pf_test_battery PUBLIC pf_test_support pf_core PRIVATE pf_warnings)

# The stretched-box fit case with a known answer (fit, batch and cohort tests, bench_estimate).
add_library(pf_test_stretched_box STATIC stretched_box.cpp)
target_link_libraries(pf_test_stretched_box
  PUBLIC pf_test_support pf_core PRIVATE pf_io_mesh pf_io_markers pf_warnings)
