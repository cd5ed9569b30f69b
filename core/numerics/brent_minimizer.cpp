#include "core/numerics/brent_minimizer.h"

#include <cmath>
#include <limits>
#include <stdexcept>

namespace pf {

namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

// Counts the call and maps failures (nullopt, NaN) to +inf.
class CountedFunction {
 public:
  explicit CountedFunction(const LineFunction& f) : f_(f) {}
  double operator()(double eta) {
    ++count_;
    const std::optional<double> value = f_(eta);
    return value && !std::isnan(*value) ? *value : kInfinity;
  }
  int count() const { return count_; }

 private:
  const LineFunction& f_;
  int count_ = 0;
};

double with_sign_of(double magnitude, double sign) {
  return sign >= 0.0 ? std::abs(magnitude) : -std::abs(magnitude);
}

}  // namespace

LineMinimum brent_minimize(const LineFunction& f, double a, double b, const BrentOptions& options) {
  if (!(a < b)) throw std::invalid_argument("Brent: the interval needs a < b");
  if (!(options.absolute_tolerance > 0.0) || !(options.relative_tolerance >= 0.0) ||
      options.max_evaluations < 1) {
    throw std::invalid_argument("Brent: tolerances and the evaluation cap must be positive");
  }
  const double golden = 0.5 * (3.0 - std::sqrt(5.0));
  CountedFunction eval(f);

  // Until one evaluation succeeds, back off towards a: a failed equilibrium usually means the
  // step is too long, and Brent's comparisons cannot order two failures.
  double x = a + golden * (b - a);
  double fx = eval(x);
  while (fx == kInfinity && eval.count() < options.max_evaluations) {
    b = x;
    x = a + golden * (b - a);
    fx = eval(x);
  }
  double w = x, v = x, fw = fx, fv = fx;
  double d = 0.0, e = 0.0;  // the last step and the one before
  LineMinimum out;
  while (true) {
    const double xm = 0.5 * (a + b);
    const double tol1 = options.relative_tolerance * std::abs(x) + options.absolute_tolerance;
    const double tol2 = 2.0 * tol1;
    if (fx < kInfinity && std::abs(x - xm) <= tol2 - 0.5 * (b - a)) {
      out.converged = true;
      break;
    }
    if (eval.count() >= options.max_evaluations) break;
    bool golden_step = true;
    if (std::abs(e) > tol1 && fx < kInfinity && fw < kInfinity && fv < kInfinity) {
      double r = (x - w) * (fx - fv);
      double q = (x - v) * (fx - fw);
      double p = (x - v) * q - (x - w) * r;
      q = 2.0 * (q - r);
      if (q > 0.0) p = -p;
      q = std::abs(q);
      const double e_before = e;
      // Accept the parabola's minimum only inside the bracket and when the step shrinks faster
      // than the one before last (else it can stall).
      if (std::abs(p) < std::abs(0.5 * q * e_before) && p > q * (a - x) && p < q * (b - x)) {
        e = d;
        d = p / q;
        const double u = x + d;
        if (u - a < tol2 || b - u < tol2) d = with_sign_of(tol1, xm - x);
        golden_step = false;
      }
    }
    if (golden_step) {
      e = (x >= xm) ? a - x : b - x;
      d = golden * e;
    }
    const double u = std::abs(d) >= tol1 ? x + d : x + with_sign_of(tol1, d);
    const double fu = eval(u);
    if (fu <= fx) {
      (u >= x ? a : b) = x;
      v = w, fv = fw;
      w = x, fw = fx;
      x = u, fx = fu;
    } else {
      (u < x ? a : b) = u;
      if (fu <= fw || w == x) {
        v = w, fv = fw;
        w = u, fw = fu;
      } else if (fu <= fv || v == x || v == w) {
        v = u, fv = fu;
      }
    }
  }
  out.eta = x;
  out.value = fx;
  out.evaluations = eval.count();
  return out;
}

LineSearchResult line_search_step(const LineFunction& f, double current_value, double first_step,
                                  const BrentOptions& options) {
  if (options.max_evaluations < 2)
    throw std::invalid_argument("line search: needs at least 2 evaluations");
  if (!(first_step > 0.0 && first_step <= 1.0))
    throw std::invalid_argument("line search: the first step must be in (0, 1]");
  LineSearchResult out;
  CountedFunction eval(f);
  const double first = eval(first_step);
  if (first < current_value) {
    out.minimum = {first_step, first, 1, true};
    out.full_step = true;
    out.decreased = true;
    return out;
  }
  BrentOptions rest = options;
  rest.max_evaluations = options.max_evaluations - 1;
  rest.absolute_tolerance = options.absolute_tolerance * first_step;
  out.minimum = brent_minimize(f, 0.0, first_step, rest);
  out.minimum.evaluations += 1;
  if (first < out.minimum.value) {
    out.minimum.eta = first_step;
    out.minimum.value = first;
  }
  out.decreased = out.minimum.value < current_value;
  return out;
}

}  // namespace pf
