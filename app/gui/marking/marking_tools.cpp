#include "app/gui/marking/marking_tools.h"

#include "app/gui/marking/marker_display.h"
#include "app/gui/marking/tool_cursors.h"
#include "viewers/four_up_view.h"
#include "viewers/slice_geometry.h"
#include "viewers/slice_view.h"
#include "viewers/surface_picker.h"
#include "viewers/viewer_scene.h"
#include "viewers/volume_view_3d.h"

#include <Eigen/Geometry>
#include <Eigen/LU>
#include <QAction>
#include <QActionGroup>
#include <QApplication>
#include <QMouseEvent>
#include <QSet>

#include <algorithm>
#include <cmath>
#include <map>
#include <optional>
#include <set>
#include <stdexcept>

namespace pf {
namespace {

// Where the segment near -> far (a line of sight in the 3D view) first meets one of the three
// slice planes the view shows through the cursor, textured with the scan: they hide what lies
// behind them. Its parameter (0 at near, 1 at far), or 2 when it meets none.
double slice_plane_hit(const ViewerScene& scene, const Eigen::Vector3d& near_point,
                       const Eigen::Vector3d& far_point) {
  const Volume* volume = scene.volume();
  if (!volume) return 2.0;
  double first = 2.0;
  for (SliceOrientation orientation : all_slice_orientations) {
    const SliceGrid grid = slice_grid(*volume, orientation, scene.cursor());
    const Eigen::Matrix4d lps_to_plane = grid.plane_to_lps.inverse();
    const Eigen::Vector3d a = (lps_to_plane * near_point.homogeneous()).head<3>();
    const Eigen::Vector3d b = (lps_to_plane * far_point.homogeneous()).head<3>();
    if (a.z() == b.z()) continue;  // along the plane
    const double t = a.z() / (a.z() - b.z());
    if (t < 0.0 || t > 1.0) continue;
    // The image's pixel centres span the plane's extent.
    const Eigen::Vector3d p = a + t * (b - a);
    const Eigen::Vector2d end =
        grid.uv_origin + grid.spacing * Eigen::Vector2d(grid.columns - 1, grid.rows - 1);
    if (p.x() >= grid.uv_origin.x() && p.x() <= end.x() && p.y() >= grid.uv_origin.y() &&
        p.y() <= end.y())
      first = std::min(first, t);
  }
  return first;
}

MarkerKind kind_of(MarkingTool tool) {
  switch (tool) {
    case MarkingTool::Landmark:
      return MarkerKind::landmark;
    case MarkingTool::Attachment:
      return MarkerKind::attachment;
    default:
      return MarkerKind::icp;
  }
}

enum class Gesture { None, Click, DragMarker, Brush, Pan };

// What the left button started, from its press to its release.
struct Press {
  Gesture gesture = Gesture::None;
  QWidget* area = nullptr;
  SliceView* slice = nullptr;  // nullptr: the 3D view
  QPoint start;
  int farthest = 0;          // pixels from `start`, the most so far
  Eigen::Vector3d lps;       // the point the press meant (a click places it)
  MarkerHit hit;             // the marker being dragged
  MarkerRecord before;       // ... as it was at the press
  int bone_mesh = -1;        // the bone being painted
  std::vector<int> brushed;  // its vertices painted by this stroke
};

// The nearest surface of a 3D ray among some scene meshes.
struct SurfaceHit {
  int mesh = -1;
  Eigen::Vector3d point;
};

}  // namespace

struct MarkingTools::Impl {
  MarkingTools* self;
  MarkerDocument* document;
  MarkerDisplay* display;
  ViewerScene* scene;
  FourUpView* views;
  MarkingTool tool = MarkingTool::Navigate;
  std::map<MarkingTool, QAction*> actions;
  int organ = -1;
  QSet<QString> bones;
  std::map<QString, Eigen::MatrixX3d> bone_targets;
  double brush_radius = 4.0;
  std::map<int, std::unique_ptr<SurfacePicker>> pickers;  // by scene mesh index, built lazily
  Press press;
  bool forwarding = false;  // our own synthetic events pass through

  int meshIndex(const QString& name) const {
    for (int m = 0; m < scene->meshCount(); ++m)
      if (scene->meshName(m) == name) return m;
    return -1;
  }

  SurfacePicker& picker(int mesh) {
    auto& picker = pickers[mesh];
    if (!picker) picker = std::make_unique<SurfacePicker>(scene->meshSurface(mesh));
    return *picker;
  }

