// `simulate TEMPLATE (--fp S | --fp-field FILE) (--attachments CSV | --pin-rigid) -o OUTDIR`:
// the forward problem (paper Eq. 4). The template takes a given plastic strain and settles into
// static equilibrium under its attachment springs: the ground truth that fits are tested on.
#include "app/cli/commands.h"
#include "app/fit_job/marker_embedding.h"
#include "app/fit_job/output_folder.h"
#include "app/fit_job/plastic_strain_input.h"
#include "app/fit_job/template_loading.h"
#include "core/fem/attachment_springs.h"
#include "core/fem/elastic_model.h"
#include "core/fem/equilibrium_solver.h"
#include "core/fem/plastic_strain.h"
#include "core/fem/rigid_pin.h"
#include "core/fem/stable_neo_hookean.h"
#include "core/geometry/embedded_surface.h"
#include "core/geometry/material_point.h"
#include "core/geometry/tet_quality.h"
#include "io/atomic_file.h"
#include "io/file_error.h"
#include "io/markers/marker_io.h"
#include "io/mesh/mesh_io.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <iostream>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace pf::cli {

namespace {

// docs/design.md "Units": only c_att / E matters; 10 mm per point met markers to <= 0.005 mm.
constexpr double kAttachmentStiffnessPerYoungsModulus = 10.0;

struct SimulateArgs {
  std::string template_path;
  std::string fp;
  std::string fp_field;
  std::string attachments;
  std::string output_dir;
  TetMeshOptions mesh_options;
  double youngs_modulus = 1.0;
  double poisson_ratio = StableNeoHookean{}.poisson_ratio;
  double stiffness = 0.0;
  bool stiffness_given = false;  // else kAttachmentStiffnessPerYoungsModulus * youngs_modulus
  bool pin_rigid = false;
  int max_iterations = EquilibriumSettings{}.max_iterations;
};

struct OutputFiles {
  std::string mesh, surface, report;
};

StableNeoHookean material_of(const SimulateArgs& args) {
  try {
    return StableNeoHookean::from_youngs_modulus(args.youngs_modulus, args.poisson_ratio);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(std::string("simulate: --youngs, --poisson: ") + e.what());
  }
}

// Everything a user can get wrong is checked before the solve, so that a refused run leaves no
// result files behind.
void check_arguments(const SimulateArgs& args) {
  if (args.fp.empty() == args.fp_field.empty()) {
    throw std::invalid_argument(
        "simulate: give the plastic strain with exactly one of --fp "
        "\"s1 s2 s3 s4 s5 s6\" and --fp-field FILE.vtu");
  }
  if (args.attachments.empty() && !args.pin_rigid) {
    throw std::invalid_argument(
        "simulate: without --attachments the object is free and its "
        "rigid motion is undetermined; give --attachments FILE.csv or "
        "--pin-rigid");
  }
  if (!args.attachments.empty() && args.pin_rigid) {
    throw std::invalid_argument(
        "simulate: --pin-rigid is for an object without attachments; "
        "the attachments already hold it");
  }
  if (args.stiffness_given && !(args.stiffness > 0.0)) {
    throw std::invalid_argument("simulate: --stiffness must be > 0");
  }
  if (args.max_iterations < 1) {
    throw std::invalid_argument("simulate: --max-iterations must be >= 1");
  }
}

OutputFiles prepare_output_dir(const std::string& dir) {
  const std::vector<std::string> paths =
      prepare_output_files(dir, {"result.vtu", "result.obj", "report.json"});
  return {paths[0], paths[1], paths[2]};
}

std::vector<MarkerPair> read_attachments(const std::string& path) {
  std::vector<MarkerPair> pairs = read_pair_csv(path);
  if (pairs.empty()) {
    throw FileError(path,
                    "no attachments in the file: the object would be free (use "
                    "--pin-rigid for that)");
  }
  return pairs;
}

std::vector<AttachmentSpring> attachment_springs(const std::vector<MarkerPair>& pairs,
                                                 const Mesh& tet_mesh, double stiffness,
                                                 const std::string& source) {
  const MaterialPointEmbedder embedder(tet_mesh);
  const double tolerance = kMarkerOutsideTolerance * bounding_box_diagonal(tet_mesh.vertices);
  const std::vector<MaterialPoint> points =
      embed_template_points(pairs, embedder, tolerance, source);
  std::vector<AttachmentSpring> springs;
  for (std::size_t k = 0; k < pairs.size(); ++k) {
    springs.push_back({points[k], pairs[k].target, stiffness});
  }
  return springs;
}

// One Newton iteration per solve() call, warm-started from the last, so that every iteration
// can be reported while the solver keeps its own convergence test and line search. A call that
// leaves the shape unchanged without converging is the solver giving up, and says why. The cost:
// the solver's wait after an indefinite exact Hessian lasts one call, so one may be retried.
EquilibriumResult solve_reporting_progress(const ElasticModel& model,
                                           std::vector<AttachmentSpring> springs,
                                           std::vector<int> pinned, const Eigen::VectorXd& s,
                                           int max_iterations, std::ostream& log) {
  EquilibriumSettings one_iteration;
  one_iteration.max_iterations = 1;
  EquilibriumSolver solver(model, std::move(springs), std::move(pinned), one_iteration);
  EquilibriumResult total;
  total.x = model.rest_positions();
  total.force_scale = solver.force_scale();
  while (true) {
    EquilibriumResult step = solver.solve(s, total.x);
    const bool moved = step.x != total.x;
    total.iterations += step.iterations;
    total.projected_iterations += step.projected_iterations;
    total.rejected_exact_hessians += step.rejected_exact_hessians;
    total.residual = step.residual;
    total.energy = step.energy;
    total.converged = step.converged;
    total.reason = step.reason;
    total.x = std::move(step.x);
    if (step.iterations > 0) {
      log << "simulate: Newton iteration " << total.iterations << " ("
          << (step.projected_iterations > 0 ? "projected" : "exact")
          << " Hessian): relative residual " << total.relative_residual() << ", energy "
          << total.energy << '\n';
    }
    if (total.converged || !moved) return total;
    if (total.iterations >= max_iterations) {
      total.reason = "iteration cap of " + std::to_string(max_iterations) +
                     " reached with relative residual " + std::to_string(total.relative_residual());
      return total;
    }
  }
}

struct AttachmentErrors {
  int count = 0;
  double mean = 0.0, max = 0.0;  // mm
};

AttachmentErrors attachment_errors(const std::vector<AttachmentSpring>& springs,
                                   const Tetrahedra& tets, const Eigen::VectorXd& x) {
  AttachmentErrors errors;
  for (const AttachmentSpring& spring : springs) {
    const double distance = (material_point_position(spring.point, tets, x) - spring.target).norm();
    errors.mean += distance;
    errors.max = std::max(errors.max, distance);
    ++errors.count;
  }
  if (errors.count > 0) errors.mean /= errors.count;
  return errors;
}

nlohmann::ordered_json report_json(const SimulateArgs& args, const Mesh& tet_mesh, double stiffness,
                                   const EquilibriumResult& result, double min_dihedral_before,
                                   double min_dihedral_after, const AttachmentErrors& errors) {
  nlohmann::ordered_json report = {
      {"template", args.template_path},
      {"plastic_strain", args.fp.empty() ? nlohmann::ordered_json{{"field", args.fp_field}}
                                         : nlohmann::ordered_json{{"uniform", args.fp}}},
      {"youngs_modulus", args.youngs_modulus},
      {"poisson_ratio", args.poisson_ratio},
      {"vertices", tet_mesh.vertices.rows()},
      {"tets", tet_mesh.tets.rows()},
      {"converged", result.converged},
      {"reason", result.reason},
      {"newton_iterations", result.iterations},
      {"projected_iterations", result.projected_iterations},
      {"residual", result.residual},
      {"relative_residual", result.relative_residual()},
      {"min_dihedral_degrees_before", min_dihedral_before},
      {"min_dihedral_degrees_after", min_dihedral_after},
  };
  if (args.pin_rigid) {
    report["rigid_motion"] = "3-2-1 pin";
  } else {
    report["attachments"] = {{"file", args.attachments},
                             {"count", errors.count},
                             {"stiffness", stiffness},
                             {"distance_mean_mm", errors.mean},
                             {"distance_max_mm", errors.max}};
  }
  return report;
}

// The equilibrium with the plastic strain that made it, as the cell array "s" (one row per tet).
Mesh deformed_tet_mesh(const Mesh& tet_mesh, const Vertices& equilibrium,
                       const Eigen::VectorXd& s) {
  using StrainRows = Eigen::Matrix<double, Eigen::Dynamic, 6, Eigen::RowMajor>;
  Mesh deformed;
  deformed.vertices = equilibrium;
  deformed.tets = tet_mesh.tets;
  deformed.triangles = tet_mesh.triangles;
  deformed.cell_data["s"] = Eigen::Map<const StrainRows>(s.data(), tet_mesh.tets.rows(), 6);
  return deformed;
}

void run_simulate(const SimulateArgs& args) {
  check_arguments(args);
  const Vector6d uniform =
      args.fp.empty() ? Vector6d::Zero() : parse_plastic_strain(args.fp, "--fp");
  const StableNeoHookean material = material_of(args);
  const double stiffness = args.stiffness_given
                               ? args.stiffness
                               : kAttachmentStiffnessPerYoungsModulus * args.youngs_modulus;
  const std::vector<MarkerPair> pairs =
      args.attachments.empty() ? std::vector<MarkerPair>{} : read_attachments(args.attachments);

  const SimulationMesh simulation =
      load_template(args.template_path, {args.mesh_options}, std::cerr);
  const Mesh& tet_mesh = simulation.tets;
  const int tets = static_cast<int>(tet_mesh.tets.rows());
  const Eigen::VectorXd s =
      args.fp.empty() ? read_plastic_strain_field(args.fp_field, tet_mesh.tets, args.template_path)
                      : uniform_plastic_strains(tets, plastic_strain_matrix(uniform));
  const ElasticModel model(tet_mesh.vertices, tet_mesh.tets, material, args.template_path);
  std::vector<AttachmentSpring> springs =
      attachment_springs(pairs, tet_mesh, stiffness, args.attachments);
  std::vector<int> pinned =
      args.pin_rigid ? three_two_one_pinned_coordinates(tet_mesh.vertices) : std::vector<int>{};
  const OutputFiles files = prepare_output_dir(args.output_dir);

  std::cerr << "simulate: " << tets << " tets, " << tet_mesh.vertices.rows() << " vertices, "
            << springs.size() << " attachments\n";
  const EquilibriumResult result = solve_reporting_progress(model, springs, std::move(pinned), s,
                                                            args.max_iterations, std::cerr);

  const double min_dihedral_before =
      tet_quality(tet_mesh.vertices, tet_mesh.tets).min_dihedral_degrees;
  const Vertices equilibrium = Eigen::Map<const Vertices>(result.x.data(), model.vertex_count(), 3);
  const double min_dihedral_after = tet_quality(equilibrium, tet_mesh.tets).min_dihedral_degrees;
  const AttachmentErrors errors = attachment_errors(springs, tet_mesh.tets, result.x);

  write_mesh(files.mesh, deformed_tet_mesh(tet_mesh, equilibrium, s));
  write_mesh(files.surface, deformed_surface(simulation.surface, tet_mesh, equilibrium));
  const nlohmann::ordered_json report = report_json(
      args, tet_mesh, stiffness, result, min_dihedral_before, min_dihedral_after, errors);
  write_file_atomically(files.report, [&](std::ostream& out) { out << report.dump(2) << '\n'; });

  std::cout << files.mesh << ": " << tets << " tets, " << result.iterations << " Newton "
            << (result.iterations == 1 ? "iteration" : "iterations") << ", relative residual "
            << result.relative_residual() << ", min dihedral angle " << min_dihedral_before
            << " -> " << min_dihedral_after << " deg";
  if (errors.count > 0) {
    std::cout << ", attachment distance mean " << errors.mean << " mm, max " << errors.max
              << " mm (" << errors.count << " points)";
  }
  std::cout << '\n';
  if (!result.converged) {
    std::cerr << "plasticfit-cli: simulate: no equilibrium: " << result.reason
              << "; wrote the last shape to " << files.mesh << " and " << files.surface
              << ", which is NOT an equilibrium\n";
    throw CLI::RuntimeError(2);
  }
}

}  // namespace

