// GUI tests of overlap removal under Xvfb, on a project made here: two spindle muscles (coarse
// tet meshes, tests/contact) whose fit results overlap by 3 mm along a contact strip, inside
// a synthetic scan. Fit > Remove overlaps between organs runs in the background; the report,
// the files written and the saved project are checked against independent overlap tests, and
// the highlight is looked for on the slices and in 3D before and after. Screenshots go to
// <test output>/gui_separation.
#include "app/fit_job/muscle_separation.h"
#include "app/gui/main_window.h"
#include "app/gui/separation/separation_overlay.h"
#include "app/gui/separation/separation_panel.h"
#include "app/gui/separation/separation_runner.h"
#include "app/gui/separation/separation_ui.h"
#include "app/gui/session/project_session.h"
#include "core/contact/penetration_detection.h"
#include "io/mesh/mesh_io.h"
#include "io/project/project.h"
#include "tests/contact/separation_cases.h"
#include "tests/gui/gui_test_scene.h"
#include "tests/support/test_surfaces.h"
#include "viewers/four_up_view.h"
#include "viewers/slice_view.h"
#include "viewers/viewer_scene.h"
#include "viewers/volume_view_3d.h"

#include <QAction>
#include <QApplication>
#include <QCheckBox>
#include <QDir>
#include <QFileInfo>
#include <QPushButton>
#include <QSignalSpy>
#include <QSurfaceFormat>
#include <QTableWidget>
#include <QVTKOpenGLNativeWidget.h>
#include <QtTest>

#include <array>
#include <fstream>
#include <memory>
#include <string>
#include <vector>

using namespace pf;

