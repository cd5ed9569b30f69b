pf_add_gtest(test_fit
  SOURCES test_brent_minimizer.cpp test_surface_closest_point.cpp test_woodbury_solver.cpp
  LIBS pf_core
  LABELS fit)
