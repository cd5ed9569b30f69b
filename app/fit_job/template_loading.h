#pragma once
// Templates as the commands take them: a closed surface or a tet mesh, made into tets fit for
// simulation (core/meshing/simulation_mesh.h: kept when TetGen's or the file's tets are good,
// else from a remeshed surface), with the template's surface carried by them.
#include "core/meshing/simulation_mesh.h"
#include "core/types/mesh.h"

#include <ostream>
#include <string>

namespace pf {

// The simulation mesh of a closed surface read from `path`. A surface whose triangles all face
// inwards is flipped and a remeshed one explained, each with a note on `notes`. The carried
// surface keeps the file's vertex order and texture coordinates. Throws std::runtime_error
// "path: why" for a surface that cannot be meshed (open, non-manifold, self-intersecting, ...).
SimulationMesh simulation_mesh_of_surface_file(Mesh surface, const std::string& path,
                                               const SimulationMeshOptions& options,
                                               std::ostream& notes);

// Reads a template: a closed surface (triangles only, any mesh format) as above; a tet mesh
// (.vtu, .vtk, .node, .veg) is checked for degenerate or inverted tets, gets its boundary
// triangles computed when the file has none, and is kept or remeshed the same way. Throws
// pf::FileError or std::runtime_error naming `path`.
SimulationMesh load_template(const std::string& path, const SimulationMeshOptions& options,
                             std::ostream& notes);

}  // namespace pf
