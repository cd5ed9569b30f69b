# Fit cases (folder or JSON file: template, markers, settings) and the fit's report: Qt-free,
# shared by the CLI's `fit` and the app.
add_library(pf_io_case STATIC
  fit_case.cpp
  fit_report.cpp
  fit_settings_json.cpp
)
target_include_directories(pf_io_case PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(pf_io_case PUBLIC pf_core pf_io_common pf_io_markers
  PRIVATE nlohmann_json::nlohmann_json pf_warnings)
