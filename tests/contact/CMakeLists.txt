# core/contact: interpenetration removal between muscles and against bones (paper §4.1.4), in
# the engine, the CLI and a project's fit job.
pf_add_gtest(test_contact
  SOURCES separation_cases.cpp test_contact_region.cpp test_contact_separation.cpp
    test_penetration_detection.cpp
  LIBS pf_core pf_test_support
  LABELS contact)
pf_add_gtest(test_separate_cli
  SOURCES separation_cases.cpp test_separate_command.cpp
  LIBS pf_core pf_io_mesh nlohmann_json::nlohmann_json pf_test_support
  LABELS contact cli)
pf_add_gtest(test_project_separation
  SOURCES separation_cases.cpp test_project_separation.cpp
  LIBS pf_fit_job pf_core pf_io_mesh pf_test_support
  LABELS contact)
