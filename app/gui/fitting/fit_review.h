#pragma once
// A fit as the views show it: the template and the result (live while the fit runs) as two
// scene meshes with their own colours and toggles (contours on the slices, paper Fig. 18-19),
// and the result painted in 3D by its distance to the template or its plastic stretches
// (Fig. 1d-e).
#include "core/fit/plastic_fit.h"
#include "core/types/mesh.h"

#include <QColor>
#include <QObject>
#include <QString>

#include <Eigen/Core>

class vtkPolyData;

namespace pf {

class ViewerScene;

enum class ResultColoring { Solid, DistanceToTemplate, MaxPrincipalStretch, StretchRatio };

// The colour bar's title for each field ("" for Solid).
QString result_coloring_title(ResultColoring coloring);

class FitReview : public QObject {
  Q_OBJECT

 public:
  explicit FitReview(ViewerScene* scene, QObject* parent = nullptr);

  // Replaces the meshes of a previous fit by `tet_mesh` as template and as result (the result
  // starts at the template).
  void showTemplate(const Mesh& tet_mesh, const QString& name);
  // Removes the template and result (a closed case).
  void clear();
  // A fit read back from its files: only the result is shown (the template at rest is not
  // saved; the distance colouring is then zero).
  void showSavedResult(const Mesh& result_tets, const FitResult& result, const QString& name);
  // The result's shape during a fit (vertices of the tet mesh).
  void showShape(const Vertices& shape);
  // The fit's outcome: its shape and plastic strains (for the stretch colourings).
  void showResult(const FitResult& result);
  // The case's high-resolution surface where the fit carried it, shown in the result's colour
  // (replacing the previous one; showTemplate removes it).
  void showCarriedSurface(const Mesh& surface, const QString& name);

  void setColoring(ResultColoring coloring);
  ResultColoring coloring() const { return coloring_; }
  void setTemplateVisible(bool visible);
  void setResultVisible(bool visible);
  void setTemplateColor(const QColor& color);
  void setResultColor(const QColor& color);
  QColor templateColor() const { return template_color_; }
  QColor resultColor() const { return result_color_; }

  // Scene indices of the two meshes, -1 when not shown (removed, or no fit yet).
  int templateIndex() const;
  int resultIndex() const;
  int carriedIndex() const;  // the carried high-resolution surface
  const Vertices& shape() const { return shape_; }

 private:
  int indexOf(const vtkPolyData* surface) const;
  const vtkPolyData* addMesh(const Mesh& mesh, const QString& name, const QColor& color,
                             bool visible);
  void updateColoring();

  ViewerScene* scene_;
  const vtkPolyData* template_surface_ = nullptr;
  const vtkPolyData* result_surface_ = nullptr;
  const vtkPolyData* carried_surface_ = nullptr;
  Mesh tet_mesh_;
  Vertices shape_;
  Eigen::VectorXd s_;  // the last result's plastic strains; empty: none yet
  ResultColoring coloring_ = ResultColoring::Solid;
  // Fig. 1 draws the template white and Fig. 18 the result green.
  QColor template_color_{255, 255, 255};
  QColor result_color_{40, 230, 40};
  bool template_visible_ = true;
  bool result_visible_ = true;
};

}  // namespace pf
