#include "app/gui/demo_files.h"

#include <QDir>
#include <QFileInfo>

namespace pf {

QStringList demo_folder_candidates(const QString& application_dir) {
  const QString relocated =
      QDir::cleanPath(application_dir + "/../" PLASTICFIT_INSTALL_DATADIR "/plasticfit/demo");
  const QStringList installed{relocated, QStringLiteral(PLASTICFIT_INSTALLED_DEMO_DIR)};
  const QString source = QStringLiteral(PLASTICFIT_SOURCE_DEMO_DIR);
  const QString build_tree = QDir::cleanPath(QStringLiteral(PLASTICFIT_BINARY_DIR));
  const bool in_build_tree = QDir::cleanPath(application_dir).startsWith(build_tree);
  QStringList candidates =
      in_build_tree ? QStringList{source} + installed : installed + QStringList{source};
  candidates.removeDuplicates();
  return candidates;
}

DemoFiles find_demo_files(const QString& application_dir) {
  for (const QString& folder : demo_folder_candidates(application_dir)) {
    const QDir dir(folder);
    const QString scan = dir.filePath(demo_scan_name);
    const QString mesh = dir.filePath(demo_mesh_name);
    const QString icp = dir.filePath(demo_icp_name);
    if (QFileInfo::exists(scan) && QFileInfo::exists(mesh))
      return {scan, mesh, QFileInfo::exists(icp) ? icp : QString()};
  }
  return {};
}

}  // namespace pf
