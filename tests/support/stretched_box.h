#pragma once
// A tiny attached fit with a known answer: a box of `length` x 10 x 10 mm starting at x = x0,
// whose ends are attached to a copy `stretch` times longer along x, with ICP markers on that
// copy's long faces (a uniform Fp reaches it without stress). Used by the fit and batch tests,
// the cohort tests (many such subjects) and the estimate's calibration benchmark.
#include "core/types/markers.h"
#include "core/types/mesh.h"

#include <filesystem>

namespace pf::test {

struct StretchedBox {
  double x0, length, stretch;

  Eigen::Vector3d target(const Eigen::Vector3d& p) const;

  // The closed surface, a grid of about `spacing` mm on each face.
  Mesh surface(double spacing) const;

  // Attachments on both ends (8), ICP markers on the four long faces of the stretched box: 8
  // per cross-section, `sections` sections.
  MarkerSet markers(int sections = 5) const;

  // Mean distance of the result's vertices from where the rest vertices should go.
  double mean_error(const Mesh& result, const Mesh& rest) const;

  // A case folder as a user hands it to `fit`: template.obj, attachments.csv, icp.csv and,
  // with max_iterations_per_stage > 0, plasticfit.json with that cap.
  void write_case(const std::filesystem::path& dir, double spacing, int sections = 5,
                  int max_iterations_per_stage = 0) const;
};

}  // namespace pf::test
