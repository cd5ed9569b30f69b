#include "app/cli/mask_surface.h"

#include "core/geometry/mesh_topology.h"
#include "core/meshing/isotropic_remesh.h"

#include <vtkCellArray.h>
#include <vtkCleanPolyData.h>
#include <vtkFlyingEdges3D.h>
#include <vtkIdList.h>
#include <vtkImageData.h>
#include <vtkImageGaussianSmooth.h>
#include <vtkImageResample.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkPolyDataConnectivityFilter.h>
#include <vtkQuadricDecimation.h>
#include <vtkSmartPointer.h>
#include <vtkTriangleFilter.h>
#include <vtkWindowedSincPolyDataFilter.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace pf {

namespace {

template <typename T>
vtkSmartPointer<T> make() {
  return vtkSmartPointer<T>::New();
}

// The mask as a float image in a frame aligned with its voxel axes (true spacing), so the
// Gaussian is isotropic in mm; `direction` and the origin map it to LPS afterwards. Padded with
// `pad` empty voxels on every side so that an organ touching the grid's border still gets a
// closed surface.
vtkSmartPointer<vtkImageData> mask_image(const BinaryMask& mask, const Eigen::Vector3d& spacing,
                                         int pad) {
  auto image = make<vtkImageData>();
  image->SetDimensions(mask.size[0] + 2 * pad, mask.size[1] + 2 * pad, mask.size[2] + 2 * pad);
  image->SetSpacing(spacing.x(), spacing.y(), spacing.z());
  image->SetOrigin(-pad * spacing.x(), -pad * spacing.y(), -pad * spacing.z());
  image->AllocateScalars(VTK_FLOAT, 1);
  auto* values = static_cast<float*>(image->GetScalarPointer());
  std::fill_n(values, image->GetNumberOfPoints(), 0.0f);
  std::size_t v = 0;
  for (int k = 0; k < mask.size[2]; ++k) {
    for (int j = 0; j < mask.size[1]; ++j) {
      for (int i = 0; i < mask.size[0]; ++i, ++v) {
        *static_cast<float*>(image->GetScalarPointer(i + pad, j + pad, k + pad)) = mask.inside[v];
      }
    }
  }
  return image;
}

Mesh to_mesh(vtkPolyData* surface, const Eigen::Matrix3d& direction,
             const Eigen::Vector3d& origin) {
  Mesh mesh;
  mesh.vertices.resize(surface->GetNumberOfPoints(), 3);
  for (vtkIdType p = 0; p < surface->GetNumberOfPoints(); ++p) {
    double xyz[3];
    surface->GetPoint(p, xyz);
    mesh.vertices.row(p) =
        (origin + direction * Eigen::Vector3d(xyz[0], xyz[1], xyz[2])).transpose();
  }
  vtkCellArray* polys = surface->GetPolys();
  mesh.triangles.resize(polys->GetNumberOfCells(), 3);
  auto ids = make<vtkIdList>();
  polys->InitTraversal();
  for (Eigen::Index t = 0; polys->GetNextCell(ids); ++t) {
    for (int c = 0; c < 3; ++c) mesh.triangles(t, c) = static_cast<int>(ids->GetId(c));
  }
  return mesh;
}

}  // namespace

