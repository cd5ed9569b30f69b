pf_add_gtest(test_meshing
  SOURCES test_surface_check.cpp test_tet_mesher.cpp test_tet_quality.cpp test_material_point.cpp
  LIBS pf_core pf_test_support
  LABELS meshing)

# The `mesh` command run as a process on files the test writes.
pf_add_gtest(test_mesh_cli SOURCES test_mesh_cli.cpp LIBS pf_core pf_io_mesh pf_test_support
  LABELS meshing cli)
