# The schema test runs Debian's python3-jsonschema (packaging/debian-packages.txt) on the
# written .mrk.json files; Debian's interpreter, not whichever python3 is first on PATH.
set(PLASTICFIT_SCHEMA_PYTHON "/usr/bin/python3" CACHE FILEPATH
  "Python 3 with the jsonschema module, for validating written markups files")
pf_add_gtest(test_io_markers
  SOURCES test_markups_json.cpp test_markups_schema.cpp test_fcsv.cpp test_marker_csv.cpp
  LIBS pf_io_markers pf_test_support nlohmann_json::nlohmann_json
  LABELS io)
target_compile_definitions(test_io_markers PRIVATE
  PLASTICFIT_SCHEMA_PYTHON="${PLASTICFIT_SCHEMA_PYTHON}")
