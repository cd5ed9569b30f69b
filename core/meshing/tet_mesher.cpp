#include "core/meshing/tet_mesher.h"

#include "core/geometry/surface_check.h"
#include "core/geometry/tet_boundary.h"
#include "core/geometry/tet_quality.h"

#include <tetgen.h>

#include <array>
#include <cmath>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace pf {

namespace {

std::string tetgen_switches(const TetMeshOptions& options) {
  if (!(options.max_volume >= 0.0) || !std::isfinite(options.max_volume)) {
    throw std::invalid_argument("tet meshing: the maximum tet volume must be >= 0 (0 = no bound)");
  }
  if (!(options.min_ratio == 0.0 || options.min_ratio >= 1.0) ||
      !std::isfinite(options.min_ratio)) {
    throw std::invalid_argument(
        "tet meshing: the radius-edge ratio bound must be >= 1 (or 0 to "
        "turn quality refinement off)");
  }
  if (!(options.min_dihedral_degrees >= 0.0 && options.min_dihedral_degrees < 70.0)) {
    throw std::invalid_argument("tet meshing: the dihedral angle bound must be in [0, 70) degrees");
  }
  // p: the input is a surface (PLC); Y: no Steiner points on it, so its triangles stay whole;
  // z: zero-based indices; Q: quiet.
  std::ostringstream out;
  out.precision(17);
  out << "pYzQ";
  if (options.min_ratio > 0.0) {
    out << 'q' << options.min_ratio;
    if (options.min_dihedral_degrees > 0.0) out << '/' << options.min_dihedral_degrees;
  }
  if (options.max_volume > 0.0) out << 'a' << options.max_volume;
  return out.str();
}

std::string tetgen_failure(int code) {
  switch (code) {
    case 1:
      return "TetGen ran out of memory (try a larger maximum tet volume)";
    case 2:
      return "TetGen hit an internal error";
    case 3:
      return "TetGen found a self-intersection of the surface";
    case 4:
      return "TetGen found a very small input feature (nearly touching parts of the surface)";
    case 5:
      return "TetGen found two very close surface triangles";
    case 10:
      return "TetGen rejected the input surface";
    default:
      return "TetGen failed with code " + std::to_string(code);
  }
}

// TetGen's output numbers the input points first in input order; this verifies that instead of
// trusting it, and maps output points to result rows otherwise.
std::vector<int> result_rows_of_tetgen_points(const Vertices& input, const tetgenio& out) {
  const int n_input = static_cast<int>(input.rows());
  const int n_out = out.numberofpoints;
  auto out_point = [&](int i) {
    return std::array<double, 3>{out.pointlist[3 * i], out.pointlist[3 * i + 1],
                                 out.pointlist[3 * i + 2]};
  };
  std::vector<int> rows(n_out);
  bool identity = n_out >= n_input;
  for (int i = 0; identity && i < n_input; ++i) {
    identity = out_point(i) == std::array<double, 3>{input(i, 0), input(i, 1), input(i, 2)};
  }
  if (identity) {
    for (int i = 0; i < n_out; ++i) rows[i] = i;
    return rows;
  }
  std::map<std::array<double, 3>, int> input_rows;
  for (int i = 0; i < n_input; ++i) input_rows[{input(i, 0), input(i, 1), input(i, 2)}] = i;
  std::vector<bool> seen(n_input, false);
  int next_steiner = n_input;
  for (int i = 0; i < n_out; ++i) {
    const auto found = input_rows.find(out_point(i));
    if (found == input_rows.end()) {
      rows[i] = next_steiner++;
    } else {
      rows[i] = found->second;
      seen[found->second] = true;
    }
  }
  for (int i = 0; i < n_input; ++i) {
    if (!seen[i]) {
      throw std::runtime_error("tet meshing: TetGen dropped surface vertex " + std::to_string(i));
    }
  }
  return rows;
}

// Every boundary face of the tets must be one input triangle, with the same outward orientation.
void check_surface_kept(const Mesh& mesh) {
  const std::vector<TetFace> faces = boundary_face_tets(mesh);
  const long n_boundary = static_cast<long>(tet_boundary_faces(mesh.tets).size());
  if (n_boundary != mesh.triangles.rows()) {
    throw std::runtime_error("tet meshing: TetGen changed the surface (" +
                             std::to_string(n_boundary) + " boundary faces for " +
                             std::to_string(mesh.triangles.rows()) + " input triangles)");
  }
  for (int i = 0; i < static_cast<int>(faces.size()); ++i) {
    const Eigen::Vector3i f = tet_face_vertices(mesh.tets, faces[i]);
    const Eigen::Vector3i t = mesh.triangles.row(i);
    const bool same_orientation = (f == t) || (f == Eigen::Vector3i(t[1], t[2], t[0])) ||
                                  (f == Eigen::Vector3i(t[2], t[0], t[1]));
    if (!same_orientation) {
      throw std::runtime_error("tet meshing: surface triangle " + std::to_string(i) +
                               " is an inward face of its tet");
    }
  }
}

}  // namespace

