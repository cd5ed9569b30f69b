#include "viewers/mesh_to_vtk.h"

#include "core/geometry/tet_boundary.h"

#include <vtkCellArray.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>

namespace pf {
vtkSmartPointer<vtkPolyData> surface_polydata(const Mesh& mesh) {
  const Triangles triangles = mesh.triangles.rows() > 0 || !mesh.has_tets()
                                  ? mesh.triangles
                                  : boundary_triangles(mesh.tets);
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
