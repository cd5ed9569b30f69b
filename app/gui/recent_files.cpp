#include "app/gui/recent_files.h"

#include <QFileInfo>
#include <QSettings>

namespace pf {
namespace {

constexpr int max_recent_files = 10;
constexpr const char* settings_key = "recentFiles";

}  // namespace

QStringList recent_files() { return QSettings().value(settings_key).toStringList(); }

void add_recent_file(const QString& path) {
  const QString absolute = QFileInfo(path).absoluteFilePath();
  QStringList files = recent_files();
  files.removeAll(absolute);
  files.prepend(absolute);
  while (files.size() > max_recent_files) files.removeLast();
  QSettings().setValue(settings_key, files);
}

void clear_recent_files() { QSettings().remove(settings_key); }

}  // namespace pf
