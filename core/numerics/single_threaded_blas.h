#pragma once
// While one of these lives, OpenBLAS runs its kernels on the calling thread only: for code
// that runs BLAS calls in parallel tasks of its own. OpenBLAS's threads on top of ours
// oversubscribe the cores, and its spin-waiting made block solves 3-4x slower in wall time on
// a busy machine. Looked up at run time: the BLAS behind CHOLMOD may not be OpenBLAS, and
// then this does nothing.
namespace pf {

class SingleThreadedBlas {
 public:
  SingleThreadedBlas();
  ~SingleThreadedBlas();
  SingleThreadedBlas(const SingleThreadedBlas&) = delete;
  SingleThreadedBlas& operator=(const SingleThreadedBlas&) = delete;

 private:
  using Set = void (*)(int);
  Set set_ = nullptr;
  int threads_ = 0;
};

}  // namespace pf
