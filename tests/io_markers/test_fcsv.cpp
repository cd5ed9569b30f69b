#include "io/markers/marker_io.h"
#include "marker_test_files.h"

#include <gtest/gtest.h>

namespace pf {
namespace {

using test::expect_file_error;
using test::slicer_data;
using test::write_test_file;

const char* const kSlicer4Columns =
    "# columns = id,x,y,z,ow,ox,oy,oz,vis,sel,lock,label,desc,associatedNodeID\n";

// Slicer 4.4, "# CoordinateSystem = 0" (RAS): x and y change sign, z stays.
TEST(Fcsv, ReadsSlicer4RasFileAsLps) {
  const std::vector<MarkerPoint> points = read_fcsv(slicer_data("L1.fcsv"));
  ASSERT_EQ(points.size(), 2u);
  EXPECT_EQ(points.front().label, "L1-P1");
  EXPECT_EQ(points.front().position, Eigen::Vector3d(-43.3769, -23.1343, 0));
  EXPECT_FALSE(points.front().locked);
  EXPECT_EQ(points.back().label, "L1-P2");
  EXPECT_EQ(points.back().position, Eigen::Vector3d(-49.8834, 4.33769, 0));
  EXPECT_FALSE(points.back().locked);
}

// Slicer 3's "Fiducial List file" with "# columns = label,x,y,z,sel,vis", always RAS.
void expect_midsag_points(const std::string& path) {
  const std::vector<MarkerPoint> points = read_fcsv(path);
  ASSERT_EQ(points.size(), 56u);
  EXPECT_EQ(points.front().label, "midsag2");
  EXPECT_EQ(points.front().position, Eigen::Vector3d(-12.5, 93.5, 7.5));
  EXPECT_EQ(points.back().label, "midsag57");
  EXPECT_EQ(points.back().position, Eigen::Vector3d(11.5, -71.5, -26.5));
  for (const MarkerPoint& point : points) EXPECT_FALSE(point.locked);
}

TEST(Fcsv, ReadsSlicer3MidsagFileAsLps) { expect_midsag_points(slicer_data("midsag.fcsv")); }

TEST(Fcsv, ReadsSlicer3FileAsLps) { expect_midsag_points(slicer_data("slicer3.fcsv")); }

TEST(Fcsv, LpsFilesAreNotConverted) {
  for (const char* system : {"LPS", "1"}) {
    const std::string path = write_test_file(
        std::string("fcsv_lps_") + system + ".fcsv",
        std::string("# Markups fiducial file version = 4.11\n# CoordinateSystem = ") + system +
            "\n" + kSlicer4Columns + "1,-1.5,2.25,3,0,0,0,1,1,1,1,tip,,vtkMRMLScalarVolumeNode1\n");
    const std::vector<MarkerPoint> points = read_fcsv(path);
    ASSERT_EQ(points.size(), 1u) << system;
    EXPECT_EQ(points[0].position, Eigen::Vector3d(-1.5, 2.25, 3)) << system;
    EXPECT_TRUE(points[0].locked) << system;
    EXPECT_EQ(points[0].label, "tip") << system;
  }
}

TEST(Fcsv, ReadsQuotedLabelsLockFlagsAndCrlf) {
  const std::string path = write_test_file(
      "fcsv_quoted.fcsv",
      "# Markups fiducial file version = 5.2\r\n# CoordinateSystem = RAS\r\n"
      "# columns = id,x,y,z,ow,ox,oy,oz,vis,sel,lock,label,desc,associatedNodeID\r\n"
      "1,10,20,30,0,0,0,1,1,1,0,\"apex, left\",\"a \"\"note\"\"\",\r\n"
      "2,-10,-20,-30,0,0,0,1,1,1,1,base,,\r\n");
  const std::vector<MarkerPoint> points = read_fcsv(path);
  ASSERT_EQ(points.size(), 2u);
  EXPECT_EQ(points[0].label, "apex, left");
  EXPECT_EQ(points[0].position, Eigen::Vector3d(-10, -20, 30));
  EXPECT_FALSE(points[0].locked);
  EXPECT_EQ(points[1].label, "base");
  EXPECT_EQ(points[1].position, Eigen::Vector3d(10, 20, -30));
  EXPECT_TRUE(points[1].locked);
}

TEST(Fcsv, EarlySlicer4FileWithoutColumnsLineUsesSlicer4Layout) {
  const std::string path =
      write_test_file("fcsv_no_columns.fcsv",
                      "# Markups fiducial file version = 4.3\n"
                      "vtkMRMLMarkupsFiducialNode_0,1,2,3,0,0,0,1,1,1,1,F-1,,\n");
  const std::vector<MarkerPoint> points = read_fcsv(path);
  ASSERT_EQ(points.size(), 1u);
  EXPECT_EQ(points[0].label, "F-1");
  EXPECT_EQ(points[0].position, Eigen::Vector3d(-1, -2, 3));
  EXPECT_TRUE(points[0].locked);
}

TEST(Fcsv, Slicer3ListLockLocksEveryPoint) {
  const std::string path =
      write_test_file("fcsv_slicer3_locked.fcsv",
                      "# Fiducial List file /tmp/a.fcsv\n# name = a\n# locked = 1\n"
                      "# columns = label,x,y,z,sel,vis\n"
                      "a1,1,2,3,1,1\na2,4,5,6,1,1\n");
  const std::vector<MarkerPoint> points = read_fcsv(path);
  ASSERT_EQ(points.size(), 2u);
  EXPECT_TRUE(points[0].locked);
  EXPECT_TRUE(points[1].locked);
  EXPECT_EQ(points[1].position, Eigen::Vector3d(-4, -5, 6));
}

TEST(Fcsv, HeaderWithoutPointsIsAnEmptyList) {
  const std::string path = write_test_file("fcsv_no_points.fcsv",
                                           std::string("# Markups fiducial file version = 4.11\n") +
                                               "# CoordinateSystem = LPS\n" + kSlicer4Columns);
  EXPECT_TRUE(read_fcsv(path).empty());
}

TEST(Fcsv, BrokenFilesGiveErrorsNamingFileAndLine) {
  const std::string missing = test::absent_path("no_such_file.fcsv").string();
  expect_file_error([&] { read_fcsv(missing); }, missing, {"cannot open"});

  const std::string empty = write_test_file("fcsv_empty.fcsv", "");
  expect_file_error([&] { read_fcsv(empty); }, empty, {"empty file"});

  const std::string header = std::string("# Markups fiducial file version = 4.4\n") +
                             "# CoordinateSystem = 0\n" + kSlicer4Columns;
  const std::string not_number = write_test_file(
      "fcsv_not_number.fcsv", header + "1,1,2,3,0,0,0,1,1,1,0,a,,\n2,1,2,zz,0,0,0,1,1,1,0,b,,\n");
  expect_file_error([&] { read_fcsv(not_number); }, not_number,
                    {"line 5", "z is not a number", "'zz'"});

  const std::string wrong_count =
      write_test_file("fcsv_wrong_count.fcsv", header + "1,1,2,3,0,0,0,1,1,1,0,a\n");
  expect_file_error([&] { read_fcsv(wrong_count); }, wrong_count,
                    {"line 4", "12 fields", "14 columns", "columns line (line 3)"});

  const std::string no_x = write_test_file(
      "fcsv_no_x.fcsv", "# Markups fiducial file version = 4.4\n# columns = label,y,z\na,1,2\n");
  expect_file_error([&] { read_fcsv(no_x); }, no_x, {"columns line (line 2)", "no column 'x'"});

  const std::string bad_lock =
      write_test_file("fcsv_bad_lock.fcsv", header + "1,1,2,3,0,0,0,1,1,1,maybe,a,,\n");
  expect_file_error([&] { read_fcsv(bad_lock); }, bad_lock,
                    {"line 4", "lock must be 0 or 1", "'maybe'"});

  const std::string ijk =
      write_test_file("fcsv_ijk.fcsv", std::string("# Markups fiducial file version = 4.4\n") +
                                           "# CoordinateSystem = 2\n" + kSlicer4Columns);
  expect_file_error([&] { read_fcsv(ijk); }, ijk, {"line 2", "IJK"});

  const std::string unknown_system =
      write_test_file("fcsv_unknown_system.fcsv",
                      "# Markups fiducial file version = 4.4\n# CoordinateSystem = XYZ\n");
  expect_file_error([&] { read_fcsv(unknown_system); }, unknown_system,
                    {"line 2", "unknown coordinate system 'XYZ'"});
}

}  // namespace
}  // namespace pf
