#include "viewers/volume_to_vtk.h"

#include <vtkFloatArray.h>
#include <vtkImageData.h>
#include <vtkMatrix4x4.h>
#include <vtkPointData.h>

namespace pf {

vtkSmartPointer<vtkImageData> voxel_space_image(const std::shared_ptr<const Volume>& volume) {
  auto scalars = vtkSmartPointer<vtkFloatArray>::New();
  scalars->SetName("intensity");
  // VTK's API is not const-correct; the viewers never write into the image.
  scalars->SetArray(const_cast<float*>(volume->voxels.data()),
                    static_cast<vtkIdType>(volume->voxels.size()), /*save=*/1);
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(volume->size[0], volume->size[1], volume->size[2]);
  image->SetOrigin(0, 0, 0);
  image->SetSpacing(1, 1, 1);
  image->GetPointData()->SetScalars(scalars);
  return image;
}

vtkSmartPointer<vtkMatrix4x4> to_vtk_matrix(const Eigen::Matrix4d& matrix) {
  auto m = vtkSmartPointer<vtkMatrix4x4>::New();
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) m->SetElement(r, c, matrix(r, c));
  return m;
}

}  // namespace pf
