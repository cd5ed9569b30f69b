// GUI tests of the scan viewer under Xvfb: the views render the scan and the template contours,
// a click links the views at the clicked LPS point, keys scroll by one voxel, bad files give a
// message naming the file, and the demo case opens.
#include "app/gui/command_line.h"
#include "app/gui/demo_files.h"
#include "app/gui/main_window.h"
#include "app/gui/window_layout.h"
#include "io/mesh/mesh_io.h"
#include "tests/gui/gui_test_scene.h"
#include "viewers/four_up_view.h"
#include "viewers/mesh_to_vtk.h"
#include "viewers/slice_view.h"
#include "viewers/viewer_scene.h"
#include "viewers/volume_view_3d.h"
#include "viewers/window_level.h"

#include <QApplication>
#include <QDir>
#include <QDockWidget>
#include <QAction>
#include <QFile>
#include <QFileDialog>
#include <QFileInfo>
#include <QLineEdit>
#include <QMenuBar>
#include <QMessageBox>
#include <QMimeData>
#include <QScreen>
#include <QSettings>
#include <QSurfaceFormat>
#include <QTimer>
#include <QVTKOpenGLNativeWidget.h>
#include <QWheelEvent>
#include <vtkPolyData.h>
#include <QtTest>

#include <functional>
#include <memory>
#include <utility>

using namespace pf;

namespace {

const QString output_dir = QStringLiteral(PLASTICFIT_TEST_OUTPUT "/gui");

void show_and_settle(QWidget& window) {
  window.show();
  QVERIFY(QTest::qWaitForWindowExposed(&window));
  QTest::qWait(300);
}

void check_view_shows_scan_and_contour(SliceView* view, const QColor& contour,
                                       const QString& name) {
  const QImage image = view->renderedImage();
  QVERIFY2(!image.isNull(), qPrintable(name));
  image.save(output_dir + "/" + name + ".png");
  const test::ImageContent content = test::image_content(image);
  QVERIFY2(
      content.lit_fraction > 0.2,
      qPrintable(QString("%1: only %2 of the pixels are lit").arg(name).arg(content.lit_fraction)));
  QVERIFY2(content.grey_levels > 20,
           qPrintable(QString("%1: only %2 grey levels").arg(name).arg(content.grey_levels)));
  const int contour_pixels = test::pixels_of_color(image, contour);
  QVERIFY2(
      contour_pixels > 30,
      qPrintable(QString("%1: %2 pixels of the contour colour").arg(name).arg(contour_pixels)));
}

}  // namespace

class GuiViewerTest : public QObject {
  Q_OBJECT

 private slots:
  void initTestCase() { QDir().mkpath(output_dir); }

  void init() {
    window_ = std::make_unique<MainWindow>();
    window_->resize(1200, 900);
  }
  void cleanup() { window_.reset(); }

  void slice_views_render_the_scan_and_the_contour() {
    show_and_settle(*window_);
    auto volume = std::make_shared<Volume>(test::synthetic_lsa_volume());
    window_->scene()->setVolume(volume);
    window_->scene()->addMesh(test::sphere_mesh(window_->scene()->cursor(), 12.0), "sphere");
    QTest::qWait(100);
    const QColor contour = window_->scene()->meshColor(0);
    for (SliceOrientation orientation : all_slice_orientations)
      check_view_shows_scan_and_contour(
          window_->views()->sliceView(orientation), contour,
          QString("synthetic_") + slice_orientation_name(orientation));
    const QImage image_3d = window_->views()->view3D()->renderedImage();
    image_3d.save(output_dir + "/synthetic_3d.png");
    QVERIFY(test::image_content(image_3d).grey_levels > 20);
    QVERIFY(window_->grab().save(output_dir + "/synthetic_window.png"));
  }

