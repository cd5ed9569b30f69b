#include "app/gui/main_window.h"

#include "app/gui/fitting/fit_panel.h"
#include "app/gui/fitting/fit_runner.h"
#include "app/gui/fitting/fitting_ui.h"
#include "app/gui/marking/marking_tools.h"
#include "app/gui/marking/marking_workbench.h"
#include "app/gui/recent_files.h"
#include "app/gui/session/project_session.h"
#include "app/gui/window_layout.h"
#include "viewers/four_up_view.h"
#include "viewers/slice_view.h"
#include "viewers/viewer_scene.h"
#include "viewers/window_level.h"

#include <QAction>
#include <QActionGroup>
#include <QCloseEvent>
#include <QDockWidget>
#include <QLabel>
#include <QMenuBar>
#include <QMessageBox>
#include <QPlainTextEdit>
#include <QStatusBar>

namespace pf {
namespace {

const char* const mouse_and_keys_help =
    "<b>Slice views</b> (axial, coronal, sagittal; radiological display as in 3D Slicer)<br>"
    "Left click or drag: move the linked cursor (all views follow)<br>"
    "Mouse wheel, Up/Down, Page Up/Page Down: previous/next slice (one voxel spacing)<br>"
    "Shift + left drag: window/level (right = wider window, up = brighter)<br>"
    "Middle drag: pan &nbsp; Right drag or Ctrl + wheel: zoom<br>"
    "R: reset all views<br><br>"
    "<b>3D view</b><br>Left drag: rotate &nbsp; Middle drag: pan &nbsp; Wheel or right drag: "
    "zoom<br><br>"
    "<b>Marking</b> (Markers menu and toolbar; Esc: back to navigating)<br>"
    "L: landmark pair: click the template (3D, or its contour in a slice), then the scan point<br>"
    "I: ICP marker: click on the organ boundary in a slice view<br>"
    "A: attachment: paint the insertion region on a bone in the 3D view<br>"
    "A click that moves less than a few pixels places at the press point; a longer drag pans "
    "(slices) or rotates (3D) and places nothing. Drag a marker to move it (tool of its kind "
    "active). Del: delete the selected markers. Ctrl+Z / Ctrl+Shift+Z: undo / redo.";

}  // namespace

MainWindow::MainWindow(QWidget* parent)
    : QMainWindow(parent), scene_(new ViewerScene(this)), views_(new FourUpView(scene_, this)) {
  setWindowTitle("PlasticFit[*]");
  setObjectName("main_window");
  setCentralWidget(views_);
  setAcceptDrops(true);

  messages_view_ = new QPlainTextEdit;
  messages_view_->setReadOnly(true);
  messages_dock_ = new QDockWidget("Messages", this);
  messages_dock_->setObjectName("messages_dock");
  messages_dock_->setWidget(messages_view_);
  addDockWidget(Qt::BottomDockWidgetArea, messages_dock_);
  messages_dock_->hide();

  position_label_ = new QLabel;
  position_label_->setObjectName("position_label");
  window_level_label_ = new QLabel;
  window_level_label_->setObjectName("window_level_label");
  statusBar()->addPermanentWidget(window_level_label_);
  statusBar()->addPermanentWidget(position_label_);
  connect(scene_, &ViewerScene::windowLevelChanged, this, [this] {
    window_level_label_->setText(
        scene_->volume() ? QString::fromStdString(window_level_text(scene_->windowLevel())) : "");
  });
  for (SliceOrientation orientation : all_slice_orientations)
    connect(views_->sliceView(orientation), &SliceView::hovered, this, &MainWindow::showHovered);

  createMenus();
  marking_ = new MarkingWorkbench(
      this, scene_, views_,
      [this](const QString& path, const QString& name) { return openMesh(path, name); });
  connect(marking_, &MarkingWorkbench::error, this, &MainWindow::reportError);
  connect(marking_, &MarkingWorkbench::warnings, this, &MainWindow::reportWarnings);
  connect(marking_, &MarkingWorkbench::message, this,
          [this](const QString& text) { statusBar()->showMessage(text, 8000); });
  session_ = new ProjectSession(this, marking_);
  session_->addActions(file_menu_, file_menu_->actions().front());
  connect(session_, &ProjectSession::modifiedChanged, this, &QWidget::setWindowModified);
  createSeparation();
  fitting_->setCaseSource([this] { return markedFitCase(); });
  connect(fitting_->runner(), &FitRunner::finished, this, &MainWindow::showFitErrors);
  connect(fitting_, &FittingUi::resultAccepted, this, &MainWindow::recordFit);
  const auto show_active_result = [this] {
    const int organ = marking_->tools()->activeOrgan();
    if (organ >= 0) showOrganResult(marking_->document()->organName(organ).toStdString());
  };
  connect(marking_->document(), &MarkerDocument::organsChanged, this, show_active_result);
  connect(marking_->tools(), &MarkingTools::activeOrganChanged, this, show_active_result);
  const auto update_marked_case = [this] {
    const int organ = marking_->tools()->activeOrgan();
    fitting_->setMarkedCase(organ >= 0 ? marked_case_summary(marking_->document()->organName(organ),
                                                             marking_->document()->markerSet(organ))
                                       : QString());
  };
  connect(marking_->document(), &MarkerDocument::markersChanged, this, update_marked_case);
  connect(marking_->document(), &MarkerDocument::organsChanged, this, update_marked_case);
  connect(marking_->tools(), &MarkingTools::activeOrganChanged, this, update_marked_case);
  restore_window_layout(this);
}

void MainWindow::closeEvent(QCloseEvent* event) {
  if (session_->confirmClose()) {
    save_window_layout(this);
    event->accept();
  } else
    event->ignore();
}

void MainWindow::statusBarMessage(const QString& text) {
  appendMessage(text);
  statusBar()->showMessage(text, 8000);
}

void MainWindow::noteRecentFile(const QString& path) {
  add_recent_file(path);
  updateRecentMenu();
}

MainWindow::~MainWindow() = default;

void MainWindow::createMenus() {
  QMenu* file = menuBar()->addMenu("&File");
  file_menu_ = file;
  file->addAction("Open &scan...", this, &MainWindow::chooseVolume, QKeySequence::Open);
  file->addAction("Open &DICOM folder...", this, &MainWindow::chooseDicomFolder);
  file->addAction("Open &mesh...", this, &MainWindow::chooseMeshes, QKeySequence("Ctrl+M"));
  file->addAction("Open fit &case...", this, &MainWindow::chooseFitCase)
      ->setObjectName("open_fit_case");
  recent_menu_ = file->addMenu("&Recent files");
  updateRecentMenu();
  file->addAction("Open d&emo", this, &MainWindow::openDemo);
  file->addAction("C&lose case", this, &MainWindow::closeCase, QKeySequence::Close)
      ->setObjectName("close_case");
  fitting_ = new FittingUi(this, scene_, file);
  file->addSeparator();
  file->addAction("&Quit", this, &QWidget::close, QKeySequence::Quit);

  QMenu* view = menuBar()->addMenu("&View");
  view->addAction("&Reset views", views_, &FourUpView::resetViews, QKeySequence("R"));
  QMenu* contrast = view->addMenu("&Window/level");
  contrast->addAction("&Auto (1st-99th percentile)", this, [this] {
    if (scene_->volume()) scene_->setWindowLevel(percentile_window_level(*scene_->volume()));
  });
  for (const PercentileWindowPreset& preset : mr_window_level_presets()) {
    const QString name = QString("%1 (%2-%3 %)")
                             .arg(QString::fromStdString(preset.name))
                             .arg(preset.low_percent)
                             .arg(preset.high_percent);
    contrast->addAction(name, this, [this, preset] {
      if (scene_->volume())
        scene_->setWindowLevel(
            percentile_window_level(*scene_->volume(), preset.low_percent, preset.high_percent));
    });
  }
  contrast->addSeparator();
  for (const WindowLevelPreset& preset : ct_window_level_presets()) {
    const QString name = QString("%1 (W%2/L%3)")
                             .arg(QString::fromStdString(preset.name))
                             .arg(preset.value.window)
                             .arg(preset.value.level);
    const WindowLevel value = preset.value;
    contrast->addAction(name, this, [this, value] { scene_->setWindowLevel(value); });
  }
  view->addAction(messages_dock_->toggleViewAction());

  QMenu* help = menuBar()->addMenu("&Help");
  help->addAction("&Mouse and keys", this, [this] {
    QMessageBox::information(this, "Mouse and keys", mouse_and_keys_help);
  });
}

void MainWindow::updateRecentMenu() {
  recent_menu_->clear();
  const QStringList files = recent_files();
  for (const QString& path : files)
    recent_menu_->addAction(path, this, [this, path] { openPath(path); });
  if (!files.isEmpty()) {
    recent_menu_->addSeparator();
    recent_menu_->addAction("Clear", this, [this] {
      clear_recent_files();
      updateRecentMenu();
    });
  }
  recent_menu_->setEnabled(!files.isEmpty());
}

QString MainWindow::positionText() const { return position_label_->text(); }

QString MainWindow::windowLevelText() const { return window_level_label_->text(); }

void MainWindow::showHovered(const Eigen::Vector3d& lps) {
  float value = 0.0f;
  const QString intensity =
      scene_->intensityAt(lps, &value) ? QString::number(value, 'g', 5) : QString("outside");
  position_label_->setText(QString("LPS (%1, %2, %3) mm   intensity %4")
                               .arg(lps.x(), 0, 'f', 1)
                               .arg(lps.y(), 0, 'f', 1)
                               .arg(lps.z(), 0, 'f', 1)
                               .arg(intensity));
}

void MainWindow::appendMessage(const QString& text) {
  messages_ << text;
  messages_view_->appendPlainText(text);
  if (messages_dock_->isHidden()) {
    messages_dock_->show();
    // A few lines are enough; the views keep the room.
    resizeDocks({messages_dock_}, {110}, Qt::Vertical);
  }
}

void MainWindow::reportError(const QString& text) {
  appendMessage("Error: " + text);
  statusBar()->clearMessage();
  // Window-modal and non-blocking: loading continues to work from scripts and tests.
  auto* box = new QMessageBox(QMessageBox::Critical, "PlasticFit", text, QMessageBox::Ok, this);
  box->setAttribute(Qt::WA_DeleteOnClose);
  box->open();
}

void MainWindow::reportWarnings(const QString& path, const QStringList& warnings) {
  for (const QString& warning : warnings) appendMessage(path + ": " + warning);
  if (!warnings.isEmpty())
    statusBar()->showMessage(
        QString("%1 warning(s) while reading %2: see Messages").arg(warnings.size()).arg(path));
}

}  // namespace pf
