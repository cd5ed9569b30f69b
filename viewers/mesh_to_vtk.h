#pragma once
// pf::Mesh -> vtkPolyData (its surface triangles, LPS mm). Internal to pf_viewers.
#include "core/types/mesh.h"

#include <vtkSmartPointer.h>

class vtkPolyData;

namespace pf {

// The mesh's triangles; for a tet mesh without stored boundary, its boundary faces.
vtkSmartPointer<vtkPolyData> surface_polydata(const Mesh& mesh);

}  // namespace pf
