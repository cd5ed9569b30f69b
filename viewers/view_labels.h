#pragma once
// The text of a slice view: the anatomical letter at the middle of each edge (as in 3D Slicer)
// and a title line in the upper-left corner. Internal to pf_viewers.
#include <vtkSmartPointer.h>

#include <array>
#include <string>

class vtkRenderer;
class vtkTextActor;

namespace pf {

class ViewLabels {
 public:
  explicit ViewLabels(vtkRenderer* renderer);
  ~ViewLabels();

  void setEdgeLetters(char top, char bottom, char left, char right);
  void setTitle(const std::string& title);

 private:
  std::array<vtkSmartPointer<vtkTextActor>, 4> edges_;  // top, bottom, left, right
  vtkSmartPointer<vtkTextActor> title_;
};

}  // namespace pf
