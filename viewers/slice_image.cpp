#include "viewers/slice_image.h"

#include "viewers/volume_to_vtk.h"

#include <vtkImageActor.h>
#include <vtkImageData.h>
#include <vtkImageMapper3D.h>
#include <vtkImageProperty.h>
#include <vtkImageReslice.h>
#include <vtkMatrix4x4.h>
#include <vtkTransform.h>

#include <Eigen/LU>

namespace pf {

SliceImage::SliceImage(SliceOrientation orientation)
    : orientation_(orientation),
      placeholder_(vtkSmartPointer<vtkImageData>::New()),
      reslice_(vtkSmartPointer<vtkImageReslice>::New()),
      actor_(vtkSmartPointer<vtkImageActor>::New()) {
  // A one-voxel placeholder keeps the pipeline valid (and VTK quiet) while there is no scan.
  placeholder_->SetDimensions(1, 1, 1);
  placeholder_->AllocateScalars(VTK_FLOAT, 1);
  reslice_->SetInputData(placeholder_);
  reslice_->SetOutputDimensionality(2);
  reslice_->SetInterpolationModeToLinear();
  reslice_->AutoCropOutputOff();
  actor_->GetMapper()->SetInputConnection(reslice_->GetOutputPort());
  actor_->GetProperty()->SetInterpolationTypeToLinear();
  actor_->VisibilityOff();
}

SliceImage::~SliceImage() = default;

void SliceImage::setVolume(const Volume* volume, vtkImageData* image) {
  volume_ = volume;
  if (!volume || !image) {
    volume_ = nullptr;
    reslice_->SetInputData(placeholder_);
    actor_->VisibilityOff();
    return;
  }
  reslice_->SetInputData(image);
  auto lps_to_voxel = vtkSmartPointer<vtkTransform>::New();
  lps_to_voxel->SetMatrix(to_vtk_matrix(volume->voxel_to_lps.inverse()));
  reslice_->SetResliceTransform(lps_to_voxel);
  // Outside the scan shows as the darkest intensity rather than an arbitrary zero.
  reslice_->SetBackgroundLevel(volume->value_range()[0]);
  actor_->VisibilityOn();
  setPlanePoint(volume_centre(*volume));
}

void SliceImage::setPlanePoint(const Eigen::Vector3d& lps) {
  if (!volume_) return;
  grid_ = slice_grid(*volume_, orientation_, lps);
  reslice_->SetResliceAxes(to_vtk_matrix(grid_.plane_to_lps));
  reslice_->SetOutputSpacing(grid_.spacing, grid_.spacing, grid_.spacing);
  reslice_->SetOutputOrigin(grid_.uv_origin.x(), grid_.uv_origin.y(), 0.0);
  reslice_->SetOutputExtent(0, grid_.columns - 1, 0, grid_.rows - 1, 0, 0);
  actor_->SetUserMatrix(to_vtk_matrix(grid_.plane_to_lps));
}

void SliceImage::setWindowLevel(const WindowLevel& wl) {
  actor_->GetProperty()->SetColorWindow(wl.window);
  actor_->GetProperty()->SetColorLevel(wl.level);
}

vtkImageActor* SliceImage::actor() const { return actor_; }

}  // namespace pf
