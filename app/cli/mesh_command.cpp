// `mesh SURFACE -o OUT.vtu [--keep-surface]`: the tetrahedral mesh of a closed template surface
// fit for simulation (TetGen; from an isotropically remeshed surface when TetGen's tets of the
// given one have slivers), or with --keep-surface TetGen's mesh of the surface as given.
#include "app/cli/commands.h"
#include "app/fit_job/template_loading.h"
#include "core/geometry/tet_quality.h"
#include "core/meshing/simulation_mesh.h"
#include "io/mesh/mesh_io.h"

#include <iostream>
#include <memory>
#include <string>

namespace pf::cli {

namespace {

struct MeshArgs {
  std::string input;
  std::string output;
  SimulationMeshOptions options;
};

void run_mesh(const MeshArgs& args) {
  const SimulationMesh simulation =
      simulation_mesh_of_surface_file(read_mesh(args.input), args.input, args.options, std::cout);
  const Mesh& mesh = simulation.tets;
  write_mesh(args.output, mesh);
  const TetQuality quality = tet_quality(mesh.vertices, mesh.tets);
  // TetGen numbers the surface's vertices first.
  const Eigen::Index on_surface = mesh.triangles.maxCoeff() + 1;
  std::cout << args.output << ": " << mesh.vertices.rows() << " vertices (" << on_surface
            << " on the surface), " << mesh.tets.rows() << " tets, " << mesh.triangles.rows()
            << " boundary triangles, min dihedral angle " << quality.min_dihedral_degrees
            << " deg, volume " << quality.total_volume / 1000.0 << " ml\n";
  const double max_volume = args.options.tetgen.max_volume;
  if (max_volume > 0.0) {
    const Eigen::VectorXd volumes = signed_volumes(mesh.vertices, mesh.tets);
    const long oversized = (volumes.array() > max_volume).count();
    if (oversized > 0) {
      std::cout << "note: " << oversized << " tets at the surface exceed --max-volume (largest "
                << volumes.maxCoeff() << " mm^3): the surface is kept unsplit, so a finer "
                << "surface is needed to refine them\n";
    }
  }
}

}  // namespace

void add_mesh_command(CLI::App& app) {
  auto args = std::make_shared<MeshArgs>();
  CLI::App* cmd = app.add_subcommand(
      "mesh",
      "Fill a closed surface with tetrahedra fit for simulation (the surface is remeshed when "
      "TetGen's tets of it have a min dihedral angle below --remesh-below)");
  cmd->add_option("surface", args->input, "Closed surface (.obj, .stl, .ply, .vtk, .vtp)")
      ->required();
  cmd->add_option("-o,--output", args->output, "Tet mesh to write (.vtu, .vtk, .node, .veg)")
      ->required();
  cmd->add_flag("--keep-surface", args->options.keep_surface,
                "Keep the surface's vertices and triangles whatever the tets' quality");
  cmd->add_option("--remesh-below", args->options.min_dihedral_degrees,
                  "Remesh the surface when the tets' min dihedral angle is below this (deg)")
      ->capture_default_str();
  cmd->add_option("--max-volume", args->options.tetgen.max_volume,
                  "Largest tet volume in mm^3 (0: no bound)")
      ->capture_default_str();
  cmd->add_option("--min-ratio", args->options.tetgen.min_ratio,
                  "Radius-edge ratio bound of the quality refinement (0: none)")
      ->capture_default_str();
  cmd->add_option("--min-dihedral", args->options.tetgen.min_dihedral_degrees,
                  "Dihedral angle bound of the quality refinement in degrees (0: none)")
      ->capture_default_str();
  cmd->callback([args] { run_mesh(*args); });
}

}  // namespace pf::cli
