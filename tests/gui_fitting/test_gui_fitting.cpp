// GUI tests of fitting and reviewing under Xvfb, on a small case made here: a 20 x 10 x 10 mm
// box whose ends are attached to a copy stretched 1.25x along x and bent in y, with ICP markers
// on that copy, placed inside a synthetic scan. Screenshots of each step go to
// <test output>/gui_fitting.
#include "app/gui/fitting/fit_panel.h"
#include "app/gui/fitting/fit_plots.h"
#include "app/gui/fitting/fit_review.h"
#include "app/gui/fitting/fit_runner.h"
#include "app/gui/fitting/fitting_ui.h"
#include "app/gui/fitting/overlay_controls.h"
#include "app/gui/main_window.h"
#include "io/markers/marker_io.h"
#include "io/mesh/mesh_io.h"
#include "tests/gui/gui_test_scene.h"
#include "tests/support/cli_run.h"
#include "tests/support/test_surfaces.h"
#include "viewers/four_up_view.h"
#include "viewers/slice_view.h"
#include "viewers/viewer_scene.h"
#include "viewers/volume_view_3d.h"

#include <QAction>
#include <QApplication>
#include <QCheckBox>
#include <QComboBox>
#include <QDir>
#include <QProcess>
#include <QProgressBar>
#include <QPushButton>
#include <QTimer>
#include <QSignalSpy>
#include <QSurfaceFormat>
#include <QVTKOpenGLNativeWidget.h>
#include <QtTest>

#include <nlohmann/json.hpp>

#include <fstream>
#include <memory>
#include <sstream>

using namespace pf;

namespace {

const QString output_dir = QStringLiteral(PLASTICFIT_TEST_OUTPUT "/gui_fitting");
const Eigen::Vector3d kSize(20, 10, 10);

Eigen::Vector3d target_of(const Eigen::Vector3d& p) {
  return {1.25 * p.x(), p.y() + 0.03 * (p.x() - 10) * (p.x() - 10), p.z()};
}

// A `plasticfit-cli fit` case folder: the box surface with `cells` rectangles along x (half
// as many along y and z), attachments on both ends, 40 ICP markers on the long faces.
QString write_box_case(const QString& name, int cells, int iterations_per_stage) {
  const QString dir = output_dir + "/" + name;
  QDir(dir).removeRecursively();
  QDir().mkpath(dir);
  const std::string folder = dir.toStdString();
  write_mesh(folder + "/template.obj",
             test::box_surface(kSize, Eigen::Vector3i(cells, cells / 2, cells / 2)));
  std::vector<MarkerPair> attachments;
  for (const double x : {0.0, kSize.x()})
    for (const auto& [y, z] : std::vector<std::pair<double, double>>{
             {2.5, 2.5}, {7.5, 2.5}, {2.5, 7.5}, {7.5, 7.5}, {5, 5}}) {
      const Eigen::Vector3d p(x, y, z);
      attachments.push_back({"end " + std::to_string(attachments.size() + 1), p, target_of(p)});
    }
  write_pair_csv(folder + "/attachments.csv", attachments);
  std::vector<MarkerPoint> icp;
  for (const double x : {3.0, 7.0, 11.0, 14.0, 18.0})
    for (const double t : {2.8, 6.9})
      for (const Eigen::Vector3d& p : {Eigen::Vector3d(x, 0, t), Eigen::Vector3d(x, 10, t),
                                       Eigen::Vector3d(x, t, 0), Eigen::Vector3d(x, t, 10)})
        icp.push_back({"icp " + std::to_string(icp.size() + 1), target_of(p)});
  write_point_csv(folder + "/icp.csv", icp);
  std::ofstream(folder + "/plasticfit.json")
      << "{\"eta_stop\": 0, \"max_iterations_per_stage\": " << iterations_per_stage << "}\n";
  return dir;
}

Vertices shape_of(const FitResult& result) {
  return Eigen::Map<const Vertices>(result.x.data(), result.x.size() / 3, 3);
}

void save(const QImage& image, const QString& name) {
  QVERIFY2(image.save(output_dir + "/" + name + ".png"), qPrintable(name));
}

}  // namespace

class GuiFittingTest : public QObject {
  Q_OBJECT

