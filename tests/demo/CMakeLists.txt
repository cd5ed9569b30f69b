pf_add_gtest(test_demo_case
  SOURCES test_mask_surface.cpp test_demo_template.cpp
  LIBS pf_mask_surface pf_core pf_io_mesh pf_io_volume
  LABELS demo)
