# The classical deformations PlasticFit is measured against (harmonic, biharmonic, non-rigid
# ICP) and the marker layouts clinicians place, for the accuracy benchmark and its tests; not
# part of the engine.
add_library(pf_baselines STATIC
  laplacian_deformation.cpp marker_layouts.cpp nonrigid_icp.cpp sparse_rows.cpp
  surface_laplacian.cpp surface_markers.cpp surface_projection.cpp)
target_include_directories(pf_baselines PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(pf_baselines PUBLIC pf_core CHOLMOD::CHOLMOD PRIVATE pf_warnings)

# The accuracy benchmark's cases (real scans in tests/data, the synthetic kidney), the methods
# run as the fit job runs them, and their scores: bench_real_anatomy and the real-pair test.
add_library(pf_anatomy_cases STATIC anatomy_cases.cpp anatomy_methods.cpp anatomy_scores.cpp
  ../fit/kidney_case.cpp ../fit/fit_test_cases.cpp)
target_include_directories(pf_anatomy_cases PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(pf_anatomy_cases PUBLIC pf_baselines pf_core PRIVATE pf_fit_job
  pf_evaluation_inputs pf_mask_surface pf_io_volume pf_io_mesh pf_io_case pf_test_support pf_warnings)

pf_add_gtest(test_baselines
  SOURCES test_surface_laplacian.cpp test_surface_deformations.cpp test_marker_layouts.cpp
    ../fit/fit_test_cases.cpp
  LIBS pf_baselines pf_core pf_test_support
  LABELS baselines)

pf_add_gtest(test_real_pair
  SOURCES test_real_pair.cpp
  LIBS pf_anatomy_cases pf_test_support
  LABELS baselines fit)
