#include "app/gui/fitting/fit_runner.h"
#include "core/numerics/stopwatch.h"

namespace pf {

FitRunner::FitRunner(QObject* parent) : QObject(parent) {
  qRegisterMetaType<pf::FitIteration>();
  qRegisterMetaType<pf::Vertices>();
}

FitRunner::~FitRunner() {
  cancel_ = true;
  worker_.wait();
}

bool FitRunner::start(std::shared_ptr<const FitInput> input, const FitSettings& settings) {
  if (running_ || !input) return false;
  running_ = true;
  cancel_ = false;
  const FitSettings fit_settings = settings;
  // Everything the worker touches is its own copy or immutable; results come back through
  // queued calls, which Qt drops if this runner is gone by then.
  input_ = input;
  settings_ = settings;
  result_.reset();
  worker_.start(
      this,
      [this, input, fit_settings] {
        const Stopwatch start_time;
        const auto progress = [this, &input](const FitProgress& p) {
          const Eigen::Index n = input->tet_mesh.vertices.rows();
          const Vertices shape = Eigen::Map<const Vertices>(p.x.data(), n, 3);
          const FitIteration iteration = p.iteration;
          deliver_to(this, [this, iteration, shape] { emit progressed(iteration, shape); });
        };
        auto result =
            std::make_shared<FitResult>(fit_template(*input, fit_settings, progress, &cancel_));
        const double seconds = start_time.seconds();
        deliver_to(this, [this, result, seconds] { deliverResult(result, seconds); });
      },
      [this](const QString& message) {
        running_ = false;
        emit failed(message);
      });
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
