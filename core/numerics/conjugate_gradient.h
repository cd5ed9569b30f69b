#pragma once
// Matrix-free conjugate gradients for a symmetric positive definite operator: the baseline the
// paper compares its Woodbury solve against (Table 1).
#include <Eigen/Core>

#include <functional>

namespace pf {

struct ConjugateGradientResult {
  Eigen::VectorXd y;
  int iterations = 0;
  double relative_residual = 0.0;  // |h - A y| / |h| of the recursively updated residual
  bool converged = false;
  double seconds = 0.0;  // wall time of the iterations (seconds / iterations per step)
};

// Solves A y = h from y = 0 until |r| <= tolerance |h| or max_iterations.
ConjugateGradientResult conjugate_gradient(
    const std::function<Eigen::VectorXd(const Eigen::VectorXd&)>& apply, const Eigen::VectorXd& h,
    double tolerance, int max_iterations);

}  // namespace pf
