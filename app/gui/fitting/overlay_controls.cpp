#include "app/gui/fitting/overlay_controls.h"

#include "app/gui/fitting/fit_review.h"

#include <QCheckBox>
#include <QColorDialog>
#include <QComboBox>
#include <QFormLayout>
#include <QGridLayout>
#include <QPushButton>

namespace pf {
namespace {

void paint_swatch(QPushButton* button, const QColor& color) {
  button->setStyleSheet(QString("background-color: %1").arg(color.name()));
}

}  // namespace

QPushButton* OverlayControls::colorButton(const QString& name, const QColor& color,
                                          void (FitReview::*apply)(const QColor&)) {
  auto* button = new QPushButton(this);
  button->setObjectName(name);
  button->setFixedWidth(36);
  button->setToolTip("Colour of the contours and of the 3D surface");
  paint_swatch(button, color);
  connect(button, &QPushButton::clicked, this, [this, button, apply] {
    const QColor chosen = QColorDialog::getColor(Qt::white, this, "Overlay colour");
    if (!chosen.isValid()) return;
    paint_swatch(button, chosen);
    (review_->*apply)(chosen);
  });
  return button;
}

OverlayControls::OverlayControls(FitReview* review, QWidget* parent)
    : QWidget(parent),
      review_(review),
      template_(new QCheckBox("Template", this)),
      result_(new QCheckBox("Result", this)),
      coloring_(new QComboBox(this)) {
  setObjectName("overlay_controls");
  template_->setObjectName("show_template");
  result_->setObjectName("show_result");
  coloring_->setObjectName("result_coloring");
  template_->setChecked(true);
  result_->setChecked(true);
  coloring_->addItem("Solid colour", int(ResultColoring::Solid));
  coloring_->addItem("Distance to template", int(ResultColoring::DistanceToTemplate));
  coloring_->addItem("Max principal stretch", int(ResultColoring::MaxPrincipalStretch));
  coloring_->addItem("Stretch ratio (max/min)", int(ResultColoring::StretchRatio));
  connect(template_, &QCheckBox::toggled, review_, &FitReview::setTemplateVisible);
  connect(result_, &QCheckBox::toggled, review_, &FitReview::setResultVisible);
  connect(coloring_, QOverload<int>::of(&QComboBox::currentIndexChanged), this, [this] {
    review_->setColoring(static_cast<ResultColoring>(coloring_->currentData().toInt()));
  });

  auto* grid = new QGridLayout(this);
  grid->setContentsMargins(0, 0, 0, 0);
  grid->addWidget(template_, 0, 0);
  grid->addWidget(
      colorButton("template_color", review_->templateColor(), &FitReview::setTemplateColor), 0, 1);
  grid->addWidget(result_, 1, 0);
  grid->addWidget(colorButton("result_color", review_->resultColor(), &FitReview::setResultColor),
                  1, 1);
  grid->addWidget(coloring_, 2, 0, 1, 2);
}

}  // namespace pf
