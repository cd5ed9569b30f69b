#pragma once
// The four views of one scene in 3D Slicer's "four-up" layout:
// axial (top left), 3D (top right), sagittal (bottom left), coronal (bottom right).
#include "viewers/slice_geometry.h"

#include <QWidget>

namespace pf {

class SliceView;
class ViewerScene;
class VolumeView3D;

class FourUpView : public QWidget {
  Q_OBJECT

 public:
  explicit FourUpView(ViewerScene* scene, QWidget* parent = nullptr);

  SliceView* sliceView(SliceOrientation orientation) const;
  VolumeView3D* view3D() const { return view_3d_; }
  void resetViews();

 private:
  SliceView* axial_;
  SliceView* coronal_;
  SliceView* sagittal_;
  VolumeView3D* view_3d_;
};

}  // namespace pf
