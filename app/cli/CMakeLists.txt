# The headless command line: core and the Qt-free I/O libraries only, so it runs without X.

# Iso-surfacing masks into templates (VTK filters, no rendering); its own library for its tests.
add_library(pf_mask_surface STATIC mask_surface.cpp)
target_include_directories(pf_mask_surface PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(pf_mask_surface PUBLIC pf_core PRIVATE VTK::CommonCore VTK::CommonDataModel
  VTK::FiltersCore VTK::FiltersGeneral VTK::ImagingCore VTK::ImagingGeneral pf_warnings)

# The evaluation commands' inputs (organ surfaces and reference masks), also read by the
# accuracy benchmark.
add_library(pf_evaluation_inputs STATIC evaluation_inputs.cpp)
target_include_directories(pf_evaluation_inputs PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(pf_evaluation_inputs PUBLIC pf_core pf_io_common PRIVATE pf_io_mesh
  pf_io_volume pf_warnings)

add_executable(plasticfit-cli
  main.cpp
  batch_command.cpp
  evaluate_command.cpp
  fit_command.cpp
  fit_estimate_report.cpp
  fit_task.cpp
  sigint_cancel.cpp
  info_command.cpp
  labelmap_command.cpp
  mesh_command.cpp
  organs_command.cpp
  separate_command.cpp
  sample_boundary_command.cpp
  simulate_command.cpp
  surface_command.cpp
  thread_limit.cpp
)
target_link_libraries(plasticfit-cli PRIVATE pf_core pf_fit_job pf_io_volume pf_io_mesh pf_io_markers
  pf_io_case pf_io_project pf_mask_surface pf_evaluation_inputs CLI11::CLI11 TBB::tbb nlohmann_json::nlohmann_json ${CMAKE_DL_LIBS} pf_warnings)
install(TARGETS plasticfit-cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
target_compile_definitions(plasticfit-cli PRIVATE PLASTICFIT_VERSION="${PROJECT_VERSION}")
