// GUI tests of marking under Xvfb, driven as a person would: simulated mouse clicks at the
// screen positions of known LPS points on the demo case, then checks of the markers in mm.
// Screenshots of every step go to PLASTICFIT_TEST_OUTPUT/gui_marking.
#include "app/gui/demo_files.h"
#include "app/gui/main_window.h"
#include "app/gui/marking/marker_display.h"
#include "app/gui/marking/marker_document.h"
#include "app/gui/marking/marker_list_dock.h"
#include "app/gui/marking/marker_table_model.h"
#include "app/gui/marking/marking_tools.h"
#include "app/gui/marking/marking_workbench.h"
#include "app/gui/session/project_session.h"
#include "app/gui/session/simulated_mouse.h"
#include "io/project/journal.h"
#include "io/fit_case/fit_case.h"
#include "io/markers/marker_io.h"
#include "io/mesh/mesh_io.h"
#include "tests/gui/gui_test_scene.h"
#include "viewers/four_up_view.h"
#include "viewers/slice_view.h"
#include "viewers/surface_picker.h"
#include "viewers/viewer_scene.h"
#include "viewers/volume_view_3d.h"

#include <QApplication>
#include <QDir>
#include <QFile>
#include <QMessageBox>
#include <QProcess>
#include <QPushButton>
#include <QTimer>
#include <QSortFilterProxyModel>
#include <QSurfaceFormat>
#include <QTableView>
#include <QUndoStack>
#include <QVTKOpenGLNativeWidget.h>
#include <QtTest>

#include <algorithm>
#include <initializer_list>
#include <memory>
#include <set>

using namespace pf;

namespace {

const QString output_dir = QStringLiteral(PLASTICFIT_TEST_OUTPUT "/gui_marking");

QString fresh_dir(const QString& name) {
  QDir dir(output_dir + "/" + name);
  dir.removeRecursively();
  QDir().mkpath(dir.path());
  return dir.path();
}

QString describe(const Eigen::Vector3d& p) {
  return QString("(%1, %2, %3)").arg(p.x(), 0, 'f', 3).arg(p.y(), 0, 'f', 3).arg(p.z(), 0, 'f', 3);
}

#define EXPECT_NEAR_MM(actual, expected, tolerance)                    \
  QVERIFY2(((actual) - (expected)).norm() <= (tolerance),              \
           qPrintable(QString("%1 is %2 mm from %3 (tolerance %4 mm)") \
                          .arg(describe(actual))                       \
                          .arg(((actual) - (expected)).norm())         \
                          .arg(describe(expected))                     \
                          .arg(tolerance)))

}  // namespace

class GuiMarkingTest : public QObject {
  Q_OBJECT

 private slots:
  void initTestCase() {
    QDir().mkpath(output_dir);
    demo_ = find_demo_files(QCoreApplication::applicationDirPath());
    if (demo_.scan.isEmpty()) QSKIP("the demo case is not there");
    template_ = read_mesh(demo_.mesh.toStdString());
  }

  void init() {
    step_ = 0;
    window_ = openDemoWindow();
  }
  void cleanup() {
    // The tests' windows end without the "unsaved changes" question.
    if (window_) window_->session()->endSession();
    window_.reset();
  }

