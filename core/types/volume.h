#pragma once
// A scalar volume with one explicit voxel-to-LPS matrix: the one image type of PlasticFit.
// Readers (io/volume) fill it; viewers and the engine read it. No ITK or VTK types here.
#include <Eigen/Core>

#include <array>
#include <string>
#include <vector>

namespace pf {

struct Volume {
  std::array<int, 3> size{0, 0, 0};  // voxels along i, j, k (ITK's index order)
  std::vector<float> voxels;         // i fastest, then j, then k
  // Maps a voxel index (i, j, k, 1), 0-based, to the LPS position of the voxel's centre in mm.
  Eigen::Matrix4d voxel_to_lps = Eigen::Matrix4d::Identity();
  std::string source;                 // the file or folder it was read from
  std::string pixel_type;             // the type stored in the file, e.g. "uint8", "int16"
  std::vector<std::string> warnings;  // what the user must be told about how it was read

  Eigen::Vector3d spacing() const;    // column norms of the linear part
  Eigen::Vector3d origin() const;     // LPS position of voxel (0, 0, 0)
  Eigen::Matrix3d direction() const;  // orthonormal columns: axis directions in LPS
  Eigen::Vector3d lps_of_voxel(const Eigen::Vector3d& ijk) const;
  Eigen::Vector3d voxel_of_lps(const Eigen::Vector3d& lps) const;  // continuous index

  bool contains_index(int i, int j, int k) const;
  float at(int i, int j, int k) const { return voxels[linear_index(i, j, k)]; }
  // Trilinear interpolation at a continuous index; `outside` beyond the volume.
  float sample(const Eigen::Vector3d& ijk, float outside = 0.0f) const;
  std::array<float, 2> value_range() const;

  std::size_t linear_index(int i, int j, int k) const {
    return static_cast<std::size_t>(i) +
           static_cast<std::size_t>(size[0]) *
               (static_cast<std::size_t>(j) + static_cast<std::size_t>(size[1]) * k);
  }
};

// The voxel-to-LPS matrix from ITK-style geometry: origin, spacing, direction (columns).
Eigen::Matrix4d voxel_to_lps_matrix(const Eigen::Vector3d& origin, const Eigen::Vector3d& spacing,
                                    const Eigen::Matrix3d& direction);

}  // namespace pf
