#include "io/markers/marker_io.h"
#include "marker_test_files.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <limits>

namespace pf {
namespace {

using test::bit_identical;
using test::example_markers;
using test::expect_file_error;
using test::write_test_file;

void expect_same_pairs(const std::vector<MarkerPair>& read, const std::vector<MarkerPair>& want) {
  ASSERT_EQ(read.size(), want.size());
  for (std::size_t i = 0; i < want.size(); ++i) {
    EXPECT_TRUE(bit_identical(read[i].template_point, want[i].template_point)) << i;
    EXPECT_TRUE(bit_identical(read[i].target, want[i].target)) << i;
    EXPECT_EQ(read[i].label, want[i].label) << i;
    EXPECT_EQ(read[i].locked, want[i].locked) << i;
  }
}

TEST(MarkupsJson, RoundTripIsIdentical) {
  const MarkerSet markers = example_markers();
  const std::string path = test::absent_path("round_trip.mrk.json").string();
  write_markups_json(path, markers);
  std::vector<std::string> warnings;
  const MarkerSet read = read_markups_json(path, warnings);
  EXPECT_TRUE(warnings.empty());
  expect_same_pairs(read.landmarks, markers.landmarks);
  expect_same_pairs(read.attachments, markers.attachments);
  ASSERT_EQ(read.icp.size(), markers.icp.size());
  for (std::size_t i = 0; i < markers.icp.size(); ++i) {
    EXPECT_TRUE(bit_identical(read.icp[i].position, markers.icp[i].position)) << i;
    EXPECT_EQ(read.icp[i].label, markers.icp[i].label) << i;
    EXPECT_EQ(read.icp[i].locked, markers.icp[i].locked) << i;
  }
}

TEST(MarkupsJson, EmptySetRoundTrips) {
  const std::string path = test::absent_path("empty_set.mrk.json").string();
  write_markups_json(path, MarkerSet{});
  EXPECT_TRUE(read_markups_json(path).empty());
}

TEST(MarkupsJson, WritesLpsMillimetreFiducialListsTaggedWithTheirKind) {
  const std::string path = test::absent_path("kinds.mrk.json").string();
  write_markups_json(path, example_markers());
  const nlohmann::json document = nlohmann::json::parse(test::read_text(path));
  const std::vector<std::string> kinds = {"landmark-template", "landmark-scan", "icp",
                                          "attachment-template", "attachment-target"};
  const std::vector<std::size_t> counts = {3, 3, 3, 2, 2};
  ASSERT_EQ(document.at("markups").size(), kinds.size());
  for (std::size_t i = 0; i < kinds.size(); ++i) {
    const nlohmann::json& markup = document["markups"][i];
    EXPECT_EQ(markup.at("type"), "Fiducial");
    EXPECT_EQ(markup.at("coordinateSystem"), "LPS");
    EXPECT_EQ(markup.at("coordinateUnits"), "mm");
    EXPECT_EQ(markup.at("plasticfit").at("kind"), kinds[i]);
    EXPECT_EQ(markup.at("controlPoints").size(), counts[i]);
  }
  // Both lists of a pair carry the pair's label, as Slicer's fiducial registration expects.
  EXPECT_EQ(document["markups"][1]["controlPoints"][1]["label"], "left \"pole\", upper");
  EXPECT_EQ(document["markups"][1]["controlPoints"][1]["locked"], true);
}

// What Slicer 5 writes for two point lists: no plasticfit objects, so all of it is ICP.
const char* const kSlicerWritten =
    "{\n"
    "  \"@schema\": \"https://raw.githubusercontent.com/slicer/slicer/master/Modules/Loadable/"
    "Markups/Resources/Schema/markups-schema-v1.0.3.json#\","
    R"(
  "markups": [
    {
      "type": "Fiducial",
      "coordinateSystem": "LPS",
      "coordinateUnits": "mm",
      "locked": false,
      "fixedNumberOfControlPoints": false,
      "labelFormat": "%N-%d",
      "lastUsedControlPointNumber": 2,
      "controlPoints": [
        {
          "id": "1", "label": "F-1", "description": "",
          "associatedNodeID": "vtkMRMLScalarVolumeNode1",
          "position": [-12.5, 93.5, 7.5],
          "orientation": [-1.0, -0.0, -0.0, -0.0, -1.0, -0.0, 0.0, 0.0, 1.0],
          "selected": true, "locked": false, "visibility": true, "positionStatus": "defined"
        },
        {
          "id": "2", "label": "F-2", "description": "", "associatedNodeID": "",
          "position": [1.25, -2.5, 1e2],
          "orientation": [-1.0, -0.0, -0.0, -0.0, -1.0, -0.0, 0.0, 0.0, 1.0],
          "selected": true, "locked": true, "visibility": true, "positionStatus": "defined"
        }
      ],
      "measurements": [],
      "display": {
        "visibility": true, "opacity": 1.0, "color": [0.4, 1.0, 1.0],
        "selectedColor": [1.0, 0.5000076295109483, 0.5000076295109483], "glyphType": "Sphere3D"
      }
    },
    {
      "type": "Fiducial",
      "locked": true,
      "controlPoints": [ { "label": "G-1", "position": [3, 4, 5] } ]
    }
  ]
})";

