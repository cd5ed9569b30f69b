# core/fem: the stable neo-Hookean material, the plastically deformed tet and its derivatives,
# the elastic model and its sparsity patterns, attachment springs, the equilibrium solver, the
# 3-2-1 pin and the Fp clamp.
pf_add_gtest(test_fem
  SOURCES
    fem_test_support.cpp
    test_stable_neo_hookean.cpp
    test_tet_element.cpp
    test_elastic_model.cpp
    test_attachment_springs.cpp
    test_tet_mesh_check.cpp
    test_equilibrium_solver.cpp
    test_tet_block_pattern.cpp
    test_rigid_pin.cpp
    test_fp_clamp.cpp
  LIBS pf_core
  LABELS fem)