  void scripted_marking_session() {
    step_ = 0;
    shot("demo_opened");
    const int organ = tools()->activeOrgan();
    QCOMPARE(document()->organName(organ), QString("brain_template.obj"));

    // Three landmark pairs: two on the template's contour in a slice, one on the template in
    // 3D; each followed by its point in the scan.
    tools()->setTool(MarkingTool::Landmark);
    const Eigen::Vector3d left = extremeVertex(Eigen::Vector3d(1, 0, 0));
    const Eigen::Vector3d front = extremeVertex(Eigen::Vector3d(0, -1, 0));
    std::vector<PlacedPair> planned;
    planned.push_back(placeLandmarkIn3D(SliceOrientation::Coronal, {8, 0, -7}));
    shot("landmark1");
    planned.push_back(placeLandmarkOnContour(SliceOrientation::Axial, left, {9, 7, 0}));
    shot("landmark2");
    planned.push_back(placeLandmarkOnContour(SliceOrientation::Sagittal, front, {0, 8, 7}));
    shot("landmark3");
    const auto& landmarks = document()->markers(organ, MarkerKind::landmark);
    QCOMPARE(landmarks.size(), std::size_t(3));

    // Ten ICP markers on the template's boundary, in all three slice views.
    tools()->setTool(MarkingTool::Icp);
    std::vector<int> order(template_.vertices.rows());
    for (std::size_t k = 0; k < order.size(); ++k) order[k] = static_cast<int>(k);
    std::sort(order.begin(), order.end(),
              [this](int a, int b) { return template_.vertices(a, 2) < template_.vertices(b, 2); });
    std::vector<Eigen::Vector3d> icp_expected;
    for (int k = 0; k < 10; ++k) {
      const Eigen::Vector3d v =
          template_.vertices.row(order[(2 * k + 1) * order.size() / 20]).transpose();
      SliceView* view = slice(all_slice_orientations[k % 3]);
      scene()->setCursor(v);  // scroll to the vertex's slice
      const QPoint at = view->positionOfLps(v);
      left_click(view->renderArea(), at);
      const auto& icp = document()->markers(organ, MarkerKind::icp);
      QCOMPARE(icp.size(), std::size_t(k + 1));
      QVERIFY2((icp.back().position - view->lpsAtPosition(at)).norm() < 1e-9,
               "an ICP marker is not where the click was");
      EXPECT_NEAR_MM(icp.back().position, v, pixel(view));
      icp_expected.push_back(icp.back().position);
    }
    shot("ten_icp_markers");

    // Move one by dragging it in the axial view; undo and redo with the keyboard.
    const MarkerId moved = document()->markers(organ, MarkerKind::icp)[4].id;
    const Eigen::Vector3d before = document()->marker(moved)->position;
    scene()->setCursor(before);
    SliceView* axial = slice(SliceOrientation::Axial);
    const QPoint from = axial->positionOfLps(before), to = from + QPoint(24, -16);
    left_drag(axial->renderArea(), straight_path(from, to, 6));
    const Eigen::Vector3d after = axial->lpsAtPosition(to);
    EXPECT_NEAR_MM(document()->marker(moved)->position, after, 1e-9);
    QVERIFY((after - before).norm() > 5 * pixel(axial));
    shot("icp_marker_moved");
    QCOMPARE(document()->undoStack()->undoText(), QString("Move I5"));
    window_->activateWindow();
    QVERIFY(QTest::qWaitForWindowActive(window_.get()));
    QTest::keyClick(window_.get(), Qt::Key_Z, Qt::ControlModifier);
    EXPECT_NEAR_MM(document()->marker(moved)->position, before, 0.0);
    shot("move_undone");
    QTest::keyClick(window_.get(), Qt::Key_Z, Qt::ControlModifier | Qt::ShiftModifier);
    EXPECT_NEAR_MM(document()->marker(moved)->position, after, 0.0);
    shot("move_redone");
    icp_expected[4] = after;

    // Save, reopen and compare.
    const MarkerSet saved = document()->markerSet(organ);
    QCOMPARE(saved.landmarks.size(), std::size_t(3));
    QCOMPARE(saved.icp.size(), std::size_t(10));
    for (std::size_t k = 0; k < 3; ++k) {
      EXPECT_NEAR_MM(saved.landmarks[k].template_point, planned[k].template_point, 1e-9);
      EXPECT_NEAR_MM(saved.landmarks[k].target, planned[k].scan_point, 1e-9);
    }
    for (std::size_t k = 0; k < 10; ++k)
      EXPECT_NEAR_MM(saved.icp[k].position, icp_expected[k], 0.0);
    const QString markups = fresh_dir("session") + "/session.mrk.json";
    QVERIFY(window_->marking()->saveMarkups(markups));
    const QString case_dir = fresh_dir("session_case");
    QVERIFY(window_->marking()->exportCase(case_dir));
    QVERIFY(QFile::exists(case_dir + "/template.obj"));

    window_ = openDemoWindow();
    QVERIFY(window_->marking()->importMarkers(markups));
    shot("markups_reopened");
    expectSameMarkers(document()->markerSet(tools()->activeOrgan()), saved);
    window_ = std::make_unique<MainWindow>();
    show(*window_);
    QVERIFY(window_->openVolume(demo_.scan));
    QVERIFY(window_->marking()->openFitCase(case_dir));
    shot("fit_case_reopened");
    expectSameMarkers(document()->markerSet(tools()->activeOrgan()), saved);
    // ... and the CLI's `fit` reads the same case.
    expectSameMarkers(read_fit_case(case_dir.toStdString()).markers, saved);
  }

  void slightly_moving_click_places_at_the_press_point() {
    tools()->setTool(MarkingTool::Icp);
    SliceView* coronal = slice(SliceOrientation::Coronal);
    QWidget* area = coronal->renderArea();
    const QPoint press(area->width() / 2 + 11, area->height() / 2 - 7);
    const Eigen::Vector3d meant = coronal->lpsAtPosition(press);
    left_drag(area, {press, press + QPoint(2, 1), press + QPoint(3, 2)});
    const int organ = tools()->activeOrgan();
    const auto& icp = document()->markers(organ, MarkerKind::icp);
    QCOMPARE(icp.size(), std::size_t(1));
    EXPECT_NEAR_MM(icp[0].position, meant, 1e-9);
    shot("jittery_click");
    // A longer drag is a pan: nothing placed, the view moved.
    const Eigen::Vector3d centre = coronal->viewCentre();
    const QPoint start = press + QPoint(-60, 40);
    left_drag(area, straight_path(start, start + QPoint(40, 0), 8));
    QCOMPARE(icp.size(), std::size_t(1));
    EXPECT_NEAR_MM(icp[0].position, meant, 0.0);
    QVERIFY2((coronal->viewCentre() - centre).norm() > 20 * pixel(coronal), "the drag did not pan");
    // The click on the marker itself selects it and does not move it.
    const QPoint on_marker = coronal->positionOfLps(meant);
    left_drag(area, {on_marker, on_marker + QPoint(1, 2), on_marker + QPoint(2, 2)});
    QCOMPARE(icp.size(), std::size_t(1));
    EXPECT_NEAR_MM(icp[0].position, meant, 0.0);
    QCOMPARE(document()->selection(), std::vector<MarkerId>{icp[0].id});
    QCOMPARE(document()->undoStack()->count(), 1);
    shot("after_pan");
  }

  void rotating_the_3d_view_moves_no_marker() {
    const int organ = tools()->activeOrgan();
    tools()->setTool(MarkingTool::Landmark);
    placeLandmarkIn3D(SliceOrientation::Axial, {8, 6, 0});
    tools()->setTool(MarkingTool::Icp);
    const Eigen::Vector3d icp_point = extremeVertex(Eigen::Vector3d(0, -1, 0.3));
    scene()->setCursor(icp_point);
    SliceView* axial = slice(SliceOrientation::Axial);
    left_click(axial->renderArea(), axial->positionOfLps(icp_point));
    const MarkerSet before = document()->markerSet(organ);
    QCOMPARE(before.landmarks.size(), std::size_t(1));
    QCOMPARE(before.icp.size(), std::size_t(1));
    shot("before_rotation");

    VolumeView3D* view = window_->views()->view3D();
    QWidget* area = view->renderArea();
    for (MarkingTool tool : {MarkingTool::Landmark, MarkingTool::Icp, MarkingTool::Attachment,
                             MarkingTool::Navigate}) {
      tools()->setTool(tool);
      // Start on the template (not on a marker) and on the ICP marker itself.
      for (const Eigen::Vector3d& start_point :
           {Eigen::Vector3d(extremeVertex(Eigen::Vector3d(0.3, -1, 0.6))), icp_point}) {
        const QPoint start = view->positionOfLps(start_point);
        const QPoint seen_before = view->positionOfLps(before.landmarks[0].template_point);
        left_drag(area, straight_path(start, start + QPoint(70, 25), 10));
        QVERIFY2(view->positionOfLps(before.landmarks[0].template_point) != seen_before,
                 "the drag did not rotate the 3D view");
        expectSameMarkers(document()->markerSet(organ), before);
        QCOMPARE(document()->pendingLandmark(organ), MarkerId(0));
      }
    }
    shot("after_rotations");
  }

