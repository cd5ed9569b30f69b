#include "viewers/four_up_view.h"

#include "viewers/slice_view.h"
#include "viewers/volume_view_3d.h"

#include <QGridLayout>

namespace pf {

FourUpView::FourUpView(ViewerScene* scene, QWidget* parent)
    : QWidget(parent),
      axial_(new SliceView(scene, SliceOrientation::Axial, this)),
      coronal_(new SliceView(scene, SliceOrientation::Coronal, this)),
      sagittal_(new SliceView(scene, SliceOrientation::Sagittal, this)),
      view_3d_(new VolumeView3D(scene, this)) {
  auto* grid = new QGridLayout(this);
  grid->setContentsMargins(0, 0, 0, 0);
  grid->setSpacing(2);
  grid->addWidget(axial_, 0, 0);
  grid->addWidget(view_3d_, 0, 1);
  grid->addWidget(sagittal_, 1, 0);
  grid->addWidget(coronal_, 1, 1);
}

SliceView* FourUpView::sliceView(SliceOrientation orientation) const {
  switch (orientation) {
    case SliceOrientation::Axial:
      return axial_;
    case SliceOrientation::Coronal:
      return coronal_;
    case SliceOrientation::Sagittal:
      return sagittal_;
  }
  return nullptr;
}

void FourUpView::resetViews() {
  for (SliceOrientation orientation : all_slice_orientations) sliceView(orientation)->resetView();
  view_3d_->resetView();
}

}  // namespace pf
