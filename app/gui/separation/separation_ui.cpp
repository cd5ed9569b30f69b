#include "app/gui/separation/separation_ui.h"

#include "app/gui/separation/separation_overlay.h"
#include "app/gui/separation/separation_panel.h"
#include "app/gui/separation/separation_runner.h"
#include "viewers/viewer_scene.h"

#include <QAction>
#include <QCheckBox>
#include <QDockWidget>
#include <QMainWindow>
#include <QMenu>
#include <QScrollArea>

namespace pf {

SeparationUi::SeparationUi(QMainWindow* window, ViewerScene* scene, QMenu* fit_menu,
                           ProjectSource project, ResultSink results)
    : QObject(window),
      project_(std::move(project)),
      results_(std::move(results)),
      runner_(new SeparationRunner(this)),
      overlay_(new SeparationOverlay(scene, this)) {
  panel_ = new SeparationPanel;
  auto* scroll = new QScrollArea;
  scroll->setWidgetResizable(true);
  scroll->setWidget(panel_);
  dock_ = new QDockWidget("Separation", window);
  dock_->setObjectName("separation_dock");
  dock_->setWidget(scroll);
  window->addDockWidget(Qt::RightDockWidgetArea, dock_);
  // A tab beside the Fit dock, where the report table has the dock's height.
  if (auto* fit_dock = window->findChild<QDockWidget*>("fit_dock"))
    window->tabifyDockWidget(fit_dock, dock_);
  dock_->hide();

  fit_menu->addSeparator();
  action_ = fit_menu->addAction("Remove &overlaps between organs", this, [this] { run(); });
  action_->setObjectName("remove_overlaps");
  action_->setToolTip(
      "Separate the fitted organs (their results) from each other and from the "
      "fixed bones where they overlap");
  fit_menu->addAction(dock_->toggleViewAction());
  // The project changes in many places (opened, restored, fitted): checked as the menu opens.
  connect(fit_menu, &QMenu::aboutToShow, this, &SeparationUi::updateAction);

  connect(panel_, &SeparationPanel::runRequested, this, &SeparationUi::run);
  connect(panel_, &SeparationPanel::revertRequested, this, &SeparationUi::revert);
  connect(panel_, &SeparationPanel::showBeforeChanged, overlay_,
          &SeparationOverlay::setShowingBefore);
  connect(panel_, &SeparationPanel::overlayVisibleChanged, overlay_,
          &SeparationOverlay::setVisible);
  // Another project replaces the scene's meshes: the last separation is not this project's.
  connect(scene, &ViewerScene::meshesChanged, this, [this] {
    if (changing_overlay_ || !applied_ || overlay_->inScene()) return;
    applied_.reset();
    overlay_->clear();
    panel_->showReverted("The project changed since the last separation.");
  });
  connect(runner_, &SeparationRunner::finished, this, &SeparationUi::showOutcome);
  connect(runner_, &SeparationRunner::failed, this, [this](const QString& text) {
    panel_->setRunning(false, {});
    panel_->showFailure(text);
    updateAction();
    reportError("The overlaps were not removed; the organs keep their results.\n" + text);
  });
  updateAction();
}

SeparationUi::~SeparationUi() = default;

void SeparationUi::updateAction() {
  action_->setEnabled(!runner_->isRunning() && can_separate(project_()));
}

void SeparationUi::reportError(const QString& text) {
  last_error_ = text;
  emit error(text);
}

bool SeparationUi::run() {
  if (runner_->isRunning()) {
    reportError("A separation is running: wait for it to finish.");
    return false;
  }
  separated_project_ = project_();
  if (!can_separate(separated_project_)) {
    reportError(
        "Nothing to separate: removing overlaps needs two organs with a fit result, or "
        "one and a fixed bone (fit the organs, or open a project with results).");
    return false;
  }
  dock_->show();
  dock_->raise();
  runner_->start(separated_project_, panel_->settings());
  panel_->setRunning(true, "Removing the overlaps between the fitted organs...");
  updateAction();
  emit message("Removing the overlaps between the fitted organs...");
  return true;
}

void SeparationUi::showOutcome() {
  const std::shared_ptr<const SeparationOutcome> outcome = runner_->outcome();
  const SeparationInput& input = outcome->separation.input;
  std::map<std::string, OrganResult> results;
  std::vector<QColor> colors;
  for (std::size_t i = 0; i < input.muscles.size(); ++i) {
    results[input.muscles[i].name] = outcome->separated[i];
    // An organ that has no colour of its own yet (no mesh shown) is drawn in the project
    // format's traditional red.
    const auto& color = separated_project_.organ(input.muscles[i].name).color;
    colors.push_back(color ? QColor((*color)[0], (*color)[1], (*color)[2]) : QColor(200, 80, 80));
  }
  results_(results);
  applied_ = outcome;
  changing_overlay_ = true;
  overlay_->show(*outcome, colors);
  changing_overlay_ = false;
  overlay_->setShowingBefore(panel_->beforeToggle()->isChecked());
  overlay_->setVisible(panel_->overlayToggle()->isChecked());
  panel_->setRunning(false, {});
  panel_->showOutcome(*outcome);
  updateAction();
  for (const std::string& note : outcome->notes) emit message(QString::fromStdString(note));
  for (const std::string& line : separation_summary_lines(input, outcome->separation.result))
    emit message(QString::fromStdString(line));
  emit message(
      QString("%1: the separated results of %2 organ(s), beside their previous ones")
          .arg(outcome->separation.result.separated() ? "Overlaps removed" : "Overlaps remain")
          .arg(input.muscles.size()) +
      QString(" (report %1)").arg(QString::fromStdString(outcome->report_file)));
}

bool SeparationUi::revert() {
  if (!applied_ || runner_->isRunning()) return false;
  std::map<std::string, OrganResult> previous;
  const SeparationInput& input = applied_->separation.input;
  for (std::size_t i = 0; i < input.muscles.size(); ++i)
    previous[input.muscles[i].name] = applied_->previous[i];
  results_(previous);
  applied_.reset();
  changing_overlay_ = true;
  overlay_->clear();
  changing_overlay_ = false;
  const QString text =
      "Reverted: the organs' results are those before the separation again (its files stay "
      "on disk).";
  panel_->showReverted(text);
  updateAction();
  emit message(text);
  return true;
}

}  // namespace pf