  // The slice planes in the 3D view hide what is behind them: a click there is on the scan,
  // not on the template behind it.
  void a_3d_click_on_a_slice_plane_does_not_reach_the_template_behind_it() {
    tools()->setTool(MarkingTool::Landmark);
    VolumeView3D* view = window_->views()->view3D();
    Eigen::Vector3d near_point, far_point;
    view->rayAtPosition(QPoint(view->renderArea()->width() / 2, view->renderArea()->height() / 2),
                        &near_point, &far_point);
    const Eigen::Vector3d toward_camera = (near_point - far_point).normalized();
    const Eigen::Vector3d front = extremeVertex(toward_camera);
    // The slice plane facing the camera most squarely, moved 3 mm past the whole template on
    // the camera's side: every line of sight to the template crosses it.
    Eigen::Index axis = 0;
    toward_camera.cwiseAbs().maxCoeff(&axis);
    Eigen::Vector3d direction = Eigen::Vector3d::Zero();
    direction[axis] = toward_camera[axis] > 0 ? 1.0 : -1.0;
    const Eigen::Vector3d centre = scene()->cursor();
    Eigen::Vector3d in_front = centre;
    in_front[axis] = extremeVertex(direction)[axis] + 3.0 * direction[axis];
    scene()->setCursor(in_front);
    QTest::qWait(100);
    shot("slice_plane_in_front");
    const int organ = tools()->activeOrgan();
    left_click(view->renderArea(), view->positionOfLps(front));
    QVERIFY(document()->markers(organ, MarkerKind::landmark).empty());

    scene()->setCursor(centre);
    QTest::qWait(100);
    left_click(view->renderArea(), view->positionOfLps(front));
    QCOMPARE(document()->markers(organ, MarkerKind::landmark).size(), std::size_t(1));
    EXPECT_NEAR_MM(document()->markers(organ, MarkerKind::landmark)[0].template_point, front, 2.0);
  }

  void attachments_are_painted_on_a_bone_in_3d() {
    const int organ = tools()->activeOrgan();
    const QString folder = fresh_dir("bone");
    const PaintedBone painted = paintBone(folder);
    const std::vector<int>& expected = painted.vertices;
    const auto& attachments = document()->markers(organ, MarkerKind::attachment);
    QCOMPARE(attachments.size(), expected.size());
    for (std::size_t k = 0; k < expected.size(); ++k) {
      QCOMPARE(attachments[k].bone, std::string("femur.ply"));
      QCOMPARE(attachments[k].bone_vertex, expected[k]);
      const Eigen::Vector3d vertex = painted.bone.vertices.row(expected[k]).transpose();
      EXPECT_NEAR_MM(attachments[k].template_point, vertex, 1e-4);
      EXPECT_NEAR_MM(attachments[k].position, vertex, 1e-4);
    }
    // Painting the same place again adds nothing; the patient's bone moves the targets.
    left_click(window_->views()->view3D()->renderArea(), painted.at);
    QCOMPARE(attachments.size(), expected.size());
    QVERIFY(window_->marking()->loadPatientBone("femur.ply", folder + "/femur_patient.ply"));
    expectTargetsOn(painted.patient, expected);
    const QString case_dir = fresh_dir("attachment_case");
    QVERIFY(window_->marking()->exportCase(case_dir));
    const std::vector<MarkerPair> written =
        read_pair_csv((case_dir + "/attachments.csv").toStdString());
    QCOMPARE(written.size(), expected.size());
    for (std::size_t k = 0; k < expected.size(); ++k) {
      EXPECT_NEAR_MM(written[k].template_point, attachments[k].template_point, 0.0);
      EXPECT_NEAR_MM(written[k].target, attachments[k].position, 0.0);
    }
    document()->undoStack()->undo();  // the patient's bone
    EXPECT_NEAR_MM(attachments[0].position, attachments[0].template_point, 0.0);
    document()->undoStack()->undo();  // the stroke
    QVERIFY(attachments.empty());
  }

  // The .mrk.json files hold positions only: the project keeps each attachment's bone vertex,
  // so "Load patient bone (same vertex order)" still moves the targets after a reopen or a
  // restore.
  void attachments_keep_their_bone_vertices_when_reopened_and_restored() {
    const QString folder = fresh_dir("bone_reopened");
    const PaintedBone painted = paintBone(folder);
    const QString path = folder + "/arm.plasticfit";
    QVERIFY(window_->session()->saveProject(path));

    window_ = std::make_unique<MainWindow>();  // the old one ends without closing: a crash
    show(*window_);
    QVERIFY(window_->session()->openProject(path));
    shot("reopened");
    expectBoneVertices(painted.vertices);
    QVERIFY(window_->marking()->loadPatientBone("femur.ply", folder + "/femur_patient.ply"));
    expectTargetsOn(painted.patient, painted.vertices);

    // Crashed after the patient bone moved the targets (a journaled edit, not saved).
    const QString journal = window_->session()->journalPath();
    QVERIFY(journal_has_unsaved_edits(journal.toStdString()));
    window_ = std::make_unique<MainWindow>();
    show(*window_);
    QVERIFY(window_->session()->restoreJournal(journal));
    shot("restored");
    expectBoneVertices(painted.vertices);
    expectTargetsOn(painted.patient, painted.vertices);
    Mesh moved_again = painted.patient;
    moved_again.vertices.col(0).array() -= 3.0;
    write_mesh((folder + "/femur_patient_2.ply").toStdString(), moved_again);
    QVERIFY(window_->marking()->loadPatientBone("femur.ply", folder + "/femur_patient_2.ply"));
    expectTargetsOn(moved_again, painted.vertices);
  }

