# The classical deformations PlasticFit is measured against (harmonic, biharmonic, non-rigid
# ICP) and the marker layouts clinicians place, for the accuracy benchmark and its tests; not
# part of the engine.
add_library(pf_baselines STATIC
  laplacian_deformation.cpp marker_layouts.cpp nonrigid_icp.cpp sparse_rows.cpp
  surface_laplacian.cpp surface_markers.cpp surface_projection.cpp)
target_include_directories(pf_baselines PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(pf_baselines PUBLIC pf_core CHOLMOD::CHOLMOD PRIVATE pf_warnings)

pf_add_gtest(test_baselines
  SOURCES test_surface_laplacian.cpp test_surface_deformations.cpp test_marker_layouts.cpp
    ../fit/fit_test_cases.cpp
  LIBS pf_baselines pf_core pf_test_support
  LABELS baselines)

