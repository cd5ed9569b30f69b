pf_add_gtest(test_gauss_newton
  SOURCES fit_test_cases.cpp test_gauss_newton_step.cpp test_attached_fit.cpp
  LIBS pf_core pf_test_support
  LABELS gauss_newton)
