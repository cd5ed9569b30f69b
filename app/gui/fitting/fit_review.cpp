#include "app/gui/fitting/fit_review.h"

#include "app/gui/fitting/fit_color_fields.h"
#include "core/fem/plastic_strain.h"
#include "core/fem/principal_stretches.h"
#include "viewers/viewer_scene.h"

namespace pf {

QString result_coloring_title(ResultColoring coloring) {
  switch (coloring) {
    case ResultColoring::Solid:
      return {};
    case ResultColoring::DistanceToTemplate:
      return "Distance to template (mm)";
    case ResultColoring::MaxPrincipalStretch:
      return "Max principal stretch";
    case ResultColoring::StretchRatio:
      return "Stretch ratio (max/min)";
  }
  return {};
}

FitReview::FitReview(ViewerScene* scene, QObject* parent) : QObject(parent), scene_(scene) {}

int FitReview::indexOf(const vtkPolyData* surface) const {
  if (!surface) return -1;
  for (int m = 0; m < scene_->meshCount(); ++m)
    if (scene_->meshSurface(m) == surface) return m;
  return -1;
}

int FitReview::templateIndex() const { return indexOf(template_surface_); }

int FitReview::resultIndex() const { return indexOf(result_surface_); }

int FitReview::carriedIndex() const { return indexOf(carried_surface_); }

void FitReview::clear() {
  // The last added first: removing a mesh moves those after it down one index.
  for (const vtkPolyData* surface : {carried_surface_, result_surface_, template_surface_}) {
    const int index = indexOf(surface);
    if (index >= 0) scene_->removeMesh(index);
  }
  carried_surface_ = result_surface_ = template_surface_ = nullptr;
  tet_mesh_ = {};
  shape_.resize(0, 3);
  s_.resize(0);
}

void FitReview::showTemplate(const Mesh& tet_mesh, const QString& name) {
  clear();
  tet_mesh_ = tet_mesh;
  shape_ = tet_mesh.vertices;
  s_.resize(0);
  template_surface_ = addMesh(tet_mesh, name + " (template)", template_color_, template_visible_);
  result_surface_ = addMesh(tet_mesh, name + " (result)", result_color_, result_visible_);
  updateColoring();
}

void FitReview::showSavedResult(const Mesh& result_tets, const FitResult& result,
                                const QString& name) {
  clear();
  tet_mesh_ = result_tets;
  shape_ = result_tets.vertices;
  s_ = result.s;
  result_surface_ = addMesh(result_tets, name + " (result)", result_color_, result_visible_);
  updateColoring();
}

const vtkPolyData* FitReview::addMesh(const Mesh& mesh, const QString& name, const QColor& color,
                                      bool visible) {
  const int index = scene_->addMesh(mesh, name, MeshRole::review);
  scene_->setMeshColor(index, color);
  scene_->setMeshVisible(index, visible);
  return scene_->meshSurface(index);
}

void FitReview::showShape(const Vertices& shape) {
  const int index = resultIndex();
  if (index < 0 || shape.rows() != tet_mesh_.vertices.rows()) return;
  shape_ = shape;
  scene_->setMeshVertices(index, shape_);
  if (coloring_ == ResultColoring::DistanceToTemplate) updateColoring();
}

void FitReview::showResult(const FitResult& result) {
  s_ = result.s;
  const Vertices shape = Eigen::Map<const Vertices>(result.x.data(), result.x.size() / 3, 3);
  showShape(shape);
  updateColoring();
}

void FitReview::showCarriedSurface(const Mesh& surface, const QString& name) {
  if (const int index = carriedIndex(); index >= 0) scene_->removeMesh(index);
  carried_surface_ =
      addMesh(surface, name + " (high-resolution result)", result_color_, result_visible_);
}

void FitReview::setColoring(ResultColoring coloring) {
  coloring_ = coloring;
  updateColoring();
}

void FitReview::updateColoring() {
  const int index = resultIndex();
  if (index < 0) return;
  const QString title = result_coloring_title(coloring_);
  if (coloring_ == ResultColoring::Solid) {
    scene_->setMeshColoring(index, {});
    return;
  }
  if (coloring_ == ResultColoring::DistanceToTemplate) {
    scene_->setMeshColoring(
        index, mesh_coloring(title, distance_to_template_surface(tet_mesh_, shape_), false));
    return;
  }
  // Before a fit the template is unstretched.
  const Eigen::VectorXd s =
      s_.size() > 0 ? s_ : identity_plastic_strains(static_cast<int>(tet_mesh_.tets.rows()));
  const PrincipalStretches stretches = principal_stretches(s);
  const Eigen::VectorXd per_tet = coloring_ == ResultColoring::MaxPrincipalStretch
                                      ? Eigen::VectorXd(stretches.col(0))
                                      : stretch_ratios(stretches);
  scene_->setMeshColoring(index,
                          mesh_coloring(title, per_boundary_triangle(tet_mesh_, per_tet), true));
}

void FitReview::setTemplateVisible(bool visible) {
  template_visible_ = visible;
  if (templateIndex() >= 0) scene_->setMeshVisible(templateIndex(), visible);
}

void FitReview::setResultVisible(bool visible) {
  result_visible_ = visible;
  if (resultIndex() >= 0) scene_->setMeshVisible(resultIndex(), visible);
}

void FitReview::setTemplateColor(const QColor& color) {
  template_color_ = color;
  if (templateIndex() >= 0) scene_->setMeshColor(templateIndex(), color);
}

void FitReview::setResultColor(const QColor& color) {
  result_color_ = color;
  if (resultIndex() >= 0) scene_->setMeshColor(resultIndex(), color);
}

}  // namespace pf
