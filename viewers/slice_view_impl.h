#pragma once
// The state and VTK pipeline behind a SliceView, shared by its drawing (slice_view.cpp) and its
// mouse and key handling (slice_view_events.cpp). Internal to pf_viewers.
#include "viewers/cursor_crosshair.h"
#include "viewers/mesh_contour.h"
#include "viewers/render_widget.h"
#include "viewers/slice_image.h"
#include "viewers/slice_view.h"
#include "viewers/view_labels.h"
#include "viewers/viewer_scene.h"

#include <QVTKOpenGLNativeWidget.h>

#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>

#include <algorithm>
#include <memory>
#include <string>
#include <vector>

namespace pf {

enum class DragMode { None, Cursor, WindowLevel, Pan, Zoom };

struct SliceView::Impl {
  ViewerScene* scene;
  SliceOrientation orientation;
  SliceAxes axes;
  RenderWidget view;
  SliceImage image;
  CursorCrosshair crosshair;
  std::vector<std::unique_ptr<MeshContour>> contours;
  std::unique_ptr<ViewLabels> labels;
  bool camera_adjusted = false;  // zoomed or panned by the user: keep it on resize
  DragMode drag = DragMode::None;
  QPoint drag_start;
  QPoint drag_last;
  WindowLevel drag_start_window_level;
  std::string title;

  Impl(ViewerScene* s, SliceOrientation o)
      : scene(s), orientation(o), axes(slice_axes(o)), image(o) {}

  // Lines and crosshair sit this far in front of the image so the image never hides them.
  double lift() const { return 0.5 * image.grid().spacing; }

  Eigen::Vector3d displayToWorld(const QPoint& position) const {
    return widget_to_world(view, position, 0.0);
  }

  void updateLabels() {
    labels->setEdgeLetters(anatomical_letter(axes.up), anatomical_letter(-axes.up),
                           anatomical_letter(-axes.right), anatomical_letter(axes.right));
    title = slice_title(orientation, scene->cursor());
    labels->setTitle(title);
  }

  void followCursor() {
    const Eigen::Vector3d cursor = scene->cursor();
    image.setPlanePoint(cursor);
    crosshair.update(cursor, image.grid(), lift());
    for (auto& contour : contours) contour->setPlane(cursor, axes.toward_viewer, lift());
    // Keep zoom and pan: slide the camera along the normal onto the new plane.
    vtkCamera* camera = view.renderer->GetActiveCamera();
    Eigen::Vector3d focal, position;
    camera->GetFocalPoint(focal.data());
    camera->GetPosition(position.data());
    const double shift = axes.toward_viewer.dot(cursor - focal);
    focal += axes.toward_viewer * shift;
    position += axes.toward_viewer * shift;
    camera->SetFocalPoint(focal.data());
    camera->SetPosition(position.data());
    view.renderer->ResetCameraClippingRange();
    updateLabels();
  }

  void resetCamera() {
    const Volume* volume = scene->volume();
    if (!volume) return;
    const SliceGrid& grid = image.grid();
    const double width = grid.spacing * (grid.columns - 1);
    const double height = grid.spacing * (grid.rows - 1);
    const Eigen::Vector3d cursor = scene->cursor();
    const Eigen::Vector3d centre_uv_on_plane =
        (grid.plane_to_lps * Eigen::Vector4d(grid.uv_origin.x() + 0.5 * width,
                                             grid.uv_origin.y() + 0.5 * height, 0.0, 1.0))
            .head<3>();
    const Eigen::Vector3d focal =
        centre_uv_on_plane +
        axes.toward_viewer * axes.toward_viewer.dot(cursor - centre_uv_on_plane);
    const double distance = 2.0 * (width + height) + 100.0;
    const Eigen::Vector3d position = focal + axes.toward_viewer * distance;
    vtkCamera* camera = view.renderer->GetActiveCamera();
    camera->ParallelProjectionOn();
    camera->SetFocalPoint(focal.data());
    camera->SetPosition(position.data());
    camera->SetViewUp(axes.up.data());
    const double aspect =
        std::max(1, view.widget->width()) / double(std::max(1, view.widget->height()));
    camera->SetParallelScale(0.5 * std::max(height, width / aspect) * 1.05);
    view.renderer->ResetCameraClippingRange();
    camera_adjusted = false;
  }

  void rebuildContours() {
    for (auto& contour : contours) view.renderer->RemoveActor(contour->actor());
    contours.clear();
    for (int m = 0; m < scene->meshCount(); ++m) {
      contours.push_back(std::make_unique<MeshContour>(scene->meshSurface(m), scene->meshColor(m)));
      contours.back()->actor()->SetVisibility(scene->meshVisible(m));
      view.renderer->AddActor(contours.back()->actor());
    }
    followCursor();
  }

  void render() { view.widget->renderWindow()->Render(); }
};

}  // namespace pf