TEST(MarkupsJson, SlicerFileWithoutPlasticfitObjectsIsReadAsIcpMarkers) {
  const std::string path = write_test_file("slicer_written.mrk.json", kSlicerWritten);
  std::vector<std::string> warnings;
  const MarkerSet markers = read_markups_json(path, warnings);
  EXPECT_TRUE(warnings.empty());
  EXPECT_TRUE(markers.landmarks.empty());
  EXPECT_TRUE(markers.attachments.empty());
  ASSERT_EQ(markers.icp.size(), 3u);
  EXPECT_EQ(markers.icp[0].label, "F-1");
  EXPECT_EQ(markers.icp[0].position, Eigen::Vector3d(-12.5, 93.5, 7.5));
  EXPECT_FALSE(markers.icp[0].locked);
  EXPECT_EQ(markers.icp[1].position, Eigen::Vector3d(1.25, -2.5, 100));
  EXPECT_TRUE(markers.icp[1].locked);
  // The second list has no coordinateSystem (the schema's default is LPS) and is locked whole.
  EXPECT_EQ(markers.icp[2].label, "G-1");
  EXPECT_EQ(markers.icp[2].position, Eigen::Vector3d(3, 4, 5));
  EXPECT_TRUE(markers.icp[2].locked);
}

std::string one_list(const std::string& markup_fields, const std::string& points) {
  return R"({"@schema": "x", "markups": [{"type": "Fiducial", )" + markup_fields +
         R"("controlPoints": [)" + points + "]}]}";
}

TEST(MarkupsJson, RasFilesAreConvertedToLps) {
  const std::string path = write_test_file(
      "ras.mrk.json", one_list(R"("coordinateSystem": "RAS", )",
                               R"({"label": "a", "position": [43.3769, -4.5, 7]})"));
  const MarkerSet markers = read_markups_json(path);
  ASSERT_EQ(markers.icp.size(), 1u);
  EXPECT_EQ(markers.icp[0].position, Eigen::Vector3d(-43.3769, 4.5, 7));
}

TEST(MarkupsJson, MicrometreFilesAreConvertedToMillimetres) {
  const std::string path = write_test_file(
      "um.mrk.json", one_list(R"("coordinateUnits": ["um", "UCUM", "micrometer"], )",
                              R"({"position": [1500, -250, 0]})"));
  const MarkerSet markers = read_markups_json(path);
  ASSERT_EQ(markers.icp.size(), 1u);
  EXPECT_NEAR(markers.icp[0].position.x(), 1.5, 1e-12);
  EXPECT_NEAR(markers.icp[0].position.y(), -0.25, 1e-12);
}

std::string pair_file(const std::string& template_points, const std::string& scan_points) {
  return R"({"@schema": "x", "markups": [
    {"type": "Fiducial", "name": "from", "plasticfit": {"kind": "landmark-template"},
     "controlPoints": [)" +
         template_points + R"(]},
    {"type": "Fiducial", "name": "to", "plasticfit": {"kind": "landmark-scan"},
     "controlPoints": [)" +
         scan_points + "]}]}";
}

TEST(MarkupsJson, PairListsOfDifferentLengthsAreAnError) {
  const std::string path = write_test_file(
      "pairs_unequal.mrk.json",
      pair_file(R"({"label": "a", "position": [0, 0, 0]}, {"label": "b", "position": [1, 0, 0]})",
                R"({"label": "a", "position": [0, 0, 1]})"));
  expect_file_error([&] { read_markups_json(path); }, path,
                    {"landmark-template list (markup 1 ('from')) has 2 points",
                     "landmark-scan list (markup 2 ('to')) has 1 point", "same number"});
}

TEST(MarkupsJson, PairListWithoutItsPartnerIsAnError) {
  const std::string path = write_test_file(
      "pairs_alone.mrk.json",
      R"({"markups": [{"type": "Fiducial", "plasticfit": {"kind": "attachment-target"},
          "controlPoints": [{"position": [0, 0, 0]}]}]})");
  expect_file_error([&] { read_markups_json(path); }, path,
                    {"there is no attachment-template list", "has 1 point;"});
}

