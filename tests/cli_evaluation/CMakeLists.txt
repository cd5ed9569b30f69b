# The evaluation commands as a user runs them: labelmap, evaluate, sample-boundary.
pf_add_gtest(test_evaluation_cli
  SOURCES test_evaluation_cli.cpp
  LIBS pf_core pf_io_volume pf_io_markers pf_test_support nlohmann_json::nlohmann_json
  LABELS cli)