namespace {

const QString output_dir = QStringLiteral(PLASTICFIT_TEST_OUTPUT "/gui_separation");
constexpr int kLengthCells = 16;
constexpr int kCrossCells = 4;
constexpr double kOverlap = 3.0;  // mm
const char* const kNames[2] = {"flexor", "lumbrical"};

QString fresh_dir(const QString& name) {
  const QString dir = output_dir + "/" + name;
  QDir(dir).removeRecursively();
  QDir().mkpath(dir);
  return dir;
}

Mesh muscle(int which) {
  return test::spindle_at({0, which * test::overlapping_axis_distance(kOverlap), 0}, kLengthCells,
                          kCrossCells);
}

// A project with the two muscles as organs: each a template (the spindle) and a fit result
// (result.vtu, result.obj) where they overlap, in red and in green; `fitted` of them have one.
// With `bone`, a fixed bone (a ball much broader than the muscle's edges) reaching 2 mm into the
// first muscle's belly from the side away from the second.
std::string write_project(const QString& dir, int fitted, bool bone = false) {
  const std::string folder = dir.toStdString();
  Project project;
  const std::array<std::uint8_t, 3> colors[2] = {{230, 50, 50}, {50, 200, 50}};
  for (int i = 0; i < 2; ++i) {
    const Mesh mesh = muscle(i);
    Organ organ;
    // The app names an organ after its template's file (MarkingWorkbench::meshFile).
    organ.name = std::string(kNames[i]) + ".vtu";
    organ.template_path = folder + "/templates/" + organ.name;
    QDir().mkpath(QString::fromStdString(folder + "/templates"));
    write_mesh(organ.template_path, mesh);
    if (i < fitted) {
      const std::string results = folder + "/results/" + kNames[i];
      QDir().mkpath(QString::fromStdString(results));
      organ.result.tet_mesh = results + "/result.vtu";
      organ.result.surface = results + "/result.obj";
      write_mesh(organ.result.tet_mesh, mesh);
      Mesh surface;
      const Eigen::Index used = mesh.triangles.maxCoeff() + 1;
      surface.vertices = mesh.vertices.topRows(used);
      surface.triangles = mesh.triangles;
      write_mesh(organ.result.surface, surface);
    }
    organ.color = colors[i];
    project.organs.push_back(organ);
  }
  if (bone) {
    const double radius = 30.0;
    Mesh ball = test::icosphere(2, radius);
    ball.vertices.rowwise() += Eigen::RowVector3d(60.0, 0.0, -(15.0 + radius - 2.0));
    // The app names a bone after its file too.
    project.bones.push_back({"ulna.obj", folder + "/ulna.obj", "", true});
    write_mesh(project.bones.back().mesh, ball);
  }
  const std::string path = folder + "/hand.plasticfit";
  save_project(path, project);
  return path;
}

// The middle of the contact strip, where the bellies overlap.
Eigen::Vector3d contact_point() { return {60, 0.5 * test::overlapping_axis_distance(kOverlap), 0}; }

// 2 mm voxels around both muscles, a smooth grey gradient.
Volume scan_around_muscles() {
  Volume volume;
  volume.size = {70, 36, 26};
  volume.voxel_to_lps = voxel_to_lps_matrix(Eigen::Vector3d(-10, -26, -26),
                                            Eigen::Vector3d(2, 2, 2), Eigen::Matrix3d::Identity());
  volume.voxels.resize(70 * 36 * 26);
  for (int k = 0; k < 26; ++k)
    for (int j = 0; j < 36; ++j)
      for (int i = 0; i < 70; ++i)
        volume.voxels[volume.linear_index(i, j, k)] = static_cast<float>(100 + i + j + k);
  volume.source = "synthetic";
  return volume;
}

// Overlap of two surfaces by core's exact test: triangles of each inside or crossing the other.
int triangles_inside(const Mesh& a, const Mesh& b) {
  const ClosedSurface surface_a(a.vertices, a.triangles), surface_b(b.vertices, b.triangles);
  return static_cast<int>(penetration_into(a.vertices, a.triangles, surface_b).triangles.size() +
                          penetration_into(b.vertices, b.triangles, surface_a).triangles.size());
}

// Pixels where the magenta highlight shows through a translucent surface: red and blue both
// well above green (no blend of the red and green organs, or of grey, does that).
int highlight_tinted_pixels(const QImage& image) {
  int count = 0;
  const QImage rgb = image.convertToFormat(QImage::Format_RGB32);
  for (int y = 0; y < rgb.height(); ++y)
    for (int x = 0; x < rgb.width(); ++x) {
      const QColor c = rgb.pixelColor(x, y);
      if (c.red() - c.green() > 40 && c.blue() - c.green() > 40) ++count;
    }
  return count;
}

double max_difference(const Vertices& a, const Vertices& b) {
  if (a.rows() != b.rows()) return 1e300;
  return (a - b).cwiseAbs().maxCoeff();
}

void save(const QImage& image, const QString& name) {
  QVERIFY2(image.save(output_dir + "/" + name + ".png"), qPrintable(name));
}

}  // namespace

class GuiSeparationTest : public QObject {
  Q_OBJECT

 private slots:
  void initTestCase() { QDir().mkpath(output_dir); }

  void init() {
    window_ = std::make_unique<MainWindow>();
    window_->resize(1300, 900);
    window_->show();
    QVERIFY(QTest::qWaitForWindowExposed(window_.get()));
  }
  void cleanup() { window_.reset(); }

