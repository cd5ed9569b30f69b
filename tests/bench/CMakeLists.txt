# Benchmarks: built with the tests, never run by ctest (timings belong here, not in tests).
add_executable(bench_woodbury bench_woodbury.cpp)
target_link_libraries(bench_woodbury PRIVATE pf_core pf_test_support pf_warnings)
add_executable(bench_equilibrium bench_equilibrium.cpp)
target_link_libraries(bench_equilibrium PRIVATE pf_core pf_warnings)
add_executable(bench_fit bench_fit.cpp)
target_link_libraries(bench_fit PRIVATE pf_core pf_warnings)
add_executable(bench_separation bench_separation.cpp)
target_link_libraries(bench_separation PRIVATE pf_core pf_warnings)
add_executable(bench_unattached bench_unattached.cpp ../fit/kidney_case.cpp
  ../fit/fit_test_cases.cpp)
target_link_libraries(bench_unattached PRIVATE pf_core pf_test_support pf_warnings)
add_executable(bench_brain_case bench_brain_case.cpp)
target_link_libraries(bench_brain_case PRIVATE pf_core pf_io_volume pf_io_mesh pf_io_markers
  pf_warnings)
target_compile_definitions(bench_brain_case PRIVATE PLASTICFIT_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  PLASTICFIT_TEST_DATA="${PLASTICFIT_TEST_DATA}")
add_executable(bench_estimate bench_estimate.cpp)
target_link_libraries(bench_estimate PRIVATE pf_test_stretched_box nlohmann_json::nlohmann_json
  pf_warnings)
target_compile_definitions(bench_estimate PRIVATE PLASTICFIT_CLI="$<TARGET_FILE:plasticfit-cli>")
add_dependencies(bench_estimate plasticfit-cli)
add_executable(bench_meshing bench_meshing.cpp)
target_link_libraries(bench_meshing PRIVATE pf_core pf_test_battery pf_warnings)
add_executable(bench_real_anatomy bench_real_anatomy.cpp)
target_link_libraries(bench_real_anatomy PRIVATE pf_anatomy_cases pf_core pf_warnings)
target_compile_definitions(bench_real_anatomy PRIVATE PLASTICFIT_TEST_DATA="${PLASTICFIT_TEST_DATA}")
