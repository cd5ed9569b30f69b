#include "app/gui/file_kinds.h"

#include "io/mesh/mesh_io.h"

#include <QFileInfo>
#include <QStringList>

namespace pf {
namespace {

const QStringList& volume_suffixes() {
  static const QStringList suffixes{".nii", ".nii.gz", ".dcm", ".ima"};
  return suffixes;
}

bool has_suffix(const QString& path, const QString& suffix) {
  return path.endsWith(suffix, Qt::CaseInsensitive);
}

}  // namespace

FileKind file_kind(const QString& path) {
  if (QFileInfo(path).isDir()) return FileKind::Volume;
  if (has_suffix(path, ".plasticfit")) return FileKind::Project;
  for (const QString& suffix : volume_suffixes())
    if (has_suffix(path, suffix)) return FileKind::Volume;
  for (const std::string& extension : mesh_file_extensions()) {
    QString suffix = QString::fromStdString(extension);
    if (!suffix.startsWith('.')) suffix.prepend('.');
    if (has_suffix(path, suffix)) return FileKind::Mesh;
  }
  return FileKind::Unknown;
}

QString volume_file_filter() {
  QStringList patterns;
  for (const QString& suffix : volume_suffixes()) patterns << "*" + suffix;
  return QString("Scans (%1);;All files (*)").arg(patterns.join(' '));
}

QString mesh_file_filter() {
  QStringList patterns;
  for (const std::string& extension : mesh_file_extensions()) {
    QString suffix = QString::fromStdString(extension);
    if (!suffix.startsWith('.')) suffix.prepend('.');
    patterns << "*" + suffix;
  }
  return QString("Meshes (%1);;All files (*)").arg(patterns.join(' '));
}

}  // namespace pf
