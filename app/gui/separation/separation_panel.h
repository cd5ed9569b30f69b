#pragma once
// The Separation dock's controls: the settings of the next run (rings, gap, as
// `plasticfit-cli separate --rings --gap`), Run and Revert, the progress, the before/after
// toggle of the overlay and the per-pair report (triangles inside and depth before and after,
// tets moved, max displacement).
#include "app/gui/separation/separation_runner.h"

#include <QString>
#include <QWidget>

class QCheckBox;
class QDoubleSpinBox;
class QLabel;
class QProgressBar;
class QPushButton;
class QSpinBox;
class QTableWidget;

namespace pf {

class SeparationPanel : public QWidget {
  Q_OBJECT

 public:
  explicit SeparationPanel(QWidget* parent = nullptr);

  SeparationSettings settings() const;
  QPushButton* runButton() const { return run_; }
  QPushButton* revertButton() const { return revert_; }
  QCheckBox* beforeToggle() const { return show_before_; }
  QCheckBox* overlayToggle() const { return show_overlay_; }
  QTableWidget* reportTable() const { return report_; }
  QString statusText() const;

  void setRunning(bool running, const QString& message);
  // Fills the report; the toggles apply to the outcome's overlay.
  void showOutcome(const SeparationOutcome& outcome);
  void showFailure(const QString& message);
  void showReverted(const QString& message);

 signals:
  void runRequested();
  void revertRequested();
  void showBeforeChanged(bool before);
  void overlayVisibleChanged(bool visible);

 private:
  QSpinBox* rings_;
  QDoubleSpinBox* gap_;
  QPushButton* run_;
  QPushButton* revert_;
  QProgressBar* progress_;
  QLabel* status_;
  QCheckBox* show_before_;
  QCheckBox* show_overlay_;
  QTableWidget* report_;
};

}  // namespace pf
