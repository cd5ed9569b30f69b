#include "app/gui/fitting/template_loader.h"

#include <QThread>

#include <exception>
#include <sstream>

namespace pf {

TemplateLoader::TemplateLoader(QObject* parent) : QObject(parent) {}

TemplateLoader::~TemplateLoader() {
  if (thread_) {
    thread_->wait();
    delete thread_;
  }
}

bool TemplateLoader::start(FitCase fit_case) {
  if (loading_) return false;
  if (thread_) {
    thread_->wait();
    delete thread_;
  }
  loading_ = true;
  fit_case_ = fit_case;
  job_.reset();
  // The worker has its own copy of the case; the job comes back through a queued call, which
  // Qt drops if this loader is gone by then.
  thread_ = QThread::create([this, fit_case = std::move(fit_case)]() mutable {
    std::ostringstream notes;
    try {
      auto job = std::make_shared<FitJob>(load_fit_job(std::move(fit_case), notes));
      const QString text = QString::fromStdString(notes.str()).trimmed();
      QMetaObject::invokeMethod(
          this,
          [this, job, text] {
            job_ = std::make_unique<FitJob>(std::move(*job));
            loading_ = false;
            emit loaded(text);
          },
          Qt::QueuedConnection);
    } catch (const std::exception& e) {
      const QString message = QString::fromStdString(e.what());
      QMetaObject::invokeMethod(
          this,
          [this, message] {
            loading_ = false;
            emit failed(message);
          },
          Qt::QueuedConnection);
    }
  });
  thread_->start();
  return true;
}

FitJob TemplateLoader::takeJob() {
  FitJob job = job_ ? std::move(*job_) : FitJob{};
  job_.reset();
  return job;
}

}  // namespace pf
