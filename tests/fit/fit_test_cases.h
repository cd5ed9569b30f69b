#pragma once
// Synthetic attached fitting cases with a known truth (paper Fig. 4, 21, 2/14).
#include "core/fit/plastic_fit.h"
#include "core/types/mesh.h"

#include <Eigen/Core>

#include <functional>
#include <vector>

namespace pf::test {

using PointMap = std::function<Eigen::Vector3d(const Eigen::Vector3d&)>;

// A mesh with its vertices moved by `map`.
Mesh mapped_mesh(const Mesh& mesh, const PointMap& map);

// Uniformly spread random points on the boundary triangles of `mesh` (fixed seed).
std::vector<Eigen::Vector3d> surface_samples(const Mesh& mesh, int count, unsigned seed);

// Mean and max distance from the points to the boundary surface of `surface_mesh` (with tets).
struct Distances {
  double mean = 0, max = 0;
};
Distances distances_to_surface(const std::vector<Eigen::Vector3d>& points,
                               const Mesh& surface_mesh);

// The boundary vertices of a tet mesh (those used by its triangles).
std::vector<int> boundary_vertices(const Mesh& mesh);

// Vertex positions of the 3n vector x at the given vertices.
std::vector<Eigen::Vector3d> points_of(const Eigen::VectorXd& x, const std::vector<int>& vertices);

// Paper Fig. 4: a length x width x width beam along x (centred on the x axis), and the truth
// that bends it along a circular arc and stretches its middle 2x in y (smoothly 1 -> 2 -> 1).
struct BeamCase {
  Mesh mesh;
  PointMap truth;
  FitInput input;
  double length = 0;
};
// `scale` scales the whole case (1: a 100 x 20 x 20 mm beam).
BeamCase bent_stretched_beam(const Eigen::Vector3i& cells, int icp_markers, double scale = 1.0);

// Maximum angle (degrees) between the normals of two boundary triangles that share an edge:
// a discrete measure of the sharpest bend of the surface.
double max_dihedral_bend_degrees(const Triangles& triangles, const Eigen::VectorXd& x);

}  // namespace pf::test
