# Project files (write/re-read, moved folders, every broken case) and the autosave journal
# (replay, torn tail, a project never saved, failing writes, kill -9).
pf_add_gtest(test_io_project
  SOURCES project_test_case.cpp test_project_file.cpp test_journal.cpp
  LIBS pf_io_project pf_io_markers pf_test_support
  LABELS io)
