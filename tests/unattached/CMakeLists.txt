pf_add_gtest(test_unattached
  SOURCES test_rigid_gauge.cpp
  LIBS pf_core
  LABELS unattached)
