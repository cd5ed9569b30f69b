// plasticfit [--demo] [VOLUME] [MESH...]: the PlasticFit application.
#include "app/gui/command_line.h"
#include "app/gui/main_window.h"

#include <QApplication>
#include <QMessageBox>
#include <QSurfaceFormat>
#include <QTimer>
#include <QVTKOpenGLNativeWidget.h>

int main(int argc, char** argv) {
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
    if (arguments.demo) window.openDemo();
    if (!arguments.volume.isEmpty()) window.openVolume(arguments.volume);
    for (const QString& mesh : arguments.meshes) window.openMesh(mesh);
  });
  return QApplication::exec();
}
