# The brain demo case (resources/demo/brain_case) against the subject's skull-strip mask.
pf_add_gtest(test_brain_case
  SOURCES test_brain_case.cpp
  LIBS pf_core pf_io_volume pf_io_mesh pf_io_markers pf_test_support
  LABELS demo)
