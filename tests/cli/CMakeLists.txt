# Runs the built plasticfit-cli as a user would and checks its JSON output and its errors.
pf_add_gtest(test_cli
  SOURCES test_info_command.cpp
  LIBS nlohmann_json::nlohmann_json pf_test_support
  LABELS cli)
