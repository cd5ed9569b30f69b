#pragma once
// Everything for marking, put into a main window: the marker document with its undo stack,
// the markers drawn in the views, the tools (toolbar, shortcuts, cursors), the marker list
// dock, the Edit menu (undo/redo) and the Markers menu (tools and marker files).
#include "app/gui/marking/marker_document.h"

#include <QHash>
#include <QObject>
#include <QString>
#include <QStringList>

#include <functional>

class QMainWindow;
class QMenu;
class QToolBar;

namespace pf {

class FourUpView;
class MarkerDisplay;
class MarkerListDock;
class MarkingTools;
class ViewerScene;

class MarkingWorkbench : public QObject {
  Q_OBJECT

 public:
  // `open_mesh(path, name)` opens a template or bone mesh file in the window as the mesh
  // `name` (false: it told the user why).
  MarkingWorkbench(QMainWindow* window, ViewerScene* scene, FourUpView* views,
                   std::function<bool(const QString&, const QString&)> open_mesh);
  ~MarkingWorkbench() override;

  MarkerDocument* document() const { return document_; }
  MarkingTools* tools() const { return tools_; }
  MarkerListDock* dock() const { return dock_; }
  MarkerDisplay* display() const { return display_; }
  QToolBar* toolBar() const { return toolbar_; }

  // Meshes are known by name: an organ's is its key in the marker document and the project, a
  // bone's is what its attachments name. `wanted` itself when no open mesh has that name yet
  // (a template opened again finds its organ's markers), else "wanted (2)", "wanted (3)", ...:
  // two fit cases with a template.obj stay two organs.
  QString uniqueMeshName(const QString& wanted) const;
  // The window tells which file a mesh came from (to put the template into an exported case,
  // and the meshes into a project).
  void noteMeshFile(const QString& mesh_name, const QString& path);
  QString meshFile(const QString& mesh_name) const;  // absolute; empty: not from a file
  // The scene's meshes are gone (another case): their files and bones are forgotten, so that
  // nothing of them attaches to a mesh of the same name.
  void forgetMeshes();
  QStringList boneNames() const;  // the open bones, in scene order
  QString patientBoneFile(const QString& bone_name) const;

  // Files; each returns false after error() with a message naming the file.
  bool importMarkers(const QString& path);  // into the active organ, one undoable edit
  bool saveMarkups(const QString& path);    // the active organ's markers as .mrk.json
  // landmarks.csv, icp.csv, attachments.csv of the active organ in `folder`, plus the template
  // (as template.<ext>) when the folder has none: a case `plasticfit-cli fit` runs.
  bool exportCase(const QString& folder);
  // A case as `plasticfit-cli fit` reads it (folder or JSON): its template and its markers, as
  // an organ named after the case folder.
  bool openFitCase(const QString& path);
  // A bone named `name` (default: after its file).
  bool openBoneMesh(const QString& path, const QString& name = {});
  // The patient's bone with the same vertex order as the open bone `bone_name`.
  bool loadPatientBone(const QString& bone_name, const QString& path);

  // Moves the linked cursor to the marker and centres the slice views on it.
  void jumpTo(MarkerId id);

 signals:
  void error(const QString& text);
  void message(const QString& text);
  // What is odd about a file read (it was read): for the Messages panel.
  void warnings(const QString& path, const QStringList& warnings);
  void bonesChanged();

 private:
  void createMenus(QMainWindow* window);
  void createToolBar(QMainWindow* window);
  QString organTemplateFile(int organ) const;

  QMainWindow* window_;
  ViewerScene* scene_;
  FourUpView* views_;
  std::function<bool(const QString&, const QString&)> open_mesh_;
  MarkerDocument* document_;
  MarkerDisplay* display_;
  MarkingTools* tools_;
  MarkerListDock* dock_;
  QToolBar* toolbar_ = nullptr;
  QHash<QString, QString> mesh_files_;     // mesh name -> file
  QHash<QString, QString> patient_bones_;  // bone name -> the patient's bone file
};

}  // namespace pf