  void click_in_axial_moves_coronal_and_sagittal_to_the_point() {
    show_and_settle(*window_);
    window_->scene()->setVolume(std::make_shared<Volume>(test::synthetic_lsa_volume()));
    QTest::qWait(100);
    SliceView* axial = window_->views()->sliceView(SliceOrientation::Axial);
    SliceView* coronal = window_->views()->sliceView(SliceOrientation::Coronal);
    SliceView* sagittal = window_->views()->sliceView(SliceOrientation::Sagittal);
    const Eigen::Vector3d before = window_->scene()->cursor();
    // 9 mm to the patient's left and 6 mm anterior of the cursor, on the axial slice.
    const Eigen::Vector3d target = before + Eigen::Vector3d(9.0, -6.0, 0.0);
    const QPoint position = axial->positionOfLps(target);
    // On screen, left is right and anterior is up.
    const QPoint centre = axial->positionOfLps(before);
    QVERIFY(position.x() > centre.x());
    QVERIFY(position.y() < centre.y());

    QTest::mouseClick(axial->renderArea(), Qt::LeftButton, Qt::NoModifier, position);
    // The point the click meant, from the camera: parallel projection centred on the focal
    // point, right = +x, up = -y, one pixel = millimetresPerPixel().
    const double mm = axial->millimetresPerPixel();
    const QWidget* area = axial->renderArea();
    const Eigen::Vector3d expected =
        axial->viewCentre() + Eigen::Vector3d(1, 0, 0) * (position.x() - area->width() / 2.0) * mm +
        Eigen::Vector3d(0, -1, 0) * (area->height() / 2.0 - position.y()) * mm;
    const Eigen::Vector3d cursor = window_->scene()->cursor();
    QVERIFY2((cursor.head<2>() - expected.head<2>()).norm() < 1.5 * mm,
             qPrintable(QString("cursor %1 mm from the clicked point")
                            .arg((cursor.head<2>() - expected.head<2>()).norm())));
    QVERIFY2((cursor - axial->lpsAtPosition(position)).norm() < 1e-6, "display-to-world differs");
    QVERIFY2((cursor - target).norm() < 1.5 * mm, "the click landed more than a pixel off");
    QCOMPARE(cursor.z(), before.z());  // the axial slice itself stays
    // The other views' slices pass through the clicked point: coronal at A = -y, sagittal at
    // R = -x (mm).
    QVERIFY(std::abs(coronal->slicePosition() - (-expected.y())) < 1.5 * mm);
    QVERIFY(std::abs(sagittal->slicePosition() - (-expected.x())) < 1.5 * mm);
    QVERIFY(std::abs(coronal->slicePosition() - (-cursor.y())) < 1e-9);
    QVERIFY(std::abs(sagittal->slicePosition() - (-cursor.x())) < 1e-9);
    // The status bar shows the clicked point and the intensity there.
    const QString expected_text = QString("LPS (%1, %2, %3) mm   intensity ")
                                      .arg(cursor.x(), 0, 'f', 1)
                                      .arg(cursor.y(), 0, 'f', 1)
                                      .arg(cursor.z(), 0, 'f', 1);
    QVERIFY2(window_->positionText().startsWith(expected_text),
             qPrintable(window_->positionText()));
    float intensity = 0;
    QVERIFY(window_->scene()->intensityAt(cursor, &intensity));
    QVERIFY(window_->positionText().endsWith(QString::number(intensity, 'g', 5)));
  }

  void slice_titles_show_the_status_bar_coordinates() {
    show_and_settle(*window_);
    window_->scene()->setVolume(std::make_shared<Volume>(test::synthetic_lsa_volume()));
    QTest::qWait(100);
    SliceView* axial = window_->views()->sliceView(SliceOrientation::Axial);
    // Off every midline, so that a flipped sign shows.
    const Eigen::Vector3d target = window_->scene()->cursor() + Eigen::Vector3d(9.0, -6.0, 0.0);
    QTest::mouseClick(axial->renderArea(), Qt::LeftButton, Qt::NoModifier,
                      axial->positionOfLps(target));
    const QString status = window_->positionText();
    const QStringList lps =
        status.mid(status.indexOf('(') + 1, status.indexOf(')') - status.indexOf('(') - 1)
            .split(", ");
    QCOMPARE(lps.size(), 3);
    QVERIFY2(std::abs(lps[0].toDouble()) > 1.0 && std::abs(lps[1].toDouble()) > 1.0,
             qPrintable(status));
    const std::pair<SliceOrientation, QString> expected[] = {
        {SliceOrientation::Axial, "Axial  LPS z = " + lps[2] + " mm"},
        {SliceOrientation::Coronal, "Coronal  LPS y = " + lps[1] + " mm"},
        {SliceOrientation::Sagittal, "Sagittal  LPS x = " + lps[0] + " mm"}};
    for (const auto& [orientation, title] : expected)
      QCOMPARE(window_->views()->sliceView(orientation)->title(), title);
  }

