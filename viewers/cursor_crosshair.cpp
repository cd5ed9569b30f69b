#include "viewers/cursor_crosshair.h"

#include <vtkActor.h>
#include <vtkCellArray.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>

namespace pf {

CursorCrosshair::CursorCrosshair()
    : points_(vtkSmartPointer<vtkPoints>::New()),
      lines_(vtkSmartPointer<vtkPolyData>::New()),
      actor_(vtkSmartPointer<vtkActor>::New()) {
  points_->SetNumberOfPoints(4);
  auto cells = vtkSmartPointer<vtkCellArray>::New();
  const vtkIdType horizontal[2] = {0, 1}, vertical[2] = {2, 3};
  cells->InsertNextCell(2, horizontal);
  cells->InsertNextCell(2, vertical);
  lines_->SetPoints(points_);
  lines_->SetLines(cells);
  auto mapper = vtkSmartPointer<vtkPolyDataMapper>::New();
  mapper->SetInputData(lines_);
  actor_->SetMapper(mapper);
  actor_->GetProperty()->SetColor(1.0, 0.85, 0.2);
  actor_->GetProperty()->SetOpacity(0.7);
  actor_->GetProperty()->LightingOff();
  actor_->PickableOff();
}

CursorCrosshair::~CursorCrosshair() = default;

void CursorCrosshair::update(const Eigen::Vector3d& cursor, const SliceGrid& grid, double lift) {
  const Eigen::Vector3d right = grid.plane_to_lps.col(0).head<3>();
  const Eigen::Vector3d up = grid.plane_to_lps.col(1).head<3>();
  const Eigen::Vector3d normal = grid.plane_to_lps.col(2).head<3>();
  const Eigen::Vector3d base = cursor + normal * lift;
  const double u0 = grid.uv_origin.x(), v0 = grid.uv_origin.y();
  const double u1 = u0 + grid.spacing * (grid.columns - 1);
  const double v1 = v0 + grid.spacing * (grid.rows - 1);
  const double u = right.dot(cursor), v = up.dot(cursor);
  const Eigen::Vector3d ends[4] = {base + right * (u0 - u), base + right * (u1 - u),
                                   base + up * (v0 - v), base + up * (v1 - v)};
  for (int p = 0; p < 4; ++p) points_->SetPoint(p, ends[p].data());
  points_->Modified();
}

vtkActor* CursorCrosshair::actor() const { return actor_; }

}  // namespace pf
