# Fitting and reviewing in the app: the background fit runner, the fit and plot docks, the
# overlays and the exports. Qt widgets; VTK stays inside pf_viewers.

# The CLI's case-to-input and result-mesh code, built from its sources (not copied) until it
# moves into a Qt-free library the CLI and the app both link.
add_library(pf_gui_cli_fit_code STATIC
  ${PROJECT_SOURCE_DIR}/app/cli/fit_outputs.cpp
  ${PROJECT_SOURCE_DIR}/app/cli/output_folder.cpp
  ${PROJECT_SOURCE_DIR}/app/cli/plastic_strain_input.cpp
  ${PROJECT_SOURCE_DIR}/app/cli/template_loading.cpp
)
target_include_directories(pf_gui_cli_fit_code PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(pf_gui_cli_fit_code PUBLIC pf_core pf_io_mesh pf_io_case PRIVATE pf_warnings)

add_library(pf_gui_fitting STATIC
  fit_color_fields.cpp
  fit_export.cpp
  fit_job.cpp
  fit_panel.cpp
  fit_plots.cpp
  fit_review.cpp
  fit_runner.cpp
  fit_settings_form.cpp
  fitting_ui.cpp
  overlay_controls.cpp
  plot_widget.cpp
)
set_target_properties(pf_gui_fitting PROPERTIES AUTOMOC ON)
target_include_directories(pf_gui_fitting PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(pf_gui_fitting
  PUBLIC pf_viewers pf_io_case pf_core Qt5::Widgets
  PRIVATE pf_gui_cli_fit_code pf_io_mesh pf_warnings)
