#include "app/gui/window_layout.h"

#include <QGuiApplication>
#include <QMainWindow>
#include <QScreen>
#include <QSettings>

namespace pf {
namespace {

const char* const geometry_key = "main_window/geometry";
const char* const state_key = "main_window/state";

}  // namespace

QSize default_window_size(const QSize& available) {
  // The frame's sides and its title bar, which the window's own size leaves out.
  const QSize frame(40, 80);
  return QSize(1400, 900).boundedTo(available - frame).expandedTo(QSize(640, 480));
}

void restore_window_layout(QMainWindow* window) {
  const QSettings settings;
  if (!window->restoreGeometry(settings.value(geometry_key).toByteArray())) {
    const QScreen* screen = QGuiApplication::primaryScreen();
    window->resize(screen ? default_window_size(screen->availableGeometry().size())
                          : QSize(1400, 900));
  }
  window->restoreState(settings.value(state_key).toByteArray());
}

void save_window_layout(const QMainWindow* window) {
  QSettings settings;
  settings.setValue(geometry_key, window->saveGeometry());
  settings.setValue(state_key, window->saveState());
}

}  // namespace pf
