// The app never loses a clinician's work or mixes two patients (under Xvfb): a finished fit is
// saved with the project and comes back on reopen and after a crash, quitting with it unsaved
// warns; another scan or the demo starts a clean case and the same case opened again adds
// nothing; a cancelled re-fit keeps the result until the user uses the new run. The crash tests
// drive `plasticfit --test-script` in a separate process and kill it (SIGKILL) while a fit
// runs and right after one finished, before any save.
#include "app/gui/demo_files.h"
#include "app/gui/fitting/fit_outcome.h"
#include "app/gui/fitting/fit_panel.h"
#include "app/gui/fitting/fit_review.h"
#include "app/gui/fitting/fit_runner.h"
#include "app/gui/fitting/fitting_ui.h"
#include "app/gui/main_window.h"
#include "app/gui/marking/marking_tools.h"
#include "app/gui/marking/marking_workbench.h"
#include "app/gui/session/project_session.h"
#include "io/markers/marker_io.h"
#include "io/mesh/mesh_io.h"
#include "io/project/journal.h"
#include "io/project/project.h"
#include "io/volume/volume_writer.h"
#include "tests/support/test_surfaces.h"
#include "viewers/viewer_scene.h"

#include <QAction>
#include <QApplication>
#include <QDir>
#include <QFileInfo>
#include <QMessageBox>
#include <QProcess>
#include <QProgressBar>
#include <QPushButton>
#include <QSignalSpy>
#include <QSurfaceFormat>
#include <QTimer>
#include <QUndoStack>
#include <QVTKOpenGLNativeWidget.h>
#include <QtTest>

#include <memory>

using namespace pf;

namespace {

const QString output_dir = QStringLiteral(PLASTICFIT_TEST_OUTPUT "/gui_case_safety");
const QString data_dir = output_dir + "/data";  // XDG_DATA_HOME: journals, unsaved fits
constexpr double kRadius = 10.0;                // the template sphere's
const QString organ = QStringLiteral("sphere.obj");

QString fresh_dir(const QString& name) {
  const QString dir = output_dir + "/" + name;
  QDir(dir).removeRecursively();
  QDir().mkpath(dir);
  return dir;
}

Vertices shape_of(const FitResult& result) {
  return Eigen::Map<const Vertices>(result.x.data(), result.x.size() / 3, 3);
}

double max_distance(const Vertices& a, const Vertices& b) {
  return a.rows() == b.rows() ? (a - b).rowwise().norm().maxCoeff() : 1e300;
}

void write_scan(const QString& path, float intensity) {
  Volume scan;
  scan.size = {40, 40, 40};
  scan.voxels.assign(40 * 40 * 40, intensity);
  scan.voxel_to_lps.block<3, 1>(0, 3) = Eigen::Vector3d::Constant(-19.5);
  write_volume(path.toStdString(), scan);
}

// Presses `button` of the question the app asks (it runs modally) and returns its text.
QString answer(QMessageBox::StandardButton button) {
  QMessageBox* box = nullptr;
  const bool asked = QTest::qWaitFor(
      [&box] {
        box = qobject_cast<QMessageBox*>(QApplication::activeModalWidget());
        return box != nullptr;
      },
      10000);
  if (!asked) return {};
  const QString text = box->text();
  box->button(button)->click();
  return text;
}

}  // namespace

class GuiCaseSafetyTest : public QObject {
  Q_OBJECT

 private slots:
  void initTestCase() {
    QDir(output_dir).removeRecursively();
    QDir().mkpath(output_dir);
    scan_ = output_dir + "/scan.nii.gz";
    other_scan_ = output_dir + "/other_patient.nii.gz";
    write_scan(scan_, 100.0f);
    write_scan(other_scan_, 300.0f);
    template_ = output_dir + "/" + organ;
    write_mesh(template_.toStdString(), test::icosphere(2, kRadius));
    // Twelve ICP markers on an ellipsoid along the icosahedron's vertex directions: no
    // similarity maps the sphere there, so a fit cancelled at its start is far from a finished
    // one.
    const Mesh directions = test::icosphere(0, 1.0);
    const Eigen::Vector3d semi_axes = kRadius * Eigen::Vector3d(1.3, 1.1, 0.9);
    for (Eigen::Index v = 0; v < directions.vertices.rows(); ++v)
      icp_.icp.push_back({"I" + std::to_string(v + 1),
                          semi_axes.cwiseProduct(directions.vertices.row(v).transpose())});
    markers_ = output_dir + "/icp.mrk.json";
    write_markups_json(markers_.toStdString(), icp_);
  }

