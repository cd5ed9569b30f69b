#pragma once
// The fit dock's controls: Run and Cancel, the progress (stage, iteration, objective, marker
// errors), the organ's result with a run waiting next to it (use it or keep the result) and the
// settings of the next run.
#include "core/fit/plastic_fit.h"
#include "core/types/markers.h"

#include <QString>
#include <QWidget>

class QLabel;
class QProgressBar;
class QPushButton;

namespace pf {

class FitSettingsForm;

class FitPanel : public QWidget {
  Q_OBJECT

 public:
  explicit FitPanel(QWidget* parent = nullptr);

  FitSettingsForm* settingsForm() const { return settings_; }
  QPushButton* runButton() const { return run_; }
  QPushButton* cancelButton() const { return cancel_; }
  QPushButton* usePendingButton() const { return use_pending_; }
  QPushButton* keepAcceptedButton() const { return keep_accepted_; }
  QString statusText() const;
  // What Run fits, or how to get something to fit.
  QString jobText() const;
  QString resultsText() const;

  // What Run fits ("": nothing, which disables Run).
  void setJobName(const QString& name);
  void setRunning(bool running);
  // A template loading in the background (`what` says which; empty: done): a busy bar.
  void showLoading(const QString& what);
  // One iteration of a fit of at most `max_iterations` iterations in all stages.
  void showIteration(const FitIteration& iteration, int done, int max_iterations);
  void showOutcome(const FitResult& result, double seconds);
  void showFailure(const QString& message);
  // The organ's result and a run waiting for the user's choice next to it, each with its
  // errors (null: none; the choice's buttons show only with both).
  void showResults(const FitResult* accepted, const FitResult* pending);

 signals:
  void runRequested();
  void cancelRequested();
  void usePendingRequested();
  void keepAcceptedRequested();

 private:
  QLabel* job_;
  QPushButton* run_;
  QPushButton* cancel_;
  QProgressBar* progress_;
  QLabel* status_;
  QLabel* results_;
  QPushButton* use_pending_;
  QPushButton* keep_accepted_;
  FitSettingsForm* settings_;
};

// "ICP mean 0.12 max 0.5 mm" for the kind of marker that decides the fit (ICP, else landmarks,
// else attachments); empty without markers.
QString marker_error_summary(const MarkerErrors& errors);

// "brain: 300 ICP markers, 2 landmarks, 0 attachments ready to fit"; empty without markers.
QString marked_case_summary(const QString& organ, const MarkerSet& markers);

// "Finished (max ICP error reached)", "Cancelled", "Diverged (...)": how the fit ended.
QString fit_state(const FitResult& result);

}  // namespace pf