 private slots:
  void initTestCase() {
    QDir().mkpath(output_dir);
    coarse_case_ = write_box_case("coarse_case", 8, 10);
    fine_case_ = write_box_case("fine_case", 12, 30);
    // The fine case with stops it cannot reach before its iteration caps: the tests that scroll
    // or cancel while a fit runs need it to run for a while, and with the case's own stops a
    // fast machine finished it within one scroll, or before the cancel (sent from a progress
    // report that arrives queued while the fit goes on) got to it.
    fine_case_every_iteration_ = fine_case_ + "/every_iteration.json";
    std::ofstream(fine_case_every_iteration_.toStdString())
        << R"({"template": "template.obj", "icp": "icp.csv", "attachments": "attachments.csv",)"
        << R"( "settings": {"eta_stop": 0, "max_iterations_per_stage": 30,)"
        << R"( "icp_max_error_stop": 1e-9, "stage_relative_decrease_stop": 0,)"
        << R"( "stall_iterations": 1000}})";
  }

  void init() {
    window_ = std::make_unique<MainWindow>();
    window_->resize(1100, 750);
    window_->show();
    QVERIFY(QTest::qWaitForWindowExposed(window_.get()));
    window_->scene()->setVolume(std::make_shared<Volume>(test::synthetic_lsa_volume()));
    // Every slice through the box, where the template and the result differ.
    window_->scene()->setCursor(Eigen::Vector3d(4, 5, 5));
    QTest::qWait(200);
  }
  void cleanup() { window_.reset(); }

  void a_broken_case_names_the_folder() {
    const QString dir = output_dir + "/empty_case";
    QDir().mkpath(dir);
    QVERIFY(!fitting()->openFitCase(dir));
    QVERIFY2(fitting()->lastError().contains(dir), qPrintable(fitting()->lastError()));
    QVERIFY(!fitting()->panel()->runButton()->isEnabled());
  }

  // Tetrahedralizing a template takes seconds on a big one: it runs in the background, with a
  // busy bar, Run waiting for it, and the event loop (timers, repaints, clicks) going on.
  void the_app_stays_responsive_while_a_template_loads() {
    const QString dir = output_dir + "/big_template_case";
    QDir(dir).removeRecursively();
    QDir().mkpath(dir);
    write_mesh((dir + "/template.obj").toStdString(), test::icosphere(4, 20.0));
    const Mesh directions = test::icosphere(0, 1.0);
    std::vector<MarkerPoint> icp;
    for (Eigen::Index v = 0; v < directions.vertices.rows(); ++v)
      icp.push_back({"p" + std::to_string(v), 22.0 * directions.vertices.row(v).transpose()});
    write_point_csv((dir + "/icp.csv").toStdString(), icp);

    QProgressBar* busy = fitting()->panel()->findChild<QProgressBar*>("fit_progress");
    QVERIFY(busy);
    int ticks_while_loading = 0;
    bool busy_shown = false, run_disabled = true;
    QTimer timer;
    connect(&timer, &QTimer::timeout, this, [&] {
      if (!fitting()->isLoading()) return;
      ++ticks_while_loading;
      busy_shown = busy_shown || busy->maximum() == 0;
      run_disabled = run_disabled && !fitting()->panel()->runButton()->isEnabled();
    });
    timer.start(5);
    QVERIFY(fitting()->openFitCase(dir));
    QVERIFY(
        fitting()->isLoading());  // openFitCase returned before the template was tetrahedralized
    QVERIFY(fitting()->panel()->statusText().contains("Loading the template template.obj"));
    save(window_->grab().toImage(), "0_template_loading");
    QTRY_VERIFY_WITH_TIMEOUT(!fitting()->isLoading(), 120000);
    timer.stop();
    QVERIFY2(ticks_while_loading >= 1, "no timer fired while the template loaded");
    QVERIFY(busy_shown);
    QVERIFY(run_disabled);
    QVERIFY(fitting()->job());
    QVERIFY(fitting()->job()->input->tet_mesh.tets.rows() > 1000);
    QCOMPARE(fitting()->job()->input->icp_targets.size(), icp.size());
    QCOMPARE(busy->maximum(), 1);
    QVERIFY(fitting()->panel()->runButton()->isEnabled());
  }

