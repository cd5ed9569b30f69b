#pragma once
// The 3D view's actor for one scene mesh: its solid colour, or a scalar field through a
// blue-to-red lookup table that a colour bar can share. Internal to pf_viewers.
#include "viewers/mesh_coloring.h"

#include <vtkSmartPointer.h>

class QColor;
class vtkActor;
class vtkLookupTable;
class vtkPolyData;

namespace pf {

// Blue (low) to red (high) over [minimum, maximum].
vtkSmartPointer<vtkLookupTable> coloring_lookup_table(const MeshColoring& coloring);

// Translucent in the solid colour so the slice planes show through it; opaque when coloured
// by a field, whose colours must read true. The surface's points are shared, so moving them
// (ViewerScene::setMeshVertices) moves the actor.
vtkSmartPointer<vtkActor> surface_actor(vtkPolyData* surface, const QColor& color,
                                        const MeshColoring& coloring);

}  // namespace pf
