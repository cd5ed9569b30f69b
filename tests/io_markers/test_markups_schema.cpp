// Written .mrk.json files checked against Slicer's own schema (JSON Schema draft-07) by Debian's
// python3-jsonschema, so "Slicer can read it" is tested by an independent validator.
#include "io/markers/marker_io.h"
#include "marker_test_files.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <sys/wait.h>

namespace pf {
namespace {

struct Validation {
  int exit_code = -1;
  std::string output;  // one line per violation (innermost reasons of anyOf), or Python's error
};

const char* const kValidator =
    "import json, sys, jsonschema\n"
    "schema = json.load(open(sys.argv[1]))\n"
    "jsonschema.Draft7Validator.check_schema(schema)\n"
    "document = json.load(open(sys.argv[2]))\n"
    "errors = list(jsonschema.Draft7Validator(schema).iter_errors(document))\n"
    "def leaves(e):\n"
    "    if not e.context: yield e\n"
    "    for c in e.context: yield from leaves(c)\n"
    "for e in errors:\n"
    "    for leaf in leaves(e):\n"
    "        print('/'.join(map(str, leaf.absolute_path)) + ': ' + leaf.message[:200])\n"
    "sys.exit(1 if errors else 0)\n";

Validation validate_against_slicer_schema(const std::string& file) {
  // One script per checked file: ctest may run these tests in parallel.
  const std::string script = file + ".validate.py";
  std::ofstream(script) << kValidator;
  const std::string schema = test::slicer_data("markups-schema-v1.0.3.json");
  for (const std::string& path : {script, schema, file}) {
    EXPECT_EQ(path.find('\''), std::string::npos) << "cannot quote " << path;
  }
  const std::string command = std::string("'") + PLASTICFIT_SCHEMA_PYTHON + "' '" + script + "' '" +
                              schema + "' '" + file + "' 2>&1";
  Validation result;
  FILE* pipe = ::popen(command.c_str(), "r");
  if (!pipe) return result;
  char buffer[4096];
  std::size_t n = 0;
  while ((n = std::fread(buffer, 1, sizeof(buffer), pipe)) > 0) result.output.append(buffer, n);
  const int status = ::pclose(pipe);
  result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return result;
}

TEST(MarkupsSchema, WrittenFileIsValidAgainstSlicerSchema) {
  const std::string path = test::absent_path("schema_all_kinds.mrk.json").string();
  write_markups_json(path, test::example_markers());
  const Validation validation = validate_against_slicer_schema(path);
  EXPECT_EQ(validation.exit_code, 0) << validation.output;
  EXPECT_EQ(validation.output, "");
}

TEST(MarkupsSchema, WrittenEmptySetIsValidAgainstSlicerSchema) {
  const std::string path = test::absent_path("schema_empty.mrk.json").string();
  write_markups_json(path, MarkerSet{});
  const Validation validation = validate_against_slicer_schema(path);
  EXPECT_EQ(validation.exit_code, 0) << validation.output;
}

// The check above can fail: a file breaking the schema (unknown markup type, a 2D position,
// no "@schema") is reported, violation by violation.
TEST(MarkupsSchema, ValidatorReportsViolations) {
  const std::string path = test::write_test_file(
      "schema_invalid.mrk.json",
      R"({"markups": [{"type": "Point", "controlPoints": [{"position": [1, 2]}]}]})");
  const Validation validation = validate_against_slicer_schema(path);
  EXPECT_EQ(validation.exit_code, 1) << validation.output;
  EXPECT_NE(validation.output.find("'@schema' is a required property"), std::string::npos)
      << validation.output;
  EXPECT_NE(validation.output.find("markups/0/type: 'Point' is not one of"), std::string::npos)
      << validation.output;
  EXPECT_NE(validation.output.find("markups/0/controlPoints/0/position: [1, 2] is too short"),
            std::string::npos)
      << validation.output;
}

}  // namespace
}  // namespace pf
