#pragma once
// pf::Mesh <-> VTK datasets (internal to io/mesh; keeps VTK out of the public header).
#include "core/types/mesh.h"

#include <vtkSmartPointer.h>

#include <string>

class vtkDataSet;
class vtkPolyData;
class vtkUnstructuredGrid;

namespace pf::mesh_formats {

// Name of the field array holding a tet mesh's boundary triangles in a .vtu/.vtk, so that its
// cells stay a clean tet grid while the surface re-reads identically.
inline constexpr const char* kBoundaryTrianglesArray = "boundary_triangles";

// The triangles (of a surface, or the boundary of a tet mesh) with the point data, and the
// cell data when the cells are the triangles. Texture coordinates are not kept.
vtkSmartPointer<vtkPolyData> to_vtk_polydata(const Mesh& mesh);

// Tetrahedra (boundary triangles in the field data) or, for a surface, triangles; with the
// point and cell data. Texture coordinates are not kept.
vtkSmartPointer<vtkUnstructuredGrid> to_vtk_unstructured_grid(const Mesh& mesh);

// Tetrahedra and triangles of any dataset; quads and polygons fan-triangulated, strips split;
// vertex and line cells ignored. Throws FileError naming `path` for other cell types.
Mesh from_vtk_dataset(vtkDataSet& data, const std::string& path);

}  // namespace pf::mesh_formats
