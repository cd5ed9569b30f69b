// Marking then fitting in one window under Xvfb, without saving a case: ICP markers placed on
// a small sphere template in a synthetic scan, Fit > Run, the errors in the marker list, the
// result exported as a label map on the scan's grid; and the demo's ICP markers.
#include "app/gui/fitting/fit_panel.h"
#include "app/gui/fitting/fit_runner.h"
#include "app/gui/fitting/fit_settings_form.h"
#include "app/gui/fitting/fitting_ui.h"
#include "app/gui/main_window.h"
#include "app/gui/marking/marker_list_dock.h"
#include "app/gui/marking/marker_table_model.h"
#include "app/gui/marking/marking_workbench.h"
#include "app/gui/session/project_session.h"
#include "io/markers/marker_io.h"
#include "io/mesh/mesh_io.h"
#include "io/volume/volume_reader.h"
#include "io/volume/volume_writer.h"
#include "tests/support/test_surfaces.h"
#include "viewers/viewer_scene.h"

#include <QAction>
#include <QDir>
#include <QLabel>
#include <QLineEdit>
#include <QRegularExpression>
#include <QSurfaceFormat>
#include <QVTKOpenGLNativeWidget.h>
#include <QtTest>

using namespace pf;

namespace {

const QString output_dir = QStringLiteral(PLASTICFIT_TEST_OUTPUT "/gui_marked_fit");
constexpr double kRadius = 10.0;  // the template sphere's; the markers are on a larger one

}  // namespace

class GuiMarkedFitTest : public QObject {
  Q_OBJECT

 private slots:
  void initTestCase() {
    QDir(output_dir).removeRecursively();
    QDir().mkpath(output_dir);
    Volume scan;
    scan.size = {40, 40, 40};
    scan.voxels.assign(40 * 40 * 40, 100.0f);
    scan.voxel_to_lps.block<3, 1>(0, 3) = Eigen::Vector3d::Constant(-19.5);
    scan_path_ = output_dir + "/scan.nii.gz";
    write_volume(scan_path_.toStdString(), scan);
    template_path_ = output_dir + "/sphere.obj";
    write_mesh(template_path_.toStdString(), test::icosphere(2, kRadius));
  }

