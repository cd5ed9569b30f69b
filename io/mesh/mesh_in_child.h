#pragma once
// VTK's mesh readers run in a child process (io/isolated_read.h): the Mesh they return comes
// back through a byte stream (internal to io/mesh).
#include "core/types/mesh.h"

#include <functional>
#include <string>

namespace pf::mesh_formats {

// Runs `read` in a child; `reader` names it in errors ("VTK's PLY reader").
Mesh read_mesh_in_child(const std::string& path, const std::string& reader,
                        const std::function<Mesh()>& read);

}  // namespace pf::mesh_formats
