#include "core/numerics/single_threaded_blas.h"

#include <dlfcn.h>

namespace pf {

SingleThreadedBlas::SingleThreadedBlas() {
  using Get = int (*)();
  const auto get = reinterpret_cast<Get>(dlsym(RTLD_DEFAULT, "openblas_get_num_threads"));
  set_ = reinterpret_cast<Set>(dlsym(RTLD_DEFAULT, "openblas_set_num_threads"));
  if (get && set_) {
    threads_ = get();
    if (threads_ > 1) set_(1);
  }
}

SingleThreadedBlas::~SingleThreadedBlas() {
  if (set_ && threads_ > 1) set_(threads_);
}

}  // namespace pf
