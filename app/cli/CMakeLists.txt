# The headless command line: core and the Qt-free I/O libraries only, so it runs without X.
add_executable(plasticfit-cli
  main.cpp
  info_command.cpp
)
target_link_libraries(plasticfit-cli PRIVATE pf_core pf_io_volume pf_io_mesh pf_io_markers
  CLI11::CLI11 nlohmann_json::nlohmann_json pf_warnings)
install(TARGETS plasticfit-cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
target_compile_definitions(plasticfit-cli PRIVATE PLASTICFIT_VERSION="${PROJECT_VERSION}")
