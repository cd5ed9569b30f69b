#pragma once
// Where the demo case (scan.nii.gz + brain_template.obj, and brain_case/icp.csv: ICP markers on
// the brain's boundary in the scan) is: installed beside the program
// (<prefix>/share/plasticfit/demo, also when the install tree was moved), at the configured
// install prefix, or in the source tree when running from the build tree.
#include <QString>
#include <QStringList>

namespace pf {

struct DemoFiles {
  QString scan;
  QString mesh;
  QString icp;  // empty: not there
};

inline constexpr const char* demo_scan_name = "scan.nii.gz";
inline constexpr const char* demo_mesh_name = "brain_template.obj";
inline constexpr const char* demo_icp_name = "brain_case/icp.csv";

// The folders to look in, in order: the installed ones first unless `application_dir` is in the
// build tree.
QStringList demo_folder_candidates(const QString& application_dir);

// The first candidate folder holding both files; empty paths when none does.
DemoFiles find_demo_files(const QString& application_dir);

}  // namespace pf
