#pragma once
// The main window's size, position and dock layout across sessions (QSettings), and the size
// of a first start, which leaves the title bar, the status bar and a panel on the screen.
#include <QSize>

class QMainWindow;

namespace pf {

// 1400 x 900 where it fits, else the screen's available area less room for the window frame
// and title bar (so a 1000-pixel-high screen shows the whole window, status bar included).
QSize default_window_size(const QSize& available);

// The saved geometry and dock/toolbar state, or default_window_size() on the window's screen
// when there is none; call once every dock and toolbar exists (Qt matches them by objectName).
void restore_window_layout(QMainWindow* window);
void save_window_layout(const QMainWindow* window);

}  // namespace pf
