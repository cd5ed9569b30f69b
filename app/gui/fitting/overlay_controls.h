#pragma once
// Which of a fit's meshes the views show, in which colour, and what the 3D result is painted
// with (solid, distance to the template, max principal stretch, stretch ratio).
#include <QWidget>

class QCheckBox;
class QComboBox;
class QPushButton;

namespace pf {

class FitReview;

class OverlayControls : public QWidget {
  Q_OBJECT

 public:
  explicit OverlayControls(FitReview* review, QWidget* parent = nullptr);

  QCheckBox* templateToggle() const { return template_; }
  QCheckBox* resultToggle() const { return result_; }
  QComboBox* coloringChoice() const { return coloring_; }

 private:
  QPushButton* colorButton(const QString& name, const QColor& color,
                           void (FitReview::*apply)(const QColor&));

  FitReview* review_;
  QCheckBox* template_;
  QCheckBox* result_;
  QComboBox* coloring_;
};

}  // namespace pf
