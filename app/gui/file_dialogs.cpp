#include "app/gui/file_dialogs.h"

#include <QDir>
#include <QFileDialog>
#include <QFileInfo>
#include <QSettings>

namespace pf {
namespace {

const char* const folder_key = "dialogs/last_folder";

QString remembered(const QString& path) {
  if (!path.isEmpty()) remember_dialog_folder(path);
  return path;
}

}  // namespace

QString dialog_folder() {
  const QString folder = QSettings().value(folder_key).toString();
  return !folder.isEmpty() && QFileInfo(folder).isDir() ? folder : QDir::homePath();
}

void remember_dialog_folder(const QString& path) {
  const QFileInfo info(path);
  QSettings().setValue(folder_key, info.isDir() ? info.absoluteFilePath() : info.absolutePath());
}

QString choose_open_file(QWidget* parent, const QString& title, const QString& filter) {
  return remembered(QFileDialog::getOpenFileName(parent, title, dialog_folder(), filter));
}

QStringList choose_open_files(QWidget* parent, const QString& title, const QString& filter) {
  const QStringList paths = QFileDialog::getOpenFileNames(parent, title, dialog_folder(), filter);
  if (!paths.isEmpty()) remember_dialog_folder(paths.front());
  return paths;
}

QString choose_save_file(QWidget* parent, const QString& title, const QString& suggested,
                         const QString& filter) {
  const QString start =
      QFileInfo(suggested).isAbsolute() ? suggested : QDir(dialog_folder()).filePath(suggested);
  return remembered(QFileDialog::getSaveFileName(parent, title, start, filter));
}

QString choose_folder(QWidget* parent, const QString& title) {
  return remembered(QFileDialog::getExistingDirectory(parent, title, dialog_folder()));
}

}  // namespace pf
