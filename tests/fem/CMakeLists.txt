pf_add_gtest(test_fem
  SOURCES
    fem_test_support.cpp
    test_stable_neo_hookean.cpp
    test_tet_element.cpp
    test_elastic_model.cpp
    test_attachment_springs.cpp
    test_plastic_laplacian.cpp
    test_tet_mesh_check.cpp
    test_box_tet_mesh.cpp
    test_equilibrium_solver.cpp
  LIBS pf_core
  LABELS fem)
