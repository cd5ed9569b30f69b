#pragma once
// The linked cursor drawn in a slice view: two lines through the cursor along the view's
// right and up axes, across the whole slice. Internal to pf_viewers.
#include "viewers/slice_geometry.h"

#include <vtkSmartPointer.h>

class vtkActor;
class vtkPoints;
class vtkPolyData;

namespace pf {

class CursorCrosshair {
 public:
  CursorCrosshair();
  ~CursorCrosshair();

  // Lines through `cursor` spanning `grid`, lifted by `lift` mm toward the viewer.
  void update(const Eigen::Vector3d& cursor, const SliceGrid& grid, double lift);
  vtkActor* actor() const;

 private:
  vtkSmartPointer<vtkPoints> points_;
  vtkSmartPointer<vtkPolyData> lines_;
  vtkSmartPointer<vtkActor> actor_;
};

}  // namespace pf
