#include "app/cli/thread_limit.h"

#include <dlfcn.h>

namespace pf::cli {

ThreadLimit::ThreadLimit(int threads) {
  if (threads <= 0) return;
  tbb_.emplace(tbb::global_control::max_allowed_parallelism, static_cast<std::size_t>(threads));
  // Looked up at run time: the BLAS behind CHOLMOD may not be OpenBLAS, which then has no limit.
  using GetBlasThreads = int (*)();
  const auto get =
      reinterpret_cast<GetBlasThreads>(dlsym(RTLD_DEFAULT, "openblas_get_num_threads"));
  set_blas_threads_ =
      reinterpret_cast<SetBlasThreads>(dlsym(RTLD_DEFAULT, "openblas_set_num_threads"));
  if (!get || !set_blas_threads_) return;
  blas_threads_ = get();
  if (blas_threads_ > threads) set_blas_threads_(threads);
}

ThreadLimit::~ThreadLimit() {
  if (set_blas_threads_ && blas_threads_ > 0) set_blas_threads_(blas_threads_);
}

}  // namespace pf::cli
