pf_add_gtest(test_unattached
  SOURCES test_rigid_gauge.cpp test_marker_frame.cpp test_unattached_fit.cpp kidney_case.cpp
          ../gauss_newton/fit_test_cases.cpp
  LIBS pf_core pf_test_support
  LABELS unattached)

pf_add_gtest(test_unattached_cli
  SOURCES test_unattached_cli.cpp kidney_case.cpp ../gauss_newton/fit_test_cases.cpp
  LIBS pf_core pf_io_mesh pf_io_markers nlohmann_json::nlohmann_json pf_test_support
  LABELS unattached cli)