  void marker_list_selects_renames_locks_deletes_and_jumps() {
    const int organ = tools()->activeOrgan();
    SliceView* axial = clickIcpMarkersInTheAxialView({{-40, 0}, {0, 30}, {45, -20}});
    QWidget* area = axial->renderArea();
    const auto& icp = document()->markers(organ, MarkerKind::icp);
    QCOMPARE(icp.size(), std::size_t(3));
    MarkerListDock* dock = window_->marking()->dock();
    QTableView* table = dock->table(MarkerKind::icp);
    MarkerTableModel* model = dock->model(MarkerKind::icp);
    QCOMPARE(table->model()->rowCount(), 3);

    // Selecting a row selects the marker; clicking a marker in a view selects its row.
    clickRow(table, 1);
    QVERIFY2(document()->selection() == std::vector<MarkerId>{icp[1].id},
             qPrintable(QString("%1 selected, first %2, wanted %3")
                            .arg(document()->selection().size())
                            .arg(document()->selection().empty() ? 0 : document()->selection()[0])
                            .arg(icp[1].id)));
    left_click(area, axial->positionOfLps(icp[2].position));
    QCOMPARE(document()->selection(), std::vector<MarkerId>{icp[2].id});
    const QModelIndexList rows = table->selectionModel()->selectedRows();
    QCOMPARE(rows.size(), 1);
    QCOMPARE(rows[0].row(), 2);
    shot("selected_from_view");

    // Rename in place, lock (a locked marker does not move), delete and undo.
    QVERIFY(model->setData(model->index(0, MarkerTableModel::Label), "apex", Qt::EditRole));
    QCOMPARE(icp[0].label, std::string("apex"));
    QVERIFY(
        model->setData(model->index(0, MarkerTableModel::Locked), Qt::Checked, Qt::CheckStateRole));
    QVERIFY(icp[0].locked);
    const Eigen::Vector3d locked_at = icp[0].position;
    const QPoint from = axial->positionOfLps(locked_at);
    left_drag(area, straight_path(from, from + QPoint(30, 30), 5));
    EXPECT_NEAR_MM(icp[0].position, locked_at, 0.0);
    clickRow(table, 1);
    const MarkerId deleted = icp[1].id;
    dock->deleteSelected();
    QCOMPARE(icp.size(), std::size_t(2));
    QCOMPARE(document()->marker(deleted), nullptr);
    shot("deleted");
    document()->undoStack()->undo();
    QCOMPARE(icp.size(), std::size_t(3));
    QCOMPARE(icp[1].id, deleted);
    document()->undoStack()->undo();  // lock
    document()->undoStack()->undo();  // rename
    QCOMPARE(icp[0].label, std::string("I1"));
    QVERIFY(!icp[0].locked);

    // Jump to: the linked cursor on the marker, every slice view centred on it.
    scene()->setCursor(scene()->cursor() + Eigen::Vector3d(0, 0, 10));
    document()->setSelection({icp[2].id});
    dock->jumpToSelected();
    EXPECT_NEAR_MM(scene()->cursor(), icp[2].position, 1e-9);
    for (SliceOrientation orientation : all_slice_orientations) {
      SliceView* view = slice(orientation);
      const QPoint seen = view->positionOfLps(icp[2].position);
      const QPoint middle(view->renderArea()->width() / 2, view->renderArea()->height() / 2);
      QVERIFY2((seen - middle).manhattanLength() <= 2,
               qPrintable(QString("%1 view: marker at (%2, %3), centre (%4, %5)")
                              .arg(slice_orientation_name(orientation))
                              .arg(seen.x())
                              .arg(seen.y())
                              .arg(middle.x())
                              .arg(middle.y())));
    }
    shot("jumped_to");
  }

  void del_deletes_the_selected_marker_from_a_view_and_from_the_list() {
    const int organ = tools()->activeOrgan();
    SliceView* axial = clickIcpMarkersInTheAxialView({{-40, 0}, {0, 30}, {45, -20}});
    QWidget* area = axial->renderArea();
    const auto& icp = document()->markers(organ, MarkerKind::icp);
    QCOMPARE(icp.size(), std::size_t(3));
    const MarkerId picked = icp[1].id;
    left_click(area, axial->positionOfLps(icp[1].position));
    QCOMPARE(document()->selection(), std::vector<MarkerId>{picked});
    // Shortcuts go to the active window, as the user's is.
    QApplication::setActiveWindow(window_.get());
    QCOMPARE(QApplication::activeWindow(), window_.get());
    area->setFocus();
    QTest::keyClick(area, Qt::Key_Delete);
    QCOMPARE(icp.size(), std::size_t(2));
    QCOMPARE(document()->marker(picked), nullptr);

    QTableView* table = window_->marking()->dock()->table(MarkerKind::icp);
    clickRow(table, 0);
    const MarkerId listed = icp[0].id;
    table->setFocus();
    QTest::keyClick(table, Qt::Key_Delete);
    QCOMPARE(icp.size(), std::size_t(1));
    QCOMPARE(document()->marker(listed), nullptr);
  }

