# core/geometry: the bounding-box tree, surface topology, self-intersections and checks, tet
# boundaries and quality, material points, closest points, rigid and similarity transforms.
pf_add_gtest(test_geometry
  SOURCES test_aabb_tree.cpp test_local_thickness.cpp test_material_point.cpp
    test_mesh_topology.cpp test_rigid_motion.cpp test_self_intersections.cpp
    test_similarity_transform.cpp test_surface_check.cpp test_surface_closest_point.cpp
    test_tet_boundary.cpp test_tet_quality.cpp
  LIBS pf_core pf_test_support
  LABELS geometry)
