#pragma once
// Which kind of file a path holds, from its name: what drag-and-drop, the command line and the
// recent-files menu use to decide between "open as scan" and "open as template mesh".
#include <QString>

namespace pf {

enum class FileKind { Volume, Mesh, Project, Unknown };

// Volumes: NIfTI (.nii, .nii.gz), DICOM files (.dcm, .ima) and folders (a DICOM series).
// Meshes: every extension pf::read_mesh understands. Projects: .plasticfit.
FileKind file_kind(const QString& path);

// The file dialog filters for scans and meshes, e.g. "Meshes (*.obj *.stl ...)".
QString volume_file_filter();
QString mesh_file_filter();

}  // namespace pf
