#include "io/mesh/vtk_mesh_conversion.h"

#include "io/file_error.h"
#include "io/mesh/rows_to_matrix.h"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkCellType.h>
#include <vtkCellTypes.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkIdList.h>
#include <vtkIntArray.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkStringArray.h>
#include <vtkUnstructuredGrid.h>

#include <array>
#include <limits>
#include <sstream>
#include <vector>

namespace pf::mesh_formats {

namespace {

vtkSmartPointer<vtkPoints> to_vtk_points(const Vertices& vertices) {
  auto points = vtkSmartPointer<vtkPoints>::New();
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(vertices.rows());
  for (Eigen::Index v = 0; v < vertices.rows(); ++v) {
    points->SetPoint(v, vertices(v, 0), vertices(v, 1), vertices(v, 2));
  }
  return points;
}

template <typename Cells>
vtkSmartPointer<vtkCellArray> to_vtk_cells(const Cells& cells) {
  auto array = vtkSmartPointer<vtkCellArray>::New();
  array->AllocateExact(cells.rows(), cells.size());
  vtkIdType ids[Cells::ColsAtCompileTime];
  for (Eigen::Index c = 0; c < cells.rows(); ++c) {
    for (int k = 0; k < Cells::ColsAtCompileTime; ++k) ids[k] = cells(c, k);
    array->InsertNextCell(Cells::ColsAtCompileTime, ids);
  }
  return array;
}

void add_arrays(const std::map<std::string, Eigen::MatrixXd>& arrays, vtkDataSetAttributes& out) {
  for (const auto& [name, values] : arrays) {
    auto array = vtkSmartPointer<vtkDoubleArray>::New();
    array->SetName(name.c_str());
    array->SetNumberOfComponents(static_cast<int>(values.cols()));
    array->SetNumberOfTuples(values.rows());
    for (Eigen::Index r = 0; r < values.rows(); ++r) {
      for (Eigen::Index c = 0; c < values.cols(); ++c) {
        array->SetTypedComponent(r, static_cast<int>(c), values(r, c));
      }
    }
    out.AddArray(array);
  }
}

void add_space_tag(vtkDataSet& data) {
  auto space = vtkSmartPointer<vtkStringArray>::New();
  space->SetName("SPACE");
  space->InsertNextValue("LPS");
  data.GetFieldData()->AddArray(space);
}

// Numeric, named arrays, restricted to the given tuples (rows) in the given order.
std::map<std::string, Eigen::MatrixXd> from_vtk_arrays(vtkFieldData& attributes,
                                                       const std::vector<vtkIdType>& rows) {
  std::map<std::string, Eigen::MatrixXd> arrays;
  for (int a = 0; a < attributes.GetNumberOfArrays(); ++a) {
    vtkDataArray* array = attributes.GetArray(a);
    if (array == nullptr || array->GetName() == nullptr) continue;
    Eigen::MatrixXd values(static_cast<Eigen::Index>(rows.size()), array->GetNumberOfComponents());
    for (std::size_t r = 0; r < rows.size(); ++r) {
      for (int c = 0; c < array->GetNumberOfComponents(); ++c) {
        values(static_cast<Eigen::Index>(r), c) = array->GetComponent(rows[r], c);
      }
    }
    arrays[array->GetName()] = std::move(values);
  }
  return arrays;
}

// A point number of a cell or of the boundary triangles as our int index. VTK's readers do not
// check them, and a cast of one beyond int would wrap onto another point (from a double, it is
// undefined); those in int's range are checked against the points with the rest of the mesh.
template <class Number>
int point_index(Number number, const std::string& where, const std::string& path) {
  if (!(number >= 0 && number <= static_cast<Number>(std::numeric_limits<int>::max())) ||
      number != static_cast<Number>(static_cast<int>(number))) {
    std::ostringstream text;
    text << where << " refers to point " << number << ", not a point number";
    throw FileError(path, text.str());
  }
  return static_cast<int>(number);
}

// Cells of a dataset split into triangles and tets, each remembering its source cell.
struct SplitCells {
  std::vector<std::array<int, 3>> triangles;
  std::vector<vtkIdType> triangle_sources;
  std::vector<std::array<int, 4>> tets;
  std::vector<vtkIdType> tet_sources;
};

SplitCells split_cells(vtkDataSet& data, const std::string& path) {
  SplitCells split;
  auto ids = vtkSmartPointer<vtkIdList>::New();
  for (vtkIdType cell = 0; cell < data.GetNumberOfCells(); ++cell) {
    const int type = data.GetCellType(cell);
    data.GetCellPoints(cell, ids);
    const vtkIdType n = ids->GetNumberOfIds();
    const auto point = [&](vtkIdType k) {
      return point_index(ids->GetId(k), "cell " + std::to_string(cell), path);
    };
    const auto add_triangle = [&](vtkIdType a, vtkIdType b, vtkIdType c) {
      split.triangles.push_back({point(a), point(b), point(c)});
      split.triangle_sources.push_back(cell);
    };
    switch (type) {
      case VTK_TETRA:
        if (n != 4) {
          throw FileError(path, "cell " + std::to_string(cell) + " is a tetrahedron of " +
                                    std::to_string(n) + " points");
        }
        split.tets.push_back({point(0), point(1), point(2), point(3)});
        split.tet_sources.push_back(cell);
        break;
      case VTK_TRIANGLE:
      case VTK_QUAD:
      case VTK_POLYGON:
        for (vtkIdType k = 2; k < n; ++k) {
          add_triangle(0, k - 1, k);
        }
        break;
      case VTK_TRIANGLE_STRIP:
        // Every other triangle of a strip is flipped to keep a consistent orientation.
        for (vtkIdType k = 2; k < n; ++k) {
          if (k % 2 == 0) {
            add_triangle(k - 2, k - 1, k);
          } else {
            add_triangle(k - 1, k - 2, k);
          }
        }
        break;
      case VTK_EMPTY_CELL:
      case VTK_VERTEX:
      case VTK_POLY_VERTEX:
      case VTK_LINE:
      case VTK_POLY_LINE:
        break;  // Markers and curves, not part of a surface or volume.
      default:
        throw FileError(path, std::string("cell ") + std::to_string(cell) + " is a " +
                                  vtkCellTypes::GetClassNameFromTypeId(type) +
                                  "; only tetrahedra and surface polygons are supported");
    }
  }
  return split;
}

Triangles boundary_triangles_from_field_data(vtkFieldData& field, const std::string& path) {
  vtkDataArray* array = field.GetArray(kBoundaryTrianglesArray);
  if (array == nullptr) return Triangles();
  if (array->GetNumberOfComponents() != 3) {
    throw FileError(path, std::string("field array '") + kBoundaryTrianglesArray + "' has " +
                              std::to_string(array->GetNumberOfComponents()) +
                              " components instead of 3");
  }
  Triangles triangles(array->GetNumberOfTuples(), 3);
  for (vtkIdType t = 0; t < array->GetNumberOfTuples(); ++t) {
    const std::string where = std::string("boundary triangle ") + std::to_string(t);
    for (int c = 0; c < 3; ++c)
      triangles(t, c) = point_index(array->GetComponent(t, c), where, path);
  }
  return triangles;
}

}  // namespace

vtkSmartPointer<vtkPolyData> to_vtk_polydata(const Mesh& mesh) {
  auto polydata = vtkSmartPointer<vtkPolyData>::New();
  polydata->SetPoints(to_vtk_points(mesh.vertices));
  polydata->SetPolys(to_vtk_cells(mesh.triangles));
  add_arrays(mesh.point_data, *polydata->GetPointData());
  if (!mesh.has_tets()) add_arrays(mesh.cell_data, *polydata->GetCellData());
  add_space_tag(*polydata);
  return polydata;
}

vtkSmartPointer<vtkUnstructuredGrid> to_vtk_unstructured_grid(const Mesh& mesh) {
  auto grid = vtkSmartPointer<vtkUnstructuredGrid>::New();
  grid->SetPoints(to_vtk_points(mesh.vertices));
  if (mesh.has_tets()) {
    grid->SetCells(VTK_TETRA, to_vtk_cells(mesh.tets));
    if (mesh.triangles.rows() > 0) {
      auto boundary = vtkSmartPointer<vtkIntArray>::New();
      boundary->SetName(kBoundaryTrianglesArray);
      boundary->SetNumberOfComponents(3);
      boundary->SetNumberOfTuples(mesh.triangles.rows());
      for (Eigen::Index t = 0; t < mesh.triangles.rows(); ++t) {
        for (int c = 0; c < 3; ++c) boundary->SetTypedComponent(t, c, mesh.triangles(t, c));
      }
      grid->GetFieldData()->AddArray(boundary);
    }
  } else {
    grid->SetCells(VTK_TRIANGLE, to_vtk_cells(mesh.triangles));
  }
  add_arrays(mesh.point_data, *grid->GetPointData());
  add_arrays(mesh.cell_data, *grid->GetCellData());
  add_space_tag(*grid);
  return grid;
}

Mesh from_vtk_dataset(vtkDataSet& data, const std::string& path) {
  Mesh mesh;
  mesh.vertices.resize(data.GetNumberOfPoints(), 3);
  for (vtkIdType v = 0; v < data.GetNumberOfPoints(); ++v) {
    data.GetPoint(v, &mesh.vertices(v, 0));
  }
  const SplitCells split = split_cells(data, path);
  mesh.tets = rows_to_matrix<Tetrahedra>(split.tets);
  mesh.triangles = rows_to_matrix<Triangles>(split.triangles);
  if (mesh.has_tets() && mesh.triangles.rows() == 0) {
    mesh.triangles = boundary_triangles_from_field_data(*data.GetFieldData(), path);
  }
  std::vector<vtkIdType> all_points(static_cast<std::size_t>(data.GetNumberOfPoints()));
  for (std::size_t v = 0; v < all_points.size(); ++v) all_points[v] = static_cast<vtkIdType>(v);
  mesh.point_data = from_vtk_arrays(*data.GetPointData(), all_points);
  mesh.cell_data = from_vtk_arrays(*data.GetCellData(),
                                   mesh.has_tets() ? split.tet_sources : split.triangle_sources);
  return mesh;
}

}  // namespace pf::mesh_formats
