#include "app/gui/fitting/fit_panel.h"

#include "app/gui/fitting/fit_settings_form.h"

#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QProgressBar>
#include <QPushButton>
#include <QStringList>
#include <QVBoxLayout>

#include <algorithm>

namespace pf {
namespace {

const char* const nothing_to_fit =
    "Nothing to fit yet: place markers on a template, or File > Open fit case...";

}  // namespace

QString marker_error_summary(const MarkerErrors& e) {
  const auto summary = [&](const char* kind, const std::vector<double>& errors) {
    return QString("%1 mean %2 max %3 mm")
        .arg(kind)
        .arg(e.mean(errors), 0, 'g', 3)
        .arg(e.max(errors), 0, 'g', 3);
  };
  if (!e.icp.empty()) return summary("ICP", e.icp);
  if (!e.landmarks.empty()) return summary("landmarks", e.landmarks);
  if (!e.attachments.empty()) return summary("attachments", e.attachments);
  return {};
}

QString marked_case_summary(const QString& organ, const MarkerSet& markers) {
  if (markers.empty()) return {};
  return QString("%1: %2 ICP markers, %3 landmarks, %4 attachments ready to fit")
      .arg(organ)
      .arg(markers.icp.size())
      .arg(markers.landmarks.size())
      .arg(markers.attachments.size());
}

QString fit_state(const FitResult& result) {
  const QString state = result.cancelled ? "Cancelled" : result.diverged ? "Diverged" : "Finished";
  return result.cancelled || result.stop_reason.empty()
             ? state
             : QString("%1 (%2)").arg(state, QString::fromStdString(result.stop_reason));
}

FitPanel::FitPanel(QWidget* parent)
    : QWidget(parent),
      job_(new QLabel(nothing_to_fit, this)),
      run_(new QPushButton("Run fit", this)),
      cancel_(new QPushButton("Cancel", this)),
      progress_(new QProgressBar(this)),
      status_(new QLabel(this)),
      results_(new QLabel(this)),
      use_pending_(new QPushButton("Use this run", this)),
      keep_accepted_(new QPushButton("Keep the result", this)),
      settings_(new FitSettingsForm(this)) {
  setObjectName("fit_panel");
  job_->setWordWrap(true);
  run_->setObjectName("run_fit");
  cancel_->setObjectName("cancel_fit");
  progress_->setObjectName("fit_progress");
  status_->setObjectName("fit_status");
  status_->setWordWrap(true);
  status_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  results_->setObjectName("fit_results");
  results_->setWordWrap(true);
  results_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  results_->hide();
  use_pending_->setObjectName("use_pending_fit");
  keep_accepted_->setObjectName("keep_accepted_fit");
  use_pending_->hide();
  keep_accepted_->hide();
  connect(use_pending_, &QPushButton::clicked, this, &FitPanel::usePendingRequested);
  connect(keep_accepted_, &QPushButton::clicked, this, &FitPanel::keepAcceptedRequested);
  run_->setEnabled(false);
  cancel_->setEnabled(false);
  progress_->setRange(0, 1);
  progress_->setValue(0);
  connect(run_, &QPushButton::clicked, this, &FitPanel::runRequested);
  connect(cancel_, &QPushButton::clicked, this, &FitPanel::cancelRequested);

  auto* buttons = new QHBoxLayout;
  buttons->addWidget(run_);
  buttons->addWidget(cancel_);
  auto* settings_box = new QGroupBox("Settings", this);
  auto* settings_layout = new QVBoxLayout(settings_box);
  settings_layout->addWidget(settings_);
  auto* layout = new QVBoxLayout(this);
  layout->addWidget(job_);
  layout->addLayout(buttons);
  layout->addWidget(progress_);
  layout->addWidget(status_);
  layout->addWidget(results_);
  auto* choice = new QHBoxLayout;
  choice->addWidget(use_pending_);
  choice->addWidget(keep_accepted_);
  layout->addLayout(choice);
  layout->addWidget(settings_box);
  layout->addStretch();
}

QString FitPanel::statusText() const { return status_->text(); }

QString FitPanel::jobText() const { return job_->text(); }

QString FitPanel::resultsText() const { return results_->text(); }

void FitPanel::setJobName(const QString& name) {
  job_->setText(name.isEmpty() ? nothing_to_fit : name);
  run_->setEnabled(!name.isEmpty() && !cancel_->isEnabled());
}

void FitPanel::setRunning(bool running) {
  run_->setEnabled(!running);
  cancel_->setEnabled(running);
  settings_->setEnabled(!running);
  if (running) {
    progress_->setFormat("%p%");
    progress_->setRange(0, 0);  // busy until the first iteration tells the scale
    status_->setText("Starting the fit...");
  }
}

void FitPanel::showLoading(const QString& what) {
  progress_->setRange(0, what.isEmpty() ? 1 : 0);
  progress_->setValue(0);
  status_->setText(what);
}

void FitPanel::showIteration(const FitIteration& iteration, int done, int max_iterations) {
  progress_->setRange(0, std::max(1, max_iterations));
  progress_->setValue(std::min(done, max_iterations));
  status_->setText(QString("%1, iteration %2\nobjective %3\n%4")
                       .arg(QString::fromStdString(iteration.stage))
                       .arg(iteration.iteration)
                       .arg(iteration.objective, 0, 'g', 4)
                       .arg(marker_error_summary(iteration.errors)));
}

void FitPanel::showOutcome(const FitResult& result, double seconds) {
  if (result.cancelled || result.diverged) {
    // The bar stays where the run stopped, saying so: it did not get to the end.
    if (progress_->maximum() == 0) progress_->setRange(0, 1);  // stopped before an iteration
    progress_->setValue(std::max(progress_->value(), progress_->minimum()));
    progress_->setFormat(result.cancelled ? "Cancelled at %p%" : "Diverged at %p%");
  } else {
    progress_->setRange(0, 1);
    progress_->setValue(1);
  }
  status_->setText(QString("%1 after %2 iterations, %3 s\n%4")
                       .arg(fit_state(result))
                       .arg(result.log.size())
                       .arg(seconds, 0, 'f', 1)
                       .arg(marker_error_summary(result.after)));
}

void FitPanel::showResults(const FitResult* accepted, const FitResult* pending) {
  const auto line = [](const char* what, const FitResult& result) {
    return QString("%1: %2, %3").arg(what, fit_state(result), marker_error_summary(result.after));
  };
  QStringList lines;
  if (accepted) lines << line("Result", *accepted);
  if (pending) lines << line("This run (not used yet)", *pending);
  results_->setText(lines.join('\n'));
  results_->setVisible(!lines.isEmpty());
  use_pending_->setVisible(accepted && pending);
  keep_accepted_->setVisible(accepted && pending);
}

void FitPanel::showFailure(const QString& message) {
  progress_->setRange(0, 1);
  progress_->setValue(0);
  status_->setText("The fit did not start: " + message);
}

}  // namespace pf