  void removes_the_overlap_and_saves_the_separated_results() {
    const QString dir = fresh_dir("two_muscles");
    const std::string project_path = write_project(dir, 2);
    QVERIFY(window_->session()->openProject(QString::fromStdString(project_path)));
    showScan();
    const Project before_project = read_project(project_path);
    std::vector<Mesh> before;
    for (const Organ& organ : before_project.organs)
      before.push_back(read_mesh(organ.result.surface));
    QVERIFY(triangles_inside(before[0], before[1]) > 0);

    QAction* action = separation()->action();
    QVERIFY(action->isEnabled());
    QSignalSpy finished(separation()->runner(), &SeparationRunner::finished);
    QSignalSpy failed(separation()->runner(), &SeparationRunner::failed);
    action->trigger();
    QVERIFY(separation()->runner()->isRunning());
    QVERIFY(!action->isEnabled());
    QVERIFY(separation()->panel()->statusText().contains("Removing"));
    // The app stays responsive: the slices scroll while it separates.
    SliceView* axial = window_->views()->sliceView(SliceOrientation::Axial);
    int scrolls = 0;
    while (separation()->runner()->isRunning()) {
      const double slice = axial->slicePosition();
      axial->scrollSlices(scrolls % 2 == 0 ? 1 : -1);
      QTest::qWait(50);
      if (axial->slicePosition() != slice) ++scrolls;
    }
    QVERIFY2(failed.isEmpty(), failed.isEmpty() ? "" : qPrintable(failed[0][0].toString()));
    QVERIFY(finished.count() == 1 || finished.wait(60000));
    qInfo("%d slice scrolls while separating", scrolls);
    window_->scene()->setCursor(contact_point());
    QTest::qWait(100);
    save(window_->grab().toImage(), "1_separated");

    // The report: overlaps before, none after, tets moved.
    const auto outcome = separation()->runner()->outcome();
    QVERIFY(outcome);
    QVERIFY(outcome->separation.result.separated());
    QTableWidget* table = separation()->panel()->reportTable();
    QCOMPARE(table->rowCount(), 1);
    QCOMPARE(table->item(0, 0)->text(), QString("flexor.vtu / lumbrical.vtu"));
    QVERIFY(table->item(0, 1)->text().toInt() > 0);
    QCOMPARE(table->item(0, 2)->text().toInt(), 0);
    QVERIFY(table->item(0, 3)->text().toDouble() > 1.0);
    QVERIFY(table->item(0, 5)->text().toInt() > 0);
    QVERIFY(table->item(0, 6)->text().toDouble() > 0.5);
    QVERIFY(separation()->panel()->statusText().contains("no overlaps remain"));

    // The files written: new ones beside the old, which are untouched; no overlap left by two
    // independent tests (core's exact predicates and ray parity).
    std::vector<Mesh> after;
    for (int i = 0; i < 2; ++i) {
      const OrganResult& written = outcome->separated[i];
      QCOMPARE(QFileInfo(QString::fromStdString(written.surface)).fileName(),
               QString("result.separated.obj"));
      QCOMPARE(QFileInfo(QString::fromStdString(written.tet_mesh)).path(),
               QFileInfo(QString::fromStdString(before_project.organs[i].result.tet_mesh)).path());
      after.push_back(read_mesh(written.surface));
      QVERIFY(after[i].triangles == before[i].triangles);
      QVERIFY2(max_difference(after[i].vertices, before[i].vertices) > 0.5,
               "the separated result moved");
      QVERIFY(read_mesh(before_project.organs[i].result.surface).vertices == before[i].vertices);
    }
    QCOMPARE(triangles_inside(after[0], after[1]), 0);
    QCOMPARE(test::surface_points_inside(after[0], after[1]), 0);
    QCOMPARE(test::surface_points_inside(after[1], after[0]), 0);
    QVERIFY(QFileInfo::exists(QString::fromStdString(outcome->report_file)));

    // The separated files are the organs' results now; saving records them, and the saved
    // project re-reads to what the app holds.
    QVERIFY(window_->session()->isModified());
    const Project held = window_->session()->currentProject();
    for (int i = 0; i < 2; ++i)
      QCOMPARE(held.organs[i].result.tet_mesh, outcome->separated[i].tet_mesh);
    QVERIFY(window_->session()->saveProject(QString::fromStdString(project_path)));
    const Project saved = read_project(project_path);
    for (int i = 0; i < 2; ++i) {
      QCOMPARE(saved.organs[i].result.surface, outcome->separated[i].surface);
      const Mesh tets = read_mesh(saved.organs[i].result.tet_mesh);
      QVERIFY(tets.tets == outcome->separation.input.muscles[i].mesh.tets);
      QVERIFY2(max_difference(tets.vertices, outcome->separation.result.muscles[i].vertices) < 1e-9,
               kNames[i]);
      QVERIFY(max_difference(read_mesh(saved.organs[i].result.surface).vertices,
                             tets.vertices.topRows(after[i].vertices.rows())) < 1e-9);
    }
    checkHighlight();

    // A second separation starts from the separated results and writes beside them again.
    QVERIFY(separation()->run());
    QVERIFY(finished.wait(60000));
    const auto again = separation()->runner()->outcome();
    QCOMPARE(QFileInfo(QString::fromStdString(again->separated[0].surface)).fileName(),
             QString("result.separated-2.obj"));
    QCOMPARE(again->separation.result.pairs[0].before.first_triangles, 0);
    // Revert: the organs get the results from before that run back.
    QVERIFY(separation()->revert());
    QCOMPARE(window_->session()->currentProject().organs[0].result.surface,
             outcome->separated[0].surface);
    QVERIFY(separation()->overlay()->isEmpty());

    // Another project: the last separation is not its to revert.
    QVERIFY(separation()->run());
    QVERIFY(finished.wait(60000));
    QVERIFY(separation()->panel()->revertButton()->isEnabled());
    QVERIFY(window_->session()->saveProject(QString::fromStdString(project_path)));
    QVERIFY(window_->session()->openProject(
        QString::fromStdString(write_project(fresh_dir("another"), 2))));
    QVERIFY(!separation()->panel()->revertButton()->isEnabled());
    QVERIFY(!separation()->revert());
    QVERIFY(separation()->overlay()->isEmpty());
  }

