#include "app/gui/fitting/template_loader.h"

#include <sstream>

namespace pf {

TemplateLoader::TemplateLoader(QObject* parent) : QObject(parent) {}

TemplateLoader::~TemplateLoader() = default;

bool TemplateLoader::start(FitCase fit_case) {
  if (loading_) return false;
  loading_ = true;
  fit_case_ = fit_case;
  job_.reset();
  // The worker has its own copy of the case; the job comes back through a queued call, which
  // Qt drops if this loader is gone by then.
  worker_.start(
      this,
      [this, fit_case = std::move(fit_case)]() mutable {
        std::ostringstream notes;
        auto job = std::make_shared<FitJob>(load_fit_job(std::move(fit_case), notes));
        const QString text = QString::fromStdString(notes.str()).trimmed();
        deliver_to(this, [this, job, text] {
          job_ = std::make_unique<FitJob>(std::move(*job));
          loading_ = false;
          emit loaded(text);
        });
      },
      [this](const QString& message) {
        loading_ = false;
        emit failed(message);
      });
  return true;
}

FitJob TemplateLoader::takeJob() {
  FitJob job = job_ ? std::move(*job_) : FitJob{};
  job_.reset();
  return job;
}

}  // namespace pf
