#include "app/gui/session/project_session.h"

#include "app/gui/file_dialogs.h"
#include "app/gui/main_window.h"
#include "app/gui/marking/marking_tools.h"
#include "app/gui/marking/marking_workbench.h"
#include "app/gui/recent_files.h"
#include "app/gui/session/marker_set_edit.h"
#include "io/file_error.h"
#include "io/project/journal.h"
#include "viewers/viewer_scene.h"

#include <QAction>
#include <QApplication>
#include <QDateTime>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QMenu>
#include <QMessageBox>
#include <QStandardPaths>
#include <QUndoStack>

#include <algorithm>
#include <exception>
#include <iterator>

namespace pf {
namespace {

QString journals_folder() {
  return QStandardPaths::writableLocation(QStandardPaths::AppDataLocation) + "/journals";
}

// Where the fits of never-saved cases are kept (results/unsaved-*/).
QString unsaved_results_folder() {
  return QStandardPaths::writableLocation(QStandardPaths::AppDataLocation) + "/results";
}

QString new_unsaved_name() {
  return QString("unsaved-%1-%2")
      .arg(QCoreApplication::applicationPid())
      .arg(QDateTime::currentMSecsSinceEpoch());
}

// base/<organ>/fit-N with the first N not there yet: a fit never replaces another's files,
// which a saved project or the journal may still name.
QString first_free_fit_folder(const QString& base, const std::string& organ) {
  const QString organ_folder = base + "/" + QString::fromStdString(organ_file_stem(organ));
  for (int n = 1;; ++n) {
    const QString folder = QString("%1/fit-%2").arg(organ_folder).arg(n);
    if (!QFileInfo::exists(folder)) return folder;
  }
}

bool is_inside(const std::string& path, const QString& folder) {
  return QFileInfo(QString::fromStdString(path))
      .absoluteFilePath()
      .startsWith(QDir(folder).absolutePath() + "/");
}

std::size_t marker_count(const Organ& organ) {
  return organ.markers.landmarks.size() + organ.markers.icp.size() +
         organ.markers.attachments.size() + (organ.unfinished_landmark ? 1 : 0);
}

MarkerDocument::Organ document_organ(const Organ& organ) {
  MarkerDocument::Organ result;
  result.name = organ.name;
  const auto pairs = [](const std::vector<MarkerPair>& pairs, MarkerKind kind) {
    std::vector<MarkerRecord> records;
    for (const MarkerPair& pair : pairs) records.push_back(MarkerRecord::fromPair(pair, kind));
    return records;
  };
  result.markers[static_cast<int>(MarkerKind::landmark)] =
      pairs(organ.markers.landmarks, MarkerKind::landmark);
  std::vector<MarkerRecord>& attachments = result.markers[static_cast<int>(MarkerKind::attachment)];
  attachments = pairs(organ.markers.attachments, MarkerKind::attachment);
  for (std::size_t k = 0; k < organ.attachment_bone_vertices.size() && k < attachments.size();
       ++k) {
    attachments[k].bone = organ.attachment_bone_vertices[k].bone;
    attachments[k].bone_vertex = organ.attachment_bone_vertices[k].vertex;
  }
  for (const MarkerPoint& point : organ.markers.icp)
    result.markers[static_cast<int>(MarkerKind::icp)].push_back(MarkerRecord::fromPoint(point));
  if (const auto& unfinished = organ.unfinished_landmark) {
    MarkerRecord landmark;
    landmark.kind = MarkerKind::landmark;
    landmark.label = unfinished->label;
    landmark.template_point = unfinished->position;
    landmark.locked = unfinished->locked;
    result.markers[static_cast<int>(MarkerKind::landmark)].push_back(landmark);
  }
  return result;
}

// The organ's markers as the document holds them (what the journal records).
Organ marked_organ(const MarkerDocument& document, int organ) {
  Organ marked;
  marked.name = document.organName(organ).toStdString();
  marked.markers = document.markerSet(organ);
  marked.attachment_bone_vertices = document.attachmentBoneVertices(organ);
  if (const MarkerRecord* pending = document.marker(document.pendingLandmark(organ)))
    marked.unfinished_landmark =
        MarkerPoint{pending->label, pending->template_point, pending->locked};
  return marked;
}

}  // namespace

ProjectSession::ProjectSession(MainWindow* window, MarkingWorkbench* marking)
    : QObject(window), window_(window), marking_(marking), unsaved_name_(new_unsaved_name()) {
  MarkerDocument* document = marking->document();
  connect(document, &MarkerDocument::markersChanged, this, [this](int organ) {
    if (!loading_) journalMarkers(organ);
  });
  connect(document, &MarkerDocument::organsChanged, this, &ProjectSession::setStructureChanged);
  connect(window->scene(), &ViewerScene::volumeChanged, this, &ProjectSession::setStructureChanged);
  connect(window->scene(), &ViewerScene::meshesChanged, this, &ProjectSession::setStructureChanged);
  connect(marking, &MarkingWorkbench::bonesChanged, this, &ProjectSession::setStructureChanged);
  connect(document->undoStack(), &QUndoStack::cleanChanged, this,
          [this] { emit modifiedChanged(isModified()); });
}

ProjectSession::~ProjectSession() = default;

void ProjectSession::addActions(QMenu* file, QAction* before) {
  auto* open = new QAction("Open &project...", file);
  open->setShortcut(QKeySequence("Ctrl+Shift+O"));
  connect(open, &QAction::triggered, this, [this] {
    const QString path =
        choose_open_file(window_, "Open project", "PlasticFit projects (*.plasticfit)");
    if (!path.isEmpty()) openProject(path);
  });
  auto* save_action = new QAction("&Save project", file);
  save_action->setShortcut(QKeySequence::Save);
  connect(save_action, &QAction::triggered, this, &ProjectSession::save);
  auto* save_as = new QAction("Save project &as...", file);
  save_as->setShortcut(QKeySequence::SaveAs);
  connect(save_as, &QAction::triggered, this, &ProjectSession::saveAs);
  file->insertActions(before, {open, save_action, save_as});
  file->insertSeparator(before);
}

QString ProjectSession::journalPath() const {
  return journal_ ? QString::fromStdString(journal_->path()) : QString();
}

bool ProjectSession::isModified() const {
  return structure_changed_ || !marking_->document()->undoStack()->isClean();
}

Project ProjectSession::currentProject() const {
  Project project;
  project.scan = {window_->scanPath().toStdString(), window_->scanSeriesUid().toStdString()};
  const MarkerDocument* document = marking_->document();
  ViewerScene* scene = window_->scene();
  for (int o = 0; o < document->organCount(); ++o) {
    const std::string name = document->organName(o).toStdString();
    Organ organ;
    for (const Organ& saved : saved_.organs)
      if (saved.name == name) organ = saved;
    organ.name = name;
    organ.template_path = marking_->meshFile(document->organName(o)).toStdString();
    const Organ marked = marked_organ(*document, o);
    organ.markers = marked.markers;
    organ.attachment_bone_vertices = marked.attachment_bone_vertices;
    organ.unfinished_landmark = marked.unfinished_landmark;
    for (int m = 0; m < scene->meshCount(); ++m)
      if (scene->meshName(m) == document->organName(o)) {
        const QColor color = scene->meshColor(m);
        organ.color = {static_cast<std::uint8_t>(color.red()),
                       static_cast<std::uint8_t>(color.green()),
                       static_cast<std::uint8_t>(color.blue())};
      }
    project.organs.push_back(organ);
  }
  for (const QString& name : marking_->boneNames()) {
    Bone bone;
    for (const Bone& saved : saved_.bones)
      if (saved.name == name.toStdString()) bone = saved;
    bone.name = name.toStdString();
    bone.mesh = marking_->meshFile(name).toStdString();
    bone.patient_mesh = marking_->patientBoneFile(name).toStdString();
    project.bones.push_back(bone);
  }
  return project;
}

void ProjectSession::setOrganResults(const std::map<std::string, OrganResult>& results) {
  // saved_ holds what the app keeps nowhere else: an organ not saved yet gets its entry here.
  for (const auto& [name, result] : results) {
    auto organ = std::find_if(saved_.organs.begin(), saved_.organs.end(),
                              [&name = name](const Organ& o) { return o.name == name; });
    if (organ == saved_.organs.end()) {
      saved_.organs.emplace_back();
      organ = std::prev(saved_.organs.end());
      organ->name = name;
    }
    organ->result = result;
    unsaved_fits_.insert(name);
  }
  setStructureChanged();
}

OrganResult ProjectSession::organResult(const std::string& organ) const {
  for (const Organ& saved : saved_.organs)
    if (saved.name == organ) return saved.result;
  return {};
}

QString ProjectSession::newResultFolder(const std::string& organ) const {
  return first_free_fit_folder(project_path_.empty()
                                   ? unsaved_results_folder() + "/" + unsaved_name_
                                   : QFileInfo(projectPath()).absolutePath() + "/results",
                               organ);
}

void ProjectSession::adoptResults(Project& project, const QString& path) const {
  const QString base = QFileInfo(path).absolutePath() + "/results";
  for (Organ& organ : project.organs) {
    if (!is_inside(organ.result.surface, unsaved_results_folder())) continue;
    const QString folder = first_free_fit_folder(base, organ.name);
    QDir().mkpath(folder);
    for (std::string* file :
         {&organ.result.surface, &organ.result.tet_mesh, &organ.result.report}) {
      const QString from = QString::fromStdString(*file);
      const QString to = folder + "/" + QFileInfo(from).fileName();
      if (!QFile::copy(from, to))
        throw FileError(to.toStdString(), "cannot be written (the fit result of '" + organ.name +
                                              "' from " + file->c_str() + ")");
      *file = to.toStdString();
    }
  }
}

void ProjectSession::startJournal(bool resume, const std::string& path) {
  journal_needs_project_ = !resume && project_path_.empty();
  try {
    journal_ = std::make_unique<ProjectJournal>(
        resume ? ProjectJournal::resume(path) : ProjectJournal::start(path, project_path_));
  } catch (const std::exception& e) {
    journal_.reset();
    if (!journal_warned_)
      window_->reportError(QString("Autosave is off: %1").arg(QString::fromStdString(e.what())));
    journal_warned_ = true;
  }
}

void ProjectSession::journal(const ProjectEdit& edit) {
  if (!journal_) {
    const std::string path =
        project_path_.empty() ? (journals_folder() + "/" + unsaved_name_ + ".journal").toStdString()
                              : journal_path_for(project_path_);
    QDir().mkpath(QFileInfo(QString::fromStdString(path)).path());
    startJournal(false, path);
    if (!journal_) return;
  }
  try {
    // A new journal of a project never saved replays onto an empty project: it starts with
    // the whole project, which already holds this edit.
    if (journal_needs_project_) {
      journal_->append(SetProject{currentProject()});
      journal_needs_project_ = false;
      return;
    }
    journal_->append(edit);
  } catch (const std::exception& e) {
    if (!journal_warned_)
      window_->reportError(
          QString("The autosave journal cannot be written (your work is kept in memory; save "
                  "the project):\n%1")
              .arg(QString::fromStdString(e.what())));
    journal_warned_ = true;
  }
}

void ProjectSession::journalMarkers(int organ) {
  Organ after = marked_organ(*marking_->document(), organ);
  const auto before = journaled_.find(after.name);
  if (before == journaled_.end()) {
    journalProject();
    return;
  }
  if (const auto edit = marker_set_edit(before->second, after)) journal(*edit);
  before->second = std::move(after);
}

void ProjectSession::journalProject() {
  journal(SetProject{currentProject()});
  rememberJournaled();
}

void ProjectSession::rememberJournaled() {
  journaled_.clear();
  const MarkerDocument* document = marking_->document();
  for (int o = 0; o < document->organCount(); ++o) {
    Organ marked = marked_organ(*document, o);
    journaled_[marked.name] = std::move(marked);
  }
}

void ProjectSession::setStructureChanged() {
  if (loading_) return;
  structure_changed_ = true;
  journalProject();
  emit modifiedChanged(true);
}

void ProjectSession::applyProject(const Project& project) {
  loading_ = true;
  // Nothing of the case open before stays: not its meshes, bones, markers or scan.
  window_->scene()->removeAllMeshes();
  marking_->forgetMeshes();
  marking_->document()->restore({});
  window_->closeScan();
  if (!project.scan.path.empty())
    window_->openVolume(QString::fromStdString(project.scan.path),
                        QString::fromStdString(project.scan.series_uid));
  // Organs and bones are known by the project's names (two templates may share a file name).
  for (const Organ& organ : project.organs)
    if (QFileInfo::exists(QString::fromStdString(organ.template_path)) &&
        window_->openMesh(QString::fromStdString(organ.template_path),
                          QString::fromStdString(organ.name)) &&
        organ.color) {
      const std::array<std::uint8_t, 3>& rgb = *organ.color;
      window_->scene()->setMeshColor(window_->scene()->meshCount() - 1,
                                     QColor(rgb[0], rgb[1], rgb[2]));
    }
  for (const Bone& bone : project.bones) {
    marking_->openBoneMesh(QString::fromStdString(bone.mesh), QString::fromStdString(bone.name));
    if (!bone.patient_mesh.empty())
      marking_->loadPatientBone(QString::fromStdString(bone.name),
                                QString::fromStdString(bone.patient_mesh));
  }
  std::vector<MarkerDocument::Organ> organs;
  for (const Organ& organ : project.organs) organs.push_back(document_organ(organ));
  marking_->document()->restore(std::move(organs));
  loading_ = false;
}

bool ProjectSession::saveProject(const QString& path) {
  Project project = currentProject();
  try {
    adoptResults(project, path);
    // The whole project into the journal first: a save cut short (marker files rewritten, the
    // project file or the journal's restart not reached) must not replay the edits since the
    // last save onto files that already hold them.
    journal(SetProject{project});
    save_project(path.toStdString(), project);
  } catch (const std::exception& e) {
    window_->reportError(
        QString("Could not save the project.\n%1").arg(QString::fromStdString(e.what())));
    return false;
  }
  // The fits of the case never saved are copies beside the project now.
  if (project_path_.empty())
    QDir(unsaved_results_folder() + "/" + unsaved_name_).removeRecursively();
  unsaved_fits_.clear();
  project_path_ = QFileInfo(path).absoluteFilePath().toStdString();
  saved_ = project;
  if (journal_)
    journal_->restart(project_path_);
  else
    startJournal(false, journal_path_for(project_path_));
  structure_changed_ = false;
  marking_->document()->undoStack()->setClean();
  rememberJournaled();
  window_->noteRecentFile(path);
  emit modifiedChanged(false);
  return true;
}

bool ProjectSession::save() {
  return project_path_.empty() ? saveAs() : saveProject(projectPath());
}

bool ProjectSession::saveAs() {
  QString path = choose_save_file(window_, "Save project", projectPath(),
                                  "PlasticFit projects (*.plasticfit)");
  if (path.isEmpty()) return false;
  if (!path.endsWith(kProjectExtension)) path += kProjectExtension;
  return saveProject(path);
}

bool ProjectSession::openProject(const QString& path) {
  if (!saveOrDiscard("Save the changes to the current project first?")) return false;
  const std::string file = QFileInfo(path).absoluteFilePath().toStdString();
  if (journal_has_unsaved_edits(journal_path_for(file))) {
    const auto answer = QMessageBox::question(
        window_, "PlasticFit",
        QString("%1 has changes that were never saved (the app did not close properly). "
                "Restore them?")
            .arg(path));
    if (answer == QMessageBox::Yes)
      return restoreJournal(QString::fromStdString(journal_path_for(file)));
  }
  Project project;
  try {
    std::vector<std::string> warnings;
    project = read_project(file, warnings);
    for (const std::string& warning : warnings)
      window_->statusBarMessage(path + ": " + QString::fromStdString(warning));
  } catch (const std::exception& e) {
    window_->reportError(
        QString("Could not open the project.\n%1").arg(QString::fromStdString(e.what())));
    return false;
  }
  if (journal_ && project_path_.empty()) QFile::remove(journalPath());
  journal_.reset();
  project_path_ = file;
  saved_ = project;
  unsaved_fits_.clear();
  applyProject(project);
  startJournal(false, journal_path_for(file));
  structure_changed_ = false;
  rememberJournaled();
  window_->noteRecentFile(path);
  emit modifiedChanged(false);
  return true;
}

QString ProjectSession::crashedJournal() {
  QStringList candidates;
  const QDir folder(journals_folder());
  for (const QFileInfo& info : folder.entryInfoList({"unsaved-*.journal"}, QDir::Files, QDir::Time))
    candidates << info.absoluteFilePath();
  for (const QString& recent : recent_files())
    if (recent.endsWith(kProjectExtension))
      candidates << QString::fromStdString(journal_path_for(recent.toStdString()));
  for (const QString& journal : candidates)
    if (journal_has_unsaved_edits(journal.toStdString())) return journal;
  return {};
}

void ProjectSession::offerRestore(const QString& journal, bool ask) {
  if (ask) {
    const auto answer = QMessageBox::question(
        window_, "PlasticFit",
        "PlasticFit did not close properly last time. Restore the unsaved changes?\n(" + journal +
            ")");
    if (answer != QMessageBox::Yes) {
      // Kept aside, not deleted: the clicks are still there if the answer was a slip.
      QFile::remove(journal + ".declined");
      QFile::rename(journal, journal + ".declined");
      return;
    }
  }
  restoreJournal(journal);
}

bool ProjectSession::restoreJournal(const QString& journal_file) {
  RestoredProject restored;
  try {
    restored = restore_from_journal(journal_file.toStdString());
  } catch (const std::exception& e) {
    window_->reportError(
        QString("Could not restore the session.\n%1").arg(QString::fromStdString(e.what())));
    return false;
  }
  for (const std::string& warning : restored.warnings)
    window_->statusBarMessage(journal_file + ": " + QString::fromStdString(warning));
  journal_.reset();
  project_path_ = restored.project_path;
  saved_ = restored.project;
  unsaved_fits_.clear();
  applyProject(restored.project);
  startJournal(true, journal_file.toStdString());
  structure_changed_ = true;
  rememberJournaled();
  // What the user recognises, not the journal's edits; the undo history is not in the journal.
  std::size_t markers = 0, fits = 0;
  for (const Organ& organ : restored.project.organs) {
    markers += marker_count(organ);
    fits += organ.result.surface.empty() ? 0 : 1;
  }
  window_->statusBarMessage(QString("Restored %1 marker(s) and %2 fit result(s) from %3. Undo "
                                    "starts here: changes made before the restore cannot be "
                                    "undone.")
                                .arg(markers)
                                .arg(fits)
                                .arg(journal_file));
  emit modifiedChanged(true);
  return true;
}

bool ProjectSession::saveOrDiscard(const QString& question) {
  if (!isModified()) return true;
  QString text = question;
  if (!unsaved_fits_.empty()) {
    QStringList organs;
    for (const std::string& organ : unsaved_fits_) organs << QString::fromStdString(organ);
    text = QString("The fit result of %1 is not saved with the project yet.\n%2")
               .arg(organs.join(", "), question);
  }
  const auto answer = QMessageBox::question(
      window_, "PlasticFit", text, QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel);
  return answer == QMessageBox::Discard || (answer == QMessageBox::Save && save());
}

bool ProjectSession::confirmClose() {
  if (!saveOrDiscard("The project has unsaved changes. Save them before closing?")) return false;
  endSession();
  return true;
}

bool ProjectSession::closeCase() {
  if (!saveOrDiscard("The case has unsaved changes. Save them before closing it?")) return false;
  endSession();
  applyProject({});
  journal_.reset();
  project_path_.clear();
  unsaved_name_ = new_unsaved_name();
  saved_ = {};
  journaled_.clear();
  unsaved_fits_.clear();
  structure_changed_ = false;
  journal_needs_project_ = false;
  emit modifiedChanged(false);
  return true;
}

void ProjectSession::endSession() {
  // A case never saved was discarded: its fits go with its journal.
  if (project_path_.empty())
    QDir(unsaved_results_folder() + "/" + unsaved_name_).removeRecursively();
  if (journal_) {
    if (project_path_.empty()) {
      const QString path = journalPath();
      journal_.reset();
      QFile::remove(path);
    } else {
      journal_->restart(project_path_);
    }
  }
}

}  // namespace pf
