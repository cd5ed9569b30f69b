#pragma once
// The fit settings a user may want to change, each with the engine's default: weights and the
// ICP stop left empty are derived from the template's size (shown as "auto: value" once the
// template is loaded). Plain names; the paper's symbols are in the tooltips.
#include "core/fit/fit_defaults.h"
#include "core/fit/plastic_fit.h"

#include <QWidget>

class QCheckBox;
class QDoubleSpinBox;
class QLineEdit;
class QSpinBox;

namespace pf {

class FitSettingsForm : public QWidget {
  Q_OBJECT

 public:
  explicit FitSettingsForm(QWidget* parent = nullptr);

  // Shows `settings` (a case's); `derived` are the values the engine derives for the fields
  // left at 0.
  void setSettings(const FitSettings& settings, const ResolvedFitWeights& derived);
  // The shown settings; fields the form does not show keep their values from setSettings.
  FitSettings settings() const;

 private:
  FitSettings base_;
  QLineEdit* alpha_;
  QLineEdit* beta_;
  QLineEdit* attachment_stiffness_;
  QLineEdit* icp_stop_;
  QSpinBox* max_iterations_;
  QDoubleSpinBox* eta_stop_;
  QCheckBox* keep_landmarks_;
  QDoubleSpinBox* landmark_weight_;
};

}  // namespace pf