  void init() {
    window_ = std::make_unique<MainWindow>();
    window_->resize(1100, 800);
    window_->show();
    QVERIFY(QTest::qWaitForWindowExposed(window_.get()));
  }

  void cleanup() {
    if (window_) window_->session()->endSession();
    window_.reset();
  }

  // Issue 16, 1: fit, save, quit, reopen: the result is the organ's, on disk and exportable.
  void a_finished_fit_is_saved_with_the_project() {
    openMarkedCase();
    const FitResult fitted = runFit();
    QVERIFY(!fitted.cancelled);

    // Written when it finished, in the autosave area while the case was never saved.
    const OrganResult unsaved = window_->session()->organResult(organ.toStdString());
    QVERIFY2(!unsaved.surface.empty(), "the finished fit is not the organ's result");
    QVERIFY2(QString::fromStdString(unsaved.tet_mesh).startsWith(data_dir),
             unsaved.tet_mesh.c_str());
    QVERIFY(max_distance(read_mesh(unsaved.tet_mesh).vertices, shape_of(fitted)) == 0.0);
    QVERIFY(window_->session()->isModified());

    // Quitting warns, naming the fit.
    QString question;
    QTimer::singleShot(0, this, [&question] { question = answer(QMessageBox::Cancel); });
    QVERIFY(!window_->close());
    QVERIFY2(question.contains("fit result of " + organ), qPrintable(question));

    const QString project = fresh_dir("saved") + "/case.plasticfit";
    QVERIFY(window_->session()->saveProject(project));
    const Project saved = read_project(project.toStdString());
    QCOMPARE(saved.organs.size(), std::size_t{1});
    const OrganResult& result = saved.organs[0].result;
    // Beside the project now, so that the folder moves as a whole.
    QVERIFY2(QString::fromStdString(result.tet_mesh).startsWith(output_dir + "/saved/results/"),
             result.tet_mesh.c_str());
    QVERIFY(max_distance(read_mesh(result.tet_mesh).vertices, shape_of(fitted)) == 0.0);
    QVERIFY(!QFileInfo::exists(QString::fromStdString(unsaved.surface)));
    QVERIFY(!window_->session()->isModified());
    window_->session()->endSession();

    window_ = std::make_unique<MainWindow>();
    QVERIFY(window_->session()->openProject(project));
    const FitOutcome* reopened = fitting()->acceptedResult();
    QVERIFY2(reopened, "the reopened project has no fit result");
    QCOMPARE(reopened->files.surface, result.surface);
    QVERIFY(fitting()->panel()->resultsText().startsWith("Result: Finished"));
    QVERIFY(fitting()->review()->resultIndex() >= 0);  // shown in the views
    QVERIFY(!window_->session()->isModified());
    const QString exported = output_dir + "/saved/exported.obj";
    QVERIFY2(fitting()->exportResult(exported), qPrintable(fitting()->lastError()));
    const Mesh surface = read_mesh(exported.toStdString());
    QVERIFY(max_distance(surface.vertices, read_mesh(result.surface).vertices) == 0.0);
    QVERIFY(fitting()->exportReport(output_dir + "/saved/exported_report.json"));
    QVERIFY(fitting()->exportLabelMap(output_dir + "/saved/label.nii.gz"));
  }

  // Issue 16, 1 and 4: a crash right after a fit: the restore brings back the markers and the
  // fit, and says what it restored in those terms.
  void a_crash_after_a_fit_restores_it() {
    openMarkedCase();
    const FitResult fitted = runFit();
    const QString journal = window_->session()->journalPath();
    QVERIFY(journal_has_unsaved_edits(journal.toStdString()));

    window_ = std::make_unique<MainWindow>();  // the old one ends without closing: a crash
    window_->show();
    QVERIFY(window_->session()->restoreJournal(journal));
    const FitOutcome* restored = fitting()->acceptedResult();
    QVERIFY2(restored, "the restored session has no fit result");
    QVERIFY(max_distance(shape_of(*restored->result), shape_of(fitted)) == 0.0);
    QCOMPARE(document()->markers(0, MarkerKind::icp).size(), icp_.icp.size());
    const QString message = window_->messages().last();
    QVERIFY2(message.contains("Restored 12 marker(s) and 1 fit result(s)"), qPrintable(message));
    QVERIFY2(message.contains("cannot be undone"), qPrintable(message));
  }

