#include "app/gui/separation/separation_runner.h"

#include "app/gui/separation/overlap_triangles.h"
#include "core/numerics/stopwatch.h"

#include <sstream>

namespace pf {
namespace {

std::shared_ptr<SeparationOutcome> separate_and_write(const Project& project,
                                                      const SeparationSettings& settings) {
  const Stopwatch start_time;
  auto outcome = std::make_shared<SeparationOutcome>();
  outcome->settings = settings;
  std::ostringstream notes;
  outcome->separation = separate_project_organs(project, settings, notes);
  const SeparationInput& input = outcome->separation.input;
  const SeparationResult& result = outcome->separation.result;

  outcome->separated = separated_result_files(project, input);
  std::vector<SeparatedFiles> files;
  for (std::size_t i = 0; i < input.muscles.size(); ++i) {
    outcome->previous.push_back(project.organ(input.muscles[i].name).result);
    files.push_back({outcome->separated[i].surface, outcome->separated[i].tet_mesh});
    write_separated_muscle(input.muscles[i], result.muscles[i].vertices, files.back());
  }
  outcome->report_file = separation_report_file(outcome->separated);
  write_separation_report(outcome->report_file, input, result, settings, files);

  std::vector<Vertices> before, after;
  for (std::size_t i = 0; i < input.muscles.size(); ++i) {
    before.push_back(input.muscles[i].mesh.vertices);
    after.push_back(result.muscles[i].vertices);
  }
  outcome->overlapping_before = overlapping_triangles(input, before);
  outcome->overlapping_after = overlapping_triangles(input, after);

  std::istringstream lines(notes.str());
  for (std::string line; std::getline(lines, line);)
    if (!line.empty()) outcome->notes.push_back(line);
  outcome->seconds = start_time.seconds();
  return outcome;
}

}  // namespace

SeparationRunner::SeparationRunner(QObject* parent) : QObject(parent) {}

SeparationRunner::~SeparationRunner() = default;

bool SeparationRunner::start(const Project& project, const SeparationSettings& settings) {
  if (running_) return false;
  running_ = true;
  // The worker has its own copies; results come back through queued calls, which Qt drops if
  // this runner is gone by then.
  worker_.start(
      this,
      [this, project, settings] {
        std::shared_ptr<const SeparationOutcome> outcome = separate_and_write(project, settings);
        deliver_to(this, [this, outcome] {
          outcome_ = outcome;
          running_ = false;
          emit finished();
        });
      },
      [this](const QString& message) {
        running_ = false;
        emit failed(message);
      });
  emit started();
  return true;
}

}  // namespace pf