  void pushes_a_muscle_off_a_fixed_bone() {
    const QString dir = fresh_dir("muscle_and_bone");
    const std::string project_path = write_project(dir, 1, true);
    QVERIFY(window_->session()->openProject(QString::fromStdString(project_path)));
    showScan();
    window_->scene()->setCursor(Eigen::Vector3d(60, 0, -14));
    QVERIFY(separation()->action()->isEnabled());
    QSignalSpy finished(separation()->runner(), &SeparationRunner::finished);
    separation()->action()->trigger();
    QVERIFY(finished.wait(60000));
    QTest::qWait(100);
    save(window_->grab().toImage(), "5_bone_separated");
    QTableWidget* table = separation()->panel()->reportTable();
    QCOMPARE(table->rowCount(), 1);
    QCOMPARE(table->item(0, 0)->text(), QString("flexor.vtu / ulna.obj"));
    QVERIFY(table->item(0, 1)->text().toInt() > 0);
    QCOMPARE(table->item(0, 2)->text().toInt(), 0);
    const auto outcome = separation()->runner()->outcome();
    const Mesh muscle = read_mesh(outcome->separated[0].surface);
    const Mesh bone = read_mesh(dir.toStdString() + "/ulna.obj");
    QCOMPARE(triangles_inside(muscle, bone), 0);
    QCOMPARE(test::surface_points_inside(muscle, bone), 0);
    QCOMPARE(test::surface_points_inside(bone, muscle), 0);
    separation()->panel()->beforeToggle()->setChecked(true);
    QTest::qWait(50);
    const QImage before = window_->views()->sliceView(SliceOrientation::Sagittal)->renderedImage();
    save(before, "5_bone_before_sagittal");
    QVERIFY(test::pixels_of_color(before, SeparationOverlay::highlightColor(), 40) > 10);
  }

  void says_why_when_there_is_nothing_to_separate() {
    const QString dir = fresh_dir("one_fitted");
    QVERIFY(window_->session()->openProject(QString::fromStdString(write_project(dir, 1))));
    QTest::qWait(10);
    QVERIFY(!separation()->action()->isEnabled());
    QVERIFY(!separation()->run());
    QVERIFY2(separation()->lastError().contains("Nothing to separate"),
             qPrintable(separation()->lastError()));
  }

