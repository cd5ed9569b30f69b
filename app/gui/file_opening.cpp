// MainWindow: opening scans and meshes (menus, command line, drag-and-drop, recent files).
#include "app/gui/demo_files.h"
#include "app/gui/file_dialogs.h"
#include "app/gui/dicom_series_dialog.h"
#include "app/gui/file_kinds.h"
#include "app/gui/fitting/fit_runner.h"
#include "app/gui/fitting/fitting_ui.h"
#include "app/gui/main_window.h"
#include "app/gui/marking/marking_tools.h"
#include "app/gui/marking/marking_workbench.h"
#include "app/gui/recent_files.h"
#include "app/gui/session/project_session.h"
#include "io/file_error.h"
#include "io/mesh/mesh_io.h"
#include "io/volume/volume_reader.h"
#include "viewers/viewer_scene.h"

#include <QApplication>
#include <QDragEnterEvent>
#include <QDropEvent>
#include <QFileInfo>
#include <QMimeData>
#include <QStatusBar>
#include <QUrl>

#include <exception>
#include <memory>

namespace pf {
namespace {

// Long reads show a busy cursor; the guard restores it however the read ends.
class BusyCursor {
 public:
  BusyCursor() {
    QApplication::setOverrideCursor(Qt::WaitCursor);
    // Paint the window and the "Reading..." message before the read blocks the event loop.
    QApplication::processEvents(QEventLoop::ExcludeUserInputEvents);
  }
  ~BusyCursor() { QApplication::restoreOverrideCursor(); }
};

QStringList to_qt(const std::vector<std::string>& lines) {
  QStringList result;
  for (const std::string& line : lines) result << QString::fromStdString(line);
  return result;
}

}  // namespace

bool MainWindow::openScan(const QString& path, const QString& series_uid) {
  if (!scan_path_.isEmpty()) {
    if (QFileInfo(path).absoluteFilePath() == scan_path_ && series_uid == scan_series_uid_) {
      statusBar()->showMessage(QString("%1 is open already").arg(path), 8000);
      return true;
    }
    // Another scan is another patient: nothing of this case may float over it.
    if (!closeCase()) return false;
  }
  return openVolume(path, series_uid);
}

bool MainWindow::closeCase() {
  if (fitting_->runner()->isRunning() || fitting_->isLoading()) {
    reportError(
        "A fit is running or a template is loading: cancel it or wait before closing "
        "the case.");
    return false;
  }
  if (!session_->closeCase()) return false;
  fitting_->clear();
  result_organ_.clear();
  statusBar()->showMessage("Closed the case.", 8000);
  return true;
}

void MainWindow::closeScan() {
  scan_path_.clear();
  scan_series_uid_.clear();
  scene_->setVolume(nullptr);
  setWindowTitle("PlasticFit[*]");
}

bool MainWindow::openVolume(const QString& path, const QString& series_uid) {
  std::shared_ptr<Volume> volume;
  statusBar()->showMessage(QString("Reading %1...").arg(path));
  try {
    const BusyCursor busy;
    VolumeReadOptions options;
    options.series_uid = series_uid.toStdString();
    volume = std::make_shared<Volume>(read_volume(path.toStdString(), options));
  } catch (const std::exception& error) {
    reportError(QString("Could not open the scan.\n%1").arg(QString::fromStdString(error.what())));
    return false;
  }
  scan_path_ = QFileInfo(path).absoluteFilePath();
  scan_series_uid_ = series_uid;
  scene_->setVolume(volume);
  add_recent_file(path);
  updateRecentMenu();
  setWindowTitle(QString("PlasticFit - %1[*]").arg(QFileInfo(path).fileName()));
  statusBar()->showMessage(QString("Opened %1 (%2 x %3 x %4 voxels)")
                               .arg(path)
                               .arg(volume->size[0])
                               .arg(volume->size[1])
                               .arg(volume->size[2]));
  reportWarnings(path, to_qt(volume->warnings));
  return true;
}

bool MainWindow::openMesh(const QString& path, const QString& name) {
  statusBar()->showMessage(QString("Reading %1...").arg(path));
  try {
    const BusyCursor busy;
    const Mesh mesh = read_mesh(path.toStdString());
    const QString mesh_name =
        name.isEmpty() ? marking_->uniqueMeshName(QFileInfo(path).fileName()) : name;
    marking_->noteMeshFile(mesh_name, path);
    scene_->addMesh(mesh, mesh_name);
  } catch (const std::exception& error) {
    reportError(QString("Could not open the mesh.\n%1").arg(QString::fromStdString(error.what())));
    return false;
  }
  add_recent_file(path);
  updateRecentMenu();
  statusBar()->showMessage(QString("Opened %1").arg(path));
  return true;
}

bool MainWindow::openPath(const QString& path) {
  switch (file_kind(path)) {
    case FileKind::Volume:
      return openScan(path);
    case FileKind::Mesh:
      return openMesh(path);
    case FileKind::Project:
      return session_->openProject(path);
    case FileKind::Unknown:
      break;
  }
  reportError(QString("%1: not a scan (.nii, .nii.gz, DICOM), a mesh or a project (.plasticfit)")
                  .arg(path));
  return false;
}

bool MainWindow::openDemo() {
  const DemoFiles demo = find_demo_files(QCoreApplication::applicationDirPath());
  if (demo.scan.isEmpty()) {
    reportError(
        QString("The demo files (%1, %2) were not found in any of:\n%3")
            .arg(demo_scan_name, demo_mesh_name,
                 demo_folder_candidates(QCoreApplication::applicationDirPath()).join('\n')));
    return false;
  }
  if (scan_path_ == QFileInfo(demo.scan).absoluteFilePath() &&
      marking_->document()->organIndex(demo_mesh_name) >= 0) {
    statusBar()->showMessage("The demo is open already.", 8000);
    return true;
  }
  if ((!scan_path_.isEmpty() || scene_->meshCount() > 0) && !closeCase()) return false;
  if (!openVolume(demo.scan) || !openMesh(demo.mesh)) return false;
  if (demo.icp.isEmpty()) return true;
  // The brain's ICP markers, so that Fit > Run works at once.
  marking_->tools()->setActiveOrgan(marking_->document()->organIndex(demo_mesh_name));
  return marking_->importMarkers(demo.icp);
}

void MainWindow::chooseVolume() {
  const QString path = choose_open_file(this, "Open scan", volume_file_filter());
  if (!path.isEmpty()) openScan(path);
}

void MainWindow::chooseDicomFolder() {
  const QString folder = choose_folder(this, "Open DICOM folder");
  if (folder.isEmpty()) return;
  std::vector<DicomSeriesInfo> series;
  try {
    const BusyCursor busy;
    series = list_dicom_series(folder.toStdString());
  } catch (const std::exception& error) {
    reportError(
        QString("Could not open the DICOM folder.\n%1").arg(QString::fromStdString(error.what())));
    return;
  }
  QString uid;
  if (series.size() > 1) {
    uid = choose_dicom_series(series, this);
    if (uid.isEmpty()) return;
  }
  openScan(folder, uid);
}

void MainWindow::chooseMeshes() {
  const QStringList paths = choose_open_files(this, "Open template meshes", mesh_file_filter());
  for (const QString& path : paths) openMesh(path);
}

void MainWindow::dragEnterEvent(QDragEnterEvent* event) {
  if (event->mimeData()->hasUrls()) event->acceptProposedAction();
}

void MainWindow::dropEvent(QDropEvent* event) {
  // The scan first, so meshes dropped with it are shown over it.
  QStringList volumes, meshes;
  for (const QUrl& url : event->mimeData()->urls()) {
    if (!url.isLocalFile()) continue;
    const QString path = url.toLocalFile();
    (file_kind(path) == FileKind::Volume ? volumes : meshes) << path;
  }
  for (const QString& path : volumes + meshes) openPath(path);
  event->acceptProposedAction();
}

}  // namespace pf