TEST(MarkupsJson, TwoListsOfOnePairKindAreAnError) {
  const std::string path = write_test_file("pairs_twice.mrk.json",
                                           R"({"markups": [
          {"type": "Fiducial", "plasticfit": {"kind": "landmark-scan"}, "controlPoints": []},
          {"type": "Fiducial", "plasticfit": {"kind": "landmark-scan"}, "controlPoints": []}]})");
  expect_file_error([&] { read_markups_json(path); }, path,
                    {"markup 1 and markup 2 both have kind landmark-scan"});
}

TEST(MarkupsJson, DifferentPairLabelsWarnAndKeepTheTemplateLabel) {
  const std::string path =
      write_test_file("pairs_labels.mrk.json",
                      pair_file(R"({"label": "from-1", "position": [1, 2, 3], "locked": true})",
                                R"({"label": "to-1", "position": [4, 5, 6]})"));
  std::vector<std::string> warnings;
  const MarkerSet markers = read_markups_json(path, warnings);
  ASSERT_EQ(markers.landmarks.size(), 1u);
  EXPECT_EQ(markers.landmarks[0].label, "from-1");
  EXPECT_EQ(markers.landmarks[0].template_point, Eigen::Vector3d(1, 2, 3));
  EXPECT_EQ(markers.landmarks[0].target, Eigen::Vector3d(4, 5, 6));
  EXPECT_TRUE(markers.landmarks[0].locked);
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_NE(warnings[0].find("landmark 1: labels differ ('from-1' and 'to-1')"), std::string::npos)
      << warnings[0];
}

TEST(MarkupsJson, NonPointMarkupsAreSkippedWithAWarning) {
  const std::string path = write_test_file("with_line.mrk.json",
                                           R"({"markups": [
          {"type": "Line", "name": "length",
           "controlPoints": [{"position": [0, 0, 0]}, {"position": [1, 1, 1]}]},
          {"type": "Fiducial", "controlPoints": [{"label": "p", "position": [1, 2, 3]}]}]})");
  std::vector<std::string> warnings;
  const MarkerSet markers = read_markups_json(path, warnings);
  ASSERT_EQ(markers.icp.size(), 1u);
  EXPECT_EQ(markers.icp[0].label, "p");
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_NE(warnings[0].find("markup 1 ('length'): a \"Line\" markup"), std::string::npos)
      << warnings[0];
}

TEST(MarkupsJson, FileWithOnlyNonPointMarkupsIsAnError) {
  const std::string path =
      write_test_file("only_roi.mrk.json", R"({"markups": [{"type": "ROI"}, {"type": "Curve"}]})");
  expect_file_error([&] { read_markups_json(path); }, path,
                    {"no \"Fiducial\" point lists", "ROI, Curve"});
}

