#include "core/fem/attachment_springs.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace pf {

void validate_springs(const std::vector<AttachmentSpring>& springs, const Tetrahedra& tets) {
  for (std::size_t k = 0; k < springs.size(); ++k) {
    const AttachmentSpring& spring = springs[k];
    const std::string name = "spring " + std::to_string(k) + ": ";
    if (spring.point.tet < 0 || spring.point.tet >= tets.rows()) {
      throw std::invalid_argument(name + "tet " + std::to_string(spring.point.tet) +
                                  " is not in the mesh of " + std::to_string(tets.rows()) +
                                  " tets");
    }
    if (!spring.point.weights.allFinite() || !spring.target.allFinite() ||
        !std::isfinite(spring.stiffness)) {
      throw std::invalid_argument(name + "weights, target or stiffness are not finite");
    }
    if (spring.stiffness < 0.0) throw std::invalid_argument(name + "negative stiffness");
  }
}

double spring_energy(const std::vector<AttachmentSpring>& springs, const Tetrahedra& tets,
                     const Eigen::VectorXd& x) {
  double energy = 0.0;
  for (const AttachmentSpring& spring : springs) {
    energy += 0.5 * spring.stiffness *
              (material_point_position(spring.point, tets, x) - spring.target).squaredNorm();
  }
  return energy;
}

void add_spring_gradient(const std::vector<AttachmentSpring>& springs, const Tetrahedra& tets,
                         const Eigen::VectorXd& x, Eigen::VectorXd& gradient) {
  for (const AttachmentSpring& spring : springs) {
    const Eigen::Vector3d force =
        spring.stiffness * (material_point_position(spring.point, tets, x) - spring.target);
    for (int a = 0; a < 4; ++a)
      gradient.segment<3>(3 * tets(spring.point.tet, a)) += spring.point.weights(a) * force;
  }
}

void add_spring_hessian(const std::vector<AttachmentSpring>& springs, const Tetrahedra& tets,
                        SparseMatrixd& hessian) {
  for (const AttachmentSpring& spring : springs)
    for (int a = 0; a < 4; ++a)
      for (int b = 0; b < 4; ++b) {
        const double value = spring.stiffness * spring.point.weights(a) * spring.point.weights(b);
        for (int i = 0; i < 3; ++i) {
          const int row = 3 * tets(spring.point.tet, a) + i;
          const int col = 3 * tets(spring.point.tet, b) + i;
          // coeffRef on an entry missing from the pattern would insert it and invalidate the
          // CHOLMOD symbolic analysis: refuse instead.
          bool found = false;
          for (SparseMatrixd::InnerIterator it(hessian, col); it; ++it) {
            if (it.row() == row) {
              it.valueRef() += value;
              found = true;
              break;
            }
          }
          if (!found) {
            throw std::invalid_argument("spring Hessian: entry outside the stiffness pattern");
          }
        }
      }
}

}  // namespace pf
