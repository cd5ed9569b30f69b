#include "app/gui/marking/marker_display.h"

#include "viewers/four_up_view.h"
#include "viewers/marker_glyphs.h"
#include "viewers/slice_view.h"
#include "viewers/viewer_scene.h"
#include "viewers/volume_view_3d.h"

#include <QTimer>

#include <vtkCommand.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>

#include <cmath>
#include <limits>

namespace pf {

QColor MarkerColors::of(MarkerKind kind, MarkerEnd end) {
  switch (kind) {
    case MarkerKind::landmark:
      return end == MarkerEnd::Template ? QColor(255, 150, 0) : QColor(170, 255, 0);
    case MarkerKind::icp:
      return QColor(0, 200, 255);
    case MarkerKind::attachment:
      return QColor(190, 120, 255);
  }
  return QColor(255, 255, 255);
}

namespace {

// A marker point as drawn in one view.
struct ShownPoint {
  MarkerId id;
  int organ;
  MarkerKind kind;
  MarkerEnd end;
  Eigen::Vector3d position;  // where it is (not where it is drawn)
};

struct ViewOverlay {
  QWidget* area;
  SliceView* slice;  // nullptr: the 3D view
  VolumeView3D* view_3d;
  vtkSmartPointer<vtkRenderer> renderer;
  std::unique_ptr<MarkerGlyphs> glyphs;
  std::vector<ShownPoint> shown;

  QPoint positionOf(const Eigen::Vector3d& lps) const {
    return slice ? slice->positionOfLps(lps) : view_3d->positionOfLps(lps);
  }
};

}  // namespace

struct MarkerDisplay::Impl {
  MarkerDocument* document;
  ViewerScene* scene;
  std::vector<ViewOverlay> views;

  void update(ViewOverlay& view) {
    view.shown.clear();
    std::vector<MarkerDot> dots;
    std::vector<MarkerLink> links;
    Eigen::Vector3d normal = Eigen::Vector3d::Zero();
    double half_slice = std::numeric_limits<double>::infinity(), lift = 0.0;
    const Eigen::Vector3d cursor = scene->cursor();
    if (view.slice) {
      normal = slice_axes(view.slice->orientation()).toward_viewer;
      half_slice = 0.5 * view.slice->sliceStep() + 1e-6;
      // In front of the image and of the template contours (lifted by half a voxel).
      lift = view.slice->sliceStep();
    }
    const auto on_view = [&](const Eigen::Vector3d& p) {
      return p.allFinite() && std::abs(normal.dot(p - cursor)) <= half_slice;
    };
    const auto drawn_at = [&](const Eigen::Vector3d& p) {
      return view.slice ? Eigen::Vector3d(p - normal * normal.dot(p - cursor) + normal * lift) : p;
    };
    for (int organ = 0; organ < document->organCount(); ++organ)
      for (MarkerKind kind : all_marker_kinds) {
        const MarkerId worst = document->worstMarker(organ, kind);
        for (const MarkerRecord& m : document->markers(organ, kind)) {
          const bool selected = document->isSelected(m.id);
          const bool highlighted = selected || m.id == worst;
          for (MarkerEnd end : {MarkerEnd::Template, MarkerEnd::Scan}) {
            const bool pair_end = end == MarkerEnd::Template;
            if (pair_end && kind != MarkerKind::landmark) continue;
            const Eigen::Vector3d& p = pair_end ? m.template_point : m.position;
            if (!on_view(p)) continue;
            const QColor color = selected        ? MarkerColors::selected()
                                 : m.id == worst ? MarkerColors::worst()
                                                 : MarkerColors::of(kind, end);
            dots.push_back({drawn_at(p), color, highlighted});
            view.shown.push_back({m.id, organ, kind, end, p});
          }
          if (kind == MarkerKind::landmark && m.hasPosition() && m.hasTemplatePoint() &&
              (on_view(m.position) || on_view(m.template_point)))
            links.push_back(
                {drawn_at(m.template_point), drawn_at(m.position), MarkerColors::link()});
        }
      }
    view.glyphs->show(dots, links);
  }

  // Before every render of a view, whoever asked for it (a slice view following the cursor,
  // a rotation, our own request), the markers are brought up to date: never a second render.
  void beforeRender(vtkObject* caller, unsigned long, void*) {
    for (ViewOverlay& view : views)
      if (view.renderer == caller) {
        update(view);
        view.renderer->ResetCameraClippingRange();
      }
  }

  // MarkerRecord edits come in bursts (a stroke, an undo of many): render once after them.
  void requestRender() {
    if (render_pending) return;
    render_pending = true;
    QTimer::singleShot(0, owner, [this] {
      render_pending = false;
      for (ViewOverlay& view : views)
        if (view.area->isVisible()) view.renderer->GetRenderWindow()->Render();
    });
  }

  QObject* owner = nullptr;
  bool render_pending = false;
};

MarkerDisplay::MarkerDisplay(MarkerDocument* document, ViewerScene* scene, FourUpView* views,
                             QObject* parent)
    : QObject(parent), impl_(std::make_unique<Impl>()) {
  impl_->document = document;
  impl_->scene = scene;
  impl_->owner = this;
  for (SliceOrientation orientation : all_slice_orientations) {
    SliceView* slice = views->sliceView(orientation);
    impl_->views.push_back({slice->renderArea(),
                            slice,
                            nullptr,
                            slice->renderer(),
                            std::make_unique<MarkerGlyphs>(slice->renderer()),
                            {}});
  }
  VolumeView3D* view_3d = views->view3D();
  impl_->views.push_back({view_3d->renderArea(),
                          nullptr,
                          view_3d,
                          view_3d->renderer(),
                          std::make_unique<MarkerGlyphs>(view_3d->renderer()),
                          {}});
  for (ViewOverlay& view : impl_->views)
    view.renderer->AddObserver(vtkCommand::StartEvent, impl_.get(), &Impl::beforeRender);
  connect(document, &MarkerDocument::markersChanged, this, &MarkerDisplay::refresh);
  connect(document, &MarkerDocument::errorsChanged, this, &MarkerDisplay::refresh);
  connect(document, &MarkerDocument::selectionChanged, this, &MarkerDisplay::refresh);
  connect(document, &MarkerDocument::organsChanged, this, &MarkerDisplay::refresh);
}

MarkerDisplay::~MarkerDisplay() {
  for (ViewOverlay& view : impl_->views) view.renderer->RemoveObservers(vtkCommand::StartEvent);
}

void MarkerDisplay::refresh() { impl_->requestRender(); }

MarkerHit MarkerDisplay::hitAt(const QWidget* area, const QPoint& position, int organ,
                               MarkerKind kind, int pixels) const {
  MarkerHit hit;
  double nearest = pixels + 0.5;
  for (ViewOverlay& view : impl_->views) {
    if (view.area != area) continue;
    impl_->update(view);
    for (const ShownPoint& shown : view.shown) {
      if (shown.organ != organ || shown.kind != kind) continue;
      const QPoint d = view.positionOf(shown.position) - position;
      const double distance = std::hypot(d.x(), d.y());
      if (distance < nearest) {
        nearest = distance;
        hit = {shown.id, shown.end};
      }
    }
  }
  return hit;
}

}  // namespace pf