  // Issue 16, 2: another scan asks, and starts a clean case; the open scan again does nothing.
  void another_scan_starts_a_clean_case() {
    openMarkedCase();
    QVERIFY(window_->marking()->openBoneMesh(template_, "bone"));
    const QString first_journal = window_->session()->journalPath();

    QTimer::singleShot(0, this, [] { answer(QMessageBox::Cancel); });
    QVERIFY(!window_->openScan(other_scan_));
    QCOMPARE(window_->scanPath(), QFileInfo(scan_).absoluteFilePath());
    QCOMPARE(document()->markers(0, MarkerKind::icp).size(), icp_.icp.size());

    // The same scan again: no question, nothing added or lost.
    QVERIFY(window_->openScan(scan_));
    QVERIFY(!qobject_cast<QMessageBox*>(QApplication::activeModalWidget()));
    QCOMPARE(window_->scene()->meshCount(), 2);  // the template and the bone
    QCOMPARE(document()->markers(0, MarkerKind::icp).size(), icp_.icp.size());

    QTimer::singleShot(0, this, [] { answer(QMessageBox::Discard); });
    QVERIFY(window_->openScan(other_scan_));
    QCOMPARE(window_->scanPath(), QFileInfo(other_scan_).absoluteFilePath());
    QCOMPARE(window_->scene()->meshCount(), 0);
    QCOMPARE(document()->organCount(), 0);
    QCOMPARE(document()->undoStack()->count(), 0);
    QVERIFY(!QFile::exists(first_journal));  // discarded: nothing of it is offered at a restart
    // The first patient's bone is not this patient's: a template of that name is an organ.
    QVERIFY(window_->openMesh(template_, "bone"));
    QCOMPARE(document()->organCount(), 1);

    QTimer::singleShot(0, this, [] { answer(QMessageBox::Discard); });
    window_->findChild<QAction*>("close_case")->trigger();
    QVERIFY(window_->scanPath().isEmpty());
    QVERIFY(!window_->scene()->volume());
  }

  // Issue 16, 2: the fit of the first patient is not the second's.
  void a_closed_case_leaves_no_fit_behind() {
    openMarkedCase();
    runFit();
    QTimer::singleShot(0, this, [] { answer(QMessageBox::Discard); });
    QVERIFY(window_->closeCase());
    QVERIFY(!fitting()->acceptedResult());
    QVERIFY(!fitting()->exportResult(output_dir + "/not_this_patient.obj"));
    QCOMPARE(fitting()->review()->resultIndex(), -1);
  }

  // Issue 16, 2: the demo (and a fit case) opened twice adds nothing the second time.
  void the_same_case_opened_again_adds_nothing() {
    const DemoFiles demo = find_demo_files(QCoreApplication::applicationDirPath());
    if (demo.scan.isEmpty()) QSKIP("the demo case is not there");
    QVERIFY(window_->openDemo());
    QCOMPARE(document()->organCount(), 1);
    const std::size_t markers = document()->markers(0, MarkerKind::icp).size();
    QCOMPARE(markers, std::size_t{300});
    QVERIFY(window_->openDemo());
    QCOMPARE(document()->organCount(), 1);
    QCOMPARE(document()->markers(0, MarkerKind::icp).size(), markers);
    QCOMPARE(window_->scene()->meshCount(), 1);

    // The demo over another case asks first.
    QTimer::singleShot(0, this, [] { answer(QMessageBox::Discard); });
    QVERIFY(window_->openScan(scan_));
    QCOMPARE(document()->organCount(), 0);
    QTimer::singleShot(0, this, [] { answer(QMessageBox::Discard); });
    QVERIFY(window_->openDemo());
    QCOMPARE(document()->organCount(), 1);
    QCOMPARE(document()->markers(0, MarkerKind::icp).size(), markers);

    const QString folder = fresh_dir("fit_case");
    QFile::copy(template_, folder + "/template.obj");
    write_point_csv((folder + "/icp.csv").toStdString(), icp_.icp);
    QVERIFY(window_->openFitCase(folder));
    QVERIFY(window_->openFitCase(folder));
    QCOMPARE(document()->organCount(), 2);
    QCOMPARE(document()->markers(document()->organIndex("fit_case"), MarkerKind::icp).size(),
             icp_.icp.size());
    QTRY_VERIFY_WITH_TIMEOUT(!fitting()->isLoading(), 60000);
  }

