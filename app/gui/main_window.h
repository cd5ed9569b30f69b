#pragma once
// The PlasticFit main window: the four linked views of a scan and its template meshes, the
// File and View menus, drag-and-drop of files, and the status bar (window/level, LPS position,
// intensity).
#include "core/types/markers.h"
#include "io/fit_case/fit_case.h"

#include <Eigen/Core>
#include <QMainWindow>
#include <QString>
#include <QStringList>

#include <optional>
#include <string>

class QLabel;
class QMenu;
class QPlainTextEdit;
class QDockWidget;

namespace pf {

class FittingUi;
class FourUpView;
class MarkingWorkbench;
class ProjectSession;
class SeparationUi;
class ViewerScene;

class MainWindow : public QMainWindow {
  Q_OBJECT

 public:
  explicit MainWindow(QWidget* parent = nullptr);
  ~MainWindow() override;

  ViewerScene* scene() const { return scene_; }
  FourUpView* views() const { return views_; }
  FittingUi* fitting() const { return fitting_; }
  // Markers: the document (undo stack, markers for a fit), tools, list dock and marker files.
  MarkingWorkbench* marking() const { return marking_; }
  // The project file and the autosave journal.
  ProjectSession* session() const { return session_; }
  // Fit > Remove overlaps between organs, on the session's fitted organs.
  SeparationUi* separation() const { return separation_; }
  // The open scan (empty: none) as the project records it.
  QString scanPath() const { return scan_path_; }
  QString scanSeriesUid() const { return scan_series_uid_; }

  // Each returns false after telling the user why (a message box naming the file).
  // A scan as the user opens it (menus, command line, drops, recent files): another patient's
  // scan closes the open case first (closeCase(), which asks); the open scan again changes
  // nothing.
  bool openScan(const QString& path, const QString& series_uid = {});
  // The scan into the open case as it is (a project's, the demo's).
  bool openVolume(const QString& path, const QString& series_uid = {});
  // The mesh is named `name` in the views, the marker document and the project (default: a
  // name made unique from the file's).
  bool openMesh(const QString& path, const QString& name = {});
  bool openPath(const QString& path);  // a scan, a mesh or a project, by its name
  // The demo case: a clean case (closeCase() first); nothing happens when it is open already.
  bool openDemo();
  // File > Close case: asks to save unsaved changes, then an empty case (no scan, meshes,
  // markers, undo history or fit). False: cancelled, or a fit is running or loading.
  bool closeCase();
  // Only the scan goes (the session's part of closing a case).
  void closeScan();
  // A `plasticfit-cli fit` case (folder or JSON): its template and markers into the marker
  // document, and the fit job.
  bool openFitCase(const QString& path);

  // Everything shown in the Messages panel (reader warnings and errors), oldest first.
  QStringList messages() const { return messages_; }
  QString positionText() const;
  // The status bar's current window/level ("W 400  L 40"; empty without a scan).
  QString windowLevelText() const;

  // A message box naming the problem (window-modal, non-blocking) and a line in Messages.
  void reportError(const QString& text);
  void statusBarMessage(const QString& text);
  void noteRecentFile(const QString& path);

 protected:
  void dragEnterEvent(QDragEnterEvent* event) override;
  void dropEvent(QDropEvent* event) override;
  void closeEvent(QCloseEvent* event) override;

 private:
  void createMenus();
  void chooseVolume();
  void chooseDicomFolder();
  void chooseMeshes();
  void chooseFitCase();
  // What Fit > Run fits: the active organ's markers on its template, with the organ's settings;
  // nullopt when it has none (the job opened as a case is fitted as it is).
  std::optional<FitCase> markedFitCase();
  // The finished fit's per-marker errors into the marker list, when the markers are still
  // those that were fitted.
  void showFitErrors();
  // The fit dock's result becomes `organ`'s saved one (what Export writes and a re-fit is
  // compared with); kept when it already is.
  void showOrganResult(const std::string& organ);
  // The fit dock's new result is saved beside the project and becomes the organ's.
  void recordFit();
  void createSeparation();
  void updateRecentMenu();
  void showHovered(const Eigen::Vector3d& lps);
  void reportWarnings(const QString& path, const QStringList& warnings);
  void appendMessage(const QString& text);

  ViewerScene* scene_;
  FourUpView* views_;
  FittingUi* fitting_ = nullptr;
  MarkingWorkbench* marking_ = nullptr;
  ProjectSession* session_ = nullptr;
  SeparationUi* separation_ = nullptr;
  QMenu* file_menu_ = nullptr;
  QString scan_path_, scan_series_uid_;
  QMenu* recent_menu_ = nullptr;
  QLabel* position_label_ = nullptr;
  QLabel* window_level_label_ = nullptr;
  QDockWidget* messages_dock_ = nullptr;
  QPlainTextEdit* messages_view_ = nullptr;
  QStringList messages_;
  std::string fitted_organ_;  // empty: the last run did not fit the marker document
  std::string result_organ_;  // whose result the fit dock holds
  MarkerSet fitted_markers_;
};

}  // namespace pf
