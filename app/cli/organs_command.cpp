// `organs PROJECT [--json]`: a project's organs, one name per line, so that a cohort workflow can
// expand a project into one task per organ when it builds its graph. --json adds, per organ,
// the folder its results go to (as `batch` names it) and the files its fit reads (a workflow's
// inputs: editing one reruns that fit), and the fixed bones that overlap removal works against.
#include "app/cli/commands.h"
#include "app/fit_job/muscle_separation.h"
#include "app/fit_job/project_fit_case.h"
#include "io/project/project.h"

#include <nlohmann/json.hpp>

#include <filesystem>
#include <iostream>
#include <memory>
#include <string>

namespace pf::cli {

namespace {

struct OrgansArgs {
  std::string project;
  bool json = false;
};

nlohmann::ordered_json organ_inputs(const std::string& project_file, const Organ& organ) {
  nlohmann::ordered_json inputs = {project_file, organ.template_path};
  for (const std::string* file :
       {&organ.marker_files.landmarks, &organ.marker_files.icp, &organ.marker_files.attachments,
        &organ.high_resolution_surface}) {
    if (!file->empty()) inputs.push_back(*file);
  }
  return inputs;
}

void run_organs(const OrgansArgs& args) {
  const Project project = read_project(args.project);
  if (!args.json) {
    for (const Organ& organ : project.organs) std::cout << organ.name << '\n';
    return;
  }
  const std::string file = std::filesystem::absolute(args.project).lexically_normal().string();
  const std::vector<std::string> dirs = organ_output_dirs("", project);
  nlohmann::ordered_json organs = nlohmann::ordered_json::array();
  for (std::size_t i = 0; i < project.organs.size(); ++i) {
    organs.push_back({{"name", project.organs[i].name},
                      {"folder", dirs[i]},
                      {"inputs", organ_inputs(file, project.organs[i])}});
  }
  nlohmann::ordered_json bones = nlohmann::ordered_json::array();
  for (const Bone& bone : project.bones) {
    if (bone.fixed) bones.push_back({{"name", bone.name}, {"mesh", fixed_bone_mesh(bone)}});
  }
  const nlohmann::ordered_json listing = {
      {"project", file}, {"organs", organs}, {"fixed_bones", bones}};
  std::cout << listing.dump(2) << '\n';
}

}  // namespace

void add_organs_command(CLI::App& app) {
  auto args = std::make_shared<OrgansArgs>();
  CLI::App* cmd = app.add_subcommand("organs", "List a project's organs, one name per line");
  cmd->add_option("project", args->project, "Project file (.plasticfit)")->required();
  cmd->add_flag("--json", args->json,
                "As JSON: each organ's results folder name and input files, and the fixed bones");
  cmd->callback([args] { run_organs(*args); });
}

}  // namespace pf::cli
