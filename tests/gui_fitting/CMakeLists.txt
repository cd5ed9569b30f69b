# Qt Test of fitting and reviewing in the app, under Xvfb: a fit run from the panel while the
# slices scroll, cancel keeping the best shape, the overlays and colourings, every export
# re-read, and the app's fit equal to plasticfit-cli's on the same case.
add_executable(test_gui_fitting test_gui_fitting.cpp ${PROJECT_SOURCE_DIR}/tests/gui/gui_test_scene.cpp)
set_target_properties(test_gui_fitting PROPERTIES AUTOMOC ON)
target_compile_definitions(test_gui_fitting PRIVATE
  PLASTICFIT_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  PLASTICFIT_TEST_OUTPUT="${PLASTICFIT_TEST_OUTPUT}")
target_link_libraries(test_gui_fitting PRIVATE pf_gui_app pf_gui_fitting pf_io_mesh pf_io_markers
  pf_test_support nlohmann_json::nlohmann_json Qt5::Test ${VTK_LIBRARIES} pf_warnings)
vtk_module_autoinit(TARGETS test_gui_fitting MODULES ${VTK_LIBRARIES})
add_test(NAME gui_fitting
  COMMAND xvfb-run -a -s "-screen 0 1600x1200x24" $<TARGET_FILE:test_gui_fitting>)
set_tests_properties(gui_fitting PROPERTIES TIMEOUT 300 LABELS gui)

pf_add_gtest(test_fit_figures
  SOURCES test_fit_figures.cpp
  LIBS pf_gui_fitting pf_core
  LABELS gui)

# Marking then fitting in one window: markers placed, Fit > Run, the errors in the marker list,
# the label map export re-read; the demo's ICP markers.
add_executable(test_gui_marked_fit test_gui_marked_fit.cpp)
set_target_properties(test_gui_marked_fit PROPERTIES AUTOMOC ON)
target_compile_definitions(test_gui_marked_fit PRIVATE
  PLASTICFIT_TEST_OUTPUT="${PLASTICFIT_TEST_OUTPUT}")
target_link_libraries(test_gui_marked_fit PRIVATE pf_gui_app pf_io_markers pf_io_mesh
  pf_io_volume pf_test_support Qt5::Test ${VTK_LIBRARIES} pf_warnings)
vtk_module_autoinit(TARGETS test_gui_marked_fit MODULES ${VTK_LIBRARIES})
add_test(NAME gui_marked_fit
  COMMAND xvfb-run -a -s "-screen 0 1600x1200x24" $<TARGET_FILE:test_gui_marked_fit>)
set_tests_properties(gui_marked_fit PROPERTIES TIMEOUT 300 LABELS gui)

# Nothing of a clinician's work is lost, no two patients mix: fits saved with the project and
# restored, a clean case per scan, a cancelled re-fit that keeps the result; and the app killed
# while it fits and after a fit (through plasticfit --test-script), then restarted.
add_executable(test_gui_case_safety test_gui_case_safety.cpp)
set_target_properties(test_gui_case_safety PROPERTIES AUTOMOC ON)
target_compile_definitions(test_gui_case_safety PRIVATE
  PLASTICFIT_TEST_OUTPUT="${PLASTICFIT_TEST_OUTPUT}"
  PLASTICFIT_APP="$<TARGET_FILE:plasticfit>")
add_dependencies(test_gui_case_safety plasticfit)
target_link_libraries(test_gui_case_safety PRIVATE pf_gui_app pf_io_markers pf_io_mesh
  pf_io_volume pf_io_project pf_test_support Qt5::Test ${VTK_LIBRARIES} pf_warnings)
vtk_module_autoinit(TARGETS test_gui_case_safety MODULES ${VTK_LIBRARIES})
add_test(NAME gui_case_safety
  COMMAND xvfb-run -a -s "-screen 0 1600x1200x24" $<TARGET_FILE:test_gui_case_safety>)
set_tests_properties(gui_case_safety PROPERTIES TIMEOUT 600 LABELS gui)