  // Issue 16, 3: a cancelled re-fit waits next to the result; Export writes the result until
  // the user uses the new run.
  void a_cancelled_refit_keeps_the_result() {
    openMarkedCase();
    const FitResult good = runFit();
    const OrganResult good_files = window_->session()->organResult(organ.toStdString());

    const FitResult cancelled = runFit(true);
    QVERIFY(cancelled.cancelled);
    QVERIFY(max_distance(shape_of(cancelled), shape_of(good)) > 0.1);
    QVERIFY(fitting()->pendingResult());
    QCOMPARE(fitting()->acceptedResult()->files.surface, good_files.surface);
    QCOMPARE(window_->session()->organResult(organ.toStdString()).surface, good_files.surface);
    const QString both = fitting()->panel()->resultsText();
    QVERIFY2(both.contains("Result: Finished") && both.contains("ICP mean") &&
                 both.contains("This run (not used yet): Cancelled"),
             qPrintable(both));
    QVERIFY(fitting()->panel()->usePendingButton()->isVisible());
    QVERIFY(fitting()->panel()->keepAcceptedButton()->isVisible());
    // Not 100 %: the bar says the run was cancelled.
    auto* progress = fitting()->panel()->findChild<QProgressBar*>("fit_progress");
    QVERIFY2(progress->text().startsWith("Cancelled"), qPrintable(progress->text()));

    const QString exported = output_dir + "/refit_exported.vtu";
    QVERIFY(fitting()->exportResult(exported));
    QVERIFY(max_distance(read_mesh(exported.toStdString()).vertices, shape_of(good)) == 0.0);

    QTest::mouseClick(fitting()->panel()->keepAcceptedButton(), Qt::LeftButton);
    QVERIFY(!fitting()->pendingResult());
    QVERIFY(max_distance(fitting()->review()->shape(), shape_of(good)) == 0.0);
    QVERIFY(!fitting()->panel()->usePendingButton()->isVisible());

    const FitResult used = runFit(true);
    QTest::mouseClick(fitting()->panel()->usePendingButton(), Qt::LeftButton);
    QVERIFY(!fitting()->pendingResult());
    const OrganResult used_files = window_->session()->organResult(organ.toStdString());
    QVERIFY(used_files.surface != good_files.surface);
    QVERIFY(QFileInfo::exists(QString::fromStdString(good_files.surface)));  // never overwritten
    QVERIFY(fitting()->exportResult(exported));
    QVERIFY(max_distance(read_mesh(exported.toStdString()).vertices, shape_of(used)) == 0.0);
  }

  // Issue 16, a crash during a save: the save stops after the marker files, as a kill there
  // leaves it (the project file's temporary, which io/atomic_file.cpp names <file>.tmp-<pid>,
  // is blocked by a folder); the restore gives every marker once.
  void a_save_cut_short_restores_every_marker_once() {
    openMarkedCase();
    const QString project = fresh_dir("cut_short") + "/case.plasticfit";
    QVERIFY(window_->session()->saveProject(project));
    document()->placeIcpMarker(0, Eigen::Vector3d(0, 0, 14));
    const QString blocked = project + ".tmp-" + QString::number(QCoreApplication::applicationPid());
    QVERIFY(QDir().mkpath(blocked));
    QVERIFY(!window_->session()->saveProject(project));
    QDir(blocked).removeRecursively();
    // The marker file holds the new marker; the project file is the old one.
    const Project on_disk = read_project(project.toStdString());
    QCOMPARE(read_markups_json(on_disk.organs[0].marker_files.icp).icp.size(), icp_.icp.size() + 1);
    const QString journal = window_->session()->journalPath();

    window_ = std::make_unique<MainWindow>();  // the old one ends without closing: a crash
    window_->show();
    QVERIFY(window_->session()->restoreJournal(journal));
    QCOMPARE(document()->markers(0, MarkerKind::icp).size(), icp_.icp.size() + 1);
  }

  // Issue 16, crash tests: killed while a fit runs, then right after a fit finished (before
  // any save), each in a case opened after another patient's: the restart brings back every
  // marker and the finished fit, nothing of the other patient. The app kills itself (SIGKILL)
  // where the script says, so the moment is exact however fast the fit is.
  void killed_while_fitting_and_after_a_fit() {
    const QString folder = fresh_dir("crash");
    const QStringList other_patient = {"open-scan " + other_scan_, "open-mesh " + template_,
                                       "import-markers " + markers_,
                                       "save-project " + folder + "/other.plasticfit"};
    // The other patient is saved: the scan after it opens a new case without a question.
    const QStringList this_patient = {"open-scan " + scan_, "open-mesh " + template_,
                                      "import-markers " + markers_};
    runKilled(folder, "fitting.txt",
              other_patient + this_patient + QStringList{"kill-while-fitting"});
    Project restored = restart(folder, "after_kill_while_fitting");
    expectThisPatient(restored);
    QVERIFY2(restored.organs[0].result.surface.empty(), "a fit that never ended was restored");

    runKilled(folder, "finished.txt",
              other_patient + this_patient + QStringList{"run-fit", "kill"});
    restored = restart(folder, "after_kill_after_fit");
    expectThisPatient(restored);
    const OrganResult& result = restored.organs[0].result;
    QVERIFY2(!result.tet_mesh.empty(), "the finished fit was not restored");
    const Mesh tets = read_mesh(result.tet_mesh);
    QVERIFY(tets.cell_data.count("s"));
    // Fitted: the sphere grew towards the markers 3 mm out along x.
    QVERIFY(tets.vertices.rowwise().norm().maxCoeff() > kRadius + 1.0);
    QVERIFY(QFileInfo::exists(QString::fromStdString(result.report)));
  }

