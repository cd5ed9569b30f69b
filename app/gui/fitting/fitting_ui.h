#pragma once
// The app's fitting and reviewing: File > Export fit result, the Fit menu, the Fit dock (run,
// cancel, progress, settings, overlays) and the Fit plots dock, all driving one FitRunner.
// MainWindow creates it once, hands it opened cases (setJob) and tells it where Run takes the
// markers from (setCaseSource: the marker document).
//
// A run that ends becomes the result (what Export writes, resultAccepted()) when it finished,
// or when there is no result yet. A re-fit that was cancelled or diverged does not replace the
// result: it waits, shown next to it with both errors, until the user uses it or keeps the
// result (the CLI, with no earlier result to protect, keeps the best shape so far instead).
#include "app/gui/fitting/fit_job.h"
#include "app/gui/fitting/fit_outcome.h"

#include <QObject>
#include <QString>

#include <functional>
#include <memory>
#include <optional>

class QAction;
class QDockWidget;
class QMainWindow;
class QMenu;

namespace pf {

class FitPanel;
class FitPlots;
class FitReview;
class FitRunner;
class OverlayControls;
class TemplateLoader;
class ViewerScene;

class FittingUi : public QObject {
  Q_OBJECT

 public:
  // Adds its actions to `file_menu` and its menu and docks to `window`.
  FittingUi(QMainWindow* window, ViewerScene* scene, QMenu* file_menu);
  ~FittingUi() override;

  // Each returns false after telling the user why (a message naming the file).
  // Reads the case, then loads its template in the background (isLoading(); Run waits for it):
  // job() is the new case once loaded.
  bool openFitCase(const QString& path);
  // Shows the job's template and settings, ready to run; false while a fit runs.
  bool setJob(FitJob job);
  // Where Run takes its case from, asked before each run: the markers to fit now, or nullopt to
  // fit the job as set. It throws (std::exception) with a message for the user. A case on the
  // job's template keeps the job's tet mesh, settings and resume strains.
  using CaseSource = std::function<std::optional<FitCase>()>;
  void setCaseSource(CaseSource source);
  // What the source has to fit now ("brain: 300 ICP markers ..."; empty: nothing): Run is
  // enabled for it without a job, and the panel names it until a job is loaded.
  void setMarkedCase(const QString& summary);
  // Fits the case source's markers, or the job; a template not loaded yet is loaded first (in
  // the background) and the fit starts once it is there. False when nothing will run.
  bool runFit();
  void cancelFit();
  // The result (acceptedResult()): a surface or tets by the extension, or report.json.
  bool exportResult(const QString& path);
  bool exportReport(const QString& path);
  // The case's high-resolution surface carried by the result's run (OBJ keeps its UVs).
  bool exportHighResolution(const QString& path);
  // The result surface voxelized on the open scan's grid, as NIfTI (.nii, .nii.gz).
  bool exportLabelMap(const QString& path);

  // The result, and the run waiting for the user's choice next to it; null: none.
  const FitOutcome* acceptedResult() const { return accepted_ ? &*accepted_ : nullptr; }
  const FitOutcome* pendingResult() const { return pending_ ? &*pending_ : nullptr; }
  // The result to export and to compare a re-fit with becomes `outcome` (another organ's, a
  // reopened project's, or the result with the files it was saved as); nothing waits any more.
  void setAcceptedResult(std::optional<FitOutcome> outcome);
  void usePending();    // the waiting run becomes the result
  void keepAccepted();  // the waiting run is dropped, the views show the result again
  // A clean case: no job, no result (not while a fit runs or a template loads).
  void clear();

  const FitJob* job() const { return job_ ? job_.get() : nullptr; }
  FitRunner* runner() const { return runner_; }
  TemplateLoader* loader() const { return loader_; }
  bool isLoading() const;
  FitReview* review() const { return review_; }
  FitPanel* panel() const { return panel_; }
  OverlayControls* overlays() const { return overlays_; }
  FitPlots* plots() const { return plots_; }
  QMenu* fitMenu() const { return fit_menu_; }
  QString lastError() const { return last_error_; }

 signals:
  // acceptedResult() is a run that has not been saved yet (it finished, or the user used it).
  void resultAccepted();

 private:
  void createMenus(QMenu* file_menu);
  void createDocks();
  void connectRunner();
  bool sameTemplate(const FitCase& fit_case) const;
  void useMarkers(FitCase fit_case);
  bool startLoading(FitCase fit_case, bool run_when_loaded);
  void finishLoading(const QString& notes);
  bool startNextCase();  // false: none waiting
  bool startRun();
  void showJobSummary();
  void accept(FitOutcome outcome);
  void showResults();
  void chooseExport(const QString& title, const QString& filter,
                    bool (FittingUi::*save)(const QString&));
  void updateActions();
  void reportError(const QString& text);

  QMainWindow* window_;
  ViewerScene* scene_;
  FitRunner* runner_;
  TemplateLoader* loader_;
  FitReview* review_;
  FitPanel* panel_ = nullptr;
  OverlayControls* overlays_ = nullptr;
  FitPlots* plots_ = nullptr;
  QDockWidget* fit_dock_ = nullptr;
  QDockWidget* plots_dock_ = nullptr;
  QAction* run_action_ = nullptr;
  QAction* cancel_action_ = nullptr;
  QMenu* export_menu_ = nullptr;
  QMenu* fit_menu_ = nullptr;
  QAction* label_map_action_ = nullptr;
  QAction* high_resolution_action_ = nullptr;
  CaseSource case_source_;
  QString marked_case_;
  std::unique_ptr<FitJob> job_;
  std::shared_ptr<const FitCase> fitted_case_;  // the case of the runner's last fit
  std::shared_ptr<const EmbeddedSurface> fitted_high_resolution_;  // that case's; null: none
  std::optional<FitOutcome> accepted_, pending_;
  bool run_when_loaded_ = false;        // Run asked for the template being loaded
  std::unique_ptr<FitCase> next_case_;  // opened while another template was loading
  int iterations_done_ = 0;
  QString last_error_;
};

}  // namespace pf
