// MainWindow: marking and fitting together. A fit case opens into both the marker document and
// the fit job; Fit > Run fits the active organ's markers as they are now, the fit's per-marker
// errors come back to the marker list, and the organ's result is saved with the project.
#include "app/gui/file_dialogs.h"
#include "app/gui/fitting/fit_outcome.h"
#include "app/gui/fitting/fit_runner.h"
#include "app/gui/fitting/fitting_ui.h"
#include "app/gui/main_window.h"
#include "app/gui/marking/marking_tools.h"
#include "app/gui/marking/marking_workbench.h"
#include "app/gui/session/project_session.h"

#include <QFileInfo>
#include <QStatusBar>

#include <stdexcept>

namespace pf {
namespace {

bool same_pairs(const std::vector<MarkerPair>& a, const std::vector<MarkerPair>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t k = 0; k < a.size(); ++k)
    if (a[k].template_point != b[k].template_point || a[k].target != b[k].target) return false;
  return true;
}

bool same_markers(const MarkerSet& a, const MarkerSet& b) {
  if (a.icp.size() != b.icp.size()) return false;
  for (std::size_t k = 0; k < a.icp.size(); ++k)
    if (a.icp[k].position != b.icp[k].position) return false;
  return same_pairs(a.landmarks, b.landmarks) && same_pairs(a.attachments, b.attachments);
}

}  // namespace

bool MainWindow::openFitCase(const QString& path) {
  if (!marking_->openFitCase(path) || !fitting_->openFitCase(path)) return false;
  // A case opened again is its organ again, with its result.
  result_organ_.clear();
  const int organ = marking_->tools()->activeOrgan();
  if (organ >= 0) showOrganResult(marking_->document()->organName(organ).toStdString());
  return true;
}

void MainWindow::chooseFitCase() {
  const QString path =
      choose_open_file(this, "Open fit case: its JSON file, or any file in its folder",
                       "Fit cases (*.json *.obj *.stl *.ply *.vtu *.csv);;All files (*)");
  if (path.isEmpty()) return;
  // A case folder holds plasticfit.json (settings) and .mrk.json markers: those open the folder.
  const QFileInfo file(path);
  const bool case_json = file.suffix().compare("json", Qt::CaseInsensitive) == 0 &&
                         file.fileName() != "plasticfit.json" &&
                         !file.fileName().endsWith(".mrk.json", Qt::CaseInsensitive);
  openFitCase(case_json ? path : file.absolutePath());
}

std::optional<FitCase> MainWindow::markedFitCase() {
  fitted_organ_.clear();
  const MarkerDocument* document = marking_->document();
  const int organ = marking_->tools()->activeOrgan();
  if (organ < 0) return std::nullopt;
  MarkerSet markers = document->markerSet(organ);
  if (markers.empty()) return std::nullopt;
  const QString name = document->organName(organ);
  const QString template_file = marking_->meshFile(name);
  if (template_file.isEmpty())
    throw std::runtime_error(name.toStdString() +
                             ": the template was not opened from a file, so it cannot be fitted");
  FitCase fit_case;
  fit_case.path = template_file.toStdString();
  fit_case.template_path = fit_case.path;
  fit_case.markers = markers;
  for (const Organ& project_organ : session_->currentProject().organs)
    if (project_organ.name == name.toStdString()) {
      fit_case.settings = project_organ.settings;
      fit_case.high_resolution_surface = project_organ.high_resolution_surface;
    }
  fitted_organ_ = name.toStdString();
  fitted_markers_ = std::move(markers);
  showOrganResult(fitted_organ_);
  return fit_case;
}

void MainWindow::showOrganResult(const std::string& organ) {
  if (fitting_->runner()->isRunning()) return;  // the running fit's organ keeps its result
  const OrganResult files = session_->organResult(organ);
  const FitOutcome* held = fitting_->acceptedResult();
  if (organ == result_organ_ && (held ? held->files.surface : std::string()) == files.surface)
    return;
  result_organ_ = organ;
  if (files.surface.empty()) {
    fitting_->setAcceptedResult(std::nullopt);
    return;
  }
  try {
    fitting_->setAcceptedResult(read_fit_outcome(files));
  } catch (const std::exception& error) {
    fitting_->setAcceptedResult(std::nullopt);
    reportError(QString("The saved fit result of %1 cannot be read; fit it again.\n%2")
                    .arg(QString::fromStdString(organ), error.what()));
  }
}

void MainWindow::recordFit() {
  if (fitted_organ_.empty()) return;  // a case fitted as it was opened: no organ to save it with
  FitOutcome outcome = *fitting_->acceptedResult();
  const QString folder = session_->newResultFolder(fitted_organ_);
  try {
    outcome.files = save_fit_outcome(outcome, folder.toStdString());
  } catch (const std::exception& error) {
    reportError(QString("The fit result of %1 could not be saved (export it before closing).\n%2")
                    .arg(QString::fromStdString(fitted_organ_), error.what()));
    return;
  }
  result_organ_ = fitted_organ_;
  fitting_->setAcceptedResult(outcome);
  session_->setOrganResults({{fitted_organ_, outcome.files}});
}

void MainWindow::showFitErrors() {
  if (fitted_organ_.empty()) return;
  MarkerDocument* document = marking_->document();
  const int organ = document->organIndex(QString::fromStdString(fitted_organ_));
  if (organ < 0 || !same_markers(document->markerSet(organ), fitted_markers_)) {
    statusBarMessage("The markers changed during the fit: run it again for their errors.");
    return;
  }
  const MarkerErrors& errors = fitting_->runner()->result().after;
  try {
    document->setMarkerErrors(organ, MarkerKind::landmark, errors.landmarks);
    document->setMarkerErrors(organ, MarkerKind::icp, errors.icp);
    document->setMarkerErrors(organ, MarkerKind::attachment, errors.attachments);
  } catch (const std::invalid_argument& error) {
    reportError(QString("The fit's marker errors do not match the markers.\n%1").arg(error.what()));
  }
}

}  // namespace pf
