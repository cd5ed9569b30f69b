#include "app/gui/separation/separation_overlay.h"

#include "viewers/viewer_scene.h"

#include <algorithm>

namespace pf {
namespace {

// The muscle's boundary triangles at `vertices`, with (`overlapping`) or without the rows in
// `rows` (sorted).
Mesh surface_part(const Mesh& tet_mesh, const Vertices& vertices, const std::vector<int>& rows,
                  bool overlapping) {
  Mesh part;
  part.vertices = vertices;
  const Eigen::Index count =
      overlapping ? static_cast<Eigen::Index>(rows.size())
                  : tet_mesh.triangles.rows() - static_cast<Eigen::Index>(rows.size());
  part.triangles.resize(count, 3);
  Eigen::Index next = 0;
  for (Eigen::Index t = 0; t < tet_mesh.triangles.rows(); ++t) {
    const bool listed = std::binary_search(rows.begin(), rows.end(), static_cast<int>(t));
    if (listed == overlapping) part.triangles.row(next++) = tet_mesh.triangles.row(t);
  }
  return part;
}

}  // namespace

SeparationOverlay::SeparationOverlay(ViewerScene* scene, QObject* parent)
    : QObject(parent), scene_(scene) {}

int SeparationOverlay::indexOf(const vtkPolyData* surface) const {
  for (int m = 0; m < scene_->meshCount(); ++m)
    if (scene_->meshSurface(m) == surface) return m;
  return -1;
}

bool SeparationOverlay::inScene() const {
  return std::any_of(parts_.begin(), parts_.end(),
                     [this](const Part& part) { return indexOf(part.surface) >= 0; });
}

void SeparationOverlay::clear() {
  // From the last: removing a mesh moves the later ones down.
  for (auto part = parts_.rbegin(); part != parts_.rend(); ++part) {
    const int index = indexOf(part->surface);
    if (index >= 0) scene_->removeMesh(index);
  }
  parts_.clear();
}

void SeparationOverlay::addPart(const Mesh& surface, const QString& name, const QColor& color,
                                Part part) {
  if (surface.triangles.rows() == 0) return;
  const int index = scene_->addMesh(surface, name, MeshRole::review);
  scene_->setMeshColor(index, color);
  part.surface = scene_->meshSurface(index);
  parts_.push_back(part);
}

void SeparationOverlay::show(const SeparationOutcome& outcome, const std::vector<QColor>& colors) {
  clear();
  const SeparationInput& input = outcome.separation.input;
  for (std::size_t i = 0; i < input.muscles.size(); ++i) {
    const SeparationMuscle& muscle = input.muscles[i];
    const QString name = QString::fromStdString(muscle.name);
    const int m = static_cast<int>(i);
    for (const bool before : {true, false}) {
      const Vertices& shape =
          before ? muscle.mesh.vertices : outcome.separation.result.muscles[i].vertices;
      const std::vector<int>& rows =
          before ? outcome.overlapping_before[i] : outcome.overlapping_after[i];
      const QString state = before ? " (before separation)" : " (separated)";
      addPart(surface_part(muscle.mesh, shape, rows, false), name + state, colors.at(i),
              {m, before, false, nullptr});
      addPart(surface_part(muscle.mesh, shape, rows, true), name + state + " overlap",
              highlightColor(), {m, before, true, nullptr});
    }
  }
  updateVisibility();
}

void SeparationOverlay::setShowingBefore(bool before) {
  showing_before_ = before;
  updateVisibility();
}

void SeparationOverlay::setVisible(bool visible) {
  visible_ = visible;
  updateVisibility();
}

void SeparationOverlay::updateVisibility() {
  for (const Part& part : parts_) {
    const int index = indexOf(part.surface);
    if (index >= 0) scene_->setMeshVisible(index, visible_ && part.before == showing_before_);
  }
}

int SeparationOverlay::partIndex(int muscle, bool before, bool overlapping) const {
  for (const Part& part : parts_)
    if (part.muscle == muscle && part.before == before && part.overlapping == overlapping)
      return indexOf(part.surface);
  return -1;
}

}  // namespace pf
