#include "viewers/view_labels.h"

#include <vtkCoordinate.h>
#include <vtkRenderer.h>
#include <vtkTextActor.h>
#include <vtkTextProperty.h>

namespace pf {
namespace {

vtkSmartPointer<vtkTextActor> make_label(vtkRenderer* renderer, double x, double y, int horizontal,
                                         int vertical) {
  auto label = vtkSmartPointer<vtkTextActor>::New();
  label->GetPositionCoordinate()->SetCoordinateSystemToNormalizedViewport();
  label->GetPositionCoordinate()->SetValue(x, y);
  vtkTextProperty* text = label->GetTextProperty();
  text->SetFontSize(16);
  text->SetColor(0.95, 0.9, 0.55);
  text->SetJustification(horizontal);
  text->SetVerticalJustification(vertical);
  label->PickableOff();
  renderer->AddViewProp(label);
  return label;
}

}  // namespace

ViewLabels::ViewLabels(vtkRenderer* renderer) {
  edges_[0] = make_label(renderer, 0.5, 0.99, VTK_TEXT_CENTERED, VTK_TEXT_TOP);
  edges_[1] = make_label(renderer, 0.5, 0.01, VTK_TEXT_CENTERED, VTK_TEXT_BOTTOM);
  edges_[2] = make_label(renderer, 0.01, 0.5, VTK_TEXT_LEFT, VTK_TEXT_CENTERED);
  edges_[3] = make_label(renderer, 0.99, 0.5, VTK_TEXT_RIGHT, VTK_TEXT_CENTERED);
  title_ = make_label(renderer, 0.01, 0.99, VTK_TEXT_LEFT, VTK_TEXT_TOP);
}

ViewLabels::~ViewLabels() = default;

void ViewLabels::setEdgeLetters(char top, char bottom, char left, char right) {
  const char letters[4] = {top, bottom, left, right};
  for (int e = 0; e < 4; ++e) edges_[e]->SetInput(std::string(1, letters[e]).c_str());
}

void ViewLabels::setTitle(const std::string& title) { title_->SetInput(title.c_str()); }

}  // namespace pf
