# Qt Test of overlap removal in the app, under Xvfb: a project with two overlapping fitted
# spindle muscles, Fit > Remove overlaps between organs run in the background, the report and
# the saved project checked independently, the overlap highlight before and after rendered.
add_executable(test_gui_separation test_gui_separation.cpp
  ${PROJECT_SOURCE_DIR}/tests/gui/gui_test_scene.cpp
  ${PROJECT_SOURCE_DIR}/tests/contact/separation_cases.cpp)
set_target_properties(test_gui_separation PROPERTIES AUTOMOC ON)
target_compile_definitions(test_gui_separation PRIVATE
  PLASTICFIT_TEST_OUTPUT="${PLASTICFIT_TEST_OUTPUT}")
target_link_libraries(test_gui_separation PRIVATE pf_gui_app pf_gui_separation pf_fit_job
  pf_io_mesh pf_io_project pf_core pf_test_support Qt5::Test ${VTK_LIBRARIES} pf_warnings)
vtk_module_autoinit(TARGETS test_gui_separation MODULES ${VTK_LIBRARIES})
add_test(NAME gui_separation
  COMMAND xvfb-run -a -s "-screen 0 1600x1200x24" $<TARGET_FILE:test_gui_separation>)
set_tests_properties(gui_separation PROPERTIES TIMEOUT 300 LABELS "gui;separation")
