#pragma once
// Reproducible random matrices for tests and benchmarks.
#include <Eigen/Core>

namespace pf::test {

// Independent standard normal entries from a Mersenne twister seeded with `seed`, filled
// column by column (the same seed gives the same matrix everywhere).
Eigen::MatrixXd gaussian_matrix(Eigen::Index rows, Eigen::Index cols, unsigned seed);

}  // namespace pf::test
