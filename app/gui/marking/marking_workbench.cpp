#include "app/gui/marking/marking_workbench.h"

#include "app/gui/file_dialogs.h"
#include "app/gui/file_kinds.h"
#include "app/gui/marking/marker_display.h"
#include "app/gui/marking/marker_files.h"
#include "app/gui/marking/marker_list_dock.h"
#include "app/gui/marking/marking_tools.h"
#include "io/fit_case/fit_case.h"
#include "io/markers/marker_io.h"
#include "io/mesh/mesh_io.h"
#include "viewers/four_up_view.h"
#include "viewers/slice_view.h"
#include "viewers/viewer_scene.h"

#include <QAction>
#include <QDir>
#include <QDoubleSpinBox>
#include <QFile>
#include <QFileInfo>
#include <QInputDialog>
#include <QLabel>
#include <QMainWindow>
#include <QMenu>
#include <QMenuBar>
#include <QToolBar>
#include <QUndoStack>

#include <algorithm>
#include <exception>
#include <vector>

namespace pf {
namespace {

QString error_text(const std::exception& e) { return QString::fromStdString(e.what()); }

int incomplete_landmarks(const MarkerDocument& document, int organ) {
  int count = 0;
  for (const MarkerRecord& m : document.markers(organ, MarkerKind::landmark))
    count += !m.complete();
  return count;
}

}  // namespace

MarkingWorkbench::MarkingWorkbench(QMainWindow* window, ViewerScene* scene, FourUpView* views,
                                   std::function<bool(const QString&, const QString&)> open_mesh)
    : QObject(window),
      window_(window),
      scene_(scene),
      views_(views),
      open_mesh_(std::move(open_mesh)),
      document_(new MarkerDocument(this)),
      display_(new MarkerDisplay(document_, scene, views, this)),
      tools_(new MarkingTools(document_, display_, scene, views, this)),
      dock_(new MarkerListDock(document_, tools_, window)) {
  window->addDockWidget(Qt::RightDockWidgetArea, dock_);
  connect(dock_, &MarkerListDock::jumpRequested, this, &MarkingWorkbench::jumpTo);
  connect(tools_, &MarkingTools::message, this, &MarkingWorkbench::message);
  createToolBar(window);
  createMenus(window);
}

MarkingWorkbench::~MarkingWorkbench() = default;

void MarkingWorkbench::createToolBar(QMainWindow* window) {
  toolbar_ = window->addToolBar("Marking");
  toolbar_->setObjectName("marking_toolbar");
  for (MarkingTool tool :
       {MarkingTool::Navigate, MarkingTool::Landmark, MarkingTool::Icp, MarkingTool::Attachment})
    toolbar_->addAction(tools_->action(tool));
  toolbar_->addSeparator();
  toolbar_->addWidget(new QLabel(" Brush "));
  auto* radius = new QDoubleSpinBox;
  radius->setObjectName("brush_radius");
  radius->setRange(0.5, 50.0);
  radius->setSingleStep(0.5);
  radius->setSuffix(" mm");
  radius->setValue(tools_->brushRadius());
  radius->setToolTip("Radius of the attachment brush");
  connect(radius, qOverload<double>(&QDoubleSpinBox::valueChanged), tools_,
          &MarkingTools::setBrushRadius);
  toolbar_->addWidget(radius);
  toolbar_->addSeparator();
  QAction* undo = document_->undoStack()->createUndoAction(this, "&Undo");
  undo->setShortcut(QKeySequence::Undo);
  undo->setObjectName("undo");
  QAction* redo = document_->undoStack()->createRedoAction(this, "&Redo");
  redo->setShortcuts({QKeySequence("Ctrl+Shift+Z"), QKeySequence("Ctrl+Y")});
  redo->setObjectName("redo");
  window->addAction(undo);
  window->addAction(redo);
  toolbar_->addAction(undo);
  toolbar_->addAction(redo);
}

void MarkingWorkbench::createMenus(QMainWindow* window) {
  // After File (and before View/Help, whichever the window has already).
  QMenuBar* bar = window->menuBar();
  const QList<QAction*> existing = bar->actions();
  QAction* before = existing.size() > 1 ? existing[1] : nullptr;
  auto* edit = new QMenu("&Edit", bar);
  edit->addAction(window->findChild<QAction*>("undo"));
  edit->addAction(window->findChild<QAction*>("redo"));
  edit->addSeparator();
  // Window-wide, so that Del works with a view focused as with the list; text fields keep
  // their own Del (they take the key before shortcuts).
  edit->addAction("&Delete selected markers", dock_, &MarkerListDock::deleteSelected,
                  QKeySequence::Delete);
  edit->addAction("&Jump to selected marker", dock_, &MarkerListDock::jumpToSelected,
                  QKeySequence("J"));
  bar->insertMenu(before, edit);

  auto* markers = new QMenu("&Markers", bar);
  for (MarkingTool tool :
       {MarkingTool::Navigate, MarkingTool::Landmark, MarkingTool::Icp, MarkingTool::Attachment})
    markers->addAction(tools_->action(tool));
  markers->addSeparator();
  markers->addAction("&Open markers (.mrk.json, .fcsv, .csv)...", this, [this] {
    const QString path = choose_open_file(window_, "Open markers",
                                          "Markers (*.mrk.json *.fcsv *.csv);;All files (*)");
    if (!path.isEmpty()) importMarkers(path);
  });
  markers->addAction("&Save markers as .mrk.json...", this, [this] {
    QString path = choose_save_file(window_, "Save markers", {}, "Slicer markups (*.mrk.json)");
    if (path.isEmpty()) return;
    if (!path.endsWith(".mrk.json")) path += ".mrk.json";
    saveMarkups(path);
  });
  markers->addAction("&Export fit case (CSVs + template)...", this, [this] {
    const QString folder = choose_folder(window_, "Export fit case to");
    if (!folder.isEmpty()) exportCase(folder);
  });
  markers->addSeparator();
  markers->addAction("Open &bone mesh...", this, [this] {
    const QString path = choose_open_file(window_, "Open bone mesh", mesh_file_filter());
    if (!path.isEmpty()) openBoneMesh(path);
  });
  markers->addAction("Load &patient bone (same vertex order)...", this, [this] {
    const QStringList bones = boneNames();
    if (bones.isEmpty()) {
      emit error("Open a bone mesh first (Markers > Open bone mesh).");
      return;
    }
    bool ok = false;
    const QString bone = QInputDialog::getItem(window_, "Patient bone",
                                               "Targets for the bone:", bones, 0, false, &ok);
    if (!ok) return;
    const QString path = choose_open_file(window_, "Patient bone mesh", mesh_file_filter());
    if (!path.isEmpty()) loadPatientBone(bone, path);
  });
  bar->insertMenu(before, markers);
}

QString MarkingWorkbench::uniqueMeshName(const QString& wanted) const {
  const auto taken = [this](const QString& name) {
    for (int m = 0; m < scene_->meshCount(); ++m)
      if (scene_->meshName(m) == name) return true;
    return false;
  };
  QString name = wanted;
  for (int n = 2; taken(name); ++n) name = QString("%1 (%2)").arg(wanted).arg(n);
  return name;
}

void MarkingWorkbench::noteMeshFile(const QString& mesh_name, const QString& path) {
  mesh_files_[mesh_name] = QFileInfo(path).absoluteFilePath();
}

QString MarkingWorkbench::meshFile(const QString& mesh_name) const {
  return mesh_files_.value(mesh_name);
}

void MarkingWorkbench::forgetMeshes() {
  mesh_files_.clear();
  patient_bones_.clear();
  tools_->forgetBones();
}

QStringList MarkingWorkbench::boneNames() const {
  QStringList names;
  for (int m = 0; m < scene_->meshCount(); ++m)
    if (tools_->isBone(scene_->meshName(m))) names << scene_->meshName(m);
  return names;
}

QString MarkingWorkbench::patientBoneFile(const QString& bone_name) const {
  return patient_bones_.value(bone_name);
}

QString MarkingWorkbench::organTemplateFile(int organ) const {
  return organ < 0 ? QString() : mesh_files_.value(document_->organName(organ));
}

namespace {

// The box the scan's voxels fill, in continuous voxel indices.
bool lies_in_scan(const Volume& scan, const Eigen::Vector3d& lps) {
  const Eigen::Vector3d ijk = scan.voxel_of_lps(lps);
  for (int axis = 0; axis < 3; ++axis)
    if (ijk[axis] < -0.5 || ijk[axis] > scan.size[axis] - 0.5) return false;
  return true;
}

// A file whose points miss the scan is most often another scan's or in RAS: say so, since the
// markers are imported all the same (the user may mean it).
QStringList scan_coverage_warnings(const MarkerSet& markers, const Volume* scan) {
  if (!scan) return {};
  std::vector<Eigen::Vector3d> points;
  for (const MarkerPoint& marker : markers.icp) points.push_back(marker.position);
  for (const MarkerPair& pair : markers.landmarks) points.push_back(pair.target);
  for (const MarkerPair& pair : markers.attachments) points.push_back(pair.target);
  const auto outside = std::count_if(points.begin(), points.end(),
                                     [scan](const auto& p) { return !lies_in_scan(*scan, p); });
  if (outside == 0) return {};
  if (outside == static_cast<std::ptrdiff_t>(points.size()))
    return {QString("all %1 markers lie outside the scan: is the file for another scan, or in RAS "
                    "rather than LPS coordinates?")
                .arg(outside)};
  return {QString("%1 of %2 markers lie outside the scan").arg(outside).arg(points.size())};
}

}  // namespace

bool MarkingWorkbench::importMarkers(const QString& path) {
  const int organ = tools_->activeOrgan();
  if (organ < 0) {
    emit error(QString("%1: open the template first; markers belong to a template").arg(path));
    return false;
  }
  try {
    std::vector<std::string> reader_warnings;
    const MarkerSet markers = read_marker_file(path.toStdString(), reader_warnings);
    QStringList warnings = scan_coverage_warnings(markers, scene_->volume());
    for (const std::string& warning : reader_warnings) warnings << QString::fromStdString(warning);
    document_->importMarkers(organ, markers, QFileInfo(path).fileName());
    if (!warnings.isEmpty()) emit this->warnings(path, warnings);
  } catch (const std::exception& e) {
    emit error(QString("Could not read the markers.\n%1").arg(error_text(e)));
    return false;
  }
  emit message(QString("Markers read from %1").arg(path));
  return true;
}

bool MarkingWorkbench::saveMarkups(const QString& path) {
  const int organ = tools_->activeOrgan();
  if (organ < 0) {
    emit error(QString("%1: no organ with markers to save").arg(path));
    return false;
  }
  try {
    write_markups_json(path.toStdString(), document_->markerSet(organ));
  } catch (const std::exception& e) {
    emit error(QString("Could not save the markers.\n%1").arg(error_text(e)));
    return false;
  }
  const int incomplete = incomplete_landmarks(*document_, organ);
  emit message(incomplete == 0 ? QString("Markers saved to %1").arg(path)
                               : QString("Markers saved to %1; %2 landmark(s) without their scan "
                                         "point are not in it")
                                     .arg(path)
                                     .arg(incomplete));
  return true;
}

bool MarkingWorkbench::exportCase(const QString& folder) {
  const int organ = tools_->activeOrgan();
  if (organ < 0) {
    emit error(QString("%1: no organ with markers to export").arg(folder));
    return false;
  }
  try {
    write_case_marker_csvs(folder.toStdString(), document_->markerSet(organ));
  } catch (const std::exception& e) {
    emit error(QString("Could not export the case.\n%1").arg(error_text(e)));
    return false;
  }
  const QString source = organTemplateFile(organ);
  const QString suffix = QFileInfo(source).suffix().toLower();
  const QDir dir(folder);
  const bool has_template =
      !dir.entryList({"template.obj", "template.stl", "template.ply", "template.vtu"}, QDir::Files)
           .isEmpty();
  if (!has_template && QStringList{"obj", "stl", "ply", "vtu"}.contains(suffix) &&
      !QFile::copy(source, dir.filePath("template." + suffix))) {
    emit error(QString("%1: could not copy the template %2 into the case")
                   .arg(dir.filePath("template." + suffix), source));
    return false;
  }
  emit message(QString("Fit case written to %1").arg(folder));
  return true;
}

bool MarkingWorkbench::openFitCase(const QString& path) {
  FitCase fit_case;
  try {
    fit_case = read_fit_case(path.toStdString());
  } catch (const std::exception& e) {
    emit error(QString("Could not open the fit case.\n%1").arg(error_text(e)));
    return false;
  }
  const QString template_path = QString::fromStdString(fit_case.template_path);
  const QFileInfo case_file(path);
  const QString wanted =
      case_file.isDir() ? QDir(path).dirName() : case_file.absoluteDir().dirName();
  // The same case again is its organ again: its template and markers are not added twice.
  for (int organ = 0; organ < document_->organCount(); ++organ) {
    const QString open = document_->organName(organ);
    if ((open == wanted || open.startsWith(wanted + " (")) &&
        QFileInfo(meshFile(open)).canonicalFilePath() ==
            QFileInfo(template_path).canonicalFilePath()) {
      tools_->setActiveOrgan(organ);
      emit message(QString("Fit case %1 is open already (%2)").arg(path, open));
      return true;
    }
  }
  const QString name = uniqueMeshName(wanted);
  if (!open_mesh_(template_path, name)) return false;
  const int organ = document_->addOrgan(name);
  tools_->setActiveOrgan(organ);
  document_->importMarkers(organ, fit_case.markers, QFileInfo(path).fileName());
  emit message(QString("Fit case %1 opened").arg(path));
  return true;
}

bool MarkingWorkbench::openBoneMesh(const QString& path, const QString& name) {
  const QString bone = uniqueMeshName(name.isEmpty() ? QFileInfo(path).fileName() : name);
  tools_->addBone(bone);
  if (!open_mesh_(path, bone)) return false;
  emit bonesChanged();
  return true;
}

bool MarkingWorkbench::loadPatientBone(const QString& bone_name, const QString& path) {
  try {
    const Mesh patient = read_mesh(path.toStdString());
    tools_->setBoneTargets(bone_name, patient.vertices);
  } catch (const std::exception& e) {
    emit error(QString("Could not use the patient bone.\n%1: %2").arg(path, error_text(e)));
    return false;
  }
  patient_bones_[bone_name] = QFileInfo(path).absoluteFilePath();
  emit bonesChanged();
  emit message(QString("Attachment targets of %1 from %2").arg(bone_name, path));
  return true;
}

void MarkingWorkbench::jumpTo(MarkerId id) {
  const MarkerRecord* m = document_->marker(id);
  if (!m) return;
  const Eigen::Vector3d target = m->hasPosition() ? m->position : m->template_point;
  if (!target.allFinite()) return;
  document_->setSelection({id});
  scene_->setCursor(target);
  for (SliceOrientation orientation : all_slice_orientations)
    views_->sliceView(orientation)->centreOn(target);
}

}  // namespace pf
