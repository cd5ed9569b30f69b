# Project files: write/re-read, moved folders, every broken case.
pf_add_gtest(test_io_project
  SOURCES project_test_case.cpp test_project_file.cpp
  LIBS pf_io_project pf_io_markers pf_test_support
  LABELS io)
