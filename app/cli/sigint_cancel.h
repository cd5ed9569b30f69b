#pragma once
// Ctrl-C as a cancel request for a long job: while a SigintCancel lives, SIGINT only sets the
// flag (all a signal handler may safely do), so the job stops at its next safe point and
// writes what it has. A second Ctrl-C gets the default action and ends the process.
#include <atomic>

namespace pf::cli {

class SigintCancel {
 public:
  SigintCancel();   // installs the handler, clears the flag
  ~SigintCancel();  // restores the previous handler
  SigintCancel(const SigintCancel&) = delete;
  SigintCancel& operator=(const SigintCancel&) = delete;

  const std::atomic<bool>* flag() const;
  bool requested() const;
};

}  // namespace pf::cli