  void a_broken_template_is_named_once_it_has_failed_to_load() {
    const QString dir = output_dir + "/broken_template_case";
    QDir(dir).removeRecursively();
    QDir().mkpath(dir);
    QFile broken(dir + "/template.obj");
    QVERIFY(broken.open(QIODevice::WriteOnly));
    broken.write("v 0 0 0\nv 1 0 0\nf 1 2 7\n");
    broken.close();
    write_point_csv((dir + "/icp.csv").toStdString(), {{"p", {1, 2, 3}}});
    QVERIFY(fitting()->openFitCase(dir));
    QTRY_VERIFY_WITH_TIMEOUT(!fitting()->isLoading(), 60000);
    QVERIFY(!fitting()->job());
    QVERIFY2(fitting()->lastError().contains("Could not load the template") &&
                 fitting()->lastError().contains(dir + "/template.obj"),
             qPrintable(fitting()->lastError()));
    QVERIFY(!fitting()->panel()->runButton()->isEnabled());
  }

  void runs_a_fit_from_the_panel_while_the_slices_scroll() {
    QVERIFY(openCase(fine_case_every_iteration_));
    QVERIFY(fitting()->panel()->runButton()->isEnabled());
    save(window_->grab().toImage(), "1_case_opened");
    QSignalSpy progressed(fitting()->runner(), &FitRunner::progressed);
    QSignalSpy finished(fitting()->runner(), &FitRunner::finished);
    SliceView* axial = window_->views()->sliceView(SliceOrientation::Axial);
    const double first_slice = axial->slicePosition();

    QTest::mouseClick(fitting()->panel()->runButton(), Qt::LeftButton);
    QVERIFY(fitting()->runner()->isRunning());
    QVERIFY(fitting()->panel()->cancelButton()->isEnabled());
    int scrolls_while_running = 0, previews_while_running = 0;
    bool preview_saved = false;
    while (fitting()->runner()->isRunning()) {
      // The event loop runs during the fit: slices scroll and each iteration is shown.
      const double before = axial->slicePosition();
      axial->scrollSlices(scrolls_while_running % 2 == 0 ? 1 : -1);
      QTest::qWait(100);
      if (axial->slicePosition() != before && fitting()->runner()->isRunning())
        ++scrolls_while_running;
      if (fitting()->runner()->isRunning()) previews_while_running = progressed.count();
      if (!preview_saved && progressed.count() >= 2) {
        save(window_->grab().toImage(), "2_live_preview");
        preview_saved = true;
      }
      QVERIFY2(finished.count() + progressed.count() < 10000, "runaway fit");
    }
    QCOMPARE(finished.count(), 1);
    QVERIFY2(scrolls_while_running >= 2, qPrintable(QString::number(scrolls_while_running)));
    QVERIFY2(previews_while_running >= 1, "no live preview arrived during the fit");
    QVERIFY(std::abs(axial->slicePosition() - first_slice) <= 2 * axial->sliceStep());

    const FitResult& result = fitting()->runner()->result();
    QVERIFY(!result.cancelled);
    QCOMPARE(static_cast<int>(progressed.count()), static_cast<int>(result.log.size()));
    QVERIFY2(result.after.max(result.after.icp) < 0.05,
             qPrintable(QString::number(result.after.max(result.after.icp))));
    // The views show the result.
    QCOMPARE(fitting()->review()->shape(), shape_of(result));
    QVERIFY2(fitting()->panel()->statusText().startsWith("Finished"),
             qPrintable(fitting()->panel()->statusText()));
    QCOMPARE(fitting()->plots()->convergence()->data().series.back().x.size() > 0, true);
    save(window_->grab().toImage(), "3_fit_finished");
    fitting()->plots()->grab().save(output_dir + "/3_fit_plots.png");
  }

  void cancel_keeps_the_best_shape() {
    QVERIFY(openCase(fine_case_every_iteration_));
    FitRunner* runner = fitting()->runner();
    std::vector<Vertices> shapes;
    connect(runner, &FitRunner::progressed, this, [&](const FitIteration&, const Vertices& shape) {
      shapes.push_back(shape);
      if (shapes.size() == 4) fitting()->cancelFit();
    });
    QSignalSpy finished(runner, &FitRunner::finished);
    QVERIFY(fitting()->runFit());
    QVERIFY(finished.wait(120000));
    const FitResult& result = runner->result();
    QVERIFY2(result.cancelled, result.stop_reason.c_str());
    QVERIFY2(fitting()->panel()->statusText().startsWith("Cancelled"),
             qPrintable(fitting()->panel()->statusText()));
    // Accepted iterations only lower the objective: the last one shown is the best, and it is
    // what the fit returns and the views keep.
    QVERIFY(shapes.size() >= 4);
    QCOMPARE(shape_of(result), shapes.back());
    QCOMPARE(fitting()->review()->shape(), shapes.back());
    QVERIFY(result.after.max(result.after.icp) < result.before.max(result.before.icp));
    const Vertices& rest = runner->input()->tet_mesh.vertices;
    const double moved = (shape_of(result) - rest).rowwise().norm().maxCoeff();
    QVERIFY2(moved > 2.0, qPrintable(QString("moved only %1 mm").arg(moved)));
    save(window_->grab().toImage(), "4_cancelled");
    // Export still works from the kept shape.
    QVERIFY(fitting()->exportResult(output_dir + "/cancelled_result.obj"));
  }

