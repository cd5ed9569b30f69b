#include "app/gui/fitting/fitting_ui.h"

#include "app/gui/file_dialogs.h"
#include "app/gui/fitting/fit_export.h"
#include "app/gui/fitting/fit_panel.h"
#include "app/gui/fitting/fit_plots.h"
#include "app/gui/fitting/fit_review.h"
#include "app/gui/fitting/fit_runner.h"
#include "app/gui/fitting/fit_settings_form.h"
#include "app/gui/fitting/overlay_controls.h"
#include "app/gui/fitting/template_loader.h"
#include "core/fit/fit_defaults.h"
#include "viewers/viewer_scene.h"

#include <QAction>
#include <QDockWidget>
#include <QFileInfo>
#include <QGroupBox>
#include <QMainWindow>
#include <QMenu>
#include <QMenuBar>
#include <QMessageBox>
#include <QPushButton>
#include <QScrollArea>
#include <QStatusBar>
#include <QVBoxLayout>

#include <exception>

namespace pf {
namespace {

// The stages a fit may run: uniform s, attachments, + landmarks, + ICP markers.
constexpr int kMaxStages = 4;

QString dialog_filter(const QString& name, const std::vector<std::string>& extensions) {
  QStringList patterns;
  for (const std::string& ext : extensions) patterns << "*" + QString::fromStdString(ext);
  return QString("%1 (%2)").arg(name, patterns.join(' '));
}

}  // namespace

FittingUi::FittingUi(QMainWindow* window, ViewerScene* scene, QMenu* file_menu)
    : QObject(window),
      window_(window),
      scene_(scene),
      runner_(new FitRunner(this)),
      loader_(new TemplateLoader(this)),
      review_(new FitReview(scene, this)) {
  createDocks();
  createMenus(file_menu);
  connectRunner();
  connect(loader_, &TemplateLoader::loaded, this, &FittingUi::finishLoading);
  connect(loader_, &TemplateLoader::failed, this, [this](const QString& message) {
    if (startNextCase()) return;
    run_when_loaded_ = false;
    panel_->showLoading({});
    updateActions();
    reportError("Could not load the template.\n" + message);
  });
  updateActions();
}

bool FittingUi::isLoading() const { return loader_->isLoading(); }

FittingUi::~FittingUi() = default;

void FittingUi::createDocks() {
  panel_ = new FitPanel;
  overlays_ = new OverlayControls(review_);
  auto* display = new QGroupBox("Display");
  auto* display_layout = new QVBoxLayout(display);
  display_layout->addWidget(overlays_);
  auto* contents = new QWidget;
  auto* layout = new QVBoxLayout(contents);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->addWidget(panel_);
  layout->addWidget(display);
  layout->addStretch();
  auto* scroll = new QScrollArea;
  scroll->setWidgetResizable(true);
  scroll->setWidget(contents);
  fit_dock_ = new QDockWidget("Fit", window_);
  fit_dock_->setObjectName("fit_dock");
  fit_dock_->setWidget(scroll);
  window_->addDockWidget(Qt::RightDockWidgetArea, fit_dock_);

  plots_ = new FitPlots;
  plots_dock_ = new QDockWidget("Fit plots", window_);
  plots_dock_->setObjectName("fit_plots_dock");
  plots_dock_->setWidget(plots_);
  // Below the views, where three plots side by side have room; shown once a fit runs.
  window_->addDockWidget(Qt::BottomDockWidgetArea, plots_dock_);
  plots_dock_->hide();

  connect(panel_, &FitPanel::runRequested, this, &FittingUi::runFit);
  connect(panel_, &FitPanel::cancelRequested, this, &FittingUi::cancelFit);
  connect(panel_, &FitPanel::usePendingRequested, this, &FittingUi::usePending);
  connect(panel_, &FitPanel::keepAcceptedRequested, this, &FittingUi::keepAccepted);
}

void FittingUi::createMenus(QMenu* file_menu) {
  export_menu_ = file_menu->addMenu("E&xport fit result");
  export_menu_->addAction("Result &surface (STL, OBJ, PLY, VTP)...", this, [this] {
    chooseExport("Export the result surface",
                 dialog_filter("Surfaces", result_surface_extensions()), &FittingUi::exportResult);
  });
  export_menu_->addAction("Result &tets (VTU, VEG, NODE/ELE)...", this, [this] {
    chooseExport("Export the result tets", dialog_filter("Tet meshes", result_tet_extensions()),
                 &FittingUi::exportResult);
  });
  label_map_action_ = export_menu_->addAction("&Label map (NIfTI)...", this, [this] {
    chooseExport("Export the result as a label map on the scan's grid", "NIfTI (*.nii.gz *.nii)",
                 &FittingUi::exportLabelMap);
  });
  label_map_action_->setObjectName("export_label_map");
  high_resolution_action_ =
      export_menu_->addAction("&High-resolution surface (OBJ keeps its UVs)...", this, [this] {
        chooseExport("Export the high-resolution surface the fit carried",
                     dialog_filter("Surfaces", result_surface_extensions()),
                     &FittingUi::exportHighResolution);
      });
  high_resolution_action_->setObjectName("export_high_resolution");
  export_menu_->addAction("&Report (report.json)...", this, [this] {
    chooseExport("Export the fit report", "JSON (*.json)", &FittingUi::exportReport);
  });
  connect(scene_, &ViewerScene::volumeChanged, this, &FittingUi::updateActions);

  QMenu* fit = window_->menuBar()->addMenu("F&it");
  fit_menu_ = fit;
  run_action_ = fit->addAction("&Run fit", this, &FittingUi::runFit, QKeySequence("Ctrl+R"));
  run_action_->setObjectName("run_fit");
  cancel_action_ =
      fit->addAction("&Cancel fit", this, &FittingUi::cancelFit, QKeySequence("Ctrl+Shift+R"));
  fit->addSeparator();
  fit->addAction(fit_dock_->toggleViewAction());
  fit->addAction(plots_dock_->toggleViewAction());
}

void FittingUi::connectRunner() {
  connect(runner_, &FitRunner::started, this, [this] {
    iterations_done_ = 0;
    if (plots_dock_->isHidden()) {
      plots_dock_->show();
      window_->resizeDocks({plots_dock_}, {230}, Qt::Vertical);
    }
    panel_->setRunning(true);
    updateActions();
  });
  connect(runner_, &FitRunner::progressed, this,
          [this](const FitIteration& iteration, const Vertices& shape) {
            review_->showShape(shape);
            panel_->showIteration(iteration, ++iterations_done_,
                                  kMaxStages * runner_->settings().max_iterations_per_stage);
            plots_->addIteration(iteration);
          });
  connect(runner_, &FitRunner::finished, this, [this] {
    const FitResult& result = runner_->result();
    review_->showResult(result);
    if (fitted_high_resolution_) {
      const Vertices shape = Eigen::Map<const Vertices>(result.x.data(), result.x.size() / 3, 3);
      review_->showCarriedSurface(
          deformed_surface(*fitted_high_resolution_, runner_->input()->tet_mesh, shape),
          QFileInfo(QString::fromStdString(fitted_case_->high_resolution_surface)).fileName());
    }
    panel_->setRunning(false);
    panel_->showOutcome(result, runner_->seconds());
    plots_->showResult(runner_->input()->tet_mesh, result);
    window_->statusBar()->showMessage(panel_->statusText().section('\n', 0, 0));
    FitOutcome outcome{runner_->input(),        runner_->sharedResult(), fitted_case_,
                       fitted_high_resolution_, runner_->seconds(),      {}};
    if (!accepted_ || (!result.cancelled && !result.diverged)) {
      accept(std::move(outcome));
    } else {
      pending_ = std::move(outcome);
      showResults();
      updateActions();
    }
  });
  connect(runner_, &FitRunner::failed, this, [this](const QString& message) {
    panel_->setRunning(false);
    panel_->showFailure(message);
    updateActions();
    reportError("The fit did not start.\n" + message);
  });
}

void FittingUi::updateActions() {
  const bool running = runner_->isRunning();
  const bool can_run =
      (job_ || (case_source_ && !marked_case_.isEmpty())) && !running && !loader_->isLoading();
  run_action_->setEnabled(can_run);
  cancel_action_->setEnabled(running);
  const bool result = accepted_ && !running;
  export_menu_->setEnabled(result);
  label_map_action_->setEnabled(result && scene_->volume());
  high_resolution_action_->setEnabled(result && accepted_->high_resolution);
  panel_->runButton()->setEnabled(can_run);
}

bool FittingUi::openFitCase(const QString& path) {
  if (runner_->isRunning()) {
    reportError("A fit is running: cancel it before opening another case.");
    return false;
  }
  FitCase fit_case;
  try {
    fit_case = read_fit_case(path.toStdString());
  } catch (const std::exception& error) {
    reportError(
        QString("Could not open the fit case.\n%1").arg(QString::fromStdString(error.what())));
    return false;
  }
  // Another case: nothing to export until it is fitted.
  accepted_.reset();
  pending_.reset();
  showResults();
  return startLoading(std::move(fit_case), false);
}

bool FittingUi::startLoading(FitCase fit_case, bool run_when_loaded) {
  const QString name = QString::fromStdString(fit_case.template_path);
  if (loader_->isLoading()) {
    // The case opened last wins: the one loading now is dropped when it is done.
    next_case_ = std::make_unique<FitCase>(std::move(fit_case));
    run_when_loaded_ = run_when_loaded;
    return true;
  }
  loader_->start(std::move(fit_case));
  run_when_loaded_ = run_when_loaded;
  const QString text = QString("Loading the template %1...").arg(QFileInfo(name).fileName());
  panel_->showLoading(text);
  window_->statusBar()->showMessage(text);
  updateActions();
  return true;
}

bool FittingUi::startNextCase() {
  if (!next_case_) return false;
  FitCase next = std::move(*next_case_);
  next_case_.reset();
  loader_->takeJob();
  startLoading(std::move(next), run_when_loaded_);
  return true;
}

void FittingUi::finishLoading(const QString& notes) {
  if (startNextCase()) return;
  panel_->showLoading({});
  const bool run = run_when_loaded_;
  run_when_loaded_ = false;
  const QString path = QString::fromStdString(loader_->fitCase().path);
  if (!setJob(loader_->takeJob())) {
    updateActions();
    return;
  }
  window_->statusBar()->showMessage(notes.isEmpty() ? QString("Opened the fit case %1").arg(path)
                                                    : notes);
  if (run) startRun();
}

bool FittingUi::setJob(FitJob job) {
  if (runner_->isRunning() || !job.input) return false;
  job_ = std::make_unique<FitJob>(std::move(job));
  const Mesh& tets = job_->input->tet_mesh;
  review_->showTemplate(tets, QFileInfo(QString::fromStdString(job_->fit_case.path)).fileName());
  panel_->settingsForm()->setSettings(
      job_->fit_case.settings,
      resolve_fit_weights(job_->fit_case.settings, bounding_box_diagonal(tets.vertices),
                          static_cast<int>(tets.tets.rows())));
  showJobSummary();
  return true;
}

void FittingUi::showJobSummary() {
  const FitInput& input = *job_->input;
  const Mesh& tets = input.tet_mesh;
  const QString name = QFileInfo(QString::fromStdString(job_->fit_case.path)).fileName();
  panel_->setJobName(QString("%1: %2 tets, %3 landmarks, %4 ICP markers, %5 attachments")
                         .arg(name)
                         .arg(tets.tets.rows())
                         .arg(input.landmarks.size())
                         .arg(input.icp_targets.size())
                         .arg(input.attachments.size()));
  plots_->startFit(tets);
  updateActions();
}

void FittingUi::setCaseSource(CaseSource source) {
  case_source_ = std::move(source);
  updateActions();
}

void FittingUi::setMarkedCase(const QString& summary) {
  marked_case_ = summary;
  if (!job_) panel_->setJobName(summary);
  updateActions();
}

bool FittingUi::sameTemplate(const FitCase& fit_case) const {
  const auto canonical = [](const std::string& path) {
    return QFileInfo(QString::fromStdString(path)).canonicalFilePath();
  };
  return job_ && canonical(job_->fit_case.template_path) == canonical(fit_case.template_path);
}

void FittingUi::useMarkers(FitCase fit_case) {
  // The same template: only the markers change; the form keeps the settings the user set.
  FitCase marked = job_->fit_case;
  marked.markers = std::move(fit_case.markers);
  const FitInput& loaded = *job_->input;
  job_->input = std::make_shared<const FitInput>(
      fit_input(marked, {loaded.tet_mesh, loaded.surface, loaded.meshing}, loaded.initial_s));
  job_->fit_case = std::move(marked);
  showJobSummary();
}

bool FittingUi::runFit() {
  if (runner_->isRunning() || loader_->isLoading()) return false;
  if (case_source_) {
    try {
      std::optional<FitCase> marked = case_source_();
      if (marked && !sameTemplate(*marked)) return startLoading(std::move(*marked), true);
      if (marked) useMarkers(std::move(*marked));
    } catch (const std::exception& error) {
      reportError(QString("Could not fit the markers.\n%1").arg(error.what()));
      return false;
    }
  }
  if (!job_) {
    reportError("Nothing to fit: place markers on a template or open a fit case first.");
    return false;
  }
  return startRun();
}

bool FittingUi::startRun() {
  review_->showShape(job_->input->tet_mesh.vertices);
  plots_->startFit(job_->input->tet_mesh);
  if (!runner_->start(job_->input, panel_->settingsForm()->settings())) return false;
  auto fitted_case = std::make_shared<FitCase>(job_->fit_case);
  fitted_case->settings = runner_->settings();
  fitted_case_ = std::move(fitted_case);
  fitted_high_resolution_ = job_->high_resolution;
  return true;
}

void FittingUi::accept(FitOutcome outcome) {
  accepted_ = std::move(outcome);
  pending_.reset();
  showResults();
  updateActions();
  emit resultAccepted();
}

void FittingUi::setAcceptedResult(std::optional<FitOutcome> outcome) {
  accepted_ = std::move(outcome);
  pending_.reset();
  if (accepted_ && accepted_->stored() && !runner_->isRunning()) {
    // "<organ>/fit-N", from where the files are.
    const QFileInfo folder(QFileInfo(QString::fromStdString(accepted_->files.surface)).path());
    review_->showSavedResult(accepted_->input->tet_mesh, *accepted_->result,
                             QFileInfo(folder.path()).fileName() + "/" + folder.fileName());
  }
  showResults();
  updateActions();
}

void FittingUi::usePending() {
  if (pending_) accept(std::move(*pending_));
}

void FittingUi::keepAccepted() {
  if (!pending_) return;
  pending_.reset();
  review_->showResult(*accepted_->result);
  showResults();
  updateActions();
  window_->statusBar()->showMessage("Kept the result; the cancelled run is dropped.");
}

void FittingUi::showResults() {
  panel_->showResults(accepted_ ? accepted_->result.get() : nullptr,
                      pending_ ? pending_->result.get() : nullptr);
}

void FittingUi::clear() {
  review_->clear();
  job_.reset();
  next_case_.reset();
  run_when_loaded_ = false;
  accepted_.reset();
  pending_.reset();
  fitted_case_.reset();
  fitted_high_resolution_.reset();
  panel_->setJobName(marked_case_);
  panel_->showLoading({});
  showResults();
  updateActions();
}

void FittingUi::cancelFit() {
  if (!runner_->isRunning()) return;
  runner_->cancel();
  window_->statusBar()->showMessage("Cancelling the fit at its next safe point...");
}

bool FittingUi::exportResult(const QString& path) {
  if (!accepted_ || runner_->isRunning()) {
    reportError("No fit result to export yet: run a fit first.");
    return false;
  }
  try {
    if (accepted_->stored())
      export_saved_result(path.toStdString(), accepted_->files);
    else
      export_fit_result(path.toStdString(), *accepted_->input, *accepted_->result);
  } catch (const std::exception& error) {
    reportError(QString("Could not export the result.\n%1").arg(error.what()));
    return false;
  }
  window_->statusBar()->showMessage(QString("Exported the result to %1 (LPS mm)").arg(path));
  return true;
}

bool FittingUi::exportHighResolution(const QString& path) {
  if (!accepted_ || runner_->isRunning() || !accepted_->high_resolution) {
    reportError(
        "No high-resolution surface to export: fit a case that names one "
        "(\"high_resolution_surface\").");
    return false;
  }
  try {
    export_high_resolution_result(path.toStdString(), *accepted_->input, *accepted_->result,
                                  *accepted_->high_resolution);
  } catch (const std::exception& error) {
    reportError(QString("Could not export the high-resolution surface.\n%1").arg(error.what()));
    return false;
  }
  window_->statusBar()->showMessage(
      QString("Exported the carried high-resolution surface to %1 (LPS mm)").arg(path));
  return true;
}

bool FittingUi::exportLabelMap(const QString& path) {
  if (!accepted_ || runner_->isRunning() || !scene_->volume()) {
    reportError("A label map needs a fit result and an open scan (its grid).");
    return false;
  }
  try {
    export_fit_label_map(path.toStdString(), *accepted_->input, *accepted_->result,
                         *scene_->volume());
  } catch (const std::exception& error) {
    reportError(QString("Could not export the label map.\n%1").arg(error.what()));
    return false;
  }
  window_->statusBar()->showMessage(
      QString("Exported the result as a label map on the scan's grid to %1").arg(path));
  return true;
}

bool FittingUi::exportReport(const QString& path) {
  if (!accepted_ || runner_->isRunning()) {
    reportError("No fit result to report yet: run a fit first.");
    return false;
  }
  if (accepted_->stored() && accepted_->files.report.empty()) {
    reportError("The saved result has no report.json to export.");
    return false;
  }
  try {
    if (accepted_->stored())
      export_saved_report(path.toStdString(), accepted_->files.report);
    else
      export_fit_report(path.toStdString(), *accepted_->fit_case, *accepted_->input,
                        *accepted_->result, accepted_->seconds);
  } catch (const std::exception& error) {
    reportError(QString("Could not write the report.\n%1").arg(error.what()));
    return false;
  }
  window_->statusBar()->showMessage(QString("Wrote the fit report %1").arg(path));
  return true;
}

void FittingUi::chooseExport(const QString& title, const QString& filter,
                             bool (FittingUi::*save)(const QString&)) {
  const QString path = choose_save_file(window_, title, {}, filter);
  if (!path.isEmpty()) (this->*save)(path);
}

void FittingUi::reportError(const QString& text) {
  last_error_ = text;
  window_->statusBar()->showMessage(text.section('\n', 0, 0));
  // Window-modal and non-blocking, like the main window's errors.
  auto* box = new QMessageBox(QMessageBox::Critical, "PlasticFit", text, QMessageBox::Ok, window_);
  box->setAttribute(Qt::WA_DeleteOnClose);
  box->open();
}

}  // namespace pf