  void fit_errors_are_sortable_and_the_worst_is_highlighted() {
    const int organ = tools()->activeOrgan();
    SliceView* axial = clickIcpMarkersInTheAxialView({{-50, 0}, {0, 40}, {50, -30}});
    document()->setSelection({});
    const auto& icp = document()->markers(organ, MarkerKind::icp);
    document()->setMarkerErrors(organ, MarkerKind::icp, {0.4, 2.75, 1.1});
    QTableView* table = window_->marking()->dock()->table(MarkerKind::icp);
    table->sortByColumn(MarkerTableModel::Error, Qt::DescendingOrder);
    QCOMPARE(table->model()->index(0, MarkerTableModel::Error).data().toString(), QString("2.75"));
    QCOMPARE(table->model()->index(0, MarkerTableModel::Label).data().toString(), QString("I2"));
    QCOMPARE(table->model()->index(2, MarkerTableModel::Label).data().toString(), QString("I1"));
    QCOMPARE(document()->worstMarker(organ, MarkerKind::icp), icp[1].id);

    const QImage image = axial->renderedImage();
    image.save(output_dir + "/worst_error_axial.png");
    const QPoint worst = axial->positionOfLps(icp[1].position);
    const QRect around(worst - QPoint(10, 10), QSize(21, 21));
    QVERIFY2(test::pixels_of_color(image.copy(around), MarkerColors::worst(), 30) > 40,
             "the worst marker is not drawn large in its colour");
    const QPoint other = axial->positionOfLps(icp[0].position);
    QCOMPARE(test::pixels_of_color(image.copy(QRect(other - QPoint(10, 10), QSize(21, 21))),
                                   MarkerColors::worst(), 30),
             0);
    shot("worst_error");
  }

  void project_saves_and_reopens_with_its_markers_and_colours() {
    tools()->setTool(MarkingTool::Icp);
    SliceView* sagittal = slice(SliceOrientation::Sagittal);
    QWidget* area = sagittal->renderArea();
    const QPoint centre(area->width() / 2, area->height() / 2);
    for (const QPoint& offset : {QPoint(-30, 10), QPoint(20, -25)})
      left_click(area, centre + offset);
    QVERIFY(window_->session()->isModified());
    const QColor organ_color(0x12, 0xab, 0xff);  // not one of the scene's palette colours
    window_->scene()->setMeshColor(0, organ_color);
    const QString path = fresh_dir("project") + "/brain.plasticfit";
    QVERIFY(window_->session()->saveProject(path));
    QVERIFY(!window_->session()->isModified());
    QCOMPARE(window_->session()->journalPath(),
             QString::fromStdString(journal_path_for(path.toStdString())));
    const MarkerSet saved = document()->markerSet(tools()->activeOrgan());
    // Another edit after saving is only in the journal, not in the project.
    left_click(area, centre + QPoint(35, 30));
    QVERIFY(window_->session()->isModified());
    QVERIFY(journal_has_unsaved_edits(journal_path_for(path.toStdString())));
    shot("saved_then_one_more");

    window_ = std::make_unique<MainWindow>();  // the old one ends without closing: a crash
    show(*window_);
    QTimer::singleShot(0, this, [] { answer(QMessageBox::No); });  // "restore the journal?"
    QVERIFY(window_->session()->openProject(path));
    QTest::qWait(100);
    shot("project_reopened");
    QCOMPARE(window_->scanPath(), QFileInfo(demo_.scan).absoluteFilePath());
    QCOMPARE(window_->scene()->meshCount(), 1);
    QCOMPARE(window_->scene()->meshColor(0), organ_color);
    QCOMPARE(document()->organName(tools()->activeOrgan()), QString("brain_template.obj"));
    expectSameMarkers(document()->markerSet(tools()->activeOrgan()), saved);
    QVERIFY(!window_->session()->isModified());
  }

  void closing_with_unsaved_changes_asks_first() {
    tools()->setTool(MarkingTool::Icp);
    SliceView* axial = slice(SliceOrientation::Axial);
    left_click(axial->renderArea(),
               QPoint(axial->renderArea()->width() / 2, axial->renderArea()->height() / 2));
    const QString journal = window_->session()->journalPath();
    QVERIFY(journal_has_unsaved_edits(journal.toStdString()));
    QTimer::singleShot(0, this, [] { answer(QMessageBox::Cancel); });
    QVERIFY(!window_->close());
    QVERIFY(window_->isVisible());
    QCOMPARE(document()->markers(tools()->activeOrgan(), MarkerKind::icp).size(), std::size_t(1));
    QTimer::singleShot(0, this, [] { answer(QMessageBox::Discard); });
    QVERIFY(window_->close());
    // Discarded on purpose: nothing is offered at the next start.
    QVERIFY(!QFile::exists(journal));
  }

