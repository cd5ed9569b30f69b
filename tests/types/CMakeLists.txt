# core/types: meshes (bounds, validation) and the volume's voxel-to-LPS geometry.
pf_add_gtest(test_types SOURCES test_mesh.cpp test_volume_geometry.cpp LIBS pf_core LABELS types)
