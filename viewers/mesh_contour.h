#pragma once
// The intersection of a template surface with a slice plane (vtkCutter), drawn as lines in the
// mesh's colour; it follows the plane as the slice moves. Internal to pf_viewers.
#include <Eigen/Core>
#include <vtkSmartPointer.h>

class QColor;
class vtkActor;
class vtkCutter;
class vtkPlane;
class vtkPolyData;

namespace pf {

class MeshContour {
 public:
  MeshContour(vtkPolyData* surface, const QColor& color);
  ~MeshContour();
  MeshContour(const MeshContour&) = delete;
  MeshContour& operator=(const MeshContour&) = delete;

  // The plane through `point` with normal `normal`, both LPS; the lines are lifted by `lift` mm
  // along the normal so they draw over the image lying in the plane.
  void setPlane(const Eigen::Vector3d& point, const Eigen::Vector3d& normal, double lift);
  vtkActor* actor() const;

 private:
  vtkSmartPointer<vtkPlane> plane_;
  vtkSmartPointer<vtkCutter> cutter_;
  vtkSmartPointer<vtkActor> actor_;
};

}  // namespace pf
