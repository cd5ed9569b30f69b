#include "app/fit_job/high_resolution_surface.h"

#include "app/fit_job/marker_embedding.h"
#include "io/file_error.h"
#include "io/mesh/mesh_io.h"

#include <stdexcept>

namespace pf {

EmbeddedSurface embed_high_resolution_surface(const std::string& path, const Mesh& tet_mesh,
                                              std::ostream& notes) {
  const Mesh surface = read_mesh(path);
  EmbeddedSurface embedded;
  try {
    embedded = embed_surface(surface, tet_mesh);
  } catch (const std::invalid_argument& e) {
    throw FileError(path, e.what());
  }
  const double size = bounding_box_diagonal(tet_mesh.vertices);
  if (embedded.max_snap_distance > kHighResolutionOutsideLimit * size) {
    throw FileError(path, "vertices up to " + std::to_string(embedded.max_snap_distance) +
                              " mm outside the template: not a surface of this template "
                              "(another coordinate system?)");
  }
  if (embedded.max_snap_distance > kMarkerOutsideTolerance * size) {
    notes << path << ": note: vertices up to " << embedded.max_snap_distance
          << " mm outside the template are carried at that offset from its surface\n";
  }
  return embedded;
}

}  // namespace pf
