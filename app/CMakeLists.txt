add_subdirectory(cli)
if(PLASTICFIT_BUILD_GUI)
  add_subdirectory(gui)
endif()
