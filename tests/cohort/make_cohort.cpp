// Writes a synthetic cohort for the workflow tests and the cohort benchmark: N subjects of two
// organs each (a long and a short stretched box, tests/support/stretched_box.h, a little
// longer per subject so that no two subjects give the same fit) and manifest.csv naming them.
// Odd subjects are case folders, one row per organ; even ones a project with both organs and
// a fixed bone beside them, one row for the whole project.
// Usage: make_cohort DIR SUBJECTS [spacing_mm=3]
#include "io/mesh/mesh_io.h"
#include "io/project/project.h"
#include "tests/support/stretched_box.h"
#include "tests/support/test_files.h"
#include "tests/support/test_surfaces.h"

#include <cstdio>
#include <filesystem>
#include <string>

namespace {

namespace fs = std::filesystem;

std::string subject_name(int i) {
  char name[16];
  std::snprintf(name, sizeof name, "s%03d", i);
  return name;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr, "usage: make_cohort DIR SUBJECTS [spacing_mm=3]\n");
    return 1;
  }
  const fs::path dir = fs::absolute(argv[1]);
  const int subjects = std::stoi(argv[2]);
  const double spacing = argc > 3 ? std::stod(argv[3]) : 3.0;
  std::string manifest = "subject,case\n";
  for (int i = 1; i <= subjects; ++i) {
    const std::string subject = subject_name(i);
    const fs::path folder = dir / "subjects" / subject;
    const pf::test::StretchedBox long_box{0, 20, 1.2 + 0.005 * i};
    const pf::test::StretchedBox short_box{40, 12, 0.9 + 0.002 * i};
    if (i % 2 == 1) {
      long_box.write_case(folder / "long", spacing, 5, 20);
      short_box.write_case(folder / "short", spacing, 5, 20);
      manifest += subject + ",subjects/" + subject + "/long\n";
      manifest += subject + ",subjects/" + subject + "/short\n";
      continue;
    }
    pf::Project project;
    for (const auto& [name, box] : {std::pair{"long box", long_box}, {"short box", short_box}}) {
      pf::Organ organ;
      organ.name = name;
      organ.template_path = (folder / (pf::organ_file_stem(name) + ".obj")).string();
      fs::create_directories(folder);
      pf::write_mesh(organ.template_path, box.surface(spacing));
      organ.markers = box.markers();
      organ.settings.max_iterations_per_stage = 20;
      project.organs.push_back(organ);
    }
    // A bone clear of both boxes: separation checks it and moves nothing for it.
    pf::Mesh bone = pf::test::icosphere(2, 4.0);
    bone.vertices.col(0).array() += 30.0;
    bone.vertices.col(1).array() += 25.0;
    pf::Bone fixed;
    fixed.name = "bone";
    fixed.mesh = (folder / "bone.obj").string();
    pf::write_mesh(fixed.mesh, bone);
    project.bones.push_back(fixed);
    const fs::path file = folder / "arm.plasticfit";
    pf::save_project(file.string(), project);
    manifest += subject + ",subjects/" + subject + "/arm.plasticfit\n";
  }
  pf::test::write_text(dir / "manifest.csv", manifest);
  std::printf("%s: %d subjects\n", (dir / "manifest.csv").c_str(), subjects);
  return 0;
}
