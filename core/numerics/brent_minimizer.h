#pragma once
// The line search of the Gauss-Newton fit (paper §3.4): gradient-free 1-D minimization of the
// objective along the step, where every evaluation is an equilibrium solve that may fail.
#include <functional>
#include <optional>

namespace pf {

// f(eta): the objective at step eta, or std::nullopt (or +inf / NaN) when the equilibrium
// did not converge; failures count as +inf.
using LineFunction = std::function<std::optional<double>(double)>;

struct BrentOptions {
  double absolute_tolerance = 1e-3;  // on eta
  double relative_tolerance = 1e-4;  // on eta, times |eta|
  int max_evaluations = 20;
};

struct LineMinimum {
  double eta = 0.0;
  double value = 0.0;  // +inf when every evaluation failed
  int evaluations = 0;
  bool converged = false;  // bracket shrank below the tolerance within the evaluation cap
};

// Brent's method (golden section + parabolic interpolation; Brent 1973, Press et al. 2007) on
// the open interval (a, b): never evaluates the end points. A failed evaluation makes the
// step golden. Throws std::invalid_argument unless a < b and the options are positive.
LineMinimum brent_minimize(const LineFunction& f, double a, double b,
                           const BrentOptions& options = {});

struct LineSearchResult {
  LineMinimum minimum;
  bool full_step = false;  // eta = first_step was accepted without a search
  bool decreased = false;  // minimum.value < the current objective
};

// docs/design.md "Line-search policy": evaluate eta = first_step and accept it whenever it lowers
// the objective below `current_value` (no sufficient-decrease test: that made late iterations
// much slower); only otherwise run Brent on (0, first_step), with the tolerances on eta scaled by
// first_step. f may cache the equilibria it computes: the result says which eta to keep. When
// nothing decreases, the best eta found is still returned with decreased = false (the caller
// stops: the step is too small to make progress). Throws std::invalid_argument unless
// 0 < first_step <= 1.
LineSearchResult line_search_step(const LineFunction& f, double current_value,
                                  double first_step = 1.0, const BrentOptions& options = {});

}  // namespace pf