 private:
  FittingUi* fitting() const { return window_->fitting(); }
  MarkerDocument* document() const { return window_->marking()->document(); }

  // The scan, the sphere template and its twelve ICP markers, as a user opens them.
  void openMarkedCase() {
    QVERIFY(window_->openScan(scan_));
    QVERIFY(window_->openMesh(template_));
    QVERIFY(window_->marking()->importMarkers(markers_));
    QCOMPARE(document()->markers(0, MarkerKind::icp).size(), icp_.icp.size());
  }

  // Fit > Run on the markers; `cancel`: cancelled at once, before its first iteration is done
  // (a re-fit, whose template is loaded: it starts at once).
  FitResult runFit(bool cancel = false) {
    FitRunner* runner = fitting()->runner();
    QSignalSpy finished(runner, &FitRunner::finished);
    window_->findChild<QAction*>("run_fit")->trigger();
    if (cancel) fitting()->cancelFit();
    if (!finished.wait(120000)) return {};
    return runner->result();
  }

  static void writeScript(const QString& path, const QStringList& lines) {
    QFile file(path);
    QVERIFY(file.open(QIODevice::WriteOnly | QIODevice::Text));
    file.write((lines.join('\n') + '\n').toUtf8());
  }

  static QProcessEnvironment environment(const QString& folder) {
    QProcessEnvironment environment = QProcessEnvironment::systemEnvironment();
    environment.insert("XDG_CONFIG_HOME", folder + "/config");
    environment.insert("XDG_DATA_HOME", folder + "/data");
    return environment;
  }

  // Runs the script, which ends in the app killing itself.
  static void runKilled(const QString& folder, const QString& script, const QStringList& lines) {
    writeScript(folder + "/" + script, lines);
    QProcess app;
    app.setProcessEnvironment(environment(folder));
    app.setProcessChannelMode(QProcess::ForwardedErrorChannel);
    app.start(PLASTICFIT_APP, {"--test-script", folder + "/" + script});
    QVERIFY(app.waitForFinished(120000));
    QVERIFY2(app.exitStatus() == QProcess::CrashExit,
             "the app was not killed where the script says");
  }

  // The restored case: this patient's scan and its one organ with all its markers.
  void expectThisPatient(const Project& restored) {
    QCOMPARE(QString::fromStdString(restored.scan.path), QFileInfo(scan_).absoluteFilePath());
    QCOMPARE(restored.organs.size(), std::size_t{1});
    QCOMPARE(restored.organs[0].markers.icp.size(), icp_.icp.size());
  }

  // Starts the app again with --restore and saves what it restored as `name`.plasticfit.
  static Project restart(const QString& folder, const QString& name) {
    const QString project = folder + "/" + name + ".plasticfit";
    writeScript(
        folder + "/" + name + ".txt",
        {"save-project " + project, "screenshot " + output_dir + "/" + name + ".png", "quit"});
    QProcess app;
    app.setProcessEnvironment(environment(folder));
    app.setProcessChannelMode(QProcess::ForwardedErrorChannel);
    app.start(PLASTICFIT_APP, {"--restore", "--test-script", folder + "/" + name + ".txt"});
    if (!app.waitForFinished(120000) || app.exitCode() != 0) return {};
    return read_project(project.toStdString());
  }

  QString scan_, other_scan_, template_, markers_;
  MarkerSet icp_;
  std::unique_ptr<MainWindow> window_;
};

int main(int argc, char** argv) {
  QSurfaceFormat::setDefaultFormat(QVTKOpenGLNativeWidget::defaultFormat());
  qputenv("XDG_CONFIG_HOME", PLASTICFIT_TEST_OUTPUT "/gui_case_safety/config");
  qputenv("XDG_DATA_HOME", PLASTICFIT_TEST_OUTPUT "/gui_case_safety/data");
  QApplication application(argc, argv);
  QApplication::setOrganizationName("PlasticFit-tests");
  GuiCaseSafetyTest test;
  return QTest::qExec(&test, argc, argv);
}

#include "test_gui_case_safety.moc"
