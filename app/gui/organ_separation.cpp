// MainWindow: overlap removal between the project's fitted organs (Fit > Remove overlaps
// between organs) on the project session: it separates the organs' results as the session
// holds them and gives the separated files back to the session as their new results.
#include "app/gui/fitting/fitting_ui.h"
#include "app/gui/main_window.h"
#include "app/gui/separation/separation_ui.h"
#include "app/gui/session/project_session.h"

namespace pf {

void MainWindow::createSeparation() {
  separation_ = new SeparationUi(
      this, scene_, fitting_->fitMenu(), [this] { return session_->currentProject(); },
      [this](const std::map<std::string, OrganResult>& results) {
        session_->setOrganResults(results);
      });
  connect(separation_, &SeparationUi::error, this, &MainWindow::reportError);
  connect(separation_, &SeparationUi::message, this, &MainWindow::statusBarMessage);
  // Queued: the session also reports changes while the window is being destroyed (its undo
  // stack going), when the project can no longer be asked.
  connect(session_, &ProjectSession::modifiedChanged, separation_, &SeparationUi::updateAction,
          Qt::QueuedConnection);
}

}  // namespace pf