void add_simulate_command(CLI::App& app) {
  auto args = std::make_shared<SimulateArgs>();
  CLI::App* cmd = app.add_subcommand(
      "simulate", "Equilibrium shape of a template under a given plastic strain (ground truth)");
  cmd->add_option("template", args->template_path,
                  "Closed surface (.obj, .stl, .ply, .vtp) or tet mesh (.vtu, .vtk, .node, .veg)")
      ->required();
  cmd->add_option("--fp", args->fp,
                  "Uniform plastic strain \"s1 s2 s3 s4 s5 s6\": Fp = [s1 s2 s3; s2 s4 s5; s3 s5 "
                  "s6]");
  cmd->add_option("--fp-field", args->fp_field,
                  "Tet mesh (.vtu) with the cell array 's' (6 components) for the template's tets");
  cmd->add_option("--attachments", args->attachments,
                  "CSV template_x,template_y,template_z,target_x,target_y,target_z[,label] "
                  "(LPS mm)");
  cmd->add_flag("--pin-rigid", args->pin_rigid,
                "No attachments: remove the rigid motions with a 3-2-1 pin");
  cmd->add_option("-o,--output", args->output_dir,
                  "Folder for result.vtu, result.obj and report.json (created if needed)")
      ->required();
  const CLI::Option* stiffness = cmd->add_option(
      "--stiffness", args->stiffness,
      "Spring stiffness per attachment (energy/mm^2; default 10 x Young's modulus)");
  cmd->add_option("--youngs", args->youngs_modulus, "Young's modulus")->capture_default_str();
  cmd->add_option("--poisson", args->poisson_ratio, "Poisson's ratio")->capture_default_str();
  cmd->add_option("--max-iterations", args->max_iterations, "Newton iteration cap")
      ->capture_default_str();
  cmd->add_option("--max-volume", args->mesh_options.max_volume,
                  "Surface template: largest tet volume in mm^3 (0: no bound)")
      ->capture_default_str();
  cmd->add_option("--min-ratio", args->mesh_options.min_ratio,
                  "Surface template: radius-edge ratio bound of the quality refinement (0: none)")
      ->capture_default_str();
  cmd->callback([args, stiffness] {
    args->stiffness_given = stiffness->count() > 0;
    run_simulate(*args);
  });
}

}  // namespace pf::cli