  void fitsTheMarkersPlacedAndExportsTheLabelMap() {
    MainWindow window;
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    QVERIFY(window.openVolume(scan_path_));
    QVERIFY(window.openMesh(template_path_));
    MarkerDocument* document = window.marking()->document();
    const int organ = document->organIndex("sphere.obj");
    QVERIFY(organ >= 0);
    // Twelve ICP markers 1.2x out along the icosahedron's vertex directions.
    const Mesh directions = test::icosphere(0, 1.0);
    for (Eigen::Index v = 0; v < directions.vertices.rows(); ++v)
      document->placeIcpMarker(organ, 1.2 * kRadius * directions.vertices.row(v).transpose());

    // Before the first run the panel names what Run fits, in words a user reads.
    FitPanel* panel = window.fitting()->panel();
    QCOMPARE(panel->jobText(),
             QString("sphere.obj: 12 ICP markers, 0 landmarks, 0 attachments ready to fit"));
    auto* marker_weight = panel->settingsForm()->findChild<QLineEdit*>("alpha");
    QVERIFY(marker_weight);
    QCOMPARE(marker_weight->placeholderText(), QString("auto, from the template's size"));
    for (const QLabel* label : panel->settingsForm()->findChildren<QLabel*>()) {
      QVERIFY2(!label->text().contains(QRegularExpression("\\b(alpha|beta|eta)\\b")),
               qPrintable(label->text()));
      QVERIFY2(!label->toolTip().isEmpty(), qPrintable(label->text() + " has no tooltip"));
    }

    auto* run = window.findChild<QAction*>("run_fit");
    QVERIFY(run && run->isEnabled());
    run->trigger();
    FitRunner* runner = window.fitting()->runner();
    QTRY_VERIFY_WITH_TIMEOUT(runner->hasResult() && !runner->isRunning(), 120000);
    // The loaded template resolves the weight the run derived.
    const QString resolved = marker_weight->placeholderText();
    QVERIFY2(resolved.startsWith("auto: ") && resolved.mid(6).toDouble() > 0, qPrintable(resolved));

    const FitResult& result = runner->result();
    QCOMPARE(result.after.icp.size(), std::size_t{12});
    QVERIFY(result.after.mean(result.after.icp) < 0.5 * result.before.mean(result.before.icp));
    MarkerTableModel* model = window.marking()->dock()->model(MarkerKind::icp);
    QCOMPARE(model->rowCount(), 12);
    for (int row = 0; row < 12; ++row)
      QVERIFY(model->data(model->index(row, MarkerTableModel::Error), Qt::DisplayRole).isValid());
    for (const MarkerRecord& m : document->markers(organ, MarkerKind::icp)) QVERIFY(m.hasError());
    // The fit's template and result overlays are shown, not offered as organs to mark.
    QCOMPARE(document->organCount(), 1);
    QImage(window.grab().toImage()).save(output_dir + "/after_fit.png");

    auto* label_map = window.findChild<QAction*>("export_label_map");
    QVERIFY(label_map && label_map->isEnabled());
    const QString path = output_dir + "/result_label.nii.gz";
    QVERIFY(window.fitting()->exportLabelMap(path));
    const Volume labels = read_volume(path.toStdString());
    QVERIFY(labels.size == (std::array<int, 3>{40, 40, 40}));
    QVERIFY(labels.voxel_to_lps.isApprox(window.scene()->volume()->voxel_to_lps, 1e-5));
    QVERIFY(labels.at(20, 20, 20) > 0);  // the centre
    QVERIFY(labels.at(31, 20, 20) > 0);  // 11.5 mm out: inside the fitted (larger) sphere
    QCOMPARE(labels.at(0, 0, 0), 0.0f);  // a corner
  }

  void aFitCaseOpensForMarkingAndFitting() {
    const QString folder = output_dir + "/case";
    const std::vector<MarkerPoint> icp = writeCase(folder, 1.1);

    MainWindow window;
    QVERIFY(window.openFitCase(folder));
    MarkerDocument* document = window.marking()->document();
    const int organ = document->organIndex("case");  // named after its folder
    QVERIFY(organ >= 0);
    QCOMPARE(document->markers(organ, MarkerKind::icp).size(), icp.size());
    QTRY_VERIFY_WITH_TIMEOUT(window.fitting()->job(), 60000);  // the template loads meanwhile
    QCOMPARE(window.fitting()->job()->input->icp_targets.size(), icp.size());
    // Run takes the markers as they are now: one removed before running.
    document->removeMarkers({document->markers(organ, MarkerKind::icp).front().id});
    QVERIFY(window.fitting()->runFit());
    FitRunner* runner = window.fitting()->runner();
    QTRY_VERIFY_WITH_TIMEOUT(runner->hasResult() && !runner->isRunning(), 120000);
    QCOMPARE(runner->input()->icp_targets.size(), icp.size() - 1);
    for (const MarkerRecord& m : document->markers(organ, MarkerKind::icp)) QVERIFY(m.hasError());
  }

