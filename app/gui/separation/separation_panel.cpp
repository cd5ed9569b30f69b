#include "app/gui/separation/separation_panel.h"

#include <QCheckBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QProgressBar>
#include <QPushButton>
#include <QSpinBox>
#include <QTableWidget>
#include <QVBoxLayout>

#include <algorithm>

namespace pf {
namespace {

const QStringList report_columns = {
    "Pair",       "Triangles inside before", "after", "Depth before (mm)", "after (mm)",
    "Tets moved", "Max displacement (mm)",   "Note"};

QString mm(double value) { return QString::number(value, 'f', 2); }

}  // namespace

SeparationPanel::SeparationPanel(QWidget* parent)
    : QWidget(parent),
      rings_(new QSpinBox(this)),
      gap_(new QDoubleSpinBox(this)),
      run_(new QPushButton("Remove overlaps", this)),
      revert_(new QPushButton("Revert to the results before", this)),
      progress_(new QProgressBar(this)),
      status_(new QLabel(this)),
      show_before_(new QCheckBox("Show before separation", this)),
      show_overlay_(new QCheckBox("Show the organs and their overlaps", this)),
      report_(new QTableWidget(0, report_columns.size(), this)) {
  setObjectName("separation_panel");
  const SeparationSettings defaults;
  rings_->setObjectName("separation_rings");
  rings_->setRange(0, 50);
  rings_->setValue(defaults.rings);
  rings_->setToolTip("Rings of tets around the overlap that may move");
  gap_->setObjectName("separation_gap");
  gap_->setRange(0.0, 10.0);
  gap_->setDecimals(2);
  gap_->setSingleStep(0.05);
  gap_->setSuffix(" mm");
  gap_->setSpecialValueText("auto (a tenth of the mean edge)");
  gap_->setValue(defaults.gap);
  run_->setObjectName("separation_run");
  revert_->setObjectName("separation_revert");
  revert_->setEnabled(false);
  revert_->setToolTip(
      "The organs' results go back to the files before this separation (the "
      "separated files stay on disk)");
  progress_->setObjectName("separation_progress");
  progress_->setRange(0, 1);
  progress_->setValue(0);
  progress_->setTextVisible(false);
  status_->setObjectName("separation_status");
  status_->setWordWrap(true);
  status_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  status_->setText(
      "Fitted organs (with results) overlapping each other or a bone: Run moves "
      "their surfaces apart where they overlap, leaving the rest as it is.");
  show_before_->setObjectName("separation_show_before");
  show_before_->setEnabled(false);
  show_overlay_->setObjectName("separation_show_overlay");
  show_overlay_->setChecked(true);
  show_overlay_->setEnabled(false);
  report_->setObjectName("separation_report");
  report_->setHorizontalHeaderLabels(report_columns);
  report_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  report_->verticalHeader()->hide();
  report_->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
  report_->setMinimumHeight(120);

  connect(run_, &QPushButton::clicked, this, &SeparationPanel::runRequested);
  connect(revert_, &QPushButton::clicked, this, &SeparationPanel::revertRequested);
  connect(show_before_, &QCheckBox::toggled, this, &SeparationPanel::showBeforeChanged);
  connect(show_overlay_, &QCheckBox::toggled, this, &SeparationPanel::overlayVisibleChanged);

  auto* settings_box = new QGroupBox("Settings", this);
  auto* form = new QFormLayout(settings_box);
  form->addRow("Rings", rings_);
  form->addRow("Gap", gap_);
  auto* buttons = new QHBoxLayout;
  buttons->addWidget(run_);
  buttons->addWidget(revert_);
  auto* layout = new QVBoxLayout(this);
  layout->addWidget(settings_box);
  layout->addLayout(buttons);
  layout->addWidget(progress_);
  layout->addWidget(status_);
  layout->addWidget(show_overlay_);
  layout->addWidget(show_before_);
  layout->addWidget(report_, 1);
}

SeparationSettings SeparationPanel::settings() const {
  SeparationSettings settings;
  settings.rings = rings_->value();
  settings.gap = gap_->value();
  return settings;
}

QString SeparationPanel::statusText() const { return status_->text(); }

void SeparationPanel::setRunning(bool running, const QString& message) {
  // A busy bar: the engine reports no steps.
  progress_->setRange(0, running ? 0 : 1);
  progress_->setValue(running ? 0 : 1);
  run_->setEnabled(!running);
  if (running) revert_->setEnabled(false);
  if (!message.isEmpty()) status_->setText(message);
}

void SeparationPanel::showOutcome(const SeparationOutcome& outcome) {
  const SeparationInput& input = outcome.separation.input;
  const SeparationResult& result = outcome.separation.result;
  report_->setRowCount(0);
  int untouched = 0;
  for (const PairSeparation& p : result.pairs) {
    if (!p.before.any() && !p.after.any() && p.tets_moved == 0) {
      ++untouched;
      continue;
    }
    const int row = report_->rowCount();
    report_->insertRow(row);
    const QStringList cells = {
        QString::fromStdString(input.muscles[p.first].name + " / " + second_name(input, p)),
        QString::number(p.before.first_triangles + p.before.second_triangles),
        QString::number(p.after.first_triangles + p.after.second_triangles),
        mm(p.before.max_depth),
        mm(p.after.max_depth),
        QString::number(p.tets_moved),
        mm(std::max(p.first_max_displacement, p.second_max_displacement)),
        QString::fromStdString(p.note)};
    for (int c = 0; c < cells.size(); ++c) report_->setItem(row, c, new QTableWidgetItem(cells[c]));
  }
  QString text =
      result.separated()
          ? QString("Separated %1 organ(s) in %2 s: no overlaps remain (gap %3 mm).")
                .arg(input.muscles.size())
                .arg(outcome.seconds, 0, 'f', 1)
                .arg(result.gap, 0, 'g', 3)
          : QString(
                "Overlaps remain after separating %1 organ(s) (see the notes below); the "
                "separated shapes are kept.")
                .arg(input.muscles.size());
  if (untouched > 0) text += QString(" %1 pair(s) did not touch.").arg(untouched);
  text +=
      "\nThe separated results are the organs' results now (save the project to keep "
      "them); report: " +
      QString::fromStdString(outcome.report_file);
  status_->setText(text);
  show_before_->setEnabled(true);
  show_overlay_->setEnabled(true);
  revert_->setEnabled(true);
}

void SeparationPanel::showFailure(const QString& message) {
  status_->setText("Not separated: " + message);
}

void SeparationPanel::showReverted(const QString& message) {
  status_->setText(message);
  revert_->setEnabled(false);
  show_before_->setEnabled(false);
  show_overlay_->setEnabled(false);
}

}  // namespace pf
