#pragma once
// pf::Volume -> vtkImageData in voxel-index space (origin 0, spacing 1, identity direction).
// The voxel-to-LPS geometry is applied explicitly by the reslicing, because many VTK filters
// ignore vtkImageData's direction matrix. Internal to pf_viewers.
#include "core/types/volume.h"

#include <vtkSmartPointer.h>

#include <memory>

class vtkImageData;
class vtkMatrix4x4;

namespace pf {

// Shares the voxel buffer (no copy): `volume` must outlive the image.
vtkSmartPointer<vtkImageData> voxel_space_image(const std::shared_ptr<const Volume>& volume);

vtkSmartPointer<vtkMatrix4x4> to_vtk_matrix(const Eigen::Matrix4d& matrix);

}  // namespace pf
