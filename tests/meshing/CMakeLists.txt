# core/meshing: TetGen meshes of closed surfaces, isotropic remeshing, meshes fit for simulation
# on the battery of shapes nobody tuned for, box meshes.
pf_add_gtest(test_meshing
  SOURCES test_box_tet_mesh.cpp test_isotropic_remesh.cpp test_simulation_mesh.cpp
    test_tet_mesher.cpp
  LIBS pf_core pf_test_support pf_test_battery
  LABELS meshing)

# The `mesh` command run as a process on files the test writes.
pf_add_gtest(test_mesh_cli SOURCES test_mesh_cli.cpp
  LIBS pf_core pf_io_mesh pf_test_support pf_test_battery
  LABELS meshing cli)