  int organMesh() const { return organ < 0 ? -1 : meshIndex(document->organName(organ)); }

  // The first surface along the line of sight through `position` in the 3D view, among the
  // active organ's template and the bones; none where a slice plane is in front of it.
  std::optional<SurfaceHit> hit3D(const QPoint& position) {
    Eigen::Vector3d near_point, far_point;
    views->view3D()->rayAtPosition(position, &near_point, &far_point);
    std::optional<SurfaceHit> best;
    double best_t = 2.0;
    for (int m = 0; m < scene->meshCount(); ++m) {
      if (m != organMesh() && !bones.contains(scene->meshName(m))) continue;
      const auto hit = picker(m).firstHit(near_point, far_point);
      if (hit && hit->t < best_t) {
        best_t = hit->t;
        best = SurfaceHit{m, hit->point};
      }
    }
    if (best && slice_plane_hit(*scene, near_point, far_point) < best_t) return std::nullopt;
    return best;
  }

  SliceView* sliceOf(QObject* area) const {
    for (SliceOrientation orientation : all_slice_orientations)
      if (views->sliceView(orientation)->renderArea() == area) return views->sliceView(orientation);
    return nullptr;
  }

  void forward(QEvent::Type type, const QPoint& position, Qt::MouseButton button,
               Qt::MouseButtons buttons) {
    QMouseEvent event(type, position, press.area->mapToGlobal(position), button, buttons,
                      Qt::NoModifier);
    forwarding = true;
    QApplication::sendEvent(press.area, &event);
    forwarding = false;
  }