  void killed_while_marking_restores_at_the_next_start() {
    const QString folder = fresh_dir("crash");
    const Eigen::Vector3d left = extremeVertex(Eigen::Vector3d(1, 0, 0));
    const Eigen::Vector3d top = extremeVertex(Eigen::Vector3d(0, 0, 1));
    const Eigen::Vector3d front = extremeVertex(Eigen::Vector3d(0, -1, 0));
    const auto lps = [](const Eigen::Vector3d& p) {
      return QString("%1 %2 %3")
          .arg(p.x(), 0, 'g', 17)
          .arg(p.y(), 0, 'g', 17)
          .arg(p.z(), 0, 'g', 17);
    };
    writeScript(folder + "/mark.txt",
                {"open-demo", "tool icp", "click axial " + lps(left), "click coronal " + lps(top),
                 "click sagittal " + lps(front), "tool landmark",
                 "click axial " + lps(left),                             // the template's contour
                 "click axial " + lps(left + Eigen::Vector3d(9, 7, 0)),  // the scan
                 "click axial " + lps(front),  // a second pair's template point, no scan point
                 "save-markers " + folder + "/before_kill.mrk.json",
                 "screenshot " + output_dir + "/killed_while_marking_01_before_kill.png",
                 "touch " + folder + "/ready"});
    writeScript(folder + "/check.txt",
                {"save-markers " + folder + "/restored.mrk.json",
                 "save-project " + folder + "/restored.plasticfit",
                 "screenshot " + output_dir + "/killed_while_marking_02_restored.png", "quit"});
    QProcessEnvironment environment = QProcessEnvironment::systemEnvironment();
    environment.insert("XDG_CONFIG_HOME", folder + "/config");
    environment.insert("XDG_DATA_HOME", folder + "/data");

    QProcess marking;
    marking.setProcessEnvironment(environment);
    marking.setProcessChannelMode(QProcess::ForwardedErrorChannel);
    marking.start(PLASTICFIT_APP, {"--test-script", folder + "/mark.txt"});
    QVERIFY(marking.waitForStarted());
    QTRY_VERIFY_WITH_TIMEOUT(
        QFile::exists(folder + "/ready") || marking.state() == QProcess::NotRunning, 120000);
    QVERIFY2(marking.state() == QProcess::Running, "the app ended before it was killed");
    marking.kill();  // SIGKILL: no chance to save or clean up
    QVERIFY(marking.waitForFinished());
    QCOMPARE(marking.exitStatus(), QProcess::CrashExit);

    QProcess restarted;
    restarted.setProcessEnvironment(environment);
    restarted.setProcessChannelMode(QProcess::ForwardedErrorChannel);
    restarted.start(PLASTICFIT_APP, {"--restore", "--test-script", folder + "/check.txt"});
    QVERIFY(restarted.waitForFinished(120000));
    QCOMPARE(restarted.exitCode(), 0);
    const MarkerSet before = read_markups_json((folder + "/before_kill.mrk.json").toStdString());
    const MarkerSet restored = read_markups_json((folder + "/restored.mrk.json").toStdString());
    QCOMPARE(before.icp.size(), std::size_t(300 + 3));  // the demo's and three clicked
    QCOMPARE(before.landmarks.size(), std::size_t(1));
    expectSameMarkers(restored, before);
    // The half-placed pair is back, waiting for its scan point.
    const Project project = read_project((folder + "/restored.plasticfit").toStdString());
    QCOMPARE(project.organs.size(), std::size_t(1));
    QVERIFY(project.organs[0].unfinished_landmark.has_value());
    QCOMPARE(project.organs[0].unfinished_landmark->label, std::string("L2"));
    EXPECT_NEAR_MM(project.organs[0].unfinished_landmark->position, front, 2.0);
  }

  // The template point is clicked, the scan point not yet: a crash, a restore, and the
  // landmark tool goes on with the same pair.
  void a_half_placed_landmark_is_restored() {
    tools()->setTool(MarkingTool::Landmark);
    const Eigen::Vector3d left = extremeVertex(Eigen::Vector3d(1, 0, 0));
    SliceView* axial = slice(SliceOrientation::Axial);
    scene()->setCursor(left);
    left_click(axial->renderArea(), axial->positionOfLps(left));
    const int organ = tools()->activeOrgan();
    const MarkerRecord* pending = document()->marker(document()->pendingLandmark(organ));
    QVERIFY(pending);
    const Eigen::Vector3d template_point = pending->template_point;
    const std::string label = pending->label;
    const QString journal = window_->session()->journalPath();
    QVERIFY(journal_has_unsaved_edits(journal.toStdString()));

    window_ = std::make_unique<MainWindow>();  // the old one ends without closing: a crash
    show(*window_);
    QVERIFY(window_->session()->restoreJournal(journal));
    tools()->setTool(MarkingTool::Landmark);
    pending = document()->marker(document()->pendingLandmark(tools()->activeOrgan()));
    QVERIFY2(pending, "the half-placed landmark was not restored");
    QCOMPARE(pending->label, label);
    EXPECT_NEAR_MM(pending->template_point, template_point, 0.0);
    shot("half_placed_restored");
    const PlacedPair pair =
        clickScanPoint(SliceOrientation::Axial, template_point, Eigen::Vector3d(6, 4, 0));
    EXPECT_NEAR_MM(pair.template_point, template_point, 0.0);
    const MarkerSet markers = document()->markerSet(tools()->activeOrgan());
    QCOMPARE(markers.landmarks.size(), std::size_t(1));
    QCOMPARE(document()->pendingLandmark(tools()->activeOrgan()), MarkerId(0));
  }

  void fcsv_outside_the_scan_is_imported_with_a_warning() {
    const auto write_fcsv = [](const QString& path, const std::vector<Eigen::Vector3d>& points) {
      QFile file(path);
      QVERIFY(file.open(QIODevice::WriteOnly));
      file.write(
          "# Markups fiducial file version = 4.11\n# CoordinateSystem = LPS\n"
          "# columns = id,x,y,z,ow,ox,oy,oz,vis,sel,lock,label,desc,associatedNodeID\n");
      for (std::size_t k = 0; k < points.size(); ++k)
        file.write(QString("F_%1,%2,%3,%4,0,0,0,1,1,1,0,F-%1,,\n")
                       .arg(k)
                       .arg(points[k].x())
                       .arg(points[k].y())
                       .arg(points[k].z())
                       .toUtf8());
    };
    const Eigen::Vector3d inside = scene()->cursor();
    const QString away = fresh_dir("fcsv") + "/another_scan.fcsv";
    write_fcsv(away, {inside + Eigen::Vector3d(5000, 0, 0), inside + Eigen::Vector3d(0, 0, -4000)});
    const int organ = tools()->activeOrgan();
    QVERIFY(window_->marking()->importMarkers(away));
    QCOMPARE(document()->markers(organ, MarkerKind::icp).size(), std::size_t(2));
    QVERIFY2(!window_->messages().isEmpty() &&
                 window_->messages().last().startsWith(away + ": all 2 markers lie outside"),
             qPrintable(window_->messages().join("\n")));

    const int messages = window_->messages().size();
    const QString here = fresh_dir("fcsv") + "/this_scan.fcsv";
    write_fcsv(here, {inside});
    QVERIFY(window_->marking()->importMarkers(here));
    QCOMPARE(document()->markers(organ, MarkerKind::icp).size(), std::size_t(3));
    QCOMPARE(window_->messages().size(), messages);
  }

