#include "app/gui/fitting/fit_export.h"

#include "app/fit_job/fit_outputs.h"
#include "core/imaging/surface_voxelization.h"
#include "io/file_error.h"
#include "io/fit_case/fit_report.h"
#include "io/mesh/mesh_io.h"
#include "io/volume/volume_writer.h"

#include <algorithm>
#include <cctype>
#include <filesystem>

namespace pf {
namespace {

std::string lower_extension(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext;
}

bool contains(const std::vector<std::string>& list, const std::string& item) {
  return std::find(list.begin(), list.end(), item) != list.end();
}

}  // namespace

std::vector<std::string> result_surface_extensions() { return {".stl", ".obj", ".ply", ".vtp"}; }

std::vector<std::string> result_tet_extensions() { return {".vtu", ".veg", ".node"}; }

namespace {

// True for a surface extension, false for a tet one; throws for another.
bool is_surface_export(const std::string& path) {
  const std::string ext = lower_extension(path);
  const bool surface = contains(result_surface_extensions(), ext);
  if (!surface && !contains(result_tet_extensions(), ext)) {
    throw FileError(path, "cannot export a result as '" + ext +
                              "': use .stl, .obj, .ply, .vtp (surface) or .vtu, .veg, .node "
                              "(tets)");
  }
  return surface;
}

}  // namespace

void export_fit_result(const std::string& path, const FitInput& input, const FitResult& result) {
  write_mesh(path, is_surface_export(path) ? result_surface(input, result.x)
                                           : result_tet_mesh(input.tet_mesh, result));
}

void export_high_resolution_result(const std::string& path, const FitInput& input,
                                   const FitResult& result, const EmbeddedSurface& surface) {
  const std::string ext = lower_extension(path);
  if (!contains(result_surface_extensions(), ext)) {
    throw FileError(path, "cannot export a surface as '" + ext +
                              "': use .obj (keeps the UVs), "
                              ".stl, .ply or .vtp");
  }
  const Vertices shape = Eigen::Map<const Vertices>(result.x.data(), result.x.size() / 3, 3);
  write_mesh(path, deformed_surface(surface, input.tet_mesh, shape));
}

void export_fit_label_map(const std::string& path, const FitInput& input, const FitResult& result,
                          const Volume& grid) {
  write_volume(path, to_volume(voxelize_surface(result_surface(input, result.x), grid)));
}

void export_fit_report(const std::string& path, const FitCase& fit_case, const FitInput& input,
                       const FitResult& result, double seconds) {
  write_fit_report(path, FitRun{fit_case, input, result, seconds, nullptr});
}

void export_saved_result(const std::string& path, const OrganResult& saved) {
  write_mesh(path, read_mesh(is_surface_export(path) ? saved.surface : saved.tet_mesh));
}

void export_saved_report(const std::string& path, const std::string& saved_report) {
  if (!std::filesystem::is_regular_file(saved_report))
    throw FileError(saved_report, "the saved fit report is not there any more");
  std::error_code error;
  std::filesystem::copy_file(saved_report, path, std::filesystem::copy_options::overwrite_existing,
                             error);
  if (error) throw FileError(path, "cannot be written: " + error.message());
}

}  // namespace pf
