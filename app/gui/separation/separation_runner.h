#pragma once
// Removes the overlaps between a project's fitted organs in a worker thread so the app stays
// responsive: reads the organs' results and the fixed bones, separates them
// (app/fit_job/muscle_separation.h, as `plasticfit-cli separate` does), writes each organ's
// separated result beside its current one (never over a file) with the report, and finds the
// overlapping triangles before and after for the views. The outcome comes back on the GUI thread.
#include "app/fit_job/muscle_separation.h"

#include "app/gui/worker_thread.h"

#include <QObject>
#include <QString>

#include <memory>
#include <string>
#include <vector>

namespace pf {

struct SeparationOutcome {
  ProjectSeparation separation;  // the organs as read and their separated shapes
  SeparationSettings settings;
  std::vector<OrganResult> previous;   // per muscle, its result before (still on disk)
  std::vector<OrganResult> separated;  // per muscle, the files written
  std::string report_file;
  // Per muscle, the rows of its triangles inside another organ, at the input and separated shapes.
  std::vector<std::vector<int>> overlapping_before, overlapping_after;
  std::vector<std::string> notes;  // organs and bones left out, templates meshed
  double seconds = 0.0;
};

class SeparationRunner : public QObject {
  Q_OBJECT

 public:
  explicit SeparationRunner(QObject* parent = nullptr);
  // The engine has no safe point to stop at: waits for a running separation to end.
  ~SeparationRunner() override;

  // Starts on a copy of `project`; false (nothing started) while one runs.
  bool start(const Project& project, const SeparationSettings& settings);
  bool isRunning() const { return running_; }
  // The last separation's outcome once finished() came; null before.
  std::shared_ptr<const SeparationOutcome> outcome() const { return outcome_; }

 signals:
  void started();
  void finished();
  // Nothing was separated, or a file could not be written (the project's results are as they
  // were); the message names the organ or the file.
  void failed(const QString& message);

 private:
  bool running_ = false;
  std::shared_ptr<const SeparationOutcome> outcome_;
  WorkerThread worker_;  // last: it waits for the job before the members the job uses go
};

}  // namespace pf
