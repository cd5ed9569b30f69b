# core/imaging: masks, slice outlines, label maps of surfaces, overlap and surface distances,
# clinician-like boundary points.
pf_add_gtest(test_imaging
  SOURCES test_binary_mask.cpp test_boundary_sampling.cpp test_overlap_metrics.cpp
    test_slice_contours.cpp test_surface_voxelization.cpp
  LIBS pf_core pf_test_support
  LABELS imaging)
