#pragma once
// SIGTERM and SIGINT ask a run to stop cleanly: the handler only records the signal;
// the runner finishes its step, writes a checkpoint and returns (see RunEnd).
namespace pendular {

// Installs the handlers (once per process). A second stop signal (either kind) ends
// the process at once by that signal, after a line on stderr that says so.
void install_stop_signal_handlers();
// The signal received (SIGTERM, SIGINT), 0 if none.
int stop_signal();
// Forgets a received signal (tests; a run that has handled it).
void clear_stop_signal();

}  // namespace pendular