  // Both cases' templates are called template.obj: they are still two organs, each with its
  // own markers, also once saved as a project and reopened.
  void twoFitCasesWithOneTemplateNameAreTwoOrgans() {
    const std::vector<MarkerPoint> left = writeCase(output_dir + "/two/left_kidney", 1.1);
    const std::vector<MarkerPoint> right = writeCase(output_dir + "/two/right_kidney", 1.3);
    writeCase(output_dir + "/two/again/left_kidney", 1.2);
    const std::vector<std::pair<QString, std::size_t>> expected = {
        {"left_kidney", left.size()}, {"right_kidney", right.size()}, {"left_kidney (2)", 12}};
    const QString project = output_dir + "/two/kidneys.plasticfit";
    {
      MainWindow window;
      for (const char* folder : {"/two/left_kidney", "/two/right_kidney", "/two/again/left_kidney"})
        QVERIFY(window.openFitCase(output_dir + folder));
      expectOrgans(window, expected);
      const MarkerDocument* document = window.marking()->document();
      QVERIFY(
          document->markers(document->organIndex("right_kidney"), MarkerKind::icp)[0].position ==
          right[0].position);
      QVERIFY(window.session()->saveProject(project));
      window.session()->endSession();
    }
    MainWindow reopened;
    QVERIFY(reopened.session()->openProject(project));
    expectOrgans(reopened, expected);
    const MarkerDocument* document = reopened.marking()->document();
    QVERIFY(document->markers(document->organIndex("right_kidney"), MarkerKind::icp)[0].position ==
            right[0].position);
    QCOMPARE(reopened.marking()->meshFile("left_kidney (2)"),
             QFileInfo(output_dir + "/two/again/left_kidney/template.obj").absoluteFilePath());
    reopened.session()->endSession();
  }

  void demoHasTheBrainIcpMarkers() {
    MainWindow window;
    QVERIFY(window.openDemo());
    MarkerDocument* document = window.marking()->document();
    const int organ = document->organIndex("brain_template.obj");
    QVERIFY(organ >= 0);
    QCOMPARE(document->markers(organ, MarkerKind::icp).size(), std::size_t{300});
    QVERIFY(window.findChild<QAction*>("run_fit")->isEnabled());
  }

 private:
  // A fit case folder: template.obj (the sphere) and twelve ICP markers `scale` x its radius out.
  static std::vector<MarkerPoint> writeCase(const QString& folder, double scale) {
    QDir().mkpath(folder);
    write_mesh((folder + "/template.obj").toStdString(), test::icosphere(2, kRadius));
    std::vector<MarkerPoint> icp;
    const Mesh directions = test::icosphere(0, 1.0);
    for (Eigen::Index v = 0; v < directions.vertices.rows(); ++v)
      icp.push_back(
          {"p" + std::to_string(v), scale * kRadius * directions.vertices.row(v).transpose()});
    write_point_csv((folder + "/icp.csv").toStdString(), icp);
    return icp;
  }

  // The window's organs, in order, by name with their number of ICP markers, each on a mesh of
  // its own.
  static void expectOrgans(MainWindow& window,
                           const std::vector<std::pair<QString, std::size_t>>& expected) {
    const MarkerDocument* document = window.marking()->document();
    QCOMPARE(document->organCount(), static_cast<int>(expected.size()));
    for (std::size_t o = 0; o < expected.size(); ++o) {
      QCOMPARE(document->organName(static_cast<int>(o)), expected[o].first);
      QCOMPARE(document->markers(static_cast<int>(o), MarkerKind::icp).size(), expected[o].second);
      int meshes = 0;
      for (int m = 0; m < window.scene()->meshCount(); ++m)
        meshes += window.scene()->meshName(m) == expected[o].first;
      QCOMPARE(meshes, 1);
    }
  }

  QString scan_path_, template_path_;
};

int main(int argc, char** argv) {
  QSurfaceFormat::setDefaultFormat(QVTKOpenGLNativeWidget::defaultFormat());
  // Recent files and the autosave journal stay inside the test output.
  qputenv("XDG_CONFIG_HOME", PLASTICFIT_TEST_OUTPUT "/gui_marked_fit_config");
  qputenv("XDG_DATA_HOME", PLASTICFIT_TEST_OUTPUT "/gui_marked_fit_data");
  QApplication app(argc, argv);
  QApplication::setOrganizationName("PlasticFit-tests");
  GuiMarkedFitTest test;
  return QTest::qExec(&test, argc, argv);
}

#include "test_gui_marked_fit.moc"