  void a_broken_result_is_named_and_nothing_changes() {
    const QString dir = fresh_dir("broken_result");
    const std::string project_path = write_project(dir, 2);
    QVERIFY(window_->session()->openProject(QString::fromStdString(project_path)));
    const Project project = read_project(project_path);
    const std::string broken = project.organs[1].result.tet_mesh;
    std::ofstream(broken) << "not a mesh\n";
    QSignalSpy failed(separation()->runner(), &SeparationRunner::failed);
    QVERIFY(separation()->run());
    QVERIFY(failed.wait(60000));
    QVERIFY2(failed[0][0].toString().contains(QString::fromStdString(broken)),
             qPrintable(failed[0][0].toString()));
    QVERIFY2(separation()->lastError().contains(QString::fromStdString(broken)),
             qPrintable(separation()->lastError()));
    QCOMPARE(window_->session()->currentProject().organs[0].result.tet_mesh,
             project.organs[0].result.tet_mesh);
    QVERIFY(!QFileInfo::exists(dir + "/results/flexor/result.separated.obj"));
    QVERIFY(separation()->action()->isEnabled());
  }

 private:
  SeparationUi* separation() const { return window_->separation(); }

  // The scan around the muscles, the cursor in the contact strip, the templates hidden (they
  // lie where the results are; the bones stay).
  void showScan() {
    window_->scene()->setVolume(std::make_shared<Volume>(scan_around_muscles()));
    window_->scene()->setCursor(contact_point());
    ViewerScene* scene = window_->scene();
    for (int m = 0; m < scene->meshCount(); ++m)
      if (scene->meshRole(m) == MeshRole::markable && scene->meshName(m).endsWith(".vtu"))
        scene->setMeshVisible(m, false);
    QTest::qWait(100);
  }

  // Highlight pixels before, none after: on every slice through the contact strip and in 3D.
  void checkHighlight() {
    SeparationPanel* panel = separation()->panel();
    const QColor highlight = SeparationOverlay::highlightColor();
    VolumeView3D* view_3d = window_->views()->view3D();
    for (const bool before : {true, false}) {
      panel->beforeToggle()->setChecked(before);
      QTest::qWait(100);
      const QString state = before ? "before" : "after";
      int slice_pixels = 0;
      for (SliceOrientation orientation : all_slice_orientations) {
        const QImage image = window_->views()->sliceView(orientation)->renderedImage();
        save(image, QString("2_%1_%2").arg(state, slice_orientation_name(orientation)));
        const int pixels = test::pixels_of_color(image, highlight, 40);
        if (before) {
          QVERIFY2(pixels > 10, qPrintable(QString("%1 %2: %3 highlight pixels")
                                               .arg(state, slice_orientation_name(orientation))
                                               .arg(pixels)));
        } else {
          QCOMPARE(pixels, 0);
        }
        slice_pixels += pixels;
      }
      const QImage shot = view_3d->renderedImage();
      save(shot, "3_" + state + "_3d");
      const int tinted = highlight_tinted_pixels(shot);
      qInfo("%s: %d highlight pixels on the slices, %d tinted in 3D", qPrintable(state),
            slice_pixels, tinted);
      if (before)
        QVERIFY2(tinted > 20, qPrintable(QString("%1 tinted pixels in 3D").arg(tinted)));
      else
        QCOMPARE(tinted, 0);
      save(window_->grab().toImage(), "4_window_" + state);
    }
    // The overlay can be hidden.
    panel->beforeToggle()->setChecked(true);
    panel->overlayToggle()->setChecked(false);
    QTest::qWait(50);
    QCOMPARE(test::pixels_of_color(
                 window_->views()->sliceView(SliceOrientation::Sagittal)->renderedImage(),
                 highlight, 40),
             0);
    panel->overlayToggle()->setChecked(true);
    panel->beforeToggle()->setChecked(false);
  }

  std::unique_ptr<MainWindow> window_;
};

int main(int argc, char** argv) {
  QSurfaceFormat::setDefaultFormat(QVTKOpenGLNativeWidget::defaultFormat());
  qputenv("XDG_CONFIG_HOME", PLASTICFIT_TEST_OUTPUT "/gui_separation/config");
  qputenv("XDG_DATA_HOME", PLASTICFIT_TEST_OUTPUT "/gui_separation/data");
  QApplication application(argc, argv);
  QApplication::setOrganizationName("PlasticFit-tests");
  GuiSeparationTest test;
  return QTest::qExec(&test, argc, argv);
}

#include "test_gui_separation.moc"
