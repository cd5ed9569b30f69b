#pragma once
// OpenBLAS 0.3.21 (Debian 12) does not recognise CPUs released after it (e.g. Xeon Sapphire and
// Emerald Rapids) and runs its generic Prescott (SSE3) kernels there: the fit's dense products
// and CHOLMOD's supernodal solves then run several times slower than with its AVX-512 kernels.
// OpenBLAS chooses its kernels when the library is loaded, before main, from OPENBLAS_CORETYPE
// when that is set; so a program fixes the choice by setting it and starting itself again.
#include <string>

namespace pf {

// The OpenBLAS kernels in use ("SkylakeX", "Haswell", "Prescott", ...), or "" when the BLAS
// loaded is not OpenBLAS.
std::string openblas_core_name();

// Call first in main, before any thread starts. When OpenBLAS runs its Prescott kernels,
// OPENBLAS_CORETYPE is unset and the CPU has AVX-512 (or AVX2 with FMA): sets OPENBLAS_CORETYPE
// to OpenBLAS's name for those kernels and executes the program again (same arguments and
// process id). Returns when there is nothing to do or the restart failed (the program then
// runs as before, only slower).
void restart_with_openblas_kernels_for_this_cpu(char** argv);

}  // namespace pf
