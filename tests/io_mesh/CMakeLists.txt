pf_add_gtest(test_io_mesh
  SOURCES test_mesh_round_trip.cpp test_obj_format.cpp test_stl_format.cpp
    test_tetgen_veg_formats.cpp test_vtk_formats.cpp test_mesh_write_failures.cpp
  LIBS pf_io_mesh pf_test_support VTK::CommonCore VTK::CommonDataModel VTK::IOXML
  LABELS io_mesh)
