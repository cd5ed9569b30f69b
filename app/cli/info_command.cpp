#include "app/cli/commands.h"

#include "io/volume/volume_reader.h"

#include <nlohmann/json.hpp>

#include <iostream>
#include <memory>
#include <stdexcept>

namespace pf::cli {
namespace {

struct InfoOptions {
  std::string volume;
  std::vector<int> voxel;
  std::string series_uid;
};

template <typename Matrix>
nlohmann::ordered_json row_arrays(const Matrix& matrix) {
  nlohmann::ordered_json rows = nlohmann::ordered_json::array();
  for (Eigen::Index r = 0; r < matrix.rows(); ++r) {
    nlohmann::ordered_json row = nlohmann::ordered_json::array();
    for (Eigen::Index c = 0; c < matrix.cols(); ++c) row.push_back(matrix(r, c));
    rows.push_back(row);
  }
  return rows;
}

nlohmann::ordered_json vector_array(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }

nlohmann::ordered_json geometry_json(const Volume& volume) {
  const auto range = volume.value_range();
  return {
      {"file", volume.source},
      {"size", volume.size},
      {"spacing", vector_array(volume.spacing())},
      {"origin", vector_array(volume.origin())},
      {"direction", row_arrays(volume.direction())},
      {"voxel_to_lps", row_arrays(volume.voxel_to_lps)},
      {"pixel_type", volume.pixel_type},
      {"value_range", {range[0], range[1]}},
      {"warnings", volume.warnings},
  };
}

// The voxel's centre in LPS millimetres and its intensity; indices 0-based in ITK's order.
void add_voxel_json(const Volume& volume, const std::vector<int>& ijk,
                    nlohmann::ordered_json& info) {
  const int i = ijk[0], j = ijk[1], k = ijk[2];
  if (!volume.contains_index(i, j, k))
    throw std::invalid_argument(volume.source + ": voxel (" + std::to_string(i) + ", " +
                                std::to_string(j) + ", " + std::to_string(k) +
                                ") is outside the volume of " + std::to_string(volume.size[0]) +
                                " x " + std::to_string(volume.size[1]) + " x " +
                                std::to_string(volume.size[2]) + " voxels (indices start at 0)");
  info["voxel"] = ijk;
  info["lps"] = vector_array(volume.lps_of_voxel(Eigen::Vector3d(i, j, k)));
  info["value"] = volume.at(i, j, k);
}

}  // namespace

void add_info_command(CLI::App& app) {
  const auto options = std::make_shared<InfoOptions>();
  CLI::App* info = app.add_subcommand(
      "info", "Print the geometry of a scan (NIfTI file, DICOM file or DICOM folder) as JSON");
  info->add_option("VOLUME", options->volume, "NIfTI file (.nii, .nii.gz), DICOM file or folder")
      ->required();
  info->add_option("--voxel", options->voxel,
                   "Also print the LPS position (mm) and value of voxel I J K (0-based)")
      ->expected(3);
  info->add_option("--series", options->series_uid,
                   "SeriesInstanceUID to read when the DICOM folder holds several series");
  info->callback([options] {
    VolumeReadOptions read_options;
    read_options.series_uid = options->series_uid;
    const Volume volume = read_volume(options->volume, read_options);
    nlohmann::ordered_json json = geometry_json(volume);
    if (!options->voxel.empty()) add_voxel_json(volume, options->voxel, json);
    std::cout << json.dump(2) << '\n';
  });
}

}  // namespace pf::cli
