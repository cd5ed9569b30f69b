#pragma once
// A point of the template embedded in the tet mesh: the tet that holds it and its barycentric
// weights, so it moves with the mesh as x(mp) = sum_i weights[i] * x[tets(tet, i)].
#include "core/types/mesh.h"

#include <Eigen/Core>

#include <memory>

namespace pf {

struct MaterialPoint {
  int tet = -1;
  Eigen::Vector4d weights = Eigen::Vector4d::Zero();  // barycentric, sum 1
};

// Where the material point is for vertex positions x (3n, vertex-major; the rest shape or a
// deformed one; as_position_vector() views a Vertices matrix this way): A_k x of Appendix F.
Eigen::Vector3d material_point_position(const MaterialPoint& point, const Tetrahedra& tets,
                                        Eigen::Ref<const Eigen::VectorXd> x);

struct Embedding {
  MaterialPoint point;
  // Distance from the given point to where the material point is in the embedding mesh: 0 for
  // a point inside the mesh, the distance to the boundary for one outside (or snapped to it).
  double distance = 0.0;
};

// Embeds points given in the coordinates of a tet mesh (usually the template at rest) as
// material points. Built once per mesh; queries are logarithmic in the number of tets.
class MaterialPointEmbedder {
 public:
  // The boundary is mesh.triangles when present (each must be a boundary face of the tets),
  // else the faces of the tets that belong to one tet only. Throws std::invalid_argument for
  // a mesh without tets or a triangle that is not on the boundary of the tets.
  explicit MaterialPointEmbedder(const Mesh& tet_mesh);
  ~MaterialPointEmbedder();
  MaterialPointEmbedder(MaterialPointEmbedder&&) noexcept;
  MaterialPointEmbedder& operator=(MaterialPointEmbedder&&) noexcept;

  // A point inside the mesh gets the tet containing it and weights that reproduce it exactly
  // (up to round-off); a point outside gets the closest boundary point and its distance.
  Embedding embed(const Eigen::Vector3d& p) const;

  // The closest point on the boundary (for points marked on the surface): weights of the
  // boundary face's three corners, zero on the tet's opposite corner.
  Embedding snap_to_boundary(const Eigen::Vector3d& p) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace pf
