// Umeyama's closed-form similarity fit: exact recovery, noise, and the clear errors for point
// sets that cannot fix a rotation or that are mirror images.
#include "core/geometry/similarity_transform.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <random>
#include <stdexcept>
#include <string>

namespace {

using pf::SimilarityTransform;

SimilarityTransform known_transform() {
  SimilarityTransform t;
  t.scale = 1.3;
  t.rotation = Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, -2, 0.5).normalized()).toRotationMatrix();
  t.translation = Eigen::Vector3d(12.0, -4.5, 30.0);
  return t;
}

std::vector<Eigen::Vector3d> random_points(int count, double extent, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> uniform(-extent, extent);
  std::vector<Eigen::Vector3d> points;
  for (int i = 0; i < count; ++i) points.emplace_back(uniform(rng), uniform(rng), uniform(rng));
  return points;
}

std::vector<Eigen::Vector3d> mapped(const SimilarityTransform& t,
                                    const std::vector<Eigen::Vector3d>& points) {
  std::vector<Eigen::Vector3d> out;
  for (const Eigen::Vector3d& p : points) out.push_back(t.apply(p));
  return out;
}

std::string error_of(const std::vector<Eigen::Vector3d>& from,
                     const std::vector<Eigen::Vector3d>& to) {
  try {
    pf::fit_similarity(from, to);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "no error";
}

TEST(SimilarityTransform, AppliesToVerticesLikeToPoints) {
  const SimilarityTransform t = known_transform();
  pf::Vertices v(2, 3);
  v << 1, 2, 3, -4, 5, 0.5;
  const pf::Vertices moved = t.apply(v);
  for (int i = 0; i < 2; ++i) {
    EXPECT_LT((moved.row(i).transpose() - t.apply(Eigen::Vector3d(v.row(i).transpose()))).norm(),
              1e-12);
  }
}

TEST(FitSimilarity, RecoversAKnownSimilarityFromNoiselessPoints) {
  const SimilarityTransform truth = known_transform();
  const std::vector<Eigen::Vector3d> from = random_points(20, 50.0, 1);
  const SimilarityTransform fit = pf::fit_similarity(from, mapped(truth, from));
  EXPECT_NEAR(fit.scale, truth.scale, 1e-10);
  EXPECT_LT((fit.rotation - truth.rotation).norm(), 1e-10);
  EXPECT_LT((fit.translation - truth.translation).norm(), 1e-10);
  EXPECT_NEAR(fit.rotation.determinant(), 1.0, 1e-12);
}

TEST(FitSimilarity, ThreePointsInAPlaneSuffice) {
  const SimilarityTransform truth = known_transform();
  const std::vector<Eigen::Vector3d> from = {{0, 0, 0}, {30, 0, 0}, {0, 20, 0}};
  const SimilarityTransform fit = pf::fit_similarity(from, mapped(truth, from));
  EXPECT_NEAR(fit.scale, truth.scale, 1e-10);
  EXPECT_LT((fit.rotation - truth.rotation).norm(), 1e-10);
  EXPECT_LT((fit.translation - truth.translation).norm(), 1e-10);
}

TEST(FitSimilarity, NoisyPointsGiveTheSimilarityWithinTheNoise) {
  const SimilarityTransform truth = known_transform();
  const std::vector<Eigen::Vector3d> from = random_points(400, 50.0, 2);
  std::vector<Eigen::Vector3d> to = mapped(truth, from);
  std::mt19937 rng(3);
  std::normal_distribution<double> noise(0.0, 0.2);  // mm, on a ~100 mm point cloud
  for (Eigen::Vector3d& p : to) p += Eigen::Vector3d(noise(rng), noise(rng), noise(rng));
  const SimilarityTransform fit = pf::fit_similarity(from, to);
  EXPECT_NEAR(fit.scale, truth.scale, 2e-3);
  EXPECT_LT(Eigen::AngleAxisd(fit.rotation.transpose() * truth.rotation).angle(), 2e-3);
  const Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  EXPECT_LT((fit.apply(centre) - truth.apply(centre)).norm(), 0.1);
}

TEST(FitSimilarity, FewerThanThreePointsIsAClearError) {
  const std::vector<Eigen::Vector3d> two = {{0, 0, 0}, {1, 0, 0}};
  const std::string message = error_of(two, two);
  EXPECT_NE(message.find("2 point pairs are too few"), std::string::npos) << message;
}

TEST(FitSimilarity, CollinearPointsAreAClearError) {
  const std::vector<Eigen::Vector3d> line = {{0, 0, 0}, {1, 1, 1}, {2, 2, 2}, {5, 5, 5}};
  const std::vector<Eigen::Vector3d> plane = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}};
  const std::string message = error_of(line, plane);
  EXPECT_NE(message.find("'from' points are collinear"), std::string::npos) << message;
  const std::string reverse = error_of(plane, line);
  EXPECT_NE(reverse.find("'to' points are collinear"), std::string::npos) << reverse;
  EXPECT_FALSE(pf::points_determine_rotation(line));
  EXPECT_TRUE(pf::points_determine_rotation(plane));
}

TEST(FitSimilarity, CoincidentPointsAreAClearError) {
  const std::vector<Eigen::Vector3d> same(4, Eigen::Vector3d(100, 200, 300));
  const std::vector<Eigen::Vector3d> spread = random_points(4, 10.0, 4);
  const std::string message = error_of(same, spread);
  EXPECT_NE(message.find("'from' points coincide"), std::string::npos) << message;
}

TEST(FitSimilarity, AMirroredPointSetIsReportedAsAReflection) {
  const std::vector<Eigen::Vector3d> from = random_points(30, 50.0, 5);
  std::vector<Eigen::Vector3d> to = mapped(known_transform(), from);
  for (Eigen::Vector3d& p : to) p.x() = -p.x();  // left-right mirrored scan
  const std::string message = error_of(from, to);
  EXPECT_NE(message.find("reflection"), std::string::npos) << message;
  EXPECT_NE(message.find("mirrored"), std::string::npos) << message;
  const SimilarityTransform proper = pf::fit_proper_similarity(from, to);
  EXPECT_NEAR(proper.rotation.determinant(), 1.0, 1e-12);
}

TEST(FitSimilarity, MismatchedCountsAndNonFinitePointsAreClearErrors) {
  const std::vector<Eigen::Vector3d> four = random_points(4, 10.0, 6);
  const std::vector<Eigen::Vector3d> five = random_points(5, 10.0, 7);
  EXPECT_NE(error_of(four, five).find("4 points to map onto 5"), std::string::npos);
  std::vector<Eigen::Vector3d> bad = four;
  bad[2].y() = std::nan("");
  EXPECT_NE(error_of(bad, four).find("not finite"), std::string::npos) << error_of(bad, four);
}

}  // namespace
