# Label maps of surfaces, overlap and surface distances, clinician-like boundary points.
pf_add_gtest(test_evaluation
  SOURCES test_surface_voxelization.cpp test_overlap_metrics.cpp test_boundary_sampling.cpp
  LIBS pf_core pf_test_support
  LABELS evaluation)
