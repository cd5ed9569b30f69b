# Overlap removal between fitted organs in the app: the background runner, the overlay of the
# overlaps before and after, and the Separation dock. Qt widgets; VTK stays inside pf_viewers.
add_library(pf_gui_separation STATIC
  overlap_triangles.cpp
  separation_overlay.cpp
  separation_panel.cpp
  separation_runner.cpp
  separation_ui.cpp
)
set_target_properties(pf_gui_separation PROPERTIES AUTOMOC ON)
target_include_directories(pf_gui_separation PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(pf_gui_separation
  PUBLIC pf_viewers pf_fit_job pf_io_project pf_core Qt5::Widgets
  PRIVATE pf_warnings)