  void broken_marker_file_shows_a_message_naming_it() {
    const QString path = fresh_dir("broken") + "/icp.csv";
    QFile file(path);
    QVERIFY(file.open(QIODevice::WriteOnly));
    file.write("x,y,wrong\n1,2,3\n");
    file.close();
    QVERIFY(!window_->marking()->importMarkers(path));
    const QList<QMessageBox*> boxes = window_->findChildren<QMessageBox*>();
    QVERIFY(!boxes.isEmpty());
    QVERIFY2(boxes.last()->text().contains(path), qPrintable(boxes.last()->text()));
    QCOMPARE(document()->undoStack()->count(), 0);
  }

 private:
  // Clicks ICP markers at these offsets (pixels) from the centre of the axial view.
  SliceView* clickIcpMarkersInTheAxialView(std::initializer_list<QPoint> offsets) {
    tools()->setTool(MarkingTool::Icp);
    SliceView* axial = slice(SliceOrientation::Axial);
    QWidget* area = axial->renderArea();
    const QPoint centre(area->width() / 2, area->height() / 2);
    for (const QPoint& offset : offsets) left_click(area, centre + offset);
    return axial;
  }

  // Presses `button` of the message box the app shows (it runs modally).
  static void answer(QMessageBox::StandardButton button) {
    QTRY_VERIFY(qobject_cast<QMessageBox*>(QApplication::activeModalWidget()) != nullptr);
    auto* box = qobject_cast<QMessageBox*>(QApplication::activeModalWidget());
    box->button(button)->click();
  }

  static void writeScript(const QString& path, const QStringList& lines) {
    QFile file(path);
    QVERIFY(file.open(QIODevice::WriteOnly | QIODevice::Text));
    file.write((lines.join('\n') + '\n').toUtf8());
  }

  std::unique_ptr<MainWindow> openDemoWindow() {
    auto window = std::make_unique<MainWindow>();
    show(*window);
    if (!window->openDemo()) return window;
    // These tests mark from scratch: the demo's ICP markers go (test_gui_marked_fit checks them).
    std::vector<MarkerDocument::Organ> organs = window->marking()->document()->organs();
    for (MarkerDocument::Organ& organ : organs)
      for (std::vector<MarkerRecord>& markers : organ.markers) markers.clear();
    window->marking()->document()->restore(std::move(organs));
    QTest::qWait(200);
    return window;
  }

  static void show(MainWindow& window) {
    window.resize(1100, 850);
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    QTest::qWait(300);
  }

  // A click on the row's label cell, as the user selects a row.
  static void clickRow(QTableView* table, int row) {
    const QRect cell = table->visualRect(table->model()->index(row, MarkerTableModel::Label));
    QTest::mouseClick(table->viewport(), Qt::LeftButton, Qt::NoModifier, cell.center());
  }

  MarkerDocument* document() const { return window_->marking()->document(); }
  MarkingTools* tools() const { return window_->marking()->tools(); }
  ViewerScene* scene() const { return window_->scene(); }
  SliceView* slice(SliceOrientation orientation) const {
    return window_->views()->sliceView(orientation);
  }
  static double pixel(const SliceView* view) { return view->millimetresPerPixel(); }

  void shot(const QString& name) {
    const QString test = QTest::currentTestFunction();
    QTest::qWait(50);
    window_->grab().save(
        QString("%1/%2_%3_%4.png").arg(output_dir, test).arg(++step_, 2, 10, QChar('0')).arg(name));
  }

  // The template vertex farthest along `direction`.
  Eigen::Vector3d extremeVertex(const Eigen::Vector3d& direction) const {
    Eigen::Index best = 0;
    (template_.vertices * direction).maxCoeff(&best);
    return template_.vertices.row(best).transpose();
  }

  struct PaintedBone {
    Mesh bone, patient;         // femur.ply and femur_patient.ply (5 mm up) in the folder
    QPoint at;                  // where the brush clicked in the 3D view
    std::vector<int> vertices;  // the bone vertices the brush reached, in order
  };

  // A bone opened beside the template and painted with one attachment brush click in 3D.
  PaintedBone paintBone(const QString& folder) {
    PaintedBone painted;
    const Eigen::Vector3d left = extremeVertex(Eigen::Vector3d(1, 0, 0));
    // Above the axial plane and left of the sagittal one: in full view of the 3D camera.
    painted.bone = test::sphere_mesh(left + Eigen::Vector3d(14, -10, 25), 10.0);
    painted.patient = painted.bone;
    painted.patient.vertices.col(2).array() += 5.0;
    write_mesh((folder + "/femur.ply").toStdString(), painted.bone);
    write_mesh((folder + "/femur_patient.ply").toStdString(), painted.patient);
    [&] {
      QVERIFY(window_->marking()->openBoneMesh(folder + "/femur.ply"));
      QCOMPARE(document()->organCount(), 1);  // a bone is no organ
    }();
    QTest::qWait(100);

    tools()->setTool(MarkingTool::Attachment);
    VolumeView3D* view = window_->views()->view3D();
    Eigen::Vector3d near_point, far_point;
    view->rayAtPosition(QPoint(view->renderArea()->width() / 2, view->renderArea()->height() / 2),
                        &near_point, &far_point);
    const Eigen::Vector3d toward_camera = (near_point - far_point).normalized();
    const Mesh& bone = painted.bone;
    int front = 0;
    for (int v = 1; v < bone.vertices.rows(); ++v)
      if (bone.vertices.row(v).dot(toward_camera) > bone.vertices.row(front).dot(toward_camera))
        front = v;
    painted.at = view->positionOfLps(bone.vertices.row(front).transpose());
    left_click(view->renderArea(), painted.at);
    shot("attachments_painted");

    // Expected: the bone's vertices within the brush radius of the surface point clicked.
    int bone_index = -1;
    for (int m = 0; m < scene()->meshCount(); ++m)
      if (scene()->meshName(m) == "femur.ply") bone_index = m;
    [&] { QVERIFY(bone_index >= 0); }();
    if (bone_index < 0) return painted;
    const SurfacePicker picker(scene()->meshSurface(bone_index));
    view->rayAtPosition(painted.at, &near_point, &far_point);
    const auto hit = picker.firstHit(near_point, far_point);
    [&] { QVERIFY(hit.has_value()); }();
    if (!hit) return painted;
    painted.vertices = picker.verticesWithin(hit->point, tools()->brushRadius());
    [&] { QVERIFY(painted.vertices.size() >= 3); }();
    return painted;
  }

