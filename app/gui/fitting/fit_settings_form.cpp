#include "app/gui/fitting/fit_settings_form.h"

#include <QCheckBox>
#include <QDoubleSpinBox>
#include <QDoubleValidator>
#include <QFormLayout>
#include <QLineEdit>
#include <QSpinBox>

#include <initializer_list>

namespace pf {
namespace {

// Empty means 0, the engine's "derive it".
QLineEdit* derived_field(QWidget* parent, const QString& name, const QString& tip) {
  auto* edit = new QLineEdit(parent);
  edit->setObjectName(name);
  auto* validator = new QDoubleValidator(0.0, 1e30, 12, edit);
  validator->setNotation(QDoubleValidator::ScientificNotation);
  edit->setValidator(validator);
  edit->setToolTip(tip + "\nEmpty: derived from the template's size.");
  return edit;
}

QString shown_text(double value) { return value > 0 ? QString::number(value, 'g', 6) : QString(); }

void show_derived(QLineEdit* edit, double value, double derived) {
  edit->setText(shown_text(value));
  // 0: the template is not loaded yet, so there is nothing to derive from.
  edit->setPlaceholderText(derived > 0 ? QString("auto: %1").arg(derived, 0, 'g', 4)
                                       : QString("auto, from the template's size"));
}

// An unedited field gives back the case's value to the last digit, so the app runs exactly
// what the CLI runs.
double derived_value(const QLineEdit* edit, double base) {
  if (edit->text() == shown_text(base)) return base;
  bool ok = false;
  const double value = edit->text().toDouble(&ok);
  return ok && value > 0 ? value : 0.0;
}

double spin_value(const QDoubleSpinBox* spin, double base) {
  return spin->value() == spin->valueFromText(spin->textFromValue(base)) ? base : spin->value();
}

}  // namespace

FitSettingsForm::FitSettingsForm(QWidget* parent)
    : QWidget(parent),
      alpha_(derived_field(this, "alpha",
                           "How strongly landmarks and ICP markers pull the template "
                           "(alpha in the paper's Eq. 3; \"alpha\" in a case file)")),
      beta_(derived_field(
          this, "beta",
          "How strongly the attachments hold in the objective (beta in the paper's Eq. 3; \"beta\" "
          "in a case file)")),
      attachment_stiffness_(derived_field(this, "attachment_stiffness",
                                          "Spring constant of the attachments in the equilibrium "
                                          "(\"attachment_stiffness\" in a case file)")),
      icp_stop_(derived_field(this, "icp_max_error_stop",
                              "Stop when every ICP marker is this close (mm)")),
      max_iterations_(new QSpinBox(this)),
      eta_stop_(new QDoubleSpinBox(this)),
      keep_landmarks_(new QCheckBox("Keep landmarks in the ICP stage", this)),
      landmark_weight_(new QDoubleSpinBox(this)) {
  max_iterations_->setObjectName("max_iterations_per_stage");
  max_iterations_->setRange(1, 1000);
  eta_stop_->setObjectName("eta_stop");
  eta_stop_->setDecimals(4);
  eta_stop_->setRange(0.0, 1.0);
  eta_stop_->setSingleStep(0.005);
  eta_stop_->setToolTip(
      "Stop when the accepted line-search step is below this (\"eta_stop\" in a case file)");
  keep_landmarks_->setObjectName("keep_landmarks_in_icp_stage");
  landmark_weight_->setObjectName("landmark_weight_in_icp_stage");
  landmark_weight_->setDecimals(3);
  landmark_weight_->setRange(0.0, 10.0);
  landmark_weight_->setSingleStep(0.05);
  landmark_weight_->setToolTip("Landmark weight in the ICP stage, relative to alpha");
  connect(keep_landmarks_, &QCheckBox::toggled, landmark_weight_, &QWidget::setEnabled);

  auto* form = new QFormLayout(this);
  form->setContentsMargins(0, 0, 0, 0);
  form->addRow("Marker weight", alpha_);
  form->addRow("Attachment weight", beta_);
  form->addRow("Attachment stiffness", attachment_stiffness_);
  form->addRow("ICP stop (mm)", icp_stop_);
  form->addRow("Iterations per stage", max_iterations_);
  form->addRow("Smallest step", eta_stop_);
  form->addRow(keep_landmarks_);
  form->addRow("Landmark weight in ICP", landmark_weight_);
  max_iterations_->setToolTip("At most this many iterations in each stage of the fit");
  // The label explains what it names, as the field does.
  for (QWidget* field :
       std::initializer_list<QWidget*>{alpha_, beta_, attachment_stiffness_, icp_stop_,
                                       max_iterations_, eta_stop_, landmark_weight_})
    form->labelForField(field)->setToolTip(field->toolTip());
  setSettings(FitSettings{}, ResolvedFitWeights{});
}

void FitSettingsForm::setSettings(const FitSettings& settings, const ResolvedFitWeights& derived) {
  base_ = settings;
  show_derived(alpha_, settings.alpha, derived.alpha);
  show_derived(beta_, settings.beta, derived.beta);
  show_derived(attachment_stiffness_, settings.attachment_stiffness, derived.attachment_stiffness);
  show_derived(icp_stop_, settings.icp_max_error_stop, derived.icp_max_error_stop);
  max_iterations_->setValue(settings.max_iterations_per_stage);
  eta_stop_->setValue(settings.eta_stop);
  keep_landmarks_->setChecked(settings.keep_landmarks_in_icp_stage);
  landmark_weight_->setValue(settings.landmark_weight_in_icp_stage);
  landmark_weight_->setEnabled(settings.keep_landmarks_in_icp_stage);
}

FitSettings FitSettingsForm::settings() const {
  FitSettings settings = base_;
  settings.alpha = derived_value(alpha_, base_.alpha);
  settings.beta = derived_value(beta_, base_.beta);
  settings.attachment_stiffness = derived_value(attachment_stiffness_, base_.attachment_stiffness);
  settings.icp_max_error_stop = derived_value(icp_stop_, base_.icp_max_error_stop);
  settings.max_iterations_per_stage = max_iterations_->value();
  settings.eta_stop = spin_value(eta_stop_, base_.eta_stop);
  settings.keep_landmarks_in_icp_stage = keep_landmarks_->isChecked();
  settings.landmark_weight_in_icp_stage =
      spin_value(landmark_weight_, base_.landmark_weight_in_icp_stage);
  return settings;
}

}  // namespace pf
