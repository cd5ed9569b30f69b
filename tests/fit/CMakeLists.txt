# core/fit: the default weights, the marker terms and rows, the plastic-strain Laplacian, the
# Woodbury solve, the Gauss-Newton step, the similarity start, the un-attached gauge and marker
# frame, whole attached and un-attached fits.
pf_add_gtest(test_fit
  SOURCES fit_test_cases.cpp kidney_case.cpp test_attached_fit.cpp test_fit_defaults.cpp
    test_fit_markers.cpp test_gauss_newton_step.cpp test_marker_frame.cpp test_marker_rows.cpp
    test_plastic_laplacian.cpp test_rigid_gauge.cpp test_similarity_alignment.cpp
    test_unattached_fit.cpp test_woodbury_solver.cpp
  LIBS pf_core pf_test_support
  LABELS fit)

pf_add_gtest(test_unattached_cli
  SOURCES test_unattached_cli.cpp kidney_case.cpp fit_test_cases.cpp
  LIBS pf_core pf_io_mesh pf_io_markers nlohmann_json::nlohmann_json pf_test_support
  LABELS fit cli)