  void overlays_render_and_colourings_switch() {
    QVERIFY(openCase(coarse_case_));
    QSignalSpy finished(fitting()->runner(), &FitRunner::finished);
    QVERIFY(fitting()->runFit());
    QVERIFY(finished.wait(120000));
    const QColor template_color(255, 0, 255), result_color(0, 255, 0);
    fitting()->review()->setTemplateColor(template_color);
    fitting()->review()->setResultColor(result_color);
    QTest::qWait(50);

    for (SliceOrientation orientation : all_slice_orientations) {
      SliceView* view = window_->views()->sliceView(orientation);
      const QString name = QString("5_contours_") + slice_orientation_name(orientation);
      const QImage image = view->renderedImage();
      save(image, name);
      const int template_pixels = test::pixels_of_color(image, template_color, 30);
      const int result_pixels = test::pixels_of_color(image, result_color, 30);
      QVERIFY2(template_pixels > 30 && result_pixels > 30,
               qPrintable(QString("%1: %2 template and %3 result pixels")
                              .arg(name)
                              .arg(template_pixels)
                              .arg(result_pixels)));
    }
    // The toggles hide and show each organ's contours.
    SliceView* axial = window_->views()->sliceView(SliceOrientation::Axial);
    fitting()->overlays()->templateToggle()->setChecked(false);
    QImage image = axial->renderedImage();
    save(image, "6_template_hidden");
    QCOMPARE(test::pixels_of_color(image, template_color, 30), 0);
    QVERIFY(test::pixels_of_color(image, result_color, 30) > 30);
    fitting()->overlays()->resultToggle()->setChecked(false);
    QCOMPARE(test::pixels_of_color(axial->renderedImage(), result_color, 30), 0);
    fitting()->overlays()->templateToggle()->setChecked(true);
    fitting()->overlays()->resultToggle()->setChecked(true);
    QVERIFY(test::pixels_of_color(axial->renderedImage(), template_color, 30) > 30);

    // The 3D result in each colouring, with its colour bar (blue to red) only when painted.
    fitting()->overlays()->templateToggle()->setChecked(false);
    VolumeView3D* view_3d = window_->views()->view3D();
    QComboBox* coloring = fitting()->overlays()->coloringChoice();
    const QColor blue(0, 0, 255), red(255, 0, 0);
    for (int i = 0; i < coloring->count(); ++i) {
      coloring->setCurrentIndex(i);
      const auto mode = static_cast<ResultColoring>(coloring->currentData().toInt());
      const QImage shot = view_3d->renderedImage();
      save(shot, QString("7_3d_coloring_%1").arg(i));
      QCOMPARE(view_3d->colorBarTitle(), result_coloring_title(mode));
      const int result_index = fitting()->review()->resultIndex();
      if (mode == ResultColoring::Solid) {
        QVERIFY(window_->scene()->meshColoring(result_index).empty());
        QVERIFY(test::pixels_of_color(shot, red, 40) < 20);
        continue;
      }
      const MeshColoring& field = window_->scene()->meshColoring(result_index);
      QVERIFY(!field.empty());
      QVERIFY2(field.maximum > field.minimum, qPrintable(coloring->currentText()));
      QVERIFY2(
          test::pixels_of_color(shot, red, 40) > 20 && test::pixels_of_color(shot, blue, 40) > 20,
          qPrintable(coloring->currentText()));
    }
    // The box is stretched 1.25x along x: that is the largest principal stretch in its middle.
    coloring->setCurrentIndex(coloring->findData(int(ResultColoring::MaxPrincipalStretch)));
    const MeshColoring& stretch =
        window_->scene()->meshColoring(fitting()->review()->resultIndex());
    QVERIFY2(stretch.maximum > 1.1 && stretch.minimum > 0.5,
             qPrintable(QString("%1..%2").arg(stretch.minimum).arg(stretch.maximum)));
    save(window_->grab().toImage(), "8_review");
  }