  void mr_presets_are_percentile_windows_and_the_status_bar_shows_window_level() {
    show_and_settle(*window_);
    QCOMPARE(window_->windowLevelText(), QString());
    const auto volume = std::make_shared<Volume>(test::synthetic_lsa_volume());
    window_->scene()->setVolume(volume);
    QCOMPARE(window_->windowLevelText(),
             QString::fromStdString(window_level_text(percentile_window_level(*volume))));
    QAction* tight = nullptr;
    for (QAction* action : window_->menuBar()->findChildren<QAction*>())
      if (action->text() == "MR tight (5-95 %)") tight = action;
    QVERIFY2(tight, "no MR preset in View > Window/level");
    tight->trigger();
    const WindowLevel expected = percentile_window_level(*volume, 5.0, 95.0);
    QCOMPARE(window_->scene()->windowLevel().window, expected.window);
    QCOMPARE(window_->scene()->windowLevel().level, expected.level);
    QVERIFY(expected.window < percentile_window_level(*volume).window);
    QCOMPARE(window_->windowLevelText(), QString::fromStdString(window_level_text(expected)));
  }

  void first_window_fits_the_screen_and_the_layout_is_remembered() {
    QSettings().remove("main_window");
    // A 1000-pixel-high screen less a 40-pixel panel: the window and its title bar fit.
    QCOMPARE(default_window_size(QSize(1920, 960)), QSize(1400, 880));
    QCOMPARE(default_window_size(QSize(1366, 728)), QSize(1326, 648));
    const QSize available = QGuiApplication::primaryScreen()->availableGeometry().size();
    {
      MainWindow first;
      QCOMPARE(first.size(), default_window_size(available));
      first.resize(1100, 700);
      show_and_settle(first);
      auto* markers = first.findChild<QDockWidget*>("markers_dock");
      QVERIFY(markers);
      first.addDockWidget(Qt::LeftDockWidgetArea, markers);
      QVERIFY(first.close());
    }
    MainWindow second;
    show_and_settle(second);
    QCOMPARE(second.size(), QSize(1100, 700));
    QCOMPARE(second.dockWidgetArea(second.findChild<QDockWidget*>("markers_dock")),
             Qt::LeftDockWidgetArea);
    QSettings().remove("main_window");
  }

  void file_dialogs_start_in_the_folder_last_chosen() {
    QSettings().remove("dialogs");
    const QString folder = output_dir + "/dialogs";
    QDir().mkpath(folder);
    const QString mesh = folder + "/sphere.obj";
    write_mesh(mesh.toStdString(), test::sphere_mesh(Eigen::Vector3d::Zero(), 10.0));
    // Runs `answer` on the next file dialog the app opens (they run modally).
    const auto on_next_dialog = [](std::function<void(QFileDialog*)> answer) {
      auto* poll = new QTimer;
      QObject::connect(poll, &QTimer::timeout, poll, [poll, answer] {
        if (auto* dialog = qobject_cast<QFileDialog*>(QApplication::activeModalWidget())) {
          poll->stop();
          poll->deleteLater();
          answer(dialog);
        }
      });
      poll->start(50);
    };
    const auto menu_action = [this](const QString& text) {
      for (QAction* action : window_->menuBar()->findChildren<QAction*>())
        if (action->text() == text) return action;
      return static_cast<QAction*>(nullptr);
    };
    QAction* open_mesh = menu_action("Open &mesh...");
    QAction* open_scan = menu_action("Open &scan...");
    QVERIFY(open_mesh && open_scan);

    QString first_start;
    on_next_dialog([&](QFileDialog* dialog) {
      first_start = dialog->directory().absolutePath();
      // Typed as a user would: selectFile() waits for the folder to be listed.
      auto* name = dialog->findChild<QLineEdit*>("fileNameEdit");
      if (!name) return dialog->reject();  // then no mesh opens and the test fails below
      name->setText(mesh);
      static_cast<QDialog*>(dialog)->accept();  // QFileDialog::accept, which is protected
    });
    open_mesh->trigger();
    QCOMPARE(window_->scene()->meshCount(), 1);
    QCOMPARE(first_start, QDir::homePath());

    QString second_start;
    on_next_dialog([&](QFileDialog* dialog) {
      second_start = dialog->directory().absolutePath();
      dialog->reject();
    });
    open_scan->trigger();
    QCOMPARE(second_start, QFileInfo(folder).absoluteFilePath());
    QSettings().remove("dialogs");
  }