  void expectBoneVertices(const std::vector<int>& vertices) {
    const auto& attachments = document()->markers(tools()->activeOrgan(), MarkerKind::attachment);
    QCOMPARE(attachments.size(), vertices.size());
    for (std::size_t k = 0; k < vertices.size(); ++k) {
      QCOMPARE(attachments[k].bone, std::string("femur.ply"));
      QCOMPARE(attachments[k].bone_vertex, vertices[k]);
    }
  }

  // Every attachment's target is its bone vertex on `patient`.
  void expectTargetsOn(const Mesh& patient, const std::vector<int>& vertices) {
    const auto& attachments = document()->markers(tools()->activeOrgan(), MarkerKind::attachment);
    QCOMPARE(attachments.size(), vertices.size());
    for (std::size_t k = 0; k < vertices.size(); ++k)
      EXPECT_NEAR_MM(attachments[k].position,
                     Eigen::Vector3d(patient.vertices.row(vertices[k]).transpose()), 1e-4);
  }

  struct PlacedPair {
    Eigen::Vector3d template_point, scan_point;
  };

  // The scan point of the pending landmark: a click `offset` mm from its template point in
  // the slice view `orientation` through that point.
  PlacedPair clickScanPoint(SliceOrientation orientation, const Eigen::Vector3d& template_point,
                            const Eigen::Vector3d& offset) {
    SliceView* view = slice(orientation);
    scene()->setCursor(template_point);
    const QPoint at = view->positionOfLps(template_point + offset);
    left_click(view->renderArea(), at);
    const MarkerRecord& placed =
        document()->markers(tools()->activeOrgan(), MarkerKind::landmark).back();
    [&] { EXPECT_NEAR_MM(placed.position, view->lpsAtPosition(at), 1e-9); }();
    [&] { EXPECT_NEAR_MM(placed.position, template_point + offset, pixel(view)); }();
    return {placed.template_point, placed.position};
  }

  PlacedPair placeLandmarkOnContour(SliceOrientation orientation, const Eigen::Vector3d& vertex,
                                    const Eigen::Vector3d& offset) {
    SliceView* view = slice(orientation);
    scene()->setCursor(vertex);
    const std::size_t count =
        document()->markers(tools()->activeOrgan(), MarkerKind::landmark).size();
    left_click(view->renderArea(), view->positionOfLps(vertex));
    const auto& landmarks = document()->markers(tools()->activeOrgan(), MarkerKind::landmark);
    [&] { QCOMPARE(landmarks.size(), count + 1); }();
    [&] { EXPECT_NEAR_MM(landmarks.back().template_point, vertex, 1.5 * pixel(view)); }();
    return clickScanPoint(orientation, landmarks.back().template_point, offset);
  }

  // A landmark's template point clicked on the template in 3D: its vertex nearest the camera.
  PlacedPair placeLandmarkIn3D(SliceOrientation scan_view, const Eigen::Vector3d& offset) {
    VolumeView3D* view = window_->views()->view3D();
    Eigen::Vector3d near_point, far_point;
    view->rayAtPosition(QPoint(view->renderArea()->width() / 2, view->renderArea()->height() / 2),
                        &near_point, &far_point);
    const Eigen::Vector3d vertex = extremeVertex((near_point - far_point).normalized());
    const QPoint at = view->positionOfLps(vertex);
    left_click(view->renderArea(), at);
    const auto& landmarks = document()->markers(tools()->activeOrgan(), MarkerKind::landmark);
    const SurfacePicker picker(scene()->meshSurface(0));
    view->rayAtPosition(at, &near_point, &far_point);
    const auto hit = picker.firstHit(near_point, far_point);
    [&] {
      QVERIFY(!landmarks.empty() && hit.has_value());
      EXPECT_NEAR_MM(landmarks.back().template_point, hit->point, 1e-9);
      EXPECT_NEAR_MM(landmarks.back().template_point, vertex, 2.0);
    }();
    return clickScanPoint(scan_view, landmarks.back().template_point, offset);
  }

  void expectSameMarkers(const MarkerSet& actual, const MarkerSet& expected) {
    QCOMPARE(actual.landmarks.size(), expected.landmarks.size());
    QCOMPARE(actual.icp.size(), expected.icp.size());
    QCOMPARE(actual.attachments.size(), expected.attachments.size());
    for (std::size_t k = 0; k < expected.landmarks.size(); ++k) {
      QCOMPARE(actual.landmarks[k].label, expected.landmarks[k].label);
      EXPECT_NEAR_MM(actual.landmarks[k].template_point, expected.landmarks[k].template_point, 0.0);
      EXPECT_NEAR_MM(actual.landmarks[k].target, expected.landmarks[k].target, 0.0);
    }
    for (std::size_t k = 0; k < expected.icp.size(); ++k) {
      QCOMPARE(actual.icp[k].label, expected.icp[k].label);
      EXPECT_NEAR_MM(actual.icp[k].position, expected.icp[k].position, 0.0);
    }
  }

  DemoFiles demo_;
  Mesh template_;
  std::unique_ptr<MainWindow> window_;
  int step_ = 0;
};

int main(int argc, char** argv) {
  QSurfaceFormat::setDefaultFormat(QVTKOpenGLNativeWidget::defaultFormat());
  qputenv("XDG_CONFIG_HOME", PLASTICFIT_TEST_OUTPUT "/gui_marking/config");
  qputenv("XDG_DATA_HOME", PLASTICFIT_TEST_OUTPUT "/gui_marking/data");  // autosave journals
  QApplication application(argc, argv);
  QApplication::setOrganizationName("PlasticFit-tests");
  GuiMarkingTest test;
  return QTest::qExec(&test, argc, argv);
}

#include "test_gui_marking.moc"
