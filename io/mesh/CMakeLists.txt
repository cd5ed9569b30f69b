add_library(pf_io_mesh STATIC
  mesh_io.cpp
  mesh_in_child.cpp
  mesh_format_checks.cpp
  text_lines.cpp
  obj_format.cpp
  stl_format.cpp
  tetgen_format.cpp
  veg_format.cpp
  vtk_mesh_conversion.cpp
  ply_structure.cpp
  vtk_messages.cpp
  vtk_formats.cpp
)
target_include_directories(pf_io_mesh PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(pf_io_mesh PUBLIC pf_core pf_io_common
  PRIVATE VTK::CommonCore VTK::CommonDataModel VTK::IOGeometry
  VTK::IOPLY VTK::IOLegacy VTK::IOXML pf_warnings)
