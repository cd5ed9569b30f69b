#include "tests/baselines/anatomy_cases.h"

#include "app/cli/evaluation_inputs.h"
#include "app/cli/mask_surface.h"
#include "core/imaging/surface_voxelization.h"
#include "io/volume/volume_reader.h"
#include "tests/baselines/marker_layouts.h"
#include "tests/fit/kidney_case.h"

#include <stdexcept>

namespace pf::baselines {

namespace {

Volume sum_of(const Volume& a, const Volume& b) {
  Volume sum = a;
  for (std::size_t v = 0; v < sum.voxels.size(); ++v) sum.voxels[v] += b.voxels[v];
  return sum;
}

void mirror_across_x(Mesh& surface, double x) {
  surface.vertices.col(0) = (2.0 * x - surface.vertices.col(0).array()).matrix();
  surface.triangles.col(1).swap(surface.triangles.col(2));  // keep the triangles outward
}

Vertices moved(const Vertices& vertices, const Eigen::Isometry3d& motion) {
  return (vertices * motion.linear().transpose()).rowwise() + motion.translation().transpose();
}

}  // namespace

BinaryMask label_organ(const Volume& label_map, int label) {
  const BinaryMask above = threshold_above(label_map, label - 0.5f);
  const BinaryMask beyond = threshold_above(label_map, label + 0.5f);
  BinaryMask organ = above;
  for (std::size_t v = 0; v < organ.inside.size(); ++v)
    organ.inside[v] = above.inside[v] && !beyond.inside[v];
  organ = fill_cavities(largest_component(organ));
  if (organ.count() == 0)
    throw std::invalid_argument(label_map.source + ": no voxel has the label " +
                                std::to_string(label));
  return organ;
}

AnatomyCase brain_case(const std::string& test_data, int template_vertices) {
  AnatomyCase c;
  c.name = "brain";
  c.subject =
      cli::read_organ_mask(test_data + "/volumes/kmeans-t1/KmeansTest_T1RawSkullStrip.nii.gz");
  // As resources/demo/make_demo.sh makes the demo's template, with fewer vertices.
  const std::string mni = test_data + "/volumes/mni152/mni_icbm152_";
  const BinaryMask brain =
      threshold_above(sum_of(read_volume(mni + "gm_tal_nlin_sym_09a_converted.nii.gz"),
                             read_volume(mni + "wm_tal_nlin_sym_09a_converted.nii.gz")),
                      51.0f);
  MaskSurfaceOptions options;
  options.smoothing_mm = 2.5;
  options.resample_mm = 2.5;
  options.target_vertices = template_vertices;
  c.template_surface = mask_surface(brain, options);
  c.template_surface.vertices =
      centroid_and_volume_placement(fill_cavities(largest_component(brain)), c.subject)
          .apply(c.template_surface.vertices);
  c.slice_spacing_mm = 10.0;
  c.points_per_slice = 10;
  return c;
}

AnatomyCase kidney_case(const std::string& name, const std::string& label_map,
                        int template_vertices) {
  const Volume labels = read_volume(label_map);
  const BinaryMask left = label_organ(labels, 3);
  AnatomyCase c;
  c.name = name;
  c.subject = label_organ(labels, 2);
  c.region = MaskRegion::inside_field_of_view;
  MaskSurfaceOptions options;
  options.smoothing_mm = 2.0;
  options.resample_mm = 1.5;
  options.target_vertices = template_vertices;
  c.template_surface = mask_surface(left, options);
  mirror_across_x(c.template_surface,
                  0.5 * (left.centroid_lps().x() + c.subject.centroid_lps().x()));
  c.slice_spacing_mm = 6.0;
  c.points_per_slice = 8;
  return c;
}

AnatomyCase synthetic_kidney_case() {
  const test::KidneyCase kidney = test::kidney_case(3, 20.0, 300);
  AnatomyCase c;
  c.name = "synthetic-kidney";
  c.template_tets = kidney.template_mesh;
  c.template_surface.triangles = kidney.template_mesh.triangles;
  c.template_surface.vertices =
      kidney.template_mesh.vertices.topRows(kidney.template_mesh.triangles.maxCoeff() + 1);
  Mesh truth = c.template_surface;
  for (Eigen::Index v = 0; v < truth.vertices.rows(); ++v)
    truth.vertices.row(v) = kidney.map(c.template_surface.vertices.row(v).transpose()).transpose();
  // Dice on a 1 mm grid around the truth.
  const Eigen::Vector3d low =
      (truth.vertices.colwise().minCoeff().transpose().array() - 3.0).matrix();
  const Eigen::Vector3d high =
      (truth.vertices.colwise().maxCoeff().transpose().array() + 3.0).matrix();
  Eigen::Matrix4d grid = Eigen::Matrix4d::Identity();
  grid.topRightCorner<3, 1>() = low;
  const Eigen::Vector3i size = (high - low).array().ceil().cast<int>();
  c.subject = voxelize_surface(truth.vertices, truth.triangles, {size[0], size[1], size[2]}, grid);
  c.truth = truth;
  c.known_markers = LayoutMarkers{"known-300", kidney.input.landmarks, kidney.input.icp_targets};
  return c;
}

AnatomyCase moved_copy(const AnatomyCase& original, const Eigen::Isometry3d& motion) {
  AnatomyCase c = original;
  c.name = original.name + "-moved";
  c.moved_from = original.name;
  c.motion = motion;
  c.subject.voxel_to_lps = motion.matrix() * original.subject.voxel_to_lps;
  if (c.truth) c.truth->vertices = moved(original.truth->vertices, motion);
  if (c.known_markers) {
    for (MarkerPair& l : c.known_markers->landmarks) l.target = motion * l.target;
    for (Eigen::Vector3d& z : c.known_markers->icp) z = motion * z;
  }
  return c;
}

std::vector<LayoutMarkers> marker_layouts(const AnatomyCase& c) {
  if (c.known_markers) return {*c.known_markers};
  std::vector<LayoutMarkers> layouts;
  for (const MarkerPlacement placement :
       {MarkerPlacement::voxel_faces, MarkerPlacement::voxel_centres}) {
    const std::string where = placement == MarkerPlacement::voxel_faces ? "faces" : "centres";
    SliceLayout slices;
    slices.slice_spacing_mm = c.slice_spacing_mm;
    slices.points_per_slice = c.points_per_slice;
    slices.placement = placement;
    const std::vector<Eigen::Vector3d> outline = slice_contour_markers(c.subject, slices);
    const std::vector<MarkerPair> landmarks =
        principal_axis_landmarks(c.template_surface, c.subject, placement);
    layouts.push_back({"slices-" + where, landmarks, outline});
    layouts.push_back({"sparse-" + where, landmarks, sparse_subset(outline, 50, 5)});
  }
  return layouts;
}

}  // namespace pf::baselines
