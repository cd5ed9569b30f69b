# The plastic-strain engine and the plain data types every layer shares.
# Eigen, CHOLMOD, TetGen and CGAL only: no Qt, VTK or ITK here.
add_library(pf_core STATIC
  aabb_tree.cpp
  attachment_springs.cpp
  binary_mask.cpp
  contact_region.cpp
  contact_separation.cpp
  boundary_sampling.cpp
  block_cholesky.cpp
  box_tet_mesh.cpp
  brent_minimizer.cpp
  conjugate_gradient.cpp
  elastic_model.cpp
  embedded_surface.cpp
  equilibrium_solver.cpp
  fit_defaults.cpp
  fit_markers.cpp
  fp_clamp.cpp
  gauss_newton_step.cpp
  isotropic_remesh.cpp
  material_point.cpp
  mesh.cpp
  marker_rows.cpp
  mask_boundary_surface.cpp
  mesh_topology.cpp
  openblas_kernels.cpp
  penetration_detection.cpp
  overlap_metrics.cpp
  marker_frame.cpp
  plastic_fit.cpp
  plastic_laplacian.cpp
  plastic_strain.cpp
  polar_decomposition.cpp
  principal_stretches.cpp
  rigid_gauge.cpp
  rigid_motion.cpp
  rigid_pin.cpp
  self_intersections.cpp
  similarity_alignment.cpp
  similarity_transform.cpp
  single_threaded_blas.cpp
  slice_contours.cpp
  stable_neo_hookean.cpp
  surface_closest_point.cpp
  surface_check.cpp
  surface_voxelization.cpp
  tet_block_pattern.cpp
  tet_boundary.cpp
  tet_element.cpp
  tet_mesh_check.cpp
  tet_mesher.cpp
  tet_quality.cpp
  volume.cpp
  woodbury_solver.cpp
)
target_include_directories(pf_core PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(pf_core PUBLIC Eigen3::Eigen PRIVATE pf_warnings)
target_link_libraries(pf_core PUBLIC CHOLMOD::CHOLMOD TBB::tbb)
target_link_libraries(pf_core PRIVATE TetGen::TetGen CGAL::CGAL)
