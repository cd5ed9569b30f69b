#pragma once
// Nothing is lost: the project file (save, save as, open; through the Qt-free io/project) and
// the autosave journal of every edit made since the last save (io/project/journal.h), which the
// next start offers to restore after a crash. Closing with unsaved changes asks first.
//
// Marker edits are journaled as they happen (one line, fsync'd, per edit: at most the edit
// being written is lost); opening a scan, a template or a bone records the whole project.
// A project never saved keeps its journal in the app's data folder (journals/unsaved-*.journal),
// a saved one beside its file ("<project>.journal"). Fit results are files too: a saved
// project's beside it (results/<organ>/fit-N/), a never-saved one's in the data folder
// (results/unsaved-*/<organ>/fit-N/), copied beside the project when it is first saved.
#include "io/project/project_edit.h"

#include <QObject>
#include <QString>

#include <map>
#include <memory>
#include <optional>
#include <set>
#include <string>

class QAction;
class QMenu;

namespace pf {

class MainWindow;
class MarkingWorkbench;
class ProjectJournal;

class ProjectSession : public QObject {
  Q_OBJECT

 public:
  ProjectSession(MainWindow* window, MarkingWorkbench* marking);
  ~ProjectSession() override;

  // Save project, Save project as, Open project, inserted into `file` before `before`.
  void addActions(QMenu* file, QAction* before);

  QString projectPath() const { return QString::fromStdString(project_path_); }
  QString journalPath() const;
  bool isModified() const;

  // The project as the app holds it now (scan, organs with their markers, bones).
  Project currentProject() const;

  // The organs' fit results become `results` (by organ name; the others keep theirs), as a
  // fit or a separation of their overlaps leaves them: the project is modified, the change
  // journaled, and the next save records the new files.
  void setOrganResults(const std::map<std::string, OrganResult>& results);
  OrganResult organResult(const std::string& organ) const;  // empty: none
  // A folder no fit has used yet for the next fit of `organ` (beside the project, or in the
  // autosave area while it was never saved).
  QString newResultFolder(const std::string& organ) const;

  // Each returns false after telling the user why (a message naming the file).
  bool saveProject(const QString& path);
  bool save();  // asks for a file when the project was never saved
  bool saveAs();
  bool openProject(const QString& path);

  // At start-up: the newest unsaved journal with edits (a session that did not end cleanly),
  // or empty.
  static QString crashedJournal();
  // Offers to restore `journal` (or restores it at once with `ask` false).
  void offerRestore(const QString& journal, bool ask);
  bool restoreJournal(const QString& journal);

  // Closing: asks Save / Discard / Cancel when there are unsaved changes; true: may close, and
  // the journal is then emptied (nothing is left to restore).
  bool confirmClose();
  // The session ends as the user wanted (saved or discarded): the journal is emptied.
  void endSession();
  // File > Close case (and before another scan or the demo): asks as confirmClose() does, then
  // starts an empty case (no meshes, markers, undo history or results; never saved). False:
  // the user cancelled.
  bool closeCase();

 signals:
  void modifiedChanged(bool modified);

 private:
  void applyProject(const Project& project);
  void journal(const ProjectEdit& edit);
  void journalMarkers(int organ);
  void journalProject();
  void startJournal(bool resume, const std::string& path);
  void setStructureChanged();
  void rememberJournaled();
  void adoptResults(Project& project, const QString& path) const;
  // Asks Save / Discard / Cancel (naming fits not saved yet) when there are unsaved changes;
  // false: cancelled, or the save failed.
  bool saveOrDiscard(const QString& question);

  MainWindow* window_;
  MarkingWorkbench* marking_;
  std::string project_path_;  // empty: never saved
  QString unsaved_name_;  // "unsaved-<pid>-<ms>": this case's journal and results while never saved
  Project saved_;         // as last saved or opened (settings, results, marker file names)
  std::unique_ptr<ProjectJournal> journal_;
  std::map<std::string, Organ> journaled_;  // per organ, the markers the journal holds
  std::set<std::string> unsaved_fits_;      // organs whose result changed since the last save
  bool loading_ = false;
  bool structure_changed_ = false;
  bool journal_warned_ = false;
  bool journal_needs_project_ = false;  // a new journal of a never-saved project: empty base
};

}  // namespace pf
