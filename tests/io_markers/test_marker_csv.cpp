#include "io/markers/marker_io.h"
#include "marker_test_files.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace pf {
namespace {

using test::bit_identical;
using test::expect_file_error;
using test::write_test_file;

// Values whose text is easy to get wrong: long fractions, denormals, huge, negative zero.
std::vector<MarkerPoint> awkward_points() {
  return {
      {"nasion", {0.1 + 0.2, -0.0, 1.0 / 3.0}, false},
      {"label, with comma", {M_PI * 100.0, -123456.78901234567, 4.9e-324}, true},
      {"with \"quotes\"", {1e300, -2.5e-8, 7.0}, false},
      {" padded ", {std::nextafter(1.0, 2.0), 0.0, -1.0}, true},
      {"two\nlines", {12.5, -93.5, 7.5}, false},
      {"", {1, 2, 3}, false},
      {"#hash first, \u00fcmlaut \u2013 dash", {-0.1, -0.2, -0.3}, false},
  };
}

TEST(PointCsv, RoundTripIsBitIdentical) {
  const std::vector<MarkerPoint> points = awkward_points();
  const std::string path = test::absent_path("points_round_trip.csv").string();
  write_point_csv(path, points);
  const std::vector<MarkerPoint> read = read_point_csv(path);
  ASSERT_EQ(read.size(), points.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    EXPECT_TRUE(bit_identical(read[i].position, points[i].position)) << i;
    EXPECT_EQ(read[i].label, points[i].label) << i;
    EXPECT_EQ(read[i].locked, points[i].locked) << i;
  }
}

TEST(PairCsv, RoundTripIsBitIdentical) {
  std::vector<MarkerPair> pairs;
  for (const MarkerPoint& p : awkward_points()) {
    pairs.push_back({p.label, p.position, -2.0 * p.position.reverse(), p.locked});
  }
  const std::string path = test::absent_path("pairs_round_trip.csv").string();
  write_pair_csv(path, pairs);
  const std::vector<MarkerPair> read = read_pair_csv(path);
  ASSERT_EQ(read.size(), pairs.size());
  for (std::size_t i = 0; i < pairs.size(); ++i) {
    EXPECT_TRUE(bit_identical(read[i].template_point, pairs[i].template_point)) << i;
    EXPECT_TRUE(bit_identical(read[i].target, pairs[i].target)) << i;
    EXPECT_EQ(read[i].label, pairs[i].label) << i;
    EXPECT_EQ(read[i].locked, pairs[i].locked) << i;
  }
}

TEST(PointCsv, WritesThePlainLayoutWhenNothingIsLocked) {
  const std::string path = test::absent_path("points_plain.csv").string();
  write_point_csv(path, {{"a", {1.5, -2, 0.1}, false}, {"b, c", {0, 0, 1e-5}, false}});
  EXPECT_EQ(test::read_text(path), "x,y,z,label\n1.5,-2,0.1,a\n0,0,1e-05,\"b, c\"\n");
}

TEST(PairCsv, WritesTheDocumentedHeader) {
  const std::string path = test::absent_path("pairs_plain.csv").string();
  write_pair_csv(path, {{"tip", {1, 2, 3}, {4, 5, 6}, false}});
  EXPECT_EQ(test::read_text(path),
            "template_x,template_y,template_z,target_x,target_y,target_z,label\n"
            "1,2,3,4,5,6,tip\n");
}

TEST(PointCsv, ReadsColumnsByNameInAnyOrderWithSpreadsheetQuirks) {
  // A UTF-8 byte order mark, CRLF, spaces around fields, upper-case names, a quoted label with
  // a comma and a doubled quote, a blank line.
  const std::string path = write_test_file("points_quirks.csv",
                                           "\xEF\xBB\xBF Label , Z,x ,  y\r\n"
                                           "\"left, \"\"upper\"\" pole\" , 3.25 ,  -1e2,+4\r\n"
                                           "\r\n"
                                           "plain ,0,0.5,-0.5\r\n");
  const std::vector<MarkerPoint> points = read_point_csv(path);
  ASSERT_EQ(points.size(), 2u);
  EXPECT_EQ(points[0].label, "left, \"upper\" pole");
  EXPECT_EQ(points[0].position, Eigen::Vector3d(-100.0, 4.0, 3.25));
  EXPECT_FALSE(points[0].locked);
  EXPECT_EQ(points[1].label, "plain");
  EXPECT_EQ(points[1].position, Eigen::Vector3d(0.5, -0.5, 0.0));
}

TEST(PointCsv, LabelAndLockedColumnsAreOptional) {
  const std::string path = write_test_file("points_xyz_only.csv", "x,y,z\n1,2,3\n");
  const std::vector<MarkerPoint> points = read_point_csv(path);
  ASSERT_EQ(points.size(), 1u);
  EXPECT_EQ(points[0].label, "");
  EXPECT_EQ(points[0].position, Eigen::Vector3d(1, 2, 3));
}

TEST(PairCsv, ReadsLockedFlagsAndAnyColumnOrder) {
  const std::string path =
      write_test_file("pairs_order.csv",
                      "locked,target_z,target_y,target_x,label,template_z,template_y,template_x\n"
                      "1,6,5,4,a,3,2,1\n"
                      "0,-6,-5,-4,b,-3,-2,-1\n");
  const std::vector<MarkerPair> pairs = read_pair_csv(path);
  ASSERT_EQ(pairs.size(), 2u);
  EXPECT_EQ(pairs[0].template_point, Eigen::Vector3d(1, 2, 3));
  EXPECT_EQ(pairs[0].target, Eigen::Vector3d(4, 5, 6));
  EXPECT_TRUE(pairs[0].locked);
  EXPECT_EQ(pairs[1].label, "b");
  EXPECT_FALSE(pairs[1].locked);
}

TEST(PointCsv, HeaderOnlyIsAnEmptyList) {
  EXPECT_TRUE(read_point_csv(write_test_file("points_header_only.csv", "x,y,z,label\n")).empty());
}

TEST(PointCsv, BrokenFilesGiveErrorsNamingFileAndLine) {
  const std::string missing = test::absent_path("no_such_points.csv").string();
  expect_file_error([&] { read_point_csv(missing); }, missing, {"cannot open"});

  const std::string empty = write_test_file("points_empty.csv", "");
  expect_file_error([&] { read_point_csv(empty); }, empty, {"empty file", "x,y,z"});

  const std::string blank = write_test_file("points_blank.csv", " \r\n\n");
  expect_file_error([&] { read_point_csv(blank); }, blank, {"empty file"});

  const std::string not_number =
      write_test_file("points_not_number.csv", "x,y,z\n1,2,3\n4,five,6\n");
  expect_file_error([&] { read_point_csv(not_number); }, not_number,
                    {"line 3", "y is not a number", "'five'"});

  const std::string not_finite = write_test_file("points_nan.csv", "x,y,z\n1,2,nan\n");
  expect_file_error([&] { read_point_csv(not_finite); }, not_finite,
                    {"line 2", "z is not a finite number"});

  const std::string empty_field = write_test_file("points_empty_field.csv", "x,y,z\n1,,3\n");
  expect_file_error([&] { read_point_csv(empty_field); }, empty_field, {"line 2", "y is empty"});

  const std::string missing_column = write_test_file("points_no_z.csv", "x,y,label\n1,2,a\n");
  expect_file_error([&] { read_point_csv(missing_column); }, missing_column,
                    {"line 1", "no column 'z'"});

  const std::string unknown_column =
      write_test_file("points_unknown.csv", "x,y,z,lable\n1,2,3,a\n");
  expect_file_error([&] { read_point_csv(unknown_column); }, unknown_column,
                    {"line 1", "unknown column 'lable'"});

  const std::string no_header = write_test_file("points_no_header.csv", "1,2,3\n");
  expect_file_error([&] { read_point_csv(no_header); }, no_header,
                    {"line 1", "unknown column '1'", "header row"});

  const std::string twice = write_test_file("points_twice.csv", "x,y,z,X\n1,2,3,4\n");
  expect_file_error([&] { read_point_csv(twice); }, twice, {"line 1", "'x' appears twice"});

  const std::string too_few =
      write_test_file("points_too_few.csv", "x,y,z,label\n1,2,3,a\n4,5,6\n");
  expect_file_error([&] { read_point_csv(too_few); }, too_few, {"line 3", "3 fields", "4 columns"});

  const std::string too_many = write_test_file("points_too_many.csv", "x,y,z\r\n1,2,3,4\r\n");
  expect_file_error([&] { read_point_csv(too_many); }, too_many,
                    {"line 2", "4 fields", "3 columns"});

  const std::string open_quote =
      write_test_file("points_open_quote.csv", "x,y,z,label\n1,2,3,ok\n1,2,3,\"never closed\n");
  expect_file_error([&] { read_point_csv(open_quote); }, open_quote,
                    {"line 3", "no closing quote"});

  const std::string after_quote =
      write_test_file("points_after_quote.csv", "x,y,z,label\n1,2,3,\"a\"b\n");
  expect_file_error([&] { read_point_csv(after_quote); }, after_quote,
                    {"line 2", "after a closing quote"});

  const std::string bad_lock = write_test_file("points_bad_lock.csv", "x,y,z,locked\n1,2,3,yes\n");
  expect_file_error([&] { read_point_csv(bad_lock); }, bad_lock,
                    {"line 2", "locked must be 0 or 1", "'yes'"});
}

TEST(PointCsv, LineNumbersCountLinesInsideQuotedLabels) {
  const std::string path =
      write_test_file("points_multiline_error.csv", "x,y,z,label\n1,2,3,\"a\nb\"\n1,2,x,c\n");
  expect_file_error([&] { read_point_csv(path); }, path, {"line 4", "z is not a number"});
}

TEST(PairCsv, BrokenFilesGiveErrorsNamingFileAndLine) {
  const std::string missing = test::absent_path("no_such_pairs.csv").string();
  expect_file_error([&] { read_pair_csv(missing); }, missing, {"cannot open"});

  const std::string empty = write_test_file("pairs_empty.csv", "");
  expect_file_error([&] { read_pair_csv(empty); }, empty, {"empty file", "template_x"});

  const std::string missing_column = write_test_file(
      "pairs_no_target_z.csv", "template_x,template_y,template_z,target_x,target_y\n1,2,3,4,5\n");
  expect_file_error([&] { read_pair_csv(missing_column); }, missing_column,
                    {"line 1", "no column 'target_z'"});

  const std::string point_layout = write_test_file("pairs_point_layout.csv", "x,y,z\n1,2,3\n");
  expect_file_error([&] { read_pair_csv(point_layout); }, point_layout,
                    {"line 1", "unknown column 'x'"});

  const std::string not_number =
      write_test_file("pairs_not_number.csv",
                      "template_x,template_y,template_z,target_x,target_y,target_z\n"
                      "1,2,3,4,5,6\n1,2,3,4,5,1.2.3\n");
  expect_file_error([&] { read_pair_csv(not_number); }, not_number,
                    {"line 3", "target_z is not a number", "'1.2.3'"});

  const std::string wrong_count =
      write_test_file("pairs_wrong_count.csv",
                      "template_x,template_y,template_z,target_x,target_y,target_z\n1,2,3,4,5\n");
  expect_file_error([&] { read_pair_csv(wrong_count); }, wrong_count,
                    {"line 2", "5 fields", "6 columns"});
}

TEST(PointCsv, RefusesNonFiniteCoordinatesAndKeepsTheOldFile) {
  const std::string path = test::absent_path("points_keep_old.csv").string();
  write_point_csv(path, {{"good", {1, 2, 3}, false}});
  const std::string before = test::read_text(path);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  expect_file_error(
      [&] {
        write_point_csv(path, {{"bad", {1, nan, 3}, false}});
      },
      path, {"point 1", "'bad'", "not a finite number"});
  EXPECT_EQ(test::read_text(path), before);
}

}  // namespace
}  // namespace pf
