#pragma once
// The PlasticFit main window: the four linked views of a scan and its template meshes, the
// File and View menus, drag-and-drop of files, and the status bar (LPS position, intensity).
#include <Eigen/Core>
#include <QMainWindow>
#include <QString>
#include <QStringList>

class QLabel;
class QMenu;
class QPlainTextEdit;
class QDockWidget;

namespace pf {

class FittingUi;
class FourUpView;
class ViewerScene;

class MainWindow : public QMainWindow {
  Q_OBJECT

 public:
  explicit MainWindow(QWidget* parent = nullptr);
  ~MainWindow() override;

  ViewerScene* scene() const { return scene_; }
  FourUpView* views() const { return views_; }
  FittingUi* fitting() const { return fitting_; }

  // Each returns false after telling the user why (a message box naming the file).
  bool openVolume(const QString& path, const QString& series_uid = {});
  bool openMesh(const QString& path);
  bool openPath(const QString& path);  // a scan or a mesh, by its name
  bool openDemo();

  // Everything shown in the Messages panel (reader warnings and errors), oldest first.
  QStringList messages() const { return messages_; }
  QString positionText() const;

 protected:
  void dragEnterEvent(QDragEnterEvent* event) override;
  void dropEvent(QDropEvent* event) override;

 private:
  void createMenus();
  void chooseVolume();
  void chooseDicomFolder();
  void chooseMeshes();
  void updateRecentMenu();
  void showHovered(const Eigen::Vector3d& lps);
  void reportError(const QString& text);
  void reportWarnings(const QString& path, const QStringList& warnings);
  void appendMessage(const QString& text);

  ViewerScene* scene_;
  FourUpView* views_;
  FittingUi* fitting_ = nullptr;
  QMenu* recent_menu_ = nullptr;
  QLabel* position_label_ = nullptr;
  QDockWidget* messages_dock_ = nullptr;
  QPlainTextEdit* messages_view_ = nullptr;
  QStringList messages_;
};

}  // namespace pf
