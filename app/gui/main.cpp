// plasticfit [--demo] [--restore] [--test-script FILE] [PROJECT | VOLUME [MESH...]]: the app.
#include "app/gui/command_line.h"
#include "app/gui/main_window.h"
#include "app/gui/session/project_session.h"
#include "app/gui/session/test_script.h"
#include "core/numerics/openblas_kernels.h"

#include <QApplication>
#include <QMessageBox>
#include <QSurfaceFormat>
#include <QTimer>
#include <QVTKOpenGLNativeWidget.h>

int main(int argc, char** argv) {
  pf::restart_with_openblas_kernels_for_this_cpu(argv);
  // VTK needs its OpenGL context format before the first window exists.
  QSurfaceFormat::setDefaultFormat(QVTKOpenGLNativeWidget::defaultFormat());
  QApplication application(argc, argv);
  QApplication::setOrganizationName("PlasticFit");
  QApplication::setApplicationName("PlasticFit");
  QApplication::setApplicationVersion(PLASTICFIT_VERSION);

  const pf::GuiArguments arguments = pf::parse_gui_arguments(QApplication::arguments());
  pf::MainWindow window;
  window.show();
  // Open after the event loop starts so the views have their size when they first render.
  QTimer::singleShot(0, &window, [&window, arguments] {
    if (!arguments.error.isEmpty()) {
      QMessageBox::critical(&window, "PlasticFit", arguments.error);
      return;
    }
    const QString crashed = pf::ProjectSession::crashedJournal();
    if (!crashed.isEmpty()) window.session()->offerRestore(crashed, !arguments.restore);
    if (arguments.demo) window.openDemo();
    if (!arguments.project.isEmpty()) window.session()->openProject(arguments.project);
    if (!arguments.volume.isEmpty()) window.openScan(arguments.volume);
    for (const QString& mesh : arguments.meshes) window.openMesh(mesh);
    if (!arguments.test_script.isEmpty()) pf::run_test_script(window, arguments.test_script);
  });
  return QApplication::exec();
}
