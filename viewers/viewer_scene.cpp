#include "viewers/viewer_scene.h"

#include "viewers/mesh_to_vtk.h"
#include "viewers/slice_geometry.h"
#include "viewers/volume_to_vtk.h"

#include <vtkImageData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>

#include <stdexcept>
#include <string>
#include <vector>

namespace pf {

struct ViewerScene::Impl {
  struct SceneMesh {
    QString name;
    MeshRole role = MeshRole::markable;
    QColor color;
    vtkSmartPointer<vtkPolyData> surface;
    bool visible = true;
    MeshColoring coloring;
  };
  std::shared_ptr<const Volume> volume;
  vtkSmartPointer<vtkImageData> image;
  std::vector<SceneMesh> meshes;
  Eigen::Vector3d cursor = Eigen::Vector3d::Zero();
  WindowLevel window_level;
};

QColor mesh_palette_color(int index) {
  static const QColor palette[] = {QColor(255, 60, 60), QColor(60, 220, 60),  QColor(70, 140, 255),
                                   QColor(255, 200, 0), QColor(230, 70, 230), QColor(0, 220, 220)};
  return palette[index % (sizeof(palette) / sizeof(palette[0]))];
}

ViewerScene::ViewerScene(QObject* parent) : QObject(parent), impl_(std::make_unique<Impl>()) {}

ViewerScene::~ViewerScene() = default;

void ViewerScene::setVolume(std::shared_ptr<const Volume> volume) {
  // The old image shares the old voxel buffer: keep both alive until every view has switched.
  const std::shared_ptr<const Volume> old_volume = std::move(impl_->volume);
  const vtkSmartPointer<vtkImageData> old_image = impl_->image;
  impl_->volume = std::move(volume);
  impl_->image = impl_->volume ? voxel_space_image(impl_->volume) : nullptr;
  if (impl_->volume) {
    impl_->cursor = volume_centre(*impl_->volume);
    impl_->window_level = percentile_window_level(*impl_->volume);
  }
  emit volumeChanged();
  emit windowLevelChanged();
  emit cursorChanged(impl_->cursor);
}

const Volume* ViewerScene::volume() const { return impl_->volume.get(); }

std::shared_ptr<const Volume> ViewerScene::sharedVolume() const { return impl_->volume; }

vtkImageData* ViewerScene::voxelImage() const { return impl_->image; }

int ViewerScene::addMesh(const Mesh& mesh, const QString& name, MeshRole role) {
  const int index = meshCount();
  impl_->meshes.push_back(
      {name, role, mesh_palette_color(index), surface_polydata(mesh), true, {}});
  emit meshesChanged();
  return index;
}

int ViewerScene::meshCount() const { return static_cast<int>(impl_->meshes.size()); }

QString ViewerScene::meshName(int index) const { return impl_->meshes.at(index).name; }

MeshRole ViewerScene::meshRole(int index) const { return impl_->meshes.at(index).role; }

QColor ViewerScene::meshColor(int index) const { return impl_->meshes.at(index).color; }

vtkPolyData* ViewerScene::meshSurface(int index) const { return impl_->meshes.at(index).surface; }

void ViewerScene::removeAllMeshes() {
  impl_->meshes.clear();
  emit meshesChanged();
}

void ViewerScene::removeMesh(int index) {
  impl_->meshes.erase(impl_->meshes.begin() + index);
  emit meshesChanged();
}

void ViewerScene::setMeshVertices(int index, const Vertices& vertices) {
  vtkPoints* points = impl_->meshes.at(index).surface->GetPoints();
  if (points->GetNumberOfPoints() != vertices.rows()) {
    throw std::invalid_argument("setMeshVertices: " + std::to_string(vertices.rows()) +
                                " positions for a mesh of " +
                                std::to_string(points->GetNumberOfPoints()) + " vertices");
  }
  for (Eigen::Index v = 0; v < vertices.rows(); ++v)
    points->SetPoint(v, vertices(v, 0), vertices(v, 1), vertices(v, 2));
  points->Modified();
  impl_->meshes[index].surface->Modified();
  emit meshGeometryChanged(index);
}

void ViewerScene::setMeshVisible(int index, bool visible) {
  impl_->meshes.at(index).visible = visible;
  emit meshStyleChanged(index);
}

bool ViewerScene::meshVisible(int index) const { return impl_->meshes.at(index).visible; }

void ViewerScene::setMeshColor(int index, const QColor& color) {
  impl_->meshes.at(index).color = color;
  emit meshStyleChanged(index);
}

void ViewerScene::setMeshColoring(int index, MeshColoring coloring) {
  Impl::SceneMesh& mesh = impl_->meshes.at(index);
  const Eigen::Index expected =
      coloring.per_triangle ? mesh.surface->GetNumberOfPolys() : mesh.surface->GetNumberOfPoints();
  if (!coloring.empty() && coloring.values.size() != expected) {
    throw std::invalid_argument("setMeshColoring: " + std::to_string(coloring.values.size()) +
                                " values for " + std::to_string(expected) +
                                (coloring.per_triangle ? " triangles" : " vertices"));
  }
  mesh.coloring = std::move(coloring);
  emit meshStyleChanged(index);
}

const MeshColoring& ViewerScene::meshColoring(int index) const {
  return impl_->meshes.at(index).coloring;
}

Eigen::Vector3d ViewerScene::cursor() const { return impl_->cursor; }

void ViewerScene::setCursor(const Eigen::Vector3d& lps) {
  Eigen::Vector3d p = lps;
  if (impl_->volume) {
    const Eigen::Matrix3d direction = impl_->volume->direction();
    for (int axis = 0; axis < 3; ++axis)
      p = clamp_to_volume_along(*impl_->volume, p, direction.col(axis));
  }
  impl_->cursor = p;
  emit cursorChanged(p);
}

WindowLevel ViewerScene::windowLevel() const { return impl_->window_level; }

void ViewerScene::setWindowLevel(const WindowLevel& wl) {
  impl_->window_level = wl;
  emit windowLevelChanged();
}

bool ViewerScene::intensityAt(const Eigen::Vector3d& lps, float* value) const {
  if (!impl_->volume) return false;
  const Eigen::Vector3d ijk = impl_->volume->voxel_of_lps(lps);
  const Eigen::Vector3d rounded = ijk.array().round();
  if (!impl_->volume->contains_index(static_cast<int>(rounded.x()), static_cast<int>(rounded.y()),
                                     static_cast<int>(rounded.z())))
    return false;
  // Clamp into the voxel-centre box so the last half voxel still samples the edge voxels.
  const Eigen::Vector3d upper(impl_->volume->size[0] - 1, impl_->volume->size[1] - 1,
                              impl_->volume->size[2] - 1);
  *value = impl_->volume->sample(ijk.cwiseMax(Eigen::Vector3d::Zero()).cwiseMin(upper));
  return true;
}

}  // namespace pf
