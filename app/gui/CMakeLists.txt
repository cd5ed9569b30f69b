# The Qt application `plasticfit`. Everything but main() is a library the GUI tests link.
# The file dialogs every part of the app opens (the fit exports too).
add_library(pf_gui_dialogs STATIC file_dialogs.cpp)
target_include_directories(pf_gui_dialogs PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(pf_gui_dialogs PUBLIC Qt5::Widgets PRIVATE pf_warnings)

add_subdirectory(fitting)
add_subdirectory(separation)
add_library(pf_gui_app STATIC
  command_line.cpp
  demo_files.cpp
  dicom_series_dialog.cpp
  file_kinds.cpp
  file_opening.cpp
  main_window.cpp
  marked_fit.cpp
  marking/marker_display.cpp
  marking/marker_document.cpp
  marking/marker_files.cpp
  marking/marker_list_dock.cpp
  marking/marker_table_model.cpp
  marking/marking_tools.cpp
  marking/marking_workbench.cpp
  marking/tool_cursors.cpp
  organ_separation.cpp
  recent_files.cpp
  session/marker_set_edit.cpp
  session/project_session.cpp
  session/simulated_mouse.cpp
  session/test_script.cpp
  window_layout.cpp
)
set_target_properties(pf_gui_app PROPERTIES AUTOMOC ON)
target_include_directories(pf_gui_app PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_definitions(pf_gui_app PRIVATE
  PLASTICFIT_SOURCE_DEMO_DIR="${PROJECT_SOURCE_DIR}/resources/demo"
  PLASTICFIT_INSTALLED_DEMO_DIR="${CMAKE_INSTALL_FULL_DATADIR}/plasticfit/demo"
  PLASTICFIT_INSTALL_DATADIR="${CMAKE_INSTALL_DATADIR}"
  PLASTICFIT_BINARY_DIR="${PROJECT_BINARY_DIR}")
target_link_libraries(pf_gui_app
  PUBLIC pf_gui_dialogs pf_viewers pf_gui_fitting pf_gui_separation pf_io_volume pf_io_mesh pf_io_markers pf_io_case pf_io_project pf_io_common Qt5::Widgets
  PRIVATE ${VTK_LIBRARIES} pf_warnings)

add_executable(plasticfit main.cpp)
set_target_properties(plasticfit PROPERTIES AUTOMOC ON)
target_compile_definitions(plasticfit PRIVATE PLASTICFIT_VERSION="${PROJECT_VERSION}")
target_link_libraries(plasticfit PRIVATE pf_gui_app ${VTK_LIBRARIES} pf_warnings)
vtk_module_autoinit(TARGETS plasticfit MODULES ${VTK_LIBRARIES})
install(TARGETS plasticfit RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
