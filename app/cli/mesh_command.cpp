// `mesh SURFACE -o OUT.vtu`: the tetrahedral mesh of a closed template surface (TetGen).
#include "app/cli/commands.h"
#include "app/fit_job/template_loading.h"
#include "core/geometry/tet_quality.h"
#include "core/meshing/tet_mesher.h"
#include "io/mesh/mesh_io.h"

#include <iostream>
#include <memory>
#include <string>

namespace pf::cli {

namespace {

struct MeshArgs {
  std::string input;
  std::string output;
  TetMeshOptions options;
};

void run_mesh(const MeshArgs& args) {
  const Mesh surface = read_mesh(args.input);
  const Mesh mesh = tetrahedralize_surface_file(surface, args.input, args.options, std::cout);
  write_mesh(args.output, mesh);
  const TetQuality quality = tet_quality(mesh.vertices, mesh.tets);
  std::cout << args.output << ": " << mesh.vertices.rows() << " vertices ("
            << surface.vertices.rows() << " on the surface), " << mesh.tets.rows() << " tets, "
            << mesh.triangles.rows() << " boundary triangles, min dihedral angle "
            << quality.min_dihedral_degrees << " deg, volume " << quality.total_volume / 1000.0
            << " ml\n";
  if (args.options.max_volume > 0.0) {
    const Eigen::VectorXd volumes = signed_volumes(mesh.vertices, mesh.tets);
    const long oversized = (volumes.array() > args.options.max_volume).count();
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
      "mesh", "Fill a closed surface with tetrahedra, keeping its vertices and triangles");
  cmd->add_option("surface", args->input, "Closed surface (.obj, .stl, .ply, .vtk, .vtp)")
      ->required();
  cmd->add_option("-o,--output", args->output, "Tet mesh to write (.vtu, .vtk, .node, .veg)")
      ->required();
  cmd->add_option("--max-volume", args->options.max_volume,
                  "Largest tet volume in mm^3 (0: no bound)")
      ->capture_default_str();
  cmd->add_option("--min-ratio", args->options.min_ratio,
                  "Radius-edge ratio bound of the quality refinement (0: none)")
      ->capture_default_str();
  cmd->add_option("--min-dihedral", args->options.min_dihedral_degrees,
                  "Dihedral angle bound of the quality refinement in degrees (0: none)")
      ->capture_default_str();
  cmd->callback([args] { run_mesh(*args); });
}

}  // namespace pf::cli
