#pragma once
// The marker terms of the fit objective (paper Eq. 5–6, Appendix F): every landmark,
// attachment and ICP marker is ½ c_k |A_k x + b_k|² on a material point with b_k = -target.
// Landmarks and attachments are embedded once in the template; ICP markers get the closest
// point of the current surface, frozen during one Gauss–Newton iteration.
#include "core/fem/tet_block_pattern.h"
#include "core/geometry/material_point.h"
#include "core/geometry/surface_closest_point.h"
#include "core/types/markers.h"
#include "core/types/mesh.h"

#include <Eigen/Core>

#include <string>
#include <vector>

namespace pf {

// ½ c |A x - y|² (3 rows), or, for an ICP marker with a unit `normal`, ½ c (nᵀ(A x - y))²
// (1 row): the distance to the surface linearized at the closest point. Its gradient is exactly
// that of ½ c dist², and it leaves the closest point free to slide along the surface, which the
// 3-row form (the paper's) does not: with it, markers next to stiff attachments asked for
// spikes in Fp that the line search then cut to 1–2 % of the step.
struct MarkerTerm {
  MaterialPoint point;
  Eigen::Vector3d target = Eigen::Vector3d::Zero();
  double weight = 0.0;                               // c_k
  Eigen::Vector3d normal = Eigen::Vector3d::Zero();  // zero: all three directions

  bool along_normal() const { return normal.squaredNorm() > 0.0; }
  int row_count() const { return along_normal() ? 1 : 3; }
};

// Embeds each pair's template point as a material point of the template. Throws
// std::invalid_argument naming the kind and label of a point farther than `max_distance` (mm)
// outside the tet mesh, or a non-finite point.
std::vector<MaterialPoint> embed_fit_pairs(const MaterialPointEmbedder& embedder,
                                           const std::vector<MarkerPair>& pairs,
                                           const std::string& kind, double max_distance);

std::vector<MarkerTerm> marker_terms(const std::vector<MaterialPoint>& points,
                                     const std::vector<MarkerPair>& pairs, double weight);

// ICP terms for the surface of the last closest.update(x) (x as given to it): one per target,
// along the direction from the target to its closest point, or along the face normal when the
// target is on the surface.
std::vector<MarkerTerm> icp_terms(const SurfaceClosestPoints& closest, const Mesh& tet_mesh,
                                  const Eigen::VectorXd& x,
                                  const std::vector<Eigen::Vector3d>& targets, double weight);

// Number of rows of R (and of r̂) for these terms.
int marker_row_count(const std::vector<MarkerTerm>& terms);

// Σ ½ c_k |A_k x - y_k|².
double marker_energy(const std::vector<MarkerTerm>& terms, const Tetrahedra& tets,
                     const Eigen::VectorXd& x);

// r̂ = [√c_k (A_k x - y_k)] (or √c_k nᵀ(A_k x - y_k)) stacked.
Eigen::VectorXd scaled_marker_residuals(const std::vector<MarkerTerm>& terms,
                                        const Tetrahedra& tets, const Eigen::VectorXd& x);

// R = [√c_k A_k] (or √c_k nᵀ A_k) stacked (marker_row_count x 3n), so that Z = R J.
SparseMatrixd scaled_marker_rows(const std::vector<MarkerTerm>& terms, const Tetrahedra& tets,
                                 int vertex_count);

// |A_k x - y_k| per material point (mm).
std::vector<double> marker_distances(const std::vector<MaterialPoint>& points,
                                     const std::vector<MarkerPair>& pairs, const Tetrahedra& tets,
                                     const Eigen::VectorXd& x);

}  // namespace pf
