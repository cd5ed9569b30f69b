# Runs the built plasticfit-cli as a user would and checks its JSON output and its errors.
pf_add_gtest(test_cli
  SOURCES test_info_command.cpp
  LIBS nlohmann_json::nlohmann_json
  LABELS cli)
target_compile_definitions(test_cli PRIVATE PLASTICFIT_CLI="$<TARGET_FILE:plasticfit-cli>")
add_dependencies(test_cli plasticfit-cli)
