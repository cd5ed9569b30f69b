#include "app/gui/fitting/fit_runner.h"

#include <QThread>

#include <chrono>
#include <exception>

namespace pf {

FitRunner::FitRunner(QObject* parent) : QObject(parent) {
  qRegisterMetaType<pf::FitIteration>();
  qRegisterMetaType<pf::Vertices>();
}

FitRunner::~FitRunner() {
  if (thread_) {
    cancel_ = true;
    thread_->wait();
    delete thread_;
  }
}

bool FitRunner::start(std::shared_ptr<const FitInput> input, const FitSettings& settings) {
  if (running_ || !input) return false;
  if (thread_) {
    thread_->wait();
    delete thread_;
  }
  running_ = true;
  cancel_ = false;
  const FitSettings fit_settings = settings;
  // Everything the worker touches is its own copy or immutable; results come back through
  // queued calls, which Qt drops if this runner is gone by then.
  thread_ = QThread::create([this, input, fit_settings] {
    const auto start_time = std::chrono::steady_clock::now();
    const auto progress = [this, &input](const FitProgress& p) {
      const Eigen::Index n = input->tet_mesh.vertices.rows();
      const Vertices shape = Eigen::Map<const Vertices>(p.x.data(), n, 3);
      const FitIteration iteration = p.iteration;
      QMetaObject::invokeMethod(
          this, [this, iteration, shape] { emit progressed(iteration, shape); },
          Qt::QueuedConnection);
    };
    try {
      auto result =
          std::make_shared<FitResult>(fit_template(*input, fit_settings, progress, &cancel_));
      const double seconds =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - start_time).count();
      QMetaObject::invokeMethod(
          this, [this, result, seconds] { deliverResult(result, seconds); }, Qt::QueuedConnection);
    } catch (const std::exception& e) {
      const QString message = QString::fromStdString(e.what());
      QMetaObject::invokeMethod(
          this,
          [this, message] {
            running_ = false;
            emit failed(message);
          },
          Qt::QueuedConnection);
    }
  });
  input_ = std::move(input);
  settings_ = settings;
  result_.reset();
  thread_->start();
  emit started();
  return true;
}

void FitRunner::cancel() { cancel_ = true; }

void FitRunner::deliverResult(std::shared_ptr<FitResult> result, double seconds) {
  result_ = std::move(result);
  seconds_ = seconds;
  running_ = false;
  emit finished();
}

}  // namespace pf
