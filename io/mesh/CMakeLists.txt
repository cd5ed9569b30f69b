add_library(pf_io_mesh STATIC
  mesh_io.cpp
)
target_include_directories(pf_io_mesh PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(pf_io_mesh PUBLIC pf_core pf_io_common
  PRIVATE VTK::CommonCore VTK::CommonDataModel VTK::IOGeometry VTK::IOPLY VTK::IOLegacy VTK::IOXML
  pf_warnings)
