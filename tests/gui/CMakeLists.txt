# Display-free unit tests of the views' geometry and contrast rules.
pf_add_gtest(test_viewer_geometry
  SOURCES test_slice_geometry.cpp test_window_level.cpp
  LIBS pf_viewer_geometry
  LABELS gui)

# Qt Test of the application's views, run under Xvfb (VTK needs the xcb platform there:
# QT_QPA_PLATFORM=offscreen renders black).
add_executable(test_gui_viewers test_gui_viewers.cpp gui_test_scene.cpp)
set_target_properties(test_gui_viewers PROPERTIES AUTOMOC ON)
target_compile_definitions(test_gui_viewers PRIVATE
  PLASTICFIT_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  PLASTICFIT_TEST_OUTPUT="${PLASTICFIT_TEST_OUTPUT}")
target_link_libraries(test_gui_viewers PRIVATE pf_gui_app Qt5::Test ${VTK_LIBRARIES} pf_warnings)
vtk_module_autoinit(TARGETS test_gui_viewers MODULES ${VTK_LIBRARIES})
add_test(NAME gui_viewers
  COMMAND xvfb-run -a -s "-screen 0 1600x1200x24" $<TARGET_FILE:test_gui_viewers>)
set_tests_properties(gui_viewers PROPERTIES TIMEOUT 180 LABELS gui)
