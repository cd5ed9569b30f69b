#pragma once
// The case's high-resolution surface (paper Fig. 12) read and embedded in the template's tets,
// so the fit carries it along, UVs kept: as `plasticfit-cli fit` and the app both do it.
#include "core/geometry/embedded_surface.h"

#include <ostream>
#include <string>

namespace pf {

// A surface this far outside the template (relative to its size) is not the template's:
// another coordinate system or another organ.
constexpr double kHighResolutionOutsideLimit = 0.05;

// Reads `path` and embeds it in `tet_mesh`; vertices slightly outside are carried at their
// offset from its surface (a line in `notes`). Throws pf::FileError naming `path` for a broken
// file, no vertices, or a surface that lies too far outside the template (another coordinate
// system).
EmbeddedSurface embed_high_resolution_surface(const std::string& path, const Mesh& tet_mesh,
                                              std::ostream& notes);

}  // namespace pf
