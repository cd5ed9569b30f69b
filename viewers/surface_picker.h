#pragma once
// Where the mouse meets a mesh surface: the first hit of a line of sight, the closest surface
// point to a point (snapping a click to a contour) and the vertices within a radius (an
// attachment brush). Locators are built once per surface (VTK, kept inside the .cpp).
#include <Eigen/Core>

#include <memory>
#include <optional>
#include <vector>

class vtkPolyData;

namespace pf {

class SurfacePicker {
 public:
  // `surface` (triangles, LPS mm) must stay alive and unchanged while this is used.
  explicit SurfacePicker(vtkPolyData* surface);
  ~SurfacePicker();
  SurfacePicker(const SurfacePicker&) = delete;
  SurfacePicker& operator=(const SurfacePicker&) = delete;

  vtkPolyData* surface() const;

  // The first intersection of the segment from -> to with the surface, and its parameter
  // along the segment (0 at `from`, 1 at `to`).
  struct Hit {
    Eigen::Vector3d point;
    double t = 0.0;
  };
  std::optional<Hit> firstHit(const Eigen::Vector3d& from, const Eigen::Vector3d& to) const;

  // The closest point of the surface and its distance (mm).
  Eigen::Vector3d closestPoint(const Eigen::Vector3d& point, double* distance) const;

  // The vertices within `radius` mm of `centre`, in increasing index order.
  std::vector<int> verticesWithin(const Eigen::Vector3d& centre, double radius) const;
  Eigen::Vector3d vertex(int index) const;
  int vertexCount() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace pf
