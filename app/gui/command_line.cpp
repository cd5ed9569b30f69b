#include "app/gui/command_line.h"

#include "app/gui/file_kinds.h"

#include <QCommandLineParser>

namespace pf {

GuiArguments parse_gui_arguments(const QStringList& arguments) {
  QCommandLineParser parser;
  parser.setApplicationDescription(
      "PlasticFit: fit anatomy templates to a patient's MRI or CT scan.");
  parser.addHelpOption();
  parser.addVersionOption();
  parser.addOption({"demo", "Open the demo scan and brain template."});
  parser.addOption(
      {"restore", "Restore the changes of a session that did not end properly without asking."});
  parser.addOption({"test-script", "Run the commands in FILE (for tests and demos).", "FILE"});
  parser.addPositionalArgument("volume", "A scan: NIfTI file (.nii, .nii.gz) or DICOM folder.",
                               "[VOLUME]");
  parser.addPositionalArgument("meshes", "Template meshes (.obj, .stl, .ply, .vtk, ...).",
                               "[MESH...]");
  parser.process(arguments);

  GuiArguments result;
  result.demo = parser.isSet("demo");
  result.restore = parser.isSet("restore");
  result.test_script = parser.value("test-script");
  for (const QString& path : parser.positionalArguments()) {
    switch (file_kind(path)) {
      case FileKind::Volume:
        if (!result.volume.isEmpty() || !result.meshes.isEmpty()) {
          result.error =
              QString("%1: only one scan can be opened, and it comes before the meshes").arg(path);
          return result;
        }
        result.volume = path;
        break;
      case FileKind::Mesh:
        result.meshes << path;
        break;
      case FileKind::Project:
        if (!result.project.isEmpty() || !result.volume.isEmpty() || !result.meshes.isEmpty()) {
          result.error = QString("%1: a project is opened on its own").arg(path);
          return result;
        }
        result.project = path;
        break;
      case FileKind::Unknown:
        result.error =
            QString("%1: not a scan (.nii, .nii.gz, DICOM), a mesh or a project (.plasticfit)")
                .arg(path);
        return result;
    }
  }
  return result;
}

}  // namespace pf
