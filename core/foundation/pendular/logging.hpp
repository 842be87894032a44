#pragma once
#include <functional>
#include <memory>
#include <string>

namespace spdlog::sinks {
class sink;
}

namespace pendular {

// Log to the terminal (stderr, so JSON on stdout stays clean) at `level` (trace,
// debug, info, warn, error, off) and, if `file` is not empty, also to that file at
// debug level. Throws InputError on an unknown level.
void setup_logging(const std::string& level, const std::string& file = "");

// `hook` runs before each line the terminal sink (stderr) writes, under that sink's
// lock: a progress bar drawn in place clears itself there (an empty hook: none).
void set_console_line_hook(std::function<void()> hook);

// A log file sink that flushes every line and remembers its first write error
// (spdlog's own file sink prints "LOG ERROR" and goes on: a full disk would lose the
// log without a word). Throws RunError when the file cannot be opened.
std::shared_ptr<spdlog::sinks::sink> checked_file_sink(const std::string& path);

// Throws RunError, one sentence naming the file and the reason, if a log file made by
// setup_logging() or checked_file_sink() failed to write a line.
void check_log_files();

// `line` and a newline to standard error in one write(2): under mpirun, each rank's
// stderr is forwarded in the pieces its process wrote, and std::cerr writes each <<
// apart, so mpirun's own banner landed between "error: " and its sentence.
void say_to_stderr(const std::string& line);

}  // namespace pendular
