#pragma once
// The cases of the real-data accuracy benchmark (issue 14): a template surface, the subject's
// organ mask it is scored on, and the marker layouts a clinician would place on that mask;
// synthetic cases carry their truth (a known map of the template) and its markers instead.
#include "core/imaging/binary_mask.h"
#include "core/imaging/overlap_metrics.h"
#include "core/types/markers.h"
#include "core/types/mesh.h"

#include <Eigen/Geometry>

#include <optional>
#include <string>
#include <vector>

namespace pf::baselines {

// One layout's markers in the subject's scan.
struct LayoutMarkers {
  std::string layout;  // e.g. "slices-faces", "sparse-centres"
  std::vector<MarkerPair> landmarks;
  std::vector<Eigen::Vector3d> icp;
};

struct AnatomyCase {
  std::string name;       // "brain", "kidney-mr", ...; "<name>-moved" for a moved copy
  Mesh template_surface;  // closed, outward; the results keep its vertex order
  BinaryMask subject;     // the organ the results are scored on (Dice on its grid)
  MaskRegion region = MaskRegion::whole_boundary;
  double slice_spacing_mm = 8.0;  // of the slice layouts
  int points_per_slice = 10;
  // Synthetic cases: the tets to fit (else the fit job meshes the surface), the truth in
  // template vertex order, and its markers (the only layout).
  Mesh template_tets;
  std::optional<Mesh> truth;
  std::optional<LayoutMarkers> known_markers;
  // A moved copy: the motion of the scan and its markers, and the case it was made from.
  std::optional<Eigen::Isometry3d> motion;
  std::string moved_from;
};

// Cross-subject brain: a coarse template (about `template_vertices`) made like the demo's from
// the MNI152 grey + white matter maps (plasticfit-cli surface ... --align-to MASK), the subject
// the demo's skull-strip mask. `test_data`: the tests/data folder.
AnatomyCase brain_case(const std::string& test_data, int template_vertices = 1000);

// Left <-> right within one scan: the left kidney (label 3) mirrored across the sagittal plane
// half-way between the kidneys is the template, the right kidney (label 2) the subject; both
// are cut by the scan's crop planes, so it is scored inside the field of view. `label_map`: a
// TotalSegmentator label map.
AnatomyCase kidney_case(const std::string& name, const std::string& label_map,
                        int template_vertices = 600);

// The synthetic un-attached case with a known map: a sphere made kidney-like
// (tests/fit/kidney_case.h), 300 markers on the truth and its 6 extreme-point landmarks.
AnatomyCase synthetic_kidney_case();

// The case with its scan (and its markers) moved by `motion`; the template stays.
AnatomyCase moved_copy(const AnatomyCase& original, const Eigen::Isometry3d& motion);

// The layouts of the case: slice outlines every slice_spacing_mm and a sparse set of 50 of
// them, on voxel faces and at boundary voxel centres, each with the 6 principal-axis landmarks
// (fixed seeds); a synthetic case's known markers.
std::vector<LayoutMarkers> marker_layouts(const AnatomyCase& c);

// The voxels of one label of a label map: its largest component, cavities filled.
BinaryMask label_organ(const Volume& label_map, int label);

}  // namespace pf::baselines
