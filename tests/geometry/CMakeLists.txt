# core/geometry: surface topology and checks, tet quality, material points, closest points,
# rigid and similarity transforms.
pf_add_gtest(test_geometry
  SOURCES test_material_point.cpp test_mesh_topology.cpp test_rigid_motion.cpp
    test_similarity_transform.cpp test_surface_check.cpp test_surface_closest_point.cpp test_tet_quality.cpp
  LIBS pf_core pf_test_support
  LABELS geometry)