Mesh tetrahedralize_surface(const Vertices& vertices, const Triangles& triangles,
                            const TetMeshOptions& options) {
  std::string switches = tetgen_switches(options);
  check_surface_for_meshing(vertices, triangles);

  tetgenio in;
  in.firstnumber = 0;
  in.numberofpoints = static_cast<int>(vertices.rows());
  in.pointlist = new REAL[3 * in.numberofpoints];
  for (int i = 0; i < in.numberofpoints; ++i) {
    for (int k = 0; k < 3; ++k) in.pointlist[3 * i + k] = vertices(i, k);
  }
  // tetgenio's destructor frees these lists with delete[].
  in.numberoffacets = static_cast<int>(triangles.rows());
  in.facetlist = new tetgenio::facet[in.numberoffacets];
  for (int t = 0; t < in.numberoffacets; ++t) {
    tetgenio::facet& facet = in.facetlist[t];
    tetgenio::init(&facet);
    facet.numberofpolygons = 1;
    facet.polygonlist = new tetgenio::polygon[1];
    tetgenio::init(&facet.polygonlist[0]);
    facet.polygonlist[0].numberofvertices = 3;
    facet.polygonlist[0].vertexlist = new int[3];
    for (int k = 0; k < 3; ++k) facet.polygonlist[0].vertexlist[k] = triangles(t, k);
  }

  tetgenbehavior behavior;
  if (!behavior.parse_commandline(switches.data())) {
    throw std::logic_error("tet meshing: TetGen refused the switches " + switches);
  }
  if (behavior.maxvolume != (options.max_volume > 0.0 ? options.max_volume : -1.0) ||
      behavior.quality != (options.min_ratio > 0.0) ||
      (options.min_ratio > 0.0 && behavior.minratio != options.min_ratio)) {
    throw std::logic_error("tet meshing: TetGen read the switches " + switches + " differently");
  }
  tetgenio out;
  try {
    tetrahedralize(&behavior, &in, &out);
  } catch (int code) {
    throw std::runtime_error("tet meshing failed: " + tetgen_failure(code));
  }
  if (out.numberoftetrahedra == 0 || out.numberofcorners != 4) {
    throw std::runtime_error("tet meshing failed: TetGen produced no tetrahedra");
  }

  const std::vector<int> rows = result_rows_of_tetgen_points(vertices, out);
  Mesh mesh;
  mesh.vertices.resize(out.numberofpoints, 3);
  for (int i = 0; i < out.numberofpoints; ++i) {
    for (int k = 0; k < 3; ++k) mesh.vertices(rows[i], k) = out.pointlist[3 * i + k];
  }
  mesh.tets.resize(out.numberoftetrahedra, 4);
  for (int t = 0; t < out.numberoftetrahedra; ++t) {
    for (int k = 0; k < 4; ++k) mesh.tets(t, k) = rows[out.tetrahedronlist[4 * t + k]];
    const Eigen::Vector3d a = mesh.vertices.row(mesh.tets(t, 0)),
                          b = mesh.vertices.row(mesh.tets(t, 1)),
                          c = mesh.vertices.row(mesh.tets(t, 2)),
                          d = mesh.vertices.row(mesh.tets(t, 3));
    // TetGen orients tets the other way round; ours have positive signed volume.
    if (signed_volume(a, b, c, d) < 0.0) std::swap(mesh.tets(t, 2), mesh.tets(t, 3));
  }
  mesh.triangles = triangles;
  check_surface_kept(mesh);
  return mesh;
}

}  // namespace pf
