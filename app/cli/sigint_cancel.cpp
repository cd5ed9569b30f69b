#include "app/cli/sigint_cancel.h"

#include <csignal>
#include <stdexcept>

namespace pf::cli {

namespace {

std::atomic<bool> g_cancel{false};
static_assert(std::atomic<bool>::is_always_lock_free, "a signal handler needs a lock-free flag");

struct sigaction g_previous {};

extern "C" void request_cancel(int) { g_cancel.store(true); }

}  // namespace

SigintCancel::SigintCancel() {
  g_cancel.store(false);
  struct sigaction action {};
  action.sa_handler = request_cancel;
  sigemptyset(&action.sa_mask);
  action.sa_flags = SA_RESETHAND;  // the second Ctrl-C is the default one
  if (sigaction(SIGINT, &action, &g_previous) != 0) {
    throw std::runtime_error("cannot install the Ctrl-C handler");
  }
}

SigintCancel::~SigintCancel() { sigaction(SIGINT, &g_previous, nullptr); }

const std::atomic<bool>* SigintCancel::flag() const { return &g_cancel; }

bool SigintCancel::requested() const { return g_cancel.load(); }

}  // namespace pf::cli
