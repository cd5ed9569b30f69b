# core/types: the volume's voxel-to-LPS geometry.
pf_add_gtest(test_types SOURCES test_volume_geometry.cpp LIBS pf_core LABELS types)
