pf_add_gtest(test_meshing
  SOURCES test_surfaces.cpp test_surface_check.cpp test_tet_mesher.cpp test_tet_quality.cpp
          test_material_point.cpp
  LIBS pf_core
  LABELS meshing)
target_include_directories(test_meshing PRIVATE ${PROJECT_SOURCE_DIR})

# The `mesh` command run as a process on files the test writes.
pf_add_gtest(test_mesh_cli SOURCES test_surfaces.cpp test_mesh_cli.cpp LIBS pf_core pf_io_mesh
  LABELS meshing cli)
target_include_directories(test_mesh_cli PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(test_mesh_cli PRIVATE PLASTICFIT_CLI="$<TARGET_FILE:plasticfit-cli>")
add_dependencies(test_mesh_cli plasticfit-cli)
