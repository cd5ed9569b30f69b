// The classical deformations on a known one: a sphere of radius 25 mm made an ellipsoid with
// half-axes 35 x 22.5 x 28.75 mm, the markers on the ellipsoid (the sphere's flat faces mapped
// linearly, so they lie exactly on the mapped mesh).
#include "core/imaging/overlap_metrics.h"
#include "tests/baselines/laplacian_deformation.h"
#include "tests/baselines/nonrigid_icp.h"
#include "tests/fit/fit_test_cases.h"
#include "tests/support/test_surfaces.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <stdexcept>

namespace {

using pf::Mesh;
using pf::baselines::Deformation;
using pf::baselines::SurfaceMarkers;

const Eigen::DiagonalMatrix<double, 3> kStretch(1.4, 0.9, 1.15);

Mesh stretched(const Mesh& surface) {
  Mesh out = surface;
  out.vertices = surface.vertices * kStretch;
  return out;
}

// `icp` markers sampled on the ellipsoid and its 6 poles as landmarks.
SurfaceMarkers ellipsoid_markers(const Mesh& sphere, int icp) {
  std::vector<pf::MarkerPair> landmarks;
  for (int axis = 0; axis < 3; ++axis) {
    for (const double sign : {1.0, -1.0}) {
      Eigen::Index pole = 0;
      (sign * sphere.vertices.col(axis)).maxCoeff(&pole);
      const Eigen::Vector3d p = sphere.vertices.row(pole).transpose();
      landmarks.push_back({"pole", p, kStretch * p});
    }
  }
  std::vector<Eigen::Vector3d> targets;
  for (const Eigen::Vector3d& p : pf::test::surface_samples(sphere, icp, 11))
    targets.push_back(kStretch * p);
  return pf::baselines::surface_markers(sphere, landmarks, targets);
}

struct MarkerFit {
  double icp_mean = 0, icp_max = 0, landmark_max = 0;
};

MarkerFit marker_fit(const Mesh& sphere, const Deformation& d, const SurfaceMarkers& markers) {
  MarkerFit fit;
  const pf::baselines::SurfaceProjection projection(d.vertices, sphere.triangles);
  for (const Eigen::Vector3d& z : markers.icp_targets) {
    const double e = projection.nearest(z).distance;
    fit.icp_mean += e / markers.icp_targets.size();
    fit.icp_max = std::max(fit.icp_max, e);
  }
  for (std::size_t k = 0; k < markers.landmark_points.size(); ++k) {
    const Eigen::Vector3d p =
        pf::baselines::position_of(markers.landmark_points[k], d.vertices, sphere.triangles);
    fit.landmark_max = std::max(fit.landmark_max, (p - markers.landmark_targets[k]).norm());
  }
  return fit;
}

Deformation harmonic(const Mesh& start, const SurfaceMarkers& markers,
                     pf::baselines::Smoothness smoothness) {
  pf::baselines::LaplacianDeformationOptions options;
  options.smoothness = smoothness;
  return pf::baselines::laplacian_deformation(start, markers, options);
}

double distance_to_ellipsoid(const Mesh& sphere, const Deformation& d) {
  Mesh result = sphere;
  result.vertices = d.vertices;
  return pf::surface_distances(result, stretched(pf::test::icosphere(5, 25.0)), 1.0).mean;
}

// With 300 markers every method meets them to a few hundredths of a millimetre and lands on
// the ellipsoid to 0.2 mm (its half-axes differ from the sphere's radius by 2.5-10 mm).
TEST(SurfaceDeformations, EachBaselineMeetsDenseMarkersOnAnEllipsoid) {
  const Mesh sphere = pf::test::icosphere(3, 25.0);
  const SurfaceMarkers markers = ellipsoid_markers(sphere, 300);
  const Deformation results[] = {harmonic(sphere, markers, pf::baselines::Smoothness::harmonic),
                                 harmonic(sphere, markers, pf::baselines::Smoothness::biharmonic),
                                 pf::baselines::nonrigid_icp(sphere, markers)};
  const char* const names[] = {"harmonic", "biharmonic", "nicp"};
  for (int m = 0; m < 3; ++m) {
    SCOPED_TRACE(names[m]);
    const Deformation& d = results[m];
    const MarkerFit fit = marker_fit(sphere, d, markers);
    EXPECT_LT(fit.icp_mean, 0.05);
    EXPECT_LT(fit.icp_max, 0.2);
    EXPECT_LT(fit.landmark_max, 0.2);
    EXPECT_LT(distance_to_ellipsoid(sphere, d), 0.2);
    EXPECT_GT(d.iterations, 1);  // the nearest points were re-found
  }
}

// Each iteration's energy, nearest points re-found, is below the one before.
TEST(SurfaceDeformations, LaplacianEnergyFallsEveryIteration) {
  const Mesh sphere = pf::test::icosphere(3, 25.0);
  for (const auto smoothness :
       {pf::baselines::Smoothness::harmonic, pf::baselines::Smoothness::biharmonic}) {
    const Deformation d = harmonic(sphere, ellipsoid_markers(sphere, 100), smoothness);
    ASSERT_GE(d.energies.size(), 3u);
    for (std::size_t i = 1; i < d.energies.size(); ++i) EXPECT_LT(d.energies[i], d.energies[i - 1]);
  }
}

// Between 20 sparse markers a membrane pulls the surface into tents at the markers; a thin plate
// bends smoothly between them and so follows the ellipsoid more closely.
TEST(SurfaceDeformations, BiharmonicIsSmootherThanHarmonicBetweenSparseMarkers) {
  const Mesh sphere = pf::test::icosphere(3, 25.0);
  const SurfaceMarkers markers = ellipsoid_markers(sphere, 14);
  const Deformation membrane = harmonic(sphere, markers, pf::baselines::Smoothness::harmonic);
  const Deformation plate = harmonic(sphere, markers, pf::baselines::Smoothness::biharmonic);
  const auto bend = [&](const Deformation& d) {
    const Eigen::VectorXd x =
        Eigen::Map<const Eigen::VectorXd>(d.vertices.data(), d.vertices.size());
    return pf::test::max_dihedral_bend_degrees(sphere.triangles, x);
  };
  EXPECT_LT(bend(plate), 0.7 * bend(membrane));
  EXPECT_LT(distance_to_ellipsoid(sphere, plate), 0.7 * distance_to_ellipsoid(sphere, membrane));
}

TEST(SurfaceDeformations, BadInputsAreClearErrors) {
  const Mesh sphere = pf::test::icosphere(2, 25.0);
  EXPECT_THROW(harmonic(sphere, SurfaceMarkers{}, pf::baselines::Smoothness::harmonic),
               std::invalid_argument);
  EXPECT_THROW(pf::baselines::nonrigid_icp(Mesh{}, ellipsoid_markers(sphere, 10)),
               std::invalid_argument);
  SurfaceMarkers three;
  three.icp_targets = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  EXPECT_THROW(pf::baselines::nonrigid_icp(sphere, three), std::invalid_argument);
}

}  // namespace