  bool pressed(QWidget* area, SliceView* slice, QMouseEvent* mouse);
  bool moved(QMouseEvent* mouse);
  bool released(QMouseEvent* mouse);
  void click(SliceView* slice, const Eigen::Vector3d& lps);
  void paint(const Eigen::Vector3d& centre);
  void finishBrush();
};

bool MarkingTools::Impl::pressed(QWidget* area, SliceView* slice, QMouseEvent* mouse) {
  press = Press();
  press.area = area;
  press.slice = slice;
  press.start = mouse->pos();
  if (organ < 0) {
    emit self->message("Open a template mesh first: markers belong to a template.");
    return false;
  }
  const MarkerKind kind = kind_of(tool);
  const MarkerHit hit = display->hitAt(area, mouse->pos(), organ, kind, marker_grab_pixels);
  if (hit) {
    document->setSelection({hit.id});
    const MarkerRecord* m = document->marker(hit.id);
    const bool movable = slice ? kind != MarkerKind::attachment
                               : kind == MarkerKind::landmark && hit.end == MarkerEnd::Template;
    if (m->locked && movable) {
      emit self->message(QString("%1 is locked").arg(QString::fromStdString(m->label)));
      return true;
    }
    if (movable) {
      press.gesture = Gesture::DragMarker;
      press.hit = hit;
      press.before = *m;
      return true;
    }
    // A marker that cannot move here: selected, and the press navigates as usual.
    return slice != nullptr;
  }
  if (slice) {
    press.gesture = Gesture::Click;
    press.lps = slice->lpsAtPosition(mouse->pos());
    return true;
  }
  // 3D: a press off the surfaces the tool uses (or a landmark waiting for its scan point)
  // only rotates.
  const auto surface = hit3D(mouse->pos());
  if (!surface) return false;
  const bool on_bone = bones.contains(scene->meshName(surface->mesh));
  if (tool == MarkingTool::Attachment && on_bone) {
    press.gesture = Gesture::Brush;
    press.bone_mesh = surface->mesh;
    paint(surface->point);
    return true;
  }
  if (tool == MarkingTool::Landmark && !on_bone) {
    if (document->pendingLandmark(organ)) {
      emit self->message("Landmark: now click the same point in the scan, in a slice view.");
    } else {
      press.gesture = Gesture::Click;
      press.lps = surface->point;
    }
  }
  return false;  // VTK sees the press: a drag from here rotates
}

bool MarkingTools::Impl::moved(QMouseEvent* mouse) {
  const QPoint d = mouse->pos() - press.start;
  press.farthest = std::max(press.farthest, static_cast<int>(std::ceil(std::hypot(d.x(), d.y()))));
  switch (press.gesture) {
    case Gesture::DragMarker:
      if (press.slice) {
        document->previewMove(press.hit.id, press.hit.end,
                              press.slice->lpsAtPosition(mouse->pos()));
      } else {
        Eigen::Vector3d near_point, far_point;
        views->view3D()->rayAtPosition(mouse->pos(), &near_point, &far_point);
        const int mesh = organMesh();
        if (mesh < 0) return true;
        if (const auto hit = picker(mesh).firstHit(near_point, far_point))
          document->previewMove(press.hit.id, press.hit.end, hit->point);
      }
      return true;
    case Gesture::Brush:
      if (const auto surface = hit3D(mouse->pos()); surface && surface->mesh == press.bone_mesh)
        paint(surface->point);
      return true;
    case Gesture::Click:
      if (press.farthest <= click_tolerance_pixels) return press.slice != nullptr;
      if (!press.slice) {
        press.gesture = Gesture::None;  // it is a rotation
        return false;
      }
      // A drag, not a click: pan the slice as the middle button does.
      press.gesture = Gesture::Pan;
      forward(QEvent::MouseButtonPress, press.start, Qt::MiddleButton, Qt::MiddleButton);
      forward(QEvent::MouseMove, mouse->pos(), Qt::NoButton, Qt::MiddleButton);
      return true;
    case Gesture::Pan:
      forward(QEvent::MouseMove, mouse->pos(), Qt::NoButton, Qt::MiddleButton);
      return true;
    case Gesture::None:
      return false;
  }
  return false;
}

bool MarkingTools::Impl::released(QMouseEvent* mouse) {
  Press done = std::move(press);
  press = Press();
  const QPoint d = mouse->pos() - done.start;
  done.farthest = std::max(done.farthest, static_cast<int>(std::ceil(std::hypot(d.x(), d.y()))));
  const bool click = done.farthest <= click_tolerance_pixels;
  switch (done.gesture) {
    case Gesture::DragMarker:
      if (click) {
        // A click on a marker selects it; the hand's jitter does not move it.
        const MarkerRecord& b = done.before;
        document->previewMove(done.hit.id, done.hit.end,
                              done.hit.end == MarkerEnd::Scan ? b.position : b.template_point);
      }
      document->finishMove(done.hit.id, done.before);
      return true;
    case Gesture::Brush:
      press = std::move(done);
      finishBrush();
      press = Press();
      return true;
    case Gesture::Click:
      if (click) this->click(done.slice, done.lps);
      return done.slice != nullptr;
    case Gesture::Pan:
      press = done;
      forward(QEvent::MouseButtonRelease, mouse->pos(), Qt::MiddleButton, Qt::NoButton);
      press = Press();
      return true;
    case Gesture::None:
      return false;
  }
  return false;
}

void MarkingTools::Impl::click(SliceView* slice, const Eigen::Vector3d& lps) {
  if (tool == MarkingTool::Icp) {
    if (!slice) return;
    document->setSelection({document->placeIcpMarker(organ, lps)});
    return;
  }
  if (tool != MarkingTool::Landmark) {
    emit self->message("Attachments: press and drag on a bone in the 3D view.");
    return;
  }
  const MarkerId pending = document->pendingLandmark(organ);
  if (pending) {
    if (!slice) return;
    document->placeLandmarkScanPoint(pending, lps);
    document->setSelection({pending});
    emit self->message("Landmark placed. Next: its point on the template.");
    return;
  }
  Eigen::Vector3d on_template = lps;
  if (slice) {
    // On the template's contour: snap to its surface if the click is close enough to it.
    const int mesh = organMesh();
    if (mesh < 0) return;
    double distance = 0.0;
    on_template = picker(mesh).closestPoint(lps, &distance);
    const double reach = std::max(2.0, 2 * marker_grab_pixels * slice->millimetresPerPixel());
    if (distance > reach) {
      emit self->message(QString("Landmark: click on the template's contour (%1 mm away), or on "
                                 "the template in the 3D view.")
                             .arg(distance, 0, 'f', 1));
      return;
    }
  }
  document->setSelection({document->placeLandmarkTemplatePoint(organ, on_template)});
  emit self->message("Template point placed. Next: the same point in the scan (a slice view).");
}

void MarkingTools::Impl::paint(const Eigen::Vector3d& centre) {
  SurfacePicker& bone = picker(press.bone_mesh);
  const std::vector<int> vertices = bone.verticesWithin(centre, brush_radius);
  press.brushed.insert(press.brushed.end(), vertices.begin(), vertices.end());
}

void MarkingTools::Impl::finishBrush() {
  const QString bone_name = scene->meshName(press.bone_mesh);
  const std::string bone = bone_name.toStdString();
  std::set<int> taken;
  for (const MarkerRecord& m : document->markers(organ, MarkerKind::attachment))
    if (m.bone == bone) taken.insert(m.bone_vertex);
  const auto targets = bone_targets.find(bone_name);
  SurfacePicker& surface = picker(press.bone_mesh);
  std::vector<MarkerRecord> added;
  for (int v : std::set<int>(press.brushed.begin(), press.brushed.end())) {
    if (!taken.insert(v).second) continue;
    MarkerRecord m;
    m.kind = MarkerKind::attachment;
    m.bone = bone;
    m.bone_vertex = v;
    m.template_point = surface.vertex(v);
    m.position = targets != bone_targets.end() ? Eigen::Vector3d(targets->second.row(v).transpose())
                                               : m.template_point;
    added.push_back(m);
  }
  if (added.empty()) return;
  const auto count = added.size();
  const std::vector<MarkerId> ids = document->addMarkers(
      organ, std::move(added), QString("Attach %1 vertices of %2").arg(count).arg(bone_name));
  document->setSelection(ids);
  emit self->message(QString("%1 attachments on %2").arg(count).arg(bone_name));
}

MarkingTools::MarkingTools(MarkerDocument* document, MarkerDisplay* display, ViewerScene* scene,
                           FourUpView* views, QObject* parent)
    : QObject(parent), impl_(std::make_unique<Impl>()) {
  impl_->self = this;
  impl_->document = document;
  impl_->display = display;
  impl_->scene = scene;
  impl_->views = views;
  auto* group = new QActionGroup(this);
  struct ToolInfo {
    MarkingTool tool;
    const char* text;
    const char* shortcut;
    QChar letter;
    QColor color;
    const char* tip;
  };
  const ToolInfo tools[] = {
      {MarkingTool::Navigate, "&Navigate", "Esc", 'N', QColor(200, 200, 200),
       "Navigate: clicks move the linked cursor, no marking (Esc)"},
      {MarkingTool::Landmark, "&Landmark pair", "L", 'L',
       MarkerColors::of(MarkerKind::landmark, MarkerEnd::Template),
       "Landmark pair: click the template (3D or its contour), then the same point in the scan "
       "(L)"},
      {MarkingTool::Icp, "&ICP marker", "I", 'I',
       MarkerColors::of(MarkerKind::icp, MarkerEnd::Scan),
       "ICP marker: click on the organ boundary in a slice view (I)"},
      {MarkingTool::Attachment, "&Attachment", "A", 'A',
       MarkerColors::of(MarkerKind::attachment, MarkerEnd::Scan),
       "Attachment: paint the insertion region on a bone in the 3D view (A)"}};
  for (const ToolInfo& info : tools) {
    auto* action = new QAction(tool_icon(info.color, info.letter), info.text, group);
    action->setCheckable(true);
    action->setShortcut(QKeySequence(info.shortcut));
    action->setToolTip(info.tip);
    action->setStatusTip(info.tip);
    action->setObjectName(QString("tool_") + QString(info.letter));
    action->setChecked(info.tool == MarkingTool::Navigate);
    const MarkingTool tool = info.tool;
    connect(action, &QAction::triggered, this, [this, tool] { setTool(tool); });
    impl_->actions[tool] = action;
  }
  for (SliceOrientation orientation : all_slice_orientations)
    views->sliceView(orientation)->renderArea()->installEventFilter(this);
  views->view3D()->renderArea()->installEventFilter(this);

  connect(scene, &ViewerScene::meshesChanged, this, [this] {
    impl_->pickers.clear();
    for (int m = 0; m < impl_->scene->meshCount(); ++m) {
      const QString name = impl_->scene->meshName(m);
      if (impl_->bones.contains(name) || impl_->scene->meshRole(m) == MeshRole::review) continue;
      const int organ = impl_->document->addOrgan(name);
      if (impl_->organ < 0) setActiveOrgan(organ);
    }
  });
  connect(document, &MarkerDocument::organsChanged, this, [this] {
    if (impl_->organ >= impl_->document->organCount()) setActiveOrgan(-1);
    if (impl_->organ < 0 && impl_->document->organCount() > 0) setActiveOrgan(0);
  });
}

MarkingTools::~MarkingTools() = default;

MarkingTool MarkingTools::tool() const { return impl_->tool; }

void MarkingTools::setTool(MarkingTool tool) {
  impl_->tool = tool;
  impl_->press = Press();
  impl_->actions.at(tool)->setChecked(true);
  std::vector<QWidget*> areas{impl_->views->view3D()->renderArea()};
  for (SliceOrientation orientation : all_slice_orientations)
    areas.push_back(impl_->views->sliceView(orientation)->renderArea());
  const QCursor cursor =
      tool == MarkingTool::Navigate
          ? QCursor(Qt::ArrowCursor)
          : tool_cursor(
                MarkerColors::of(kind_of(tool), tool == MarkingTool::Landmark ? MarkerEnd::Template
                                                                              : MarkerEnd::Scan),
                tool == MarkingTool::Landmark ? 'L'
                : tool == MarkingTool::Icp    ? 'I'
                                              : 'A');
  for (QWidget* area : areas) {
    if (tool == MarkingTool::Navigate)
      area->unsetCursor();
    else
      area->setCursor(cursor);
  }
  emit toolChanged(tool);
}

QAction* MarkingTools::action(MarkingTool tool) const { return impl_->actions.at(tool); }

int MarkingTools::activeOrgan() const { return impl_->organ; }

void MarkingTools::setActiveOrgan(int organ) {
  if (organ >= impl_->document->organCount()) organ = -1;
  if (organ == impl_->organ) return;
  impl_->organ = organ;
  emit activeOrganChanged(organ);
}

void MarkingTools::addBone(const QString& mesh_name) { impl_->bones.insert(mesh_name); }

void MarkingTools::forgetBones() {
  impl_->bones.clear();
  impl_->bone_targets.clear();
}

bool MarkingTools::isBone(const QString& mesh_name) const {
  return impl_->bones.contains(mesh_name);
}

void MarkingTools::setBoneTargets(const QString& mesh_name, const Eigen::MatrixX3d& vertices) {
  const int mesh = impl_->meshIndex(mesh_name);
  if (mesh < 0 || !isBone(mesh_name))
    throw std::invalid_argument(mesh_name.toStdString() + " is not an open bone mesh");
  const int expected = impl_->picker(mesh).vertexCount();
  if (vertices.rows() != expected)
    throw std::invalid_argument("the patient's bone has " + std::to_string(vertices.rows()) +
                                " vertices, the bone " + mesh_name.toStdString() + " " +
                                std::to_string(expected) + ": not the same vertex order");
  impl_->bone_targets[mesh_name] = vertices;
  std::vector<MarkerRecord> changed;
  for (int organ = 0; organ < impl_->document->organCount(); ++organ)
    for (MarkerRecord m : impl_->document->markers(organ, MarkerKind::attachment))
      if (m.bone == mesh_name.toStdString() && m.bone_vertex >= 0) {
        m.position = vertices.row(m.bone_vertex).transpose();
        changed.push_back(m);
      }
  impl_->document->changeMarkers(changed, "Attachment targets from the patient's " + mesh_name);
}

double MarkingTools::brushRadius() const { return impl_->brush_radius; }

void MarkingTools::setBrushRadius(double mm) { impl_->brush_radius = mm; }

bool MarkingTools::eventFilter(QObject* watched, QEvent* event) {
  const QEvent::Type type = event->type();
  if (impl_->forwarding || impl_->tool == MarkingTool::Navigate ||
      (type != QEvent::MouseButtonPress && type != QEvent::MouseMove &&
       type != QEvent::MouseButtonRelease))
    return false;
  auto* area = qobject_cast<QWidget*>(watched);
  SliceView* slice = impl_->sliceOf(watched);
  switch (event->type()) {
    case QEvent::MouseButtonPress: {
      auto* mouse = static_cast<QMouseEvent*>(event);
      if (mouse->button() != Qt::LeftButton || mouse->modifiers() != Qt::NoModifier) return false;
      if (slice) area->setFocus();
      return impl_->pressed(area, slice, mouse);
    }
    case QEvent::MouseMove:
      if (impl_->press.area != watched) return false;
      return impl_->moved(static_cast<QMouseEvent*>(event));
    case QEvent::MouseButtonRelease: {
      auto* mouse = static_cast<QMouseEvent*>(event);
      if (mouse->button() != Qt::LeftButton || impl_->press.area != watched) return false;
      return impl_->released(mouse);
    }
    default:
      return false;
  }
}

}  // namespace pf
