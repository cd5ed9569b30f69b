# The `simulate` command run as a process on templates, fields and attachments the test writes.
pf_add_gtest(test_simulate_cli SOURCES test_simulate_cli.cpp
  LIBS pf_core pf_io_mesh nlohmann_json::nlohmann_json pf_test_support
  LABELS cli)
