# The plastic-strain engine and the plain data types every layer shares.
# Eigen, CHOLMOD, TetGen and CGAL only: no Qt, VTK or ITK here.
add_library(pf_core STATIC
  mesh.cpp
  mesh_topology.cpp
  volume.cpp
)
target_include_directories(pf_core PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(pf_core PUBLIC Eigen3::Eigen PRIVATE pf_warnings)
