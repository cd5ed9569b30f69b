# The headless command line: core and the Qt-free I/O libraries only, so it runs without X.

# Iso-surfacing masks into templates (VTK filters, no rendering); its own library for its tests.
add_library(pf_mask_surface STATIC mask_surface.cpp)
target_include_directories(pf_mask_surface PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(pf_mask_surface PUBLIC pf_core PRIVATE VTK::CommonCore VTK::CommonDataModel
  VTK::FiltersCore VTK::FiltersGeneral VTK::ImagingCore VTK::ImagingGeneral pf_warnings)

add_executable(plasticfit-cli
  main.cpp
  fit_command.cpp
  sigint_cancel.cpp
  info_command.cpp
  mesh_command.cpp
  separate_command.cpp
  simulate_command.cpp
  surface_command.cpp
)
target_link_libraries(plasticfit-cli PRIVATE pf_core pf_fit_job pf_io_volume pf_io_mesh pf_io_markers
  pf_io_case pf_mask_surface CLI11::CLI11 nlohmann_json::nlohmann_json pf_warnings)
install(TARGETS plasticfit-cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
target_compile_definitions(plasticfit-cli PRIVATE PLASTICFIT_VERSION="${PROJECT_VERSION}")
