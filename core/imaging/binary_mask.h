#pragma once
// Binary masks on a volume's grid: what turns a segmentation or probability map into one solid
// organ (largest component, cavities filled) and what overlap measures (Dice) are computed on.
#include "core/types/volume.h"

#include <Eigen/Core>

#include <array>
#include <cstdint>
#include <vector>

namespace pf {

struct BinaryMask {
  std::array<int, 3> size{0, 0, 0};
  std::vector<std::uint8_t> inside;  // 1 inside, 0 outside; i fastest, like pf::Volume
  Eigen::Matrix4d voxel_to_lps = Eigen::Matrix4d::Identity();

  long count() const;
  double voxel_volume() const;  // mm^3
  Eigen::Vector3d centroid_lps() const;
};

// The part of space a mask's grid covers: strictly inside its outer voxel faces (by 1e-6 of a
// voxel). A mask's boundary on the border is where the scan ends, not the organ.
class FieldOfView {
 public:
  explicit FieldOfView(const BinaryMask& mask);
  bool contains(const Eigen::Vector3d& lps) const;

 private:
  Eigen::Matrix4d lps_to_voxel_;
  std::array<int, 3> size_;
};

// Voxels whose value is strictly above `threshold`.
BinaryMask threshold_above(const Volume& volume, float threshold);

// Keeps the largest 6-connected component.
BinaryMask largest_component(const BinaryMask& mask);

// Fills every cavity: voxels not reachable from the grid's border through outside voxels
// (6-connected) become inside. Ventricles and enclosed holes disappear.
BinaryMask fill_cavities(const BinaryMask& mask);

// The mask as a float volume (1 inside, 0 outside) for iso-surfacing.
Volume to_volume(const BinaryMask& mask);

}  // namespace pf
