#pragma once
// OBJ text written by hand, so that a test does not depend on the mesh writer it checks against.
#include "core/types/mesh.h"

#include <filesystem>

namespace pf::test {

// Vertices at full double precision and 1-based triangles; creates the parent folders.
std::filesystem::path write_obj_text(const std::filesystem::path& path, const Mesh& mesh);

}  // namespace pf::test
