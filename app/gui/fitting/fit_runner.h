#pragma once
// Runs pf::fit_template in a worker thread so the app stays responsive: one signal per
// iteration with the current shape (delivered on the GUI thread), cancel at the engine's next
// safe point (the engine then returns the best shape so far), and the result when it ends.
// Any source of a FitInput (a case folder, the marker model) drives the same runner.
#include "core/fit/plastic_fit.h"
#include "core/types/mesh.h"

#include <QMetaType>
#include "app/gui/worker_thread.h"

#include <QObject>
#include <QString>

#include <atomic>
#include <memory>

namespace pf {

class FitRunner : public QObject {
  Q_OBJECT

 public:
  explicit FitRunner(QObject* parent = nullptr);
  // Cancels a running fit and waits for the engine to stop.
  ~FitRunner() override;

  // Starts a fit of `input` with `settings`; false (nothing started) while a fit runs.
  bool start(std::shared_ptr<const FitInput> input, const FitSettings& settings);
  // Asks the running fit to stop; finished() follows with the best shape so far.
  void cancel();
  bool isRunning() const { return running_; }

  // The input and settings of the running or last fit; its outcome once it has ended
  // (hasResult() is false from start() until finished()).
  std::shared_ptr<const FitInput> input() const { return input_; }
  const FitSettings& settings() const { return settings_; }
  bool hasResult() const { return result_ != nullptr; }
  const FitResult& result() const { return *result_; }
  std::shared_ptr<const FitResult> sharedResult() const { return result_; }
  double seconds() const { return seconds_; }

 signals:
  void started();
  // One accepted iteration: its log entry and the shape it reached (vertices of the tet mesh).
  void progressed(const pf::FitIteration& iteration, const pf::Vertices& shape);
  // The fit ended (finished, cancelled or diverged): result() holds it.
  void finished();
  // The engine refused the input (markers outside the template, ...); nothing was fitted.
  void failed(const QString& message);

 private:
  void deliverResult(std::shared_ptr<FitResult> result, double seconds);

  std::atomic<bool> cancel_{false};
  bool running_ = false;
  std::shared_ptr<const FitInput> input_;
  FitSettings settings_;
  std::shared_ptr<const FitResult> result_;
  double seconds_ = 0.0;
  WorkerThread worker_;  // last: it waits for the job before the members the job uses go
};

}  // namespace pf

Q_DECLARE_METATYPE(pf::FitIteration)
Q_DECLARE_METATYPE(pf::Vertices)
