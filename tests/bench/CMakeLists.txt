# Benchmarks: built with the tests, never run by ctest (timings belong here, not in tests).
add_executable(bench_woodbury bench_woodbury.cpp)
target_link_libraries(bench_woodbury PRIVATE pf_core pf_warnings)
add_executable(bench_equilibrium bench_equilibrium.cpp)
target_link_libraries(bench_equilibrium PRIVATE pf_core pf_warnings)
add_executable(bench_fit bench_fit.cpp)
target_link_libraries(bench_fit PRIVATE pf_core pf_warnings)
add_executable(bench_separation bench_separation.cpp)
target_link_libraries(bench_separation PRIVATE pf_core pf_warnings)
