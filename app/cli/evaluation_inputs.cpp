#include "app/cli/evaluation_inputs.h"

#include "core/geometry/tet_boundary.h"
#include "core/imaging/surface_voxelization.h"
#include "io/file_error.h"
#include "io/mesh/mesh_io.h"
#include "io/volume/volume_reader.h"

#include <cmath>
#include <set>
#include <sstream>
#include <stdexcept>

namespace pf::cli {

namespace {

// More distinct values than this and the volume is an image, not a label map.
constexpr std::size_t kMaxMaskLabels = 64;

}  // namespace

Mesh read_organ_surface(const std::string& path) {
  Mesh mesh = read_mesh(path);
  if (mesh.triangles.rows() == 0 && mesh.has_tets()) mesh.triangles = boundary_triangles(mesh.tets);
  if (mesh.triangles.rows() == 0) throw FileError(path, "holds no triangles: not an organ surface");
  return mesh;
}

BinaryMask label_map_on_grid(const Mesh& surface, const std::string& path, const Volume& grid) {
  try {
    return voxelize_surface(surface, grid);
  } catch (const std::invalid_argument& e) {
    throw FileError(path, e.what());
  }
}

BinaryMask read_organ_mask(const std::string& path) {
  const Volume volume = read_volume(path);
  std::set<float> labels;
  for (const float value : volume.voxels) {
    if (!std::isfinite(value) || value != std::round(value)) {
      std::ostringstream text;
      text << value;
      throw FileError(path, "is not a mask or label map: it holds the value " + text.str() +
                                " where a mask holds integer labels");
    }
    if (labels.insert(value).second && labels.size() > kMaxMaskLabels)
      throw FileError(path, "is not a mask or label map: it holds more than " +
                                std::to_string(kMaxMaskLabels) +
                                " distinct values (an image?) where a mask holds a few labels");
  }
  const BinaryMask organ = fill_cavities(largest_component(threshold_above(volume, 0.0f)));
  if (organ.count() == 0) throw FileError(path, "the mask is empty (no voxel above 0)");
  return organ;
}

}  // namespace pf::cli
