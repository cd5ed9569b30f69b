# The `simulate` command run as a process on templates, fields and attachments the test writes.
pf_add_gtest(test_simulate_cli SOURCES test_simulate_cli.cpp
  LIBS pf_core pf_io_mesh nlohmann_json::nlohmann_json
  LABELS cli)
target_include_directories(test_simulate_cli PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(test_simulate_cli PRIVATE PLASTICFIT_CLI="$<TARGET_FILE:plasticfit-cli>")
add_dependencies(test_simulate_cli plasticfit-cli)
