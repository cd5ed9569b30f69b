#pragma once
// `--threads N`: the job's TBB loops and OpenBLAS's kernels use at most N threads, so that N
// tasks run side by side on as many cores (a workflow's `threads`) without crowding them; on a
// cluster node with no CPU binding the process would otherwise see, and use, every core.
#include <tbb/global_control.h>

#include <optional>

namespace pf::cli {

class ThreadLimit {
 public:
  explicit ThreadLimit(int threads);  // 0: no limit
  ~ThreadLimit();
  ThreadLimit(const ThreadLimit&) = delete;
  ThreadLimit& operator=(const ThreadLimit&) = delete;

 private:
  std::optional<tbb::global_control> tbb_;
  using SetBlasThreads = void (*)(int);
  SetBlasThreads set_blas_threads_ = nullptr;
  int blas_threads_ = 0;  // before the limit
};

}  // namespace pf::cli