  void exports_every_format_and_rereads_them() {
    QVERIFY(openCase(coarse_case_));
    QSignalSpy finished(fitting()->runner(), &FitRunner::finished);
    QVERIFY(fitting()->runFit());
    QVERIFY(finished.wait(120000));
    const FitResult& result = fitting()->runner()->result();
    const Mesh& tets = fitting()->runner()->input()->tet_mesh;
    const Vertices shape = shape_of(result);
    const Mesh template_surface = read_mesh(coarse_case_.toStdString() + "/template.obj");
    const Eigen::Index surface_vertices = template_surface.vertices.rows();

    for (const char* ext : {".stl", ".obj", ".ply", ".vtp", ".vtu", ".veg", ".node"}) {
      const QString path = output_dir + "/export/result" + ext;
      QDir().mkpath(output_dir + "/export");
      QVERIFY2(fitting()->exportResult(path), qPrintable(fitting()->lastError()));
      const Mesh mesh = read_mesh(path.toStdString());
      const bool is_tets = mesh.has_tets();
      QCOMPARE(is_tets, std::string(".vtu .veg .node").find(ext) != std::string::npos);
      // Float formats (STL, PLY) keep ~7 digits: 1e-5 mm on a 25 mm box.
      const double tolerance =
          std::string(".stl .ply").find(ext) != std::string::npos ? 1e-5 : 1e-9;
      const Eigen::Index expected = is_tets ? tets.vertices.rows() : surface_vertices;
      QVERIFY2(mesh.vertices.rows() == expected, qPrintable(QString("%1: %2 vertices, expected %3")
                                                                .arg(ext)
                                                                .arg(mesh.vertices.rows())
                                                                .arg(expected)));
      if (is_tets) QCOMPARE(mesh.tets, tets.tets);
      // STL numbers its vertices by first appearance in the triangles: compare as a set.
      double worst = 0.0;
      for (Eigen::Index v = 0; v < mesh.vertices.rows(); ++v) {
        const double d = std::string(ext) == ".stl"
                             ? (shape.topRows(surface_vertices).rowwise() - mesh.vertices.row(v))
                                   .rowwise()
                                   .norm()
                                   .minCoeff()
                             : (shape.row(v) - mesh.vertices.row(v)).norm();
        worst = std::max(worst, d);
      }
      QVERIFY2(worst <= tolerance, qPrintable(QString("%1: %2 mm off").arg(ext).arg(worst)));
    }
    const QString report_path = output_dir + "/export/report.json";
    QVERIFY(fitting()->exportReport(report_path));
    std::ifstream in(report_path.toStdString());
    const nlohmann::json report = nlohmann::json::parse(in);
    QCOMPARE(report["status"].get<std::string>(), std::string("finished"));
    QCOMPARE(report["errors"]["icp"]["count"].get<int>(), 40);
    QCOMPARE(report["iterations"].get<int>(), static_cast<int>(result.log.size()));
    QCOMPARE(report["settings"]["given"]["eta_stop"].get<double>(), 0.0);
    QCOMPARE(report["settings"]["used"]["eta_stop"].get<double>(), 0.0);

    QVERIFY(!fitting()->exportResult(output_dir + "/export/result.xyz"));
    QVERIFY2(fitting()->lastError().contains("result.xyz"), qPrintable(fitting()->lastError()));
    // Another case opened: nothing to export until it is fitted.
    QVERIFY(openCase(fine_case_));
    QVERIFY(!fitting()->exportResult(output_dir + "/export/not_fitted.obj"));
    QVERIFY(!QFile::exists(output_dir + "/export/not_fitted.obj"));
  }

