pf_add_gtest(test_polar SOURCES test_polar_decomposition.cpp LIBS pf_core LABELS polar)
