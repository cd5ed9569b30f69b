#include "app/cli/commands.h"
#include "core/numerics/openblas_kernels.h"

#include <exception>
#include <iostream>

int main(int argc, char** argv) {
  pf::restart_with_openblas_kernels_for_this_cpu(argv);
  CLI::App app{"PlasticFit command line: scans, meshes and fits without a display"};
  app.require_subcommand(1);
  app.set_version_flag("--version", std::string("plasticfit-cli ") + PLASTICFIT_VERSION);
  pf::cli::add_batch_command(app);
  pf::cli::add_evaluate_command(app);
  pf::cli::add_fit_command(app);
  pf::cli::add_info_command(app);
  pf::cli::add_labelmap_command(app);
  pf::cli::add_mesh_command(app);
  pf::cli::add_organs_command(app);
  pf::cli::add_separate_command(app);
  pf::cli::add_sample_boundary_command(app);
  pf::cli::add_simulate_command(app);
  pf::cli::add_surface_command(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  } catch (const std::exception& e) {
    // Subcommands run from their callbacks; a failure is one clear line on stderr.
    std::cerr << "plasticfit-cli: " << e.what() << '\n';
    return 1;
  }
  return 0;
}
