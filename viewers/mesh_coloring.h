#pragma once
// A scalar field painted on a mesh's surface in the 3D view (distance to the template, a
// principal stretch, ...), with the range and title its colour bar shows.
#include <QString>

#include <Eigen/Core>

namespace pf {

struct MeshColoring {
  QString title;           // the colour bar's title, with its unit
  Eigen::VectorXd values;  // one per vertex, or one per surface triangle when per_triangle
  bool per_triangle = false;
  double minimum = 0.0;  // the colours span [minimum, maximum]
  double maximum = 1.0;

  bool empty() const { return values.size() == 0; }
};

// The field with its colour range set to the values' finite minimum and maximum (a flat field
// gets a range of 1 around its value, so the bar stays readable).
MeshColoring mesh_coloring(const QString& title, Eigen::VectorXd values, bool per_triangle);

}  // namespace pf
