# The marker document without a display (GoogleTest).
pf_add_gtest(test_marker_document
  SOURCES test_marker_document.cpp test_marker_set_edit.cpp
  LIBS pf_gui_app
  LABELS gui)

# A marking session as a person does it, by simulated mouse clicks on the views, under Xvfb;
# and a crash test that kills the app while it marks and restarts it.
add_executable(test_gui_marking test_gui_marking.cpp
  ${PROJECT_SOURCE_DIR}/tests/gui/gui_test_scene.cpp)
set_target_properties(test_gui_marking PROPERTIES AUTOMOC ON)
target_compile_definitions(test_gui_marking PRIVATE
  PLASTICFIT_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  PLASTICFIT_TEST_OUTPUT="${PLASTICFIT_TEST_OUTPUT}"
  PLASTICFIT_APP="$<TARGET_FILE:plasticfit>")
add_dependencies(test_gui_marking plasticfit)
target_link_libraries(test_gui_marking PRIVATE pf_gui_app Qt5::Test ${VTK_LIBRARIES} pf_warnings)
vtk_module_autoinit(TARGETS test_gui_marking MODULES ${VTK_LIBRARIES})
add_test(NAME gui_marking
  COMMAND xvfb-run -a -s "-screen 0 1600x1200x24" $<TARGET_FILE:test_gui_marking>)
set_tests_properties(gui_marking PROPERTIES TIMEOUT 600 LABELS gui)
