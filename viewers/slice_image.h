#pragma once
// One resliced anatomical plane of the scan as a vtkImageActor placed in LPS world (mm):
// vtkImageReslice samples the voxel-space image through inverse(voxel_to_lps) on the plane's
// grid, and the actor's user matrix puts the 2D result back on the plane. Used by the slice views
// and, as textured planes, by the 3D view. Internal to pf_viewers.
#include "core/types/volume.h"
#include "viewers/slice_geometry.h"
#include "viewers/window_level.h"

#include <vtkSmartPointer.h>

class vtkImageActor;
class vtkImageData;
class vtkImageReslice;

namespace pf {

class SliceImage {
 public:
  explicit SliceImage(SliceOrientation orientation);
  ~SliceImage();
  SliceImage(const SliceImage&) = delete;
  SliceImage& operator=(const SliceImage&) = delete;

  // `image` is the voxel-space image of `volume` (see voxel_space_image); null hides the slice.
  void setVolume(const Volume* volume, vtkImageData* image);
  void setPlanePoint(const Eigen::Vector3d& lps);
  void setWindowLevel(const WindowLevel& wl);

  vtkImageActor* actor() const;
  // The grid of the current plane (valid once a volume is set).
  const SliceGrid& grid() const { return grid_; }

 private:
  SliceOrientation orientation_;
  const Volume* volume_ = nullptr;
  SliceGrid grid_;
  vtkSmartPointer<vtkImageData> placeholder_;
  vtkSmartPointer<vtkImageReslice> reslice_;
  vtkSmartPointer<vtkImageActor> actor_;
};

}  // namespace pf
