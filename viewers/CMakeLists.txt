# VTK+Qt widgets: slice views, the 3D view and overlays. They know nothing of the optimizer.

# The views' geometry and contrast rules: plain Eigen, testable without a display.
add_library(pf_viewer_geometry STATIC
  slice_geometry.cpp
  window_level.cpp
)
target_include_directories(pf_viewer_geometry PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(pf_viewer_geometry PUBLIC pf_core PRIVATE pf_warnings)

add_library(pf_viewers STATIC
  cursor_crosshair.cpp
  four_up_view.cpp
  marker_glyphs.cpp
  mesh_coloring.cpp
  mesh_contour.cpp
  mesh_to_vtk.cpp
  render_widget.cpp
  slice_image.cpp
  slice_view.cpp
  slice_view_events.cpp
  surface_actor.cpp
  surface_picker.cpp
  view_labels.cpp
  viewer_scene.cpp
  volume_to_vtk.cpp
  volume_view_3d.cpp
)
set_target_properties(pf_viewers PROPERTIES AUTOMOC ON)
target_include_directories(pf_viewers PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(pf_viewers
  PUBLIC pf_viewer_geometry pf_core Qt5::Widgets Qt5::Gui
  PRIVATE ${VTK_LIBRARIES} pf_warnings)
vtk_module_autoinit(TARGETS pf_viewers MODULES ${VTK_LIBRARIES})