  void keys_and_wheel_scroll_by_one_voxel_spacing() {
    show_and_settle(*window_);
    window_->scene()->setVolume(std::make_shared<Volume>(test::synthetic_lsa_volume()));
    SliceView* axial = window_->views()->sliceView(SliceOrientation::Axial);
    SliceView* coronal = window_->views()->sliceView(SliceOrientation::Coronal);
    QCOMPARE(axial->sliceStep(), 1.2);    // j (superior) spacing
    QCOMPARE(coronal->sliceStep(), 2.0);  // k (anterior) spacing
    axial->renderArea()->setFocus();
    const double start = axial->slicePosition();
    QTest::keyClick(axial->renderArea(), Qt::Key_Up);
    QVERIFY(std::abs(axial->slicePosition() - (start + 1.2)) < 1e-9);
    QVERIFY(std::abs(window_->scene()->cursor().z() - (start + 1.2)) < 1e-9);  // superior = +z
    QTest::keyClick(axial->renderArea(), Qt::Key_PageDown);
    QTest::keyClick(axial->renderArea(), Qt::Key_Down);
    QVERIFY(std::abs(axial->slicePosition() - (start - 1.2)) < 1e-9);

    const double coronal_start = coronal->slicePosition();
    const QPoint inside(coronal->renderArea()->width() / 2, coronal->renderArea()->height() / 2);
    QWheelEvent wheel(inside, coronal->renderArea()->mapToGlobal(inside), QPoint(), QPoint(0, 120),
                      Qt::NoButton, Qt::NoModifier, Qt::NoScrollPhase, false);
    QApplication::sendEvent(coronal->renderArea(), &wheel);
    QVERIFY(std::abs(coronal->slicePosition() - (coronal_start + 2.0)) < 1e-9);
  }

  void shift_drag_sets_window_level_and_reset_undoes_zoom() {
    show_and_settle(*window_);
    window_->scene()->setVolume(std::make_shared<Volume>(test::synthetic_lsa_volume()));
    SliceView* sagittal = window_->views()->sliceView(SliceOrientation::Sagittal);
    QWidget* area = sagittal->renderArea();
    const WindowLevel before = window_->scene()->windowLevel();
    const Eigen::Vector3d cursor = window_->scene()->cursor();
    const QPoint start(area->width() / 2, area->height() / 2), end = start + QPoint(100, -50);
    const auto send = [area](QEvent::Type type, const QPoint& at, Qt::MouseButton button,
                             Qt::MouseButtons buttons) {
      QMouseEvent event(type, at, area->mapToGlobal(at), button, buttons, Qt::ShiftModifier);
      QApplication::sendEvent(area, &event);
    };
    send(QEvent::MouseButtonPress, start, Qt::LeftButton, Qt::LeftButton);
    send(QEvent::MouseMove, end, Qt::NoButton, Qt::LeftButton);
    send(QEvent::MouseButtonRelease, end, Qt::LeftButton, Qt::NoButton);
    const WindowLevel after = window_->scene()->windowLevel();
    QVERIFY(after.window > before.window);                          // dragged right: wider
    QVERIFY(after.level < before.level);                            // dragged up: brighter
    QVERIFY((window_->scene()->cursor() - cursor).norm() < 1e-12);  // Shift-drag is not a click
    QCOMPARE(window_->windowLevelText(), QString::fromStdString(window_level_text(after)));

    const double mm = sagittal->millimetresPerPixel();
    sagittal->zoomBy(2.0);
    QVERIFY(std::abs(sagittal->millimetresPerPixel() - mm / 2) < 1e-9);
    area->setFocus();
    QTest::keyClick(area, Qt::Key_R);
    QVERIFY(std::abs(sagittal->millimetresPerPixel() - mm) < 1e-9);
  }

  void broken_files_show_a_message_naming_the_file() {
    show_and_settle(*window_);
    const QString broken_scan = output_dir + "/broken.nii.gz";
    const QString broken_mesh = output_dir + "/broken.obj";
    for (const QString& path : {broken_scan, broken_mesh}) {
      QFile file(path);
      QVERIFY(file.open(QIODevice::WriteOnly));
      file.write("this is not a valid file\nv 1 2\nf 1 2 9\n");
    }
    QVERIFY(!window_->openVolume(broken_scan));
    QVERIFY(!window_->openMesh(broken_mesh));
    QVERIFY(!window_->openVolume(output_dir + "/missing.nii"));
    const QList<QMessageBox*> boxes = window_->findChildren<QMessageBox*>();
    QCOMPARE(boxes.size(), 3);
    QVERIFY(boxes[0]->text().contains(broken_scan));
    QVERIFY(boxes[1]->text().contains(broken_mesh));
    QVERIFY(window_->messages().last().contains("missing.nii"));
    QVERIFY(window_->scene()->volume() == nullptr);
  }

