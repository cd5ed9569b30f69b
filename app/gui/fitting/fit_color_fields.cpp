#include "app/gui/fitting/fit_color_fields.h"

#include "core/geometry/surface_closest_point.h"
#include "core/geometry/tet_boundary.h"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

namespace pf {

Eigen::VectorXd distance_to_template_surface(const Mesh& tet_mesh, const Vertices& result) {
  SurfaceClosestPoints closest(tet_mesh);
  closest.update(as_position_vector(tet_mesh.vertices));
  Eigen::VectorXd distances =
      Eigen::VectorXd::Constant(result.rows(), std::numeric_limits<double>::quiet_NaN());
  for (Eigen::Index t = 0; t < tet_mesh.triangles.rows(); ++t)
    for (int c = 0; c < 3; ++c) {
      const int v = tet_mesh.triangles(t, c);
      if (std::isnan(distances[v]))
        distances[v] = closest.closest(result.row(v).transpose()).distance;
    }
  return distances;
}

Eigen::VectorXd per_boundary_triangle(const Mesh& tet_mesh, const Eigen::VectorXd& per_tet) {
  if (per_tet.size() != tet_mesh.tets.rows())
    throw std::invalid_argument("per_boundary_triangle: " + std::to_string(per_tet.size()) +
                                " values for " + std::to_string(tet_mesh.tets.rows()) + " tets");
  const std::vector<TetFace> faces = boundary_face_tets(tet_mesh);
  Eigen::VectorXd values(static_cast<Eigen::Index>(faces.size()));
  for (std::size_t t = 0; t < faces.size(); ++t)
    values[static_cast<Eigen::Index>(t)] = per_tet[faces[t].tet];
  return values;
}

}  // namespace pf
