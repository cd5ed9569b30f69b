# The plastic-strain engine and the plain data types every layer shares: one static library per
# area (core/<area>/), Eigen, CHOLMOD, TetGen and CGAL only (no Qt, VTK or ITK). The areas form a
# DAG, lowest first; an area's files include only its own headers and those of the areas it
# DEPENDS on (tests/architecture checks every #include against what is declared here). pf_core is
# all of them, for the layers above.

# pf_core_area(NAME SOURCES a.cpp ... DEPENDS area ... PUBLIC_LIBS ... PRIVATE_LIBS ...)
function(pf_core_area name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPENDS;PUBLIC_LIBS;PRIVATE_LIBS" ${ARGN})
  add_library(pf_core_${name} STATIC ${ARG_SOURCES})
  target_include_directories(pf_core_${name} PUBLIC ${PROJECT_SOURCE_DIR})
  list(TRANSFORM ARG_DEPENDS PREPEND pf_core_ OUTPUT_VARIABLE area_targets)
  target_link_libraries(pf_core_${name} PUBLIC Eigen3::Eigen ${area_targets} ${ARG_PUBLIC_LIBS}
    PRIVATE pf_warnings ${ARG_PRIVATE_LIBS})
  string(REPLACE ";" " " deps "${ARG_DEPENDS}")
  set_property(GLOBAL APPEND PROPERTY PF_CORE_AREAS "${name}: ${deps}")
  target_link_libraries(pf_core INTERFACE pf_core_${name})
endfunction()

add_library(pf_core INTERFACE)

# Dense and sparse linear algebra and 1-D minimization, knowing nothing of meshes.
pf_core_area(numerics
  SOURCES numerics/block_cholesky.cpp numerics/brent_minimizer.cpp numerics/conjugate_gradient.cpp
    numerics/openblas_kernels.cpp numerics/polar_decomposition.cpp numerics/single_threaded_blas.cpp
  PUBLIC_LIBS CHOLMOD::CHOLMOD PRIVATE_LIBS TBB::tbb)

# The plain data types: meshes, volumes (voxel-to-LPS geometry) and the clinician's markers.
pf_core_area(types SOURCES types/mesh.cpp types/volume.cpp)

# Rigid and similarity motions, surface and tet-mesh geometry, material points, closest points.
pf_core_area(geometry
  SOURCES geometry/aabb_tree.cpp geometry/embedded_surface.cpp geometry/local_thickness.cpp
    geometry/material_point.cpp geometry/mesh_topology.cpp geometry/rigid_motion.cpp geometry/self_intersections.cpp
    geometry/similarity_transform.cpp geometry/surface_check.cpp geometry/surface_closest_point.cpp
    geometry/tet_boundary.cpp geometry/tet_quality.cpp geometry/triangle_closest_point.cpp
  DEPENDS types PRIVATE_LIBS CGAL::CGAL)

# Binary masks of a scan, their boundary surfaces and contours, overlap and surface distances.
pf_core_area(imaging
  SOURCES imaging/binary_mask.cpp imaging/boundary_sampling.cpp imaging/mask_boundary_surface.cpp
    imaging/mask_comparison.cpp
    imaging/overlap_metrics.cpp imaging/slice_contours.cpp imaging/surface_voxelization.cpp
  DEPENDS types geometry PRIVATE_LIBS CGAL::CGAL)

# Tet meshes from closed surfaces (TetGen), isotropic remeshing (CGAL), meshes fit for
# simulation from any closed surface (remeshed when TetGen's tets are slivers), box meshes.
pf_core_area(meshing
  SOURCES meshing/box_tet_mesh.cpp meshing/isotropic_remesh.cpp meshing/meshing_report.cpp
    meshing/simulation_mesh.cpp meshing/tet_mesher.cpp
  DEPENDS types geometry PRIVATE_LIBS TetGen::TetGen CGAL::CGAL)

# The plastically deformed elastic model (paper §3.2, Appendix B) and its static equilibrium.
pf_core_area(fem
  SOURCES fem/attachment_springs.cpp fem/elastic_model.cpp fem/equilibrium_solver.cpp
    fem/fp_clamp.cpp fem/plastic_strain.cpp fem/principal_stretches.cpp fem/rigid_pin.cpp
    fem/stable_neo_hookean.cpp fem/tet_block_pattern.cpp fem/tet_element.cpp fem/tet_mesh_check.cpp
  DEPENDS types geometry PUBLIC_LIBS CHOLMOD::CHOLMOD PRIVATE_LIBS TBB::tbb)

# The fit of a template to markers (paper §3.3-3.7): plastic-strain Laplacian, Gauss-Newton with
# the Woodbury solve, the un-attached gauge, the stages. Its input carries the template's surface
# and how its tets were made (meshing).
pf_core_area(fit
  SOURCES fit/fit_defaults.cpp fit/fit_markers.cpp fit/gauss_newton_step.cpp fit/marker_frame.cpp
    fit/marker_rows.cpp fit/plastic_fit.cpp fit/plastic_laplacian.cpp fit/rigid_gauge.cpp
    fit/similarity_alignment.cpp fit/woodbury_solver.cpp
  DEPENDS types geometry numerics meshing fem PRIVATE_LIBS TBB::tbb)

# Interpenetration removal between muscles and against bones (paper §4.1.4).
pf_core_area(contact
  SOURCES contact/contact_region.cpp contact/contact_separation.cpp
    contact/penetration_detection.cpp
  DEPENDS types geometry fem PRIVATE_LIBS CGAL::CGAL TBB::tbb)

get_property(areas GLOBAL PROPERTY PF_CORE_AREAS)
list(JOIN areas "\n" areas)
file(WRITE "${PROJECT_BINARY_DIR}/core_areas.txt" "${areas}\n")
