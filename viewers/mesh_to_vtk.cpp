#include "viewers/mesh_to_vtk.h"

#include <vtkCellArray.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>

#include <algorithm>
#include <array>
#include <map>

namespace pf {
namespace {

// Faces of the tets that belong to one tet only (the boundary), keeping each tet's orientation.
Triangles tet_boundary_faces(const Tetrahedra& tets) {
  static constexpr int face_corners[4][3] = {{1, 2, 3}, {0, 3, 2}, {0, 1, 3}, {0, 2, 1}};
  std::map<std::array<int, 3>, std::pair<int, std::array<int, 3>>> faces;
  for (Eigen::Index t = 0; t < tets.rows(); ++t) {
    for (const auto& corners : face_corners) {
      const std::array<int, 3> face{tets(t, corners[0]), tets(t, corners[1]), tets(t, corners[2])};
      std::array<int, 3> key = face;
      std::sort(key.begin(), key.end());
      auto [it, inserted] = faces.try_emplace(key, 0, face);
      ++it->second.first;
    }
  }
  std::vector<std::array<int, 3>> boundary;
  for (const auto& [key, count_face] : faces)
    if (count_face.first == 1) boundary.push_back(count_face.second);
  Triangles triangles(static_cast<Eigen::Index>(boundary.size()), 3);
  for (std::size_t f = 0; f < boundary.size(); ++f)
    for (int c = 0; c < 3; ++c) triangles(static_cast<Eigen::Index>(f), c) = boundary[f][c];
  return triangles;
}

}  // namespace

vtkSmartPointer<vtkPolyData> surface_polydata(const Mesh& mesh) {
  const Triangles triangles = mesh.triangles.rows() > 0 || !mesh.has_tets()
                                  ? mesh.triangles
                                  : tet_boundary_faces(mesh.tets);
  auto points = vtkSmartPointer<vtkPoints>::New();
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(mesh.vertices.rows());
  for (Eigen::Index v = 0; v < mesh.vertices.rows(); ++v)
    points->SetPoint(v, mesh.vertices(v, 0), mesh.vertices(v, 1), mesh.vertices(v, 2));
  auto cells = vtkSmartPointer<vtkCellArray>::New();
  for (Eigen::Index t = 0; t < triangles.rows(); ++t) {
    const vtkIdType ids[3] = {triangles(t, 0), triangles(t, 1), triangles(t, 2)};
    cells->InsertNextCell(3, ids);
  }
  auto polydata = vtkSmartPointer<vtkPolyData>::New();
  polydata->SetPoints(points);
  polydata->SetPolys(cells);
  return polydata;
}

}  // namespace pf
