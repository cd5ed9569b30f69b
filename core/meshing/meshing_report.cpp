#include "core/meshing/meshing_report.h"

#include <sstream>

namespace pf {

std::string MeshingReport::describe() const {
  std::ostringstream out;
  out.precision(3);
  if (!remeshed) {
    out << "kept the surface: min dihedral angle " << min_dihedral << " deg";
    return out.str();
  }
  out << "remeshed the surface (";
  if (given_failure.empty()) {
    out << "TetGen's tets of it had a min dihedral angle of " << given_min_dihedral << " deg < "
        << bound_degrees;
  } else {
    out << given_failure;
  }
  out << "): edges of " << edge_length_mm << " mm (thinnest part " << thinnest_mm
      << " mm), min dihedral angle " << min_dihedral << " deg after " << tries
      << (tries == 1 ? " try" : " tries");
  if (min_dihedral < bound_degrees) out << ", still below " << bound_degrees;
  return out.str();
}

}  // namespace pf
