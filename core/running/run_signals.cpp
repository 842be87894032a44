#include "pendular/run_signals.hpp"

#include <csignal>

namespace pendular {
namespace {

volatile std::sig_atomic_t received = 0;

extern "C" void on_stop_signal(int sig) { received = sig; }

}  // namespace

void install_stop_signal_handlers() {
  struct sigaction sa {};
  sa.sa_handler = on_stop_signal;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = SA_RESETHAND;  // a second signal: the default action (the process ends)
  sigaction(SIGTERM, &sa, nullptr);
  sigaction(SIGINT, &sa, nullptr);
}

int stop_signal() { return received; }

void clear_stop_signal() { received = 0; }

}  // namespace pendular
