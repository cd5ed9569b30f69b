#include "viewers/mesh_contour.h"

#include <QColor>

#include <vtkActor.h>
#include <vtkCutter.h>
#include <vtkPlane.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>

namespace pf {

MeshContour::MeshContour(vtkPolyData* surface, const QColor& color)
    : plane_(vtkSmartPointer<vtkPlane>::New()),
      cutter_(vtkSmartPointer<vtkCutter>::New()),
      actor_(vtkSmartPointer<vtkActor>::New()) {
  cutter_->SetInputData(surface);
  cutter_->SetCutFunction(plane_);
  auto mapper = vtkSmartPointer<vtkPolyDataMapper>::New();
  mapper->SetInputConnection(cutter_->GetOutputPort());
  mapper->ScalarVisibilityOff();
  actor_->SetMapper(mapper);
  actor_->GetProperty()->SetColor(color.redF(), color.greenF(), color.blueF());
  actor_->GetProperty()->SetLineWidth(2.0);
  actor_->GetProperty()->LightingOff();
  actor_->PickableOff();
}

MeshContour::~MeshContour() = default;

void MeshContour::setPlane(const Eigen::Vector3d& point, const Eigen::Vector3d& normal,
                           double lift) {
  plane_->SetOrigin(point.x(), point.y(), point.z());
  plane_->SetNormal(normal.x(), normal.y(), normal.z());
  const Eigen::Vector3d offset = normal.normalized() * lift;
  actor_->SetPosition(offset.x(), offset.y(), offset.z());
}

vtkActor* MeshContour::actor() const { return actor_; }

}  // namespace pf
