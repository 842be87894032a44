#include "pendular/run_signals.hpp"

#include <unistd.h>

#include <csignal>

namespace pendular {
namespace {

volatile std::sig_atomic_t received = 0;

// A second stop signal (a second Ctrl-C; `timeout -s INT`, which signals the child and
// its process group) ends the process at once by the signal's default action, after
// one line that says so (write(2) and raise(3) are async-signal-safe).
extern "C" void on_stop_signal(int sig) {
  if (received == 0) {
    received = sig;
    return;
  }
  static const char line[] =
      "\npendular: a second stop signal: stopped at once, with no checkpoint at this step; --resume continues from "
      "the last checkpoint written\n";
  [[maybe_unused]] const ssize_t n = ::write(STDERR_FILENO, line, sizeof line - 1);
  std::signal(sig, SIG_DFL);
  std::raise(sig);
}

}  // namespace

void install_stop_signal_handlers() {
  struct sigaction sa {};
  sa.sa_handler = on_stop_signal;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = 0;  // a second signal: on_stop_signal ends the process
  sigaction(SIGTERM, &sa, nullptr);
  sigaction(SIGINT, &sa, nullptr);
}

int stop_signal() { return received; }

void clear_stop_signal() { received = 0; }

}  // namespace pendular
