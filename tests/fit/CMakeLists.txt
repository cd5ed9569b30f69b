pf_add_gtest(test_fit
  SOURCES test_block_cholesky.cpp test_brent_minimizer.cpp test_surface_closest_point.cpp
    test_woodbury_solver.cpp
  LIBS pf_core pf_test_support
  LABELS fit)
