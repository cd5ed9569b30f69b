# Interpenetration removal between muscles and against bones (paper §4.1.4), core and CLI.
pf_add_gtest(test_separation
  SOURCES separation_cases.cpp test_contact_separation.cpp
  LIBS pf_core pf_test_support
  LABELS separation)