  void dropped_mesh_file_opens_as_template() {
    show_and_settle(*window_);
    window_->scene()->setVolume(std::make_shared<Volume>(test::synthetic_lsa_volume()));
    const QString path = output_dir + "/dropped_sphere.obj";
    write_mesh(path.toStdString(), test::sphere_mesh(window_->scene()->cursor(), 10.0));
    QMimeData data;
    data.setUrls({QUrl::fromLocalFile(path)});
    const QPoint centre(window_->width() / 2, window_->height() / 2);
    QDragEnterEvent enter(centre, Qt::CopyAction, &data, Qt::LeftButton, Qt::NoModifier);
    QApplication::sendEvent(window_.get(), &enter);
    QVERIFY(enter.isAccepted());
    QDropEvent drop(centre, Qt::CopyAction, &data, Qt::LeftButton, Qt::NoModifier);
    QApplication::sendEvent(window_.get(), &drop);
    QCOMPARE(window_->scene()->meshCount(), 1);
    QCOMPARE(window_->scene()->meshName(0), QString("dropped_sphere.obj"));
  }

  void demo_is_looked_up_installed_first_unless_in_the_build_tree() {
    const QStringList installed = demo_folder_candidates("/opt/plasticfit/bin");
    QVERIFY(installed.size() >= 2);
    QCOMPARE(installed.front(), QString("/opt/plasticfit/share/plasticfit/demo"));
    QCOMPARE(installed.back(), QString(PLASTICFIT_SOURCE_DIR "/resources/demo"));
    const QStringList in_build = demo_folder_candidates(QCoreApplication::applicationDirPath());
    QCOMPARE(in_build.front(), QString(PLASTICFIT_SOURCE_DIR "/resources/demo"));
  }

  void tet_mesh_without_triangles_shows_its_boundary() {
    Mesh mesh;
    mesh.vertices.resize(5, 3);
    mesh.vertices << 0, 0, 0, 10, 0, 0, 0, 10, 0, 0, 0, 10, 10, 10, 10;
    mesh.tets.resize(2, 4);
    mesh.tets << 0, 1, 2, 3, 1, 2, 3, 4;  // two tets sharing the face (1, 2, 3)
    const auto surface = surface_polydata(mesh);
    QCOMPARE(surface->GetNumberOfPolys(), vtkIdType(6));
    QCOMPARE(surface->GetNumberOfPoints(), vtkIdType(5));
  }

  void command_line_sorts_scan_and_meshes() {
    const GuiArguments ok =
        parse_gui_arguments({"plasticfit", "--demo", "head.nii.gz", "a.obj", "b.stl"});
    QVERIFY(ok.demo);
    QCOMPARE(ok.volume, QString("head.nii.gz"));
    QCOMPARE(ok.meshes, QStringList({"a.obj", "b.stl"}));
    QVERIFY(ok.error.isEmpty());
    const GuiArguments bad = parse_gui_arguments({"plasticfit", "notes.txt"});
    QVERIFY(bad.error.contains("notes.txt"));
  }

  void demo_opens_with_scan_and_template() {
    const QString demo = QStringLiteral(PLASTICFIT_SOURCE_DIR "/resources/demo");
    if (!QFile::exists(demo + "/scan.nii.gz") || !QFile::exists(demo + "/brain_template.obj"))
      QSKIP(
          "resources/demo/scan.nii.gz or brain_template.obj is not there yet (the lead adds "
          "the demo case)");
    show_and_settle(*window_);
    QVERIFY(window_->openDemo());
    QTest::qWait(300);
    const Volume* volume = window_->scene()->volume();
    QVERIFY(volume != nullptr);
    QCOMPARE(volume->size[0], 128);
    QCOMPARE(volume->size[1], 128);
    QCOMPARE(volume->size[2], 62);
    QCOMPARE(window_->scene()->meshCount(), 1);
    const QColor contour = window_->scene()->meshColor(0);
    for (SliceOrientation orientation : all_slice_orientations)
      check_view_shows_scan_and_contour(window_->views()->sliceView(orientation), contour,
                                        QString("demo_") + slice_orientation_name(orientation));
    window_->views()->view3D()->renderedImage();
    QVERIFY(window_->grab().save(output_dir + "/demo_window.png"));
  }

 private:
  std::unique_ptr<MainWindow> window_;
};

int main(int argc, char** argv) {
  QSurfaceFormat::setDefaultFormat(QVTKOpenGLNativeWidget::defaultFormat());
  // Keep the recent-files list of the tests out of the user's settings.
  qputenv("XDG_CONFIG_HOME", PLASTICFIT_TEST_OUTPUT "/gui/config");
  qputenv("XDG_DATA_HOME", PLASTICFIT_TEST_OUTPUT "/gui/data");  // autosave journals
  QApplication application(argc, argv);
  QApplication::setOrganizationName("PlasticFit-tests");
  GuiViewerTest test;
  return QTest::qExec(&test, argc, argv);
}

#include "test_gui_viewers.moc"
