#include "tests/support/obj_text.h"

#include <fstream>
#include <iomanip>

namespace pf::test {

std::filesystem::path write_obj_text(const std::filesystem::path& path, const Mesh& mesh) {
  std::filesystem::create_directories(path.parent_path());
  std::ofstream out(path);
  out << std::setprecision(17);
  for (Eigen::Index v = 0; v < mesh.vertices.rows(); ++v) {
    out << "v " << mesh.vertices(v, 0) << ' ' << mesh.vertices(v, 1) << ' ' << mesh.vertices(v, 2)
        << '\n';
  }
  for (Eigen::Index t = 0; t < mesh.triangles.rows(); ++t) {
    out << "f " << mesh.triangles(t, 0) + 1 << ' ' << mesh.triangles(t, 1) + 1 << ' '
        << mesh.triangles(t, 2) + 1 << '\n';
  }
  return path;
}

}  // namespace pf::test
