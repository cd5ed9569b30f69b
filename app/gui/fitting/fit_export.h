#pragma once
// Exports of a fit's result in the scan's LPS mm, through io/mesh and the CLI's writers: the
// surface (.stl .obj .ply .vtp: the template surface's vertices and faces, moved), the tets
// (.vtu with the cell arrays s, principal_stretches and stretch_ratio; .veg; .node/.ele) and
// report.json.
#include "core/fit/plastic_fit.h"
#include "core/geometry/embedded_surface.h"
#include "core/types/volume.h"
#include "io/fit_case/fit_case.h"
#include "io/project/project.h"

#include <string>
#include <vector>

namespace pf {

// File dialog filters, e.g. "*.stl *.obj *.ply *.vtp".
std::vector<std::string> result_surface_extensions();
std::vector<std::string> result_tet_extensions();

// By the extension: a surface or a tet mesh. Throws pf::FileError naming `path` for another
// extension or a failed write.
void export_fit_result(const std::string& path, const FitInput& input, const FitResult& result);

// The case's high-resolution surface where the fit carried it (its triangles and, in OBJ, its
// UVs as given), as a surface by the extension. Throws pf::FileError naming `path`.
void export_high_resolution_result(const std::string& path, const FitInput& input,
                                   const FitResult& result, const EmbeddedSurface& surface);

// The result surface voxelized on `grid`'s grid (1 inside, 0 outside) as NIfTI (.nii, .nii.gz),
// to overlay on the scan in any viewer. Throws pf::FileError naming `path`.
void export_fit_label_map(const std::string& path, const FitInput& input, const FitResult& result,
                          const Volume& grid);

// report.json as `plasticfit-cli fit` writes it. Throws pf::FileError naming `path`.
void export_fit_report(const std::string& path, const FitCase& fit_case, const FitInput& input,
                       const FitResult& result, double seconds);

// A result saved before (a reopened project's, which may be a separation's): its surface or its
// tets (with the cell arrays they were saved with) by the extension, and its report.json.
// Throws pf::FileError naming the file that could not be read or written.
void export_saved_result(const std::string& path, const OrganResult& saved);
void export_saved_report(const std::string& path, const std::string& saved_report);

}  // namespace pf
