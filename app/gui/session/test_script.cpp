#include "app/gui/session/test_script.h"

#include "app/gui/fitting/fit_runner.h"
#include "app/gui/fitting/fitting_ui.h"
#include "app/gui/main_window.h"
#include "app/gui/marking/marking_tools.h"
#include "app/gui/marking/marking_workbench.h"
#include "app/gui/session/project_session.h"
#include "app/gui/session/simulated_mouse.h"
#include "viewers/four_up_view.h"
#include "viewers/slice_view.h"
#include "viewers/viewer_scene.h"
#include "viewers/volume_view_3d.h"

#include <QApplication>
#include <QFile>
#include <QTextStream>

#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <map>

namespace pf {
namespace {

[[noreturn]] void fail(int line, const QString& problem) {
  std::fprintf(stderr, "test-script: line %d: %s\n", line, qPrintable(problem));
  std::exit(3);
}

void click(MainWindow& window, const QString& view, const Eigen::Vector3d& lps, int line) {
  FourUpView* views = window.views();
  if (view == "3d") {
    left_click(views->view3D()->renderArea(), views->view3D()->positionOfLps(lps));
    return;
  }
  const std::map<QString, SliceOrientation> slices{{"axial", SliceOrientation::Axial},
                                                   {"coronal", SliceOrientation::Coronal},
                                                   {"sagittal", SliceOrientation::Sagittal}};
  const auto found = slices.find(view);
  if (found == slices.end()) fail(line, "no view " + view);
  SliceView* slice = views->sliceView(found->second);
  window.scene()->setCursor(lps);
  left_click(slice->renderArea(), slice->positionOfLps(lps));
}

}  // namespace

void run_test_script(MainWindow& window, const QString& path) {
  QFile file(path);
  if (!file.open(QIODevice::ReadOnly | QIODevice::Text)) fail(0, path + ": cannot be read");
  QTextStream text(&file);
  const std::map<QString, MarkingTool> tools{{"navigate", MarkingTool::Navigate},
                                             {"landmark", MarkingTool::Landmark},
                                             {"icp", MarkingTool::Icp},
                                             {"attachment", MarkingTool::Attachment}};
  for (int line = 1; !text.atEnd(); ++line) {
    const QStringList words = text.readLine().section('#', 0, 0).split(' ', Qt::SkipEmptyParts);
    if (words.isEmpty()) continue;
    const QString& command = words[0];
    QApplication::processEvents();
    if (command == "open-demo") {
      if (!window.openDemo()) fail(line, "the demo did not open");
    } else if (command == "open-scan" && words.size() == 2) {
      if (!window.openScan(words[1])) fail(line, "could not open " + words[1]);
    } else if (command == "open-mesh" && words.size() == 2) {
      if (!window.openMesh(words[1])) fail(line, "could not open " + words[1]);
    } else if (command == "import-markers" && words.size() == 2) {
      if (!window.marking()->importMarkers(words[1])) fail(line, "could not import " + words[1]);
    } else if (command == "run-fit" || command == "kill-while-fitting") {
      FittingUi* fitting = window.fitting();
      // From the first iteration's report, delivered before the fit's end can be: the fit runs
      // and nothing of it is saved, however fast it is.
      if (command == "kill-while-fitting")
        QObject::connect(fitting->runner(), &FitRunner::progressed, [] { std::raise(SIGKILL); });
      if (!fitting->runFit()) fail(line, "the fit did not start: " + fitting->lastError());
      while (fitting->isLoading() || fitting->runner()->isRunning())
        QApplication::processEvents(QEventLoop::WaitForMoreEvents, 50);
      if (!fitting->runner()->hasResult()) fail(line, "no fit ended: " + fitting->lastError());
      if (command == "kill-while-fitting") fail(line, "the fit ended without an iteration");
    } else if (command == "kill") {
      std::raise(SIGKILL);
    } else if (command == "tool" && words.size() == 2 && tools.count(words[1])) {
      window.marking()->tools()->setTool(tools.at(words[1]));
    } else if (command == "click" && words.size() == 5) {
      bool ok[3] = {false, false, false};
      const Eigen::Vector3d lps(words[2].toDouble(&ok[0]), words[3].toDouble(&ok[1]),
                                words[4].toDouble(&ok[2]));
      if (!ok[0] || !ok[1] || !ok[2]) fail(line, "click needs a view and three numbers");
      click(window, words[1], lps, line);
    } else if (command == "save-markers" && words.size() == 2) {
      if (!window.marking()->saveMarkups(words[1])) fail(line, "could not save " + words[1]);
    } else if (command == "save-project" && words.size() == 2) {
      if (!window.session()->saveProject(words[1])) fail(line, "could not save " + words[1]);
    } else if (command == "screenshot" && words.size() == 2) {
      QApplication::processEvents();
      if (!window.grab().save(words[1])) fail(line, "cannot write " + words[1]);
    } else if (command == "touch" && words.size() == 2) {
      QFile done(words[1]);
      if (!done.open(QIODevice::WriteOnly)) fail(line, "cannot write " + words[1]);
    } else if (command == "quit") {
      QApplication::quit();
      return;
    } else {
      fail(line, "unknown command or wrong arguments: " + words.join(' '));
    }
  }
}

}  // namespace pf
