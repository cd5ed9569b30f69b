# Fitting and reviewing in the app: the background fit runner, the fit and plot docks, the
# overlays and the exports. Qt widgets; VTK stays inside pf_viewers.

add_library(pf_gui_fitting STATIC
  fit_color_fields.cpp
  fit_export.cpp
  fit_job.cpp
  fit_outcome.cpp
  fit_panel.cpp
  fit_plots.cpp
  fit_review.cpp
  fit_runner.cpp
  fit_settings_form.cpp
  fitting_ui.cpp
  overlay_controls.cpp
  plot_widget.cpp
  template_loader.cpp
)
set_target_properties(pf_gui_fitting PROPERTIES AUTOMOC ON)
target_include_directories(pf_gui_fitting PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(pf_gui_fitting
  PUBLIC pf_viewers pf_io_case pf_io_project pf_core Qt5::Widgets
  PRIVATE pf_gui_dialogs pf_fit_job pf_io_mesh pf_io_volume nlohmann_json::nlohmann_json pf_warnings)
