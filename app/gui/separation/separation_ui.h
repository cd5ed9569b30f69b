#pragma once
// The app's overlap removal between fitted organs (paper §4.1.4, issue 7): Fit > Remove overlaps
// between organs and the Separation dock, driving one SeparationRunner on the project as the app
// holds it. When it finishes, the separated files become the organs' results (through the
// result sink: the project session, so they are journaled and saved with the project), the
// overlay shows the overlaps before and after, and Revert gives the organs their previous
// results back. MainWindow wires the project source and the result sink.
#include "io/project/project.h"

#include <QObject>
#include <QString>

#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

class QAction;
class QDockWidget;
class QMainWindow;
class QMenu;

namespace pf {

class SeparationOverlay;
class SeparationPanel;
class SeparationRunner;
struct SeparationOutcome;
class ViewerScene;

class SeparationUi : public QObject {
  Q_OBJECT

 public:
  using ProjectSource = std::function<Project()>;
  // New results by organ name; the other organs keep theirs.
  using ResultSink = std::function<void(const std::map<std::string, OrganResult>&)>;

  // Adds its action and dock toggle to `fit_menu` and its dock to `window`.
  SeparationUi(QMainWindow* window, ViewerScene* scene, QMenu* fit_menu, ProjectSource project,
               ResultSink results);
  ~SeparationUi() override;

  QAction* action() const { return action_; }
  SeparationRunner* runner() const { return runner_; }
  SeparationPanel* panel() const { return panel_; }
  SeparationOverlay* overlay() const { return overlay_; }
  QDockWidget* dock() const { return dock_; }
  QString lastError() const { return last_error_; }

  // Starts separating the project's fitted organs; false after telling why (nothing to
  // separate, one running).
  bool run();
  // The organs separated last get their results from before it back.
  bool revert();
  // Enabled when the project has two fitted organs, or one and a fixed bone, and none runs.
  void updateAction();

 signals:
  void error(const QString& text);
  void message(const QString& text);

 private:
  void showOutcome();
  void reportError(const QString& text);

  ProjectSource project_;
  ResultSink results_;
  SeparationRunner* runner_;
  SeparationOverlay* overlay_;
  SeparationPanel* panel_ = nullptr;
  QDockWidget* dock_ = nullptr;
  QAction* action_ = nullptr;
  Project separated_project_;  // the project as the running or last separation took it
  std::shared_ptr<const SeparationOutcome> applied_;  // the outcome whose results are applied
  bool changing_overlay_ = false;  // the overlay's own meshes come and go, not the project's
  QString last_error_;
};

}  // namespace pf
