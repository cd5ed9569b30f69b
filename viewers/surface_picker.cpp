#include "viewers/surface_picker.h"

#include <vtkCellLocator.h>
#include <vtkGenericCell.h>
#include <vtkIdList.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>
#include <vtkStaticPointLocator.h>

#include <algorithm>
#include <cmath>

namespace pf {

struct SurfacePicker::Impl {
  vtkPolyData* surface;
  vtkSmartPointer<vtkCellLocator> cells = vtkSmartPointer<vtkCellLocator>::New();
  vtkSmartPointer<vtkStaticPointLocator> points = vtkSmartPointer<vtkStaticPointLocator>::New();
};

SurfacePicker::SurfacePicker(vtkPolyData* surface) : impl_(std::make_unique<Impl>()) {
  impl_->surface = surface;
  impl_->cells->SetDataSet(surface);
  impl_->cells->BuildLocator();
  impl_->points->SetDataSet(surface);
  impl_->points->BuildLocator();
}

SurfacePicker::~SurfacePicker() = default;

vtkPolyData* SurfacePicker::surface() const { return impl_->surface; }

std::optional<SurfacePicker::Hit> SurfacePicker::firstHit(const Eigen::Vector3d& from,
                                                          const Eigen::Vector3d& to) const {
  if (impl_->surface->GetNumberOfCells() == 0) return std::nullopt;
  double a[3] = {from.x(), from.y(), from.z()}, b[3] = {to.x(), to.y(), to.z()};
  double t = 0.0, x[3], pcoords[3];
  int sub_id = 0;
  vtkIdType cell = -1;
  auto generic = vtkSmartPointer<vtkGenericCell>::New();
  if (!impl_->cells->IntersectWithLine(a, b, 0.0, t, x, pcoords, sub_id, cell, generic))
    return std::nullopt;
  return Hit{Eigen::Vector3d(x[0], x[1], x[2]), t};
}

Eigen::Vector3d SurfacePicker::closestPoint(const Eigen::Vector3d& point, double* distance) const {
  double p[3] = {point.x(), point.y(), point.z()}, closest[3] = {point.x(), point.y(), point.z()};
  double squared = 0.0;
  vtkIdType cell = -1;
  int sub_id = 0;
  if (impl_->surface->GetNumberOfCells() > 0)
    impl_->cells->FindClosestPoint(p, closest, cell, sub_id, squared);
  if (distance) *distance = impl_->surface->GetNumberOfCells() > 0 ? std::sqrt(squared) : INFINITY;
  return Eigen::Vector3d(closest[0], closest[1], closest[2]);
}

std::vector<int> SurfacePicker::verticesWithin(const Eigen::Vector3d& centre, double radius) const {
  auto ids = vtkSmartPointer<vtkIdList>::New();
  double c[3] = {centre.x(), centre.y(), centre.z()};
  impl_->points->FindPointsWithinRadius(radius, c, ids);
  std::vector<int> result;
  for (vtkIdType i = 0; i < ids->GetNumberOfIds(); ++i)
    result.push_back(static_cast<int>(ids->GetId(i)));
  std::sort(result.begin(), result.end());
  return result;
}

Eigen::Vector3d SurfacePicker::vertex(int index) const {
  double p[3];
  impl_->surface->GetPoint(index, p);
  return Eigen::Vector3d(p[0], p[1], p[2]);
}

int SurfacePicker::vertexCount() const {
  return static_cast<int>(impl_->surface->GetNumberOfPoints());
}

}  // namespace pf
