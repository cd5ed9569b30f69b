pf_add_gtest(test_core_data SOURCES test_binary_mask.cpp test_mesh_topology.cpp test_volume_geometry.cpp LIBS pf_core LABELS core)
