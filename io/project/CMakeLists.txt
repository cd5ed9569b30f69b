# Projects (the app's file and `plasticfit-cli batch`'s input) and their autosave journal:
# Qt-free, shared by the CLI and the app.
add_library(pf_io_project STATIC
  edit_json.cpp
  journal.cpp
  project.cpp
  project_edit.cpp
  project_json.cpp
)
target_include_directories(pf_io_project PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(pf_io_project PUBLIC pf_core pf_io_common
  PRIVATE pf_io_markers pf_io_case nlohmann_json::nlohmann_json pf_warnings)
