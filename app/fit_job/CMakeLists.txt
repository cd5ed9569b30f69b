# The building blocks of a fit job, shared by plasticfit-cli and the app (Qt-free): template
# loading (surface -> tets), marker embedding, plastic-strain input, the output folder and the
# result files with the report, a project's organs as fit jobs, and the overlap removal between
# fitted organs (`separate`).
add_library(pf_fit_job STATIC
  fit_estimate.cpp
  fit_input_loading.cpp
  fit_outputs.cpp
  high_resolution_surface.cpp
  marker_embedding.cpp
  muscle_separation.cpp
  output_folder.cpp
  plastic_strain_input.cpp
  project_fit_case.cpp
  template_loading.cpp
)
target_include_directories(pf_fit_job PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(pf_fit_job PUBLIC pf_core pf_io_common pf_io_mesh pf_io_case pf_io_project
  PRIVATE nlohmann_json::nlohmann_json pf_warnings)
