# The fit job: case loading, the carried high-resolution surface, and `plasticfit-cli fit` and
# `batch` run end to end on tiny attached cases and projects.
pf_add_gtest(test_fit_job
  SOURCES test_fit_case.cpp test_embedded_surface.cpp
  LIBS pf_io_case pf_io_markers pf_core pf_test_support
  LABELS fit_job)

# Templates loaded as the commands do (kept or remeshed) and the surface a fit writes.
pf_add_gtest(test_template_loading
  SOURCES test_template_loading.cpp
  LIBS pf_fit_job pf_io_mesh pf_test_support pf_test_battery nlohmann_json::nlohmann_json
  LABELS fit_job)

pf_add_gtest(test_fit_command
  SOURCES test_fit_command.cpp
  LIBS pf_io_mesh pf_io_markers nlohmann_json::nlohmann_json pf_test_support
  LABELS fit_job cli)

pf_add_gtest(test_batch_command
  SOURCES test_batch_command.cpp
  LIBS pf_io_project pf_io_mesh nlohmann_json::nlohmann_json pf_test_stretched_box
  LABELS fit_job cli)
