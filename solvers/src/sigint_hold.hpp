// Clp's ClpSimplex::initialSolve installs a SIGINT handler of its own for
// the length of the solve (it only ends its own iterations) and then puts
// the caller's back: a Ctrl-C that arrives meanwhile never reaches the
// caller, whose stop flag stays down (spaplan's `exact` ran on after one).
// A SigintHold keeps SIGINT blocked in this thread across such a call, so
// Clp's handler never runs; a SIGINT that arrives meanwhile waits, and is
// delivered to the caller's own handler when the hold ends. pending() lets
// the solver's event handlers end the solve early meanwhile. (Per thread:
// in a program with other threads that leave SIGINT unblocked, the kernel
// may hand the signal to one of those, which runs whatever handler is in
// place; spaplan's command line has one thread.)
#pragma once

#include <pthread.h>

#include <csignal>

namespace spaplan::solvers::detail {

class SigintHold {
 public:
  SigintHold() {
    // A caller that ignores SIGINT ignores it here too.
    struct sigaction now {};
    stops_ = ::sigaction(SIGINT, nullptr, &now) == 0 && now.sa_handler != SIG_IGN;
    sigset_t s;
    sigemptyset(&s);
    sigaddset(&s, SIGINT);
    held_ = ::pthread_sigmask(SIG_BLOCK, &s, &old_) == 0;
  }
  ~SigintHold() {
    if (held_) ::pthread_sigmask(SIG_SETMASK, &old_, nullptr);
  }
  SigintHold(const SigintHold&) = delete;
  SigintHold& operator=(const SigintHold&) = delete;

  // A SIGINT waits for the end of the hold (and the caller does not ignore it).
  bool pending() const {
    if (!held_ || !stops_) return false;
    sigset_t s;
    return ::sigpending(&s) == 0 && sigismember(&s, SIGINT) == 1;
  }

 private:
  sigset_t old_{};
  bool held_ = false;
  bool stops_ = false;
};

}  // namespace spaplan::solvers::detail
