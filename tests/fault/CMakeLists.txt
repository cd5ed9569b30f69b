# Fault injection (issue 8): failed and killed writes, readers that crash or hang in their child
# process, NaN and infinity in every input format, unusable templates and unreachable markers,
# and the inputs the fuzzers found (fuzz_inputs/), each replayed through its reader.
pf_add_gtest(test_fault
  SOURCES file_replay.cpp test_failed_writes.cpp test_reader_isolation.cpp test_non_finite_inputs.cpp
    test_bad_fits.cpp test_fuzz_findings.cpp
  LIBS pf_io_case pf_io_markers pf_io_mesh pf_io_volume pf_core pf_test_support
  LABELS fault)
target_compile_definitions(test_fault PRIVATE
  PLASTICFIT_FUZZ_INPUTS="${CMAKE_CURRENT_SOURCE_DIR}/fuzz_inputs")
