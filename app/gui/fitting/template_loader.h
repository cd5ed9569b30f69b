#pragma once
// Builds a fit's input (reads the template and, for a surface, tetrahedralizes it: seconds on a
// big template) in a worker thread, as FitRunner runs the fit, so the app stays responsive
// meanwhile. One load at a time; the job or the error comes back on the GUI thread.
#include "app/gui/fitting/fit_job.h"

#include "app/gui/worker_thread.h"

#include <QObject>
#include <QString>

#include <memory>

namespace pf {

class TemplateLoader : public QObject {
  Q_OBJECT

 public:
  explicit TemplateLoader(QObject* parent = nullptr);
  // Waits for a running load (a template reader cannot be interrupted).
  ~TemplateLoader() override;

  // Starts loading `fit_case`'s template; false (nothing started) while a load runs.
  bool start(FitCase fit_case);
  bool isLoading() const { return loading_; }
  // The case being loaded, or the last one.
  const FitCase& fitCase() const { return fit_case_; }
  // After loaded(): the job, once (empty afterwards).
  FitJob takeJob();

 signals:
  // `notes`: what the loading noticed (a flipped surface, ...), empty if nothing.
  void loaded(const QString& notes);
  // The template could not be loaded: `message` names the file and the problem.
  void failed(const QString& message);

 private:
  bool loading_ = false;
  FitCase fit_case_;
  std::unique_ptr<FitJob> job_;
  WorkerThread worker_;  // last: it waits for the job before the members the job uses go
};

}  // namespace pf
