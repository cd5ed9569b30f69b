#pragma once
// The background thread of a runner object (a fit, a template load, a separation): one job at a
// time, each on a fresh QThread. A job reports back through queued calls to its owner, which Qt
// drops if the owner is gone by then; the owner's destructor waits for a running job first.
#include <QMetaObject>
#include <QObject>
#include <QString>
#include <QThread>

#include <exception>
#include <memory>
#include <utility>

namespace pf {

// Calls `deliver` later in `receiver`'s thread (nothing if `receiver` is destroyed first).
template <class Deliver>
void deliver_to(QObject* receiver, Deliver deliver) {
  QMetaObject::invokeMethod(receiver, std::move(deliver), Qt::QueuedConnection);
}

class WorkerThread {
 public:
  WorkerThread() = default;
  WorkerThread(const WorkerThread&) = delete;
  WorkerThread& operator=(const WorkerThread&) = delete;
  ~WorkerThread() { wait(); }

  // Runs `work` on a new thread once the previous job's thread has ended; an exception out of it
  // becomes `failed(message)` called in `owner`'s thread.
  template <class Work, class Failed>
  void start(QObject* owner, Work work, Failed failed) {
    wait();
    thread_.reset(
        QThread::create([owner, work = std::move(work), failed = std::move(failed)]() mutable {
          try {
            work();
          } catch (const std::exception& e) {
            const QString message = QString::fromStdString(e.what());
            deliver_to(owner, [failed, message] { failed(message); });
          }
        }));
    thread_->start();
  }

  void wait() {
    if (thread_) thread_->wait();
  }

 private:
  std::unique_ptr<QThread> thread_;
};

}  // namespace pf