Mesh mask_surface(const BinaryMask& input, const MaskSurfaceOptions& options) {
  const BinaryMask mask = fill_cavities(largest_component(input));
  if (mask.count() == 0) throw std::runtime_error("the mask is empty: there is no surface to make");

  const Eigen::Vector3d spacing = mask.voxel_to_lps.topLeftCorner<3, 3>().colwise().norm();
  const Eigen::Matrix3d direction =
      mask.voxel_to_lps.topLeftCorner<3, 3>() * spacing.cwiseInverse().asDiagonal();
  const Eigen::Vector3d origin = mask.voxel_to_lps.topRightCorner<3, 1>();

  auto smooth = make<vtkImageGaussianSmooth>();
  const int pad = 2 + static_cast<int>(std::ceil(3 * options.smoothing_mm / spacing.minCoeff()));
  smooth->SetInputData(mask_image(mask, spacing, pad));
  smooth->SetDimensionality(3);
  smooth->SetStandardDeviations(options.smoothing_mm / spacing.x(),
                                options.smoothing_mm / spacing.y(),
                                options.smoothing_mm / spacing.z());
  smooth->SetRadiusFactors(3, 3, 3);

  auto resample = make<vtkImageResample>();
  resample->SetInputConnection(smooth->GetOutputPort());
  resample->SetDimensionality(3);
  for (int axis = 0; axis < 3; ++axis) resample->SetAxisOutputSpacing(axis, options.resample_mm);
  resample->SetInterpolationModeToLinear();

  auto iso = make<vtkFlyingEdges3D>();
  iso->SetInputConnection(resample->GetOutputPort());
  iso->SetValue(0, 0.5);
  iso->ComputeNormalsOff();
  iso->ComputeGradientsOff();
  iso->ComputeScalarsOff();

  auto largest = make<vtkPolyDataConnectivityFilter>();
  largest->SetInputConnection(iso->GetOutputPort());
  largest->SetExtractionModeToLargestRegion();

  auto clean = make<vtkCleanPolyData>();
  clean->SetInputConnection(largest->GetOutputPort());
  clean->PointMergingOn();
  clean->SetTolerance(0.0);

  auto triangles = make<vtkTriangleFilter>();
  triangles->SetInputConnection(clean->GetOutputPort());
  triangles->Update();

  vtkAlgorithmOutput* last = triangles->GetOutputPort();
  auto decimate = make<vtkQuadricDecimation>();
  const vtkIdType points = triangles->GetOutput()->GetNumberOfPoints();
  if (options.target_vertices > 0 && points > options.target_vertices) {
    decimate->SetInputConnection(last);
    decimate->SetTargetReduction(1.0 - static_cast<double>(options.target_vertices) / points);
    decimate->VolumePreservationOn();
    last = decimate->GetOutputPort();
  }

  // Windowed-sinc smoothing evens out the triangles that iso-surfacing and decimation leave.
  auto relax = make<vtkWindowedSincPolyDataFilter>();
  relax->SetInputConnection(last);
  relax->SetNumberOfIterations(20);
  relax->SetPassBand(0.1);
  relax->NonManifoldSmoothingOn();
  relax->NormalizeCoordinatesOn();
  relax->BoundarySmoothingOff();
  relax->FeatureEdgeSmoothingOff();
  relax->Update();

  const Mesh relaxed = to_mesh(relax->GetOutput(), direction, origin);
  const int vertex_count = options.target_vertices > 0 ? options.target_vertices
                                                       : static_cast<int>(relaxed.vertices.rows());
  Mesh mesh =
      remesh_isotropic(relaxed.vertices, relaxed.triangles,
                       edge_length_for_vertex_count(
                           surface_area(relaxed.vertices, relaxed.triangles), vertex_count));
  if (enclosed_volume(mesh.vertices, mesh.triangles) < 0) {
    mesh.triangles.col(1).swap(mesh.triangles.col(2));
  }
  const SurfaceTopology topology = analyze_surface(mesh.vertices, mesh.triangles);
  if (!topology.closed_manifold() || topology.components != 1) {
    throw std::runtime_error("the iso-surface is not one closed manifold shell: " +
                             topology.describe());
  }
  return mesh;
}

SimilarityTransform centroid_and_volume_placement(const BinaryMask& own, const BinaryMask& target) {
  SimilarityTransform placement;
  placement.scale =
      std::cbrt((target.count() * target.voxel_volume()) / (own.count() * own.voxel_volume()));
  placement.translation = target.centroid_lps() - placement.scale * own.centroid_lps();
  return placement;
}

}  // namespace pf
