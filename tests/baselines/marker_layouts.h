#pragma once
// Marker layouts as clinicians place them, generated from a subject's label mask with fixed
// seeds: outlines on slices every few millimetres, a sparse set, and landmarks at the poles of
// the principal axes; each marker either on the mask's boundary (a voxel face) or at the centre
// of the boundary voxel (how a click on a voxel lands).
#include "core/imaging/binary_mask.h"
#include "core/types/markers.h"
#include "core/types/mesh.h"

#include <Eigen/Core>

#include <vector>

namespace pf::baselines {

enum class MarkerPlacement { voxel_faces, voxel_centres };

struct SliceLayout {
  double slice_spacing_mm = 8.0;  // along each voxel axis (axial, coronal, sagittal)
  int points_per_slice = 10;      // evenly along the slice's outlines together
  double min_contour_mm = 10.0;   // shorter outlines (specks, tips) get no points
  MarkerPlacement placement = MarkerPlacement::voxel_faces;
  unsigned seed = 1;  // where the first slice and each slice's first point fall
};

// Points on the outlines of slices every slice_spacing_mm across each voxel axis: at outline
// vertices (the mid-points of the faces between an inside voxel and an outside one) or at the
// centre of that inside voxel, in LPS mm; none on the grid's border (where a crop cuts the
// organ). Deterministic for a seed. Throws
// std::invalid_argument for an empty mask or a layout out of range.
std::vector<Eigen::Vector3d> slice_contour_markers(const BinaryMask& mask,
                                                   const SliceLayout& layout);

// `count` of the markers (all when fewer), a seeded random choice in their order.
std::vector<Eigen::Vector3d> sparse_subset(const std::vector<Eigen::Vector3d>& markers, int count,
                                           unsigned seed);

// A solid's centroid and principal axes (columns, largest second moment first), in LPS mm.
struct PrincipalAxes {
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  Eigen::Matrix3d axes = Eigen::Matrix3d::Identity();
};
PrincipalAxes principal_axes(const BinaryMask& mask);
// Of the solid a closed, outward-oriented surface bounds (exact volume moments).
PrincipalAxes principal_axes(const Mesh& closed_surface);

// Up to six landmarks: where the line through the template's centroid along each of its
// principal axes leaves the template surface last (template point), and where the line through
// the mask's centroid along the mask's most parallel axis, signed alike, leaves the mask last
// (target: on the voxel face or at the last inside voxel's centre). Poles along principal axes
// are consistent between subjects where extreme points are not (a flat top's extreme point
// wanders). A pole where the line leaves the grid (a crop, not the organ) is left out. Throws
// std::invalid_argument when a line misses the template surface.
std::vector<MarkerPair> principal_axis_landmarks(const Mesh& template_surface,
                                                 const BinaryMask& mask, MarkerPlacement placement);

}  // namespace pf::baselines