TEST(MarkupsJson, UnplacedPointsAreSkippedInIcpListsAndRefusedInPairLists) {
  const std::string icp = write_test_file("unplaced_icp.mrk.json",
                                          one_list("", R"({"label": "a", "position": [1, 2, 3]},
                      {"label": "b", "positionStatus": "undefined"})"));
  std::vector<std::string> warnings;
  EXPECT_EQ(read_markups_json(icp, warnings).icp.size(), 1u);
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_NE(warnings[0].find("control point 2 ('b') is not placed"), std::string::npos);

  const std::string pairs = write_test_file(
      "unplaced_pair.mrk.json",
      pair_file(R"({"label": "a", "positionStatus": "undefined"})", R"({"position": [1, 2, 3]})"));
  expect_file_error([&] { read_markups_json(pairs); }, pairs,
                    {"markup 1 ('from'), control point 1 ('a') is not placed"});
}

TEST(MarkupsJson, BrokenFilesGiveClearErrorsNamingTheFile) {
  const std::string missing = test::absent_path("no_such_file.mrk.json").string();
  expect_file_error([&] { read_markups_json(missing); }, missing, {"cannot open"});

  const std::string empty = write_test_file("empty.mrk.json", "");
  expect_file_error([&] { read_markups_json(empty); }, empty, {"empty file"});

  const std::string invalid = write_test_file(
      "invalid.mrk.json", "{\n  \"markups\": [\n    {\"type\": \"Fiducial\",}\n  ]\n}\n");
  expect_file_error([&] { read_markups_json(invalid); }, invalid, {"invalid JSON", "line 3"});

  const std::string truncated = write_test_file("truncated.mrk.json", "{\"markups\": [\n{\"type\"");
  expect_file_error([&] { read_markups_json(truncated); }, truncated, {"invalid JSON", "line 2"});

  const std::string no_markups = write_test_file("no_markups.mrk.json", R"({"points": []})");
  expect_file_error([&] { read_markups_json(no_markups); }, no_markups, {"no \"markups\" array"});

  const std::string not_number = write_test_file(
      "not_number.mrk.json",
      one_list(R"("name": "scan", )",
               R"({"position": [1, 2, 3]}, {"label": "b", "position": [1, "two", 3]})"));
  expect_file_error([&] { read_markups_json(not_number); }, not_number,
                    {"markup 1 ('scan'), control point 2 ('b')", "\"position\" must be 3 numbers",
                     "[1,\"two\",3]"});

  const std::string two_numbers =
      write_test_file("two_numbers.mrk.json", one_list("", R"({"position": [1, 2]})"));
  expect_file_error([&] { read_markups_json(two_numbers); }, two_numbers,
                    {"control point 1", "\"position\" must be 3 numbers"});

  const std::string no_position =
      write_test_file("no_position.mrk.json", one_list("", R"({"label": "x"})"));
  expect_file_error([&] { read_markups_json(no_position); }, no_position,
                    {"control point 1 ('x') has no \"position\""});

  const std::string bad_lock = write_test_file(
      "bad_lock.mrk.json", one_list("", R"({"position": [1, 2, 3], "locked": "yes"})"));
  expect_file_error([&] { read_markups_json(bad_lock); }, bad_lock,
                    {"\"locked\" must be true or false"});

  const std::string unknown_kind =
      write_test_file("unknown_kind.mrk.json",
                      R"({"markups": [{"type": "Fiducial", "plasticfit": {"kind": "landmark"}}]})");
  expect_file_error([&] { read_markups_json(unknown_kind); }, unknown_kind,
                    {"unknown plasticfit kind \"landmark\"", "landmark-template"});

  const std::string kind_on_line = write_test_file(
      "kind_on_line.mrk.json", R"({"markups": [{"type": "Line", "plasticfit": {"kind": "icp"}}]})");
  expect_file_error([&] { read_markups_json(kind_on_line); }, kind_on_line,
                    {"kind icp needs a \"Fiducial\" point list"});

  const std::string bad_system =
      write_test_file("bad_system.mrk.json", one_list(R"("coordinateSystem": "IJK", )", ""));
  expect_file_error([&] { read_markups_json(bad_system); }, bad_system,
                    {"unknown coordinateSystem 'IJK'"});

  const std::string bad_units =
      write_test_file("bad_units.mrk.json", one_list(R"("coordinateUnits": "cm", )", ""));
  expect_file_error([&] { read_markups_json(bad_units); }, bad_units,
                    {"unsupported coordinateUnits \"cm\""});
}

TEST(MarkupsJson, RefusesNonFinitePositionsAndKeepsTheOldFile) {
  const std::string path = test::absent_path("keep_old.mrk.json").string();
  write_markups_json(path, example_markers());
  const std::string before = test::read_text(path);
  MarkerSet bad = example_markers();
  bad.attachments[1].target.y() = std::numeric_limits<double>::infinity();
  expect_file_error([&] { write_markups_json(path, bad); }, path,
                    {"attachment 2 ('bone')", "not a finite number"});
  EXPECT_EQ(test::read_text(path), before);
}

TEST(MarkupsJson, RefusesLabelsThatAreNotUtf8) {
  // E.g. a Latin-1 label from an old .fcsv: JSON text must be UTF-8.
  const std::string path = test::absent_path("latin1_label.mrk.json").string();
  MarkerSet markers;
  markers.icp = {{"M\xfcller", {1, 2, 3}, false}};
  expect_file_error([&] { write_markups_json(path, markers); }, path, {"not valid UTF-8"});
}

}  // namespace
}  // namespace pf
