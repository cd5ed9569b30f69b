# core/numerics: the supernodal multi-right-hand-side Cholesky, Brent's minimizer, conjugate
# gradients, the polar decomposition and its derivatives.
pf_add_gtest(test_numerics
  SOURCES test_block_cholesky.cpp test_brent_minimizer.cpp test_conjugate_gradient.cpp
    test_polar_decomposition.cpp
  LIBS pf_core pf_test_support
  LABELS numerics)
