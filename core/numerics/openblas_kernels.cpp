#include "core/numerics/openblas_kernels.h"

#include <dlfcn.h>
#include <unistd.h>

#include <cstdlib>

namespace pf {

namespace {

// OpenBLAS's name of the fastest kernels this CPU runs, among those OpenBLAS 0.3.21 has and
// falls back from; nullptr when the CPU has neither.
const char* kernels_for_this_cpu() {
  __builtin_cpu_init();
  if (__builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512dq") &&
      __builtin_cpu_supports("avx512bw") && __builtin_cpu_supports("avx512vl"))
    return "SkylakeX";
  if (__builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma")) return "Haswell";
  return nullptr;
}

}  // namespace

std::string openblas_core_name() {
  using CoreName = char* (*)();
  // Looked up at run time: the BLAS behind CHOLMOD may not be OpenBLAS.
  const auto core_name = reinterpret_cast<CoreName>(dlsym(RTLD_DEFAULT, "openblas_get_corename"));
  const char* name = core_name ? core_name() : nullptr;
  return name ? name : "";
}

void restart_with_openblas_kernels_for_this_cpu(char** argv) {
  if (std::getenv("OPENBLAS_CORETYPE") || openblas_core_name() != "Prescott") return;
  const char* kernels = kernels_for_this_cpu();
  if (!kernels || setenv("OPENBLAS_CORETYPE", kernels, 1) != 0) return;
  execv("/proc/self/exe", argv);
}

}  // namespace pf