  // A case naming a high-resolution surface (paper Fig. 12): the fit carries it along, and it
  // exports with its own triangles and UVs, where the fitted tets put its vertices.
  void carries_the_high_resolution_surface_and_exports_it() {
    const std::string folder = coarse_case_.toStdString();
    Mesh skin = test::box_surface(0.9 * kSize, Eigen::Vector3i(6, 3, 3));
    skin.vertices.rowwise() += (0.05 * kSize).transpose();
    skin.uvs = skin.vertices.leftCols(2) / 20.0;
    skin.uv_triangles = skin.triangles;
    write_mesh(folder + "/skin.obj", skin);
    std::ofstream(folder + "/with_skin.json")
        << R"({"template": "template.obj", "icp": "icp.csv", "attachments": "attachments.csv",)"
        << R"( "settings": {"eta_stop": 0, "max_iterations_per_stage": 10},)"
        << R"( "high_resolution_surface": "skin.obj"})";
    QVERIFY(openCase(coarse_case_ + "/with_skin.json"));
    QVERIFY(fitting()->job()->high_resolution);
    QSignalSpy finished(fitting()->runner(), &FitRunner::finished);
    QVERIFY(fitting()->runFit());
    QVERIFY(finished.wait(120000));
    auto* action = window_->findChild<QAction*>("export_high_resolution");
    QVERIFY(action && action->isEnabled());
    const QString path = output_dir + "/export/skin_result.obj";
    QVERIFY(fitting()->exportHighResolution(path));

    const Mesh carried = read_mesh(path.toStdString());
    QCOMPARE(carried.vertices.rows(), skin.vertices.rows());
    QVERIFY(carried.triangles == skin.triangles);
    QVERIFY(carried.has_uvs());
    QVERIFY((carried.uvs - skin.uvs).cwiseAbs().maxCoeff() <= 1e-6);
    const Vertices shape = shape_of(fitting()->runner()->result());
    const Mesh expected = deformed_surface(*fitting()->job()->high_resolution,
                                           fitting()->runner()->input()->tet_mesh, shape);
    const double off = (carried.vertices - expected.vertices).cwiseAbs().maxCoeff();
    QVERIFY2(off <= 1e-5, qPrintable(QString("%1 mm off").arg(off)));
    // Shown over the scan with the result.
    const int shown = fitting()->review()->carriedIndex();
    QVERIFY(shown >= 0);
    QCOMPARE(window_->scene()->meshName(shown), QString("skin.obj (high-resolution result)"));
    save(window_->grab().toImage(), "8_high_resolution_carried");
    // The fit moved it: stretched 1.25x along x like the box.
    const double length = carried.vertices.col(0).maxCoeff() - carried.vertices.col(0).minCoeff();
    QVERIFY2(length > 1.15 * 0.9 * kSize.x(), qPrintable(QString("%1 mm long").arg(length)));
    // A case without one has nothing to export.
    QVERIFY(openCase(coarse_case_));
    QCOMPARE(fitting()->review()->carriedIndex(), -1);
    QVERIFY(!fitting()->exportHighResolution(output_dir + "/export/none.obj"));
    QVERIFY2(fitting()->lastError().contains("high_resolution_surface"),
             qPrintable(fitting()->lastError()));
  }

  void the_apps_fit_equals_the_clis() {
    QVERIFY(openCase(coarse_case_));
    QSignalSpy finished(fitting()->runner(), &FitRunner::finished);
    QTest::mouseClick(fitting()->panel()->runButton(), Qt::LeftButton);
    QVERIFY(finished.wait(120000));
    const Vertices app = shape_of(fitting()->runner()->result());

    const QString out = output_dir + "/cli_out";
    QDir(out).removeRecursively();
    QProcess cli;
    cli.setProcessChannelMode(QProcess::MergedChannels);
    cli.start(QString::fromStdString(test::cli_executable().string()),
              {"fit", coarse_case_, "-o", out});
    QVERIFY(cli.waitForFinished(120000));
    QVERIFY2(cli.exitCode() == 0, cli.readAll().constData());
    const Mesh from_cli = read_mesh((out + "/result.vtu").toStdString());
    QCOMPARE(from_cli.vertices.rows(), app.rows());
    const double difference = (from_cli.vertices - app).cwiseAbs().maxCoeff();
    QVERIFY2(difference <= 1e-6, qPrintable(QString("%1 mm apart").arg(difference)));
    save(window_->grab().toImage(), "9_same_as_cli");
  }

 private:
  FittingUi* fitting() const { return window_->fitting(); }

  // Opens the case and waits for its template to load.
  bool openCase(const QString& path) {
    if (!fitting()->openFitCase(path)) return false;
    return QTest::qWaitFor([this] { return !fitting()->isLoading(); }, 120000) &&
           fitting()->job() != nullptr;
  }

  QString coarse_case_, fine_case_, fine_case_every_iteration_;
  std::unique_ptr<MainWindow> window_;
};

int main(int argc, char** argv) {
  QSurfaceFormat::setDefaultFormat(QVTKOpenGLNativeWidget::defaultFormat());
  qputenv("XDG_CONFIG_HOME", PLASTICFIT_TEST_OUTPUT "/gui_fitting/config");
  QApplication application(argc, argv);
  QApplication::setOrganizationName("PlasticFit-tests");
  GuiFittingTest test;
  return QTest::qExec(&test, argc, argv);
}

#include "test_gui_fitting.moc"
