#include "core/numerics/conjugate_gradient.h"

#include "core/numerics/stopwatch.h"

#include <cmath>
#include <stdexcept>

namespace pf {

ConjugateGradientResult conjugate_gradient(
    const std::function<Eigen::VectorXd(const Eigen::VectorXd&)>& apply, const Eigen::VectorXd& h,
    double tolerance, int max_iterations) {
  const Stopwatch watch;
  ConjugateGradientResult out;
  out.y = Eigen::VectorXd::Zero(h.size());
  const double h_norm = h.norm();
  if (h_norm == 0.0) {
    out.converged = true;
    return out;
  }
  Eigen::VectorXd r = h;
  Eigen::VectorXd p = r;
  double rr = r.squaredNorm();
  while (out.iterations < max_iterations && std::sqrt(rr) > tolerance * h_norm) {
    const Eigen::VectorXd ap = apply(p);
    const double curvature = p.dot(ap);
    if (!(curvature > 0.0))
      throw std::runtime_error("conjugate gradients: the operator is not positive definite");
    const double alpha = rr / curvature;
    out.y += alpha * p;
    r -= alpha * ap;
    const double rr_next = r.squaredNorm();
    p = r + (rr_next / rr) * p;
    rr = rr_next;
    ++out.iterations;
  }
  out.relative_residual = std::sqrt(rr) / h_norm;
  out.converged = out.relative_residual <= tolerance;
  out.seconds = watch.seconds();
  return out;
}

}  // namespace pf
