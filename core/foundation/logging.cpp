#include "pendular/logging.hpp"

#include <spdlog/sinks/base_sink.h>
#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <functional>
#include <iostream>
#include <mutex>
#include <vector>

#include <unistd.h>
#include <filesystem>

#include "pendular/error.hpp"

namespace pendular {
namespace {

class CheckedFileSink : public spdlog::sinks::base_sink<std::mutex> {
 public:
  explicit CheckedFileSink(const std::string& path) : path_(path) {
    file_ = std::fopen(path.c_str(), "ab");
    if (!file_) throw RunError("cannot open the log file " + path + ": " + std::strerror(errno));
  }
  ~CheckedFileSink() override {
    if (file_) std::fclose(file_);
  }
  // The first write error, empty if none.
  std::string error() {
    std::lock_guard<std::mutex> lock(mutex_);
    return error_;
  }

 protected:
  void sink_it_(const spdlog::details::log_msg& msg) override {
    spdlog::memory_buf_t text;
    formatter_->format(msg, text);
    write(text.data(), text.size());
  }
  void flush_() override { write(nullptr, 0); }

 private:
  void write(const char* data, size_t size) {
    if (!error_.empty()) return;
    errno = 0;
    // Every line is flushed: a log is read while the run goes on, and a full disk
    // shows up at the line that did not fit.
    if ((size > 0 && std::fwrite(data, 1, size, file_) != size) || std::fflush(file_) != 0)
      error_ = errno ? std::strerror(errno) : "write error";
  }
  std::string path_;
  std::FILE* file_ = nullptr;
  std::string error_;
 public:
  const std::string& path() const { return path_; }
};

std::mutex registry_mutex;

// The hook the terminal's lines run first (console_line_hook): a progress bar drawn in
// place clears itself, so that a log line does not land on the end of the bar.
std::mutex console_hook_mutex;
std::function<void()>& console_hook() {
  static std::function<void()> hook;
  return hook;
}

// The terminal's sink: spdlog's coloured stderr sink, after the hook.
class ConsoleSink : public spdlog::sinks::sink {
 public:
  ConsoleSink() : inner_(std::make_shared<spdlog::sinks::stderr_color_sink_mt>()) {}
  void log(const spdlog::details::log_msg& msg) override {
    std::lock_guard<std::mutex> lock(console_hook_mutex);
    if (console_hook()) console_hook()();
    inner_->log(msg);
  }
  void flush() override { inner_->flush(); }
  void set_pattern(const std::string& pattern) override { inner_->set_pattern(pattern); }
  void set_formatter(std::unique_ptr<spdlog::formatter> f) override { inner_->set_formatter(std::move(f)); }

 private:
  std::shared_ptr<spdlog::sinks::sink> inner_;
};
std::vector<std::weak_ptr<CheckedFileSink>>& checked_sinks() {
  static std::vector<std::weak_ptr<CheckedFileSink>> sinks;
  return sinks;
}

}  // namespace

std::shared_ptr<spdlog::sinks::sink> checked_file_sink(const std::string& path) {
  auto sink = std::make_shared<CheckedFileSink>(path);
  std::lock_guard<std::mutex> lock(registry_mutex);
  checked_sinks().push_back(sink);
  return sink;
}

void check_log_files() {
  std::lock_guard<std::mutex> lock(registry_mutex);
  for (const auto& weak : checked_sinks())
    if (auto sink = weak.lock()) {
      sink->flush();
      const std::string why = sink->error();
      if (!why.empty()) throw RunError("cannot write the log file " + sink->path() + ": " + why + "; the log is incomplete");
    }
}

void set_console_line_hook(std::function<void()> hook) {
  std::lock_guard<std::mutex> lock(console_hook_mutex);
  console_hook() = std::move(hook);
}

void setup_logging(const std::string& level, const std::string& file) {
  const auto lvl = spdlog::level::from_str(level);
  if (lvl == spdlog::level::off && level != "off")
    throw InputError("--log-level '" + level + "' is refused; allowed: trace, debug, info, warn, error, off.");
  std::vector<spdlog::sink_ptr> sinks;
  auto console = std::make_shared<ConsoleSink>();
  console->set_level(lvl);
  sinks.push_back(console);
  if (!file.empty()) {
    // Refused as bad input (exit 2) with a sentence: a directory, or a path whose
    // folder does not exist or cannot be written.
    std::error_code ec;
    const std::filesystem::path path(file);
    if (std::filesystem::is_directory(path, ec))
      throw InputError("--log-file '" + file + "' is a directory; allowed: a file path in an existing, writable folder.");
    const std::filesystem::path folder = path.has_parent_path() ? path.parent_path() : std::filesystem::path(".");
    if (!std::filesystem::is_directory(folder, ec))
      throw InputError("--log-file '" + file + "' is refused: its folder '" + folder.string() +
                       "' does not exist; allowed: a file path in an existing, writable folder.");
    std::shared_ptr<spdlog::sinks::sink> f;
    try {
      f = checked_file_sink(file);
    } catch (const RunError& e) {
      throw InputError("--log-file '" + file + "' cannot be opened (" + std::string(e.what()) +
                       "); allowed: a file path in an existing, writable folder.");
    }
    f->set_level(spdlog::level::debug);
    sinks.push_back(f);
  }
  auto logger = std::make_shared<spdlog::logger>("pendular", sinks.begin(), sinks.end());
  logger->set_level(file.empty() ? lvl : std::min(lvl, spdlog::level::debug));
  logger->set_pattern("[%H:%M:%S.%e] [%^%l%$] %v");
  spdlog::set_default_logger(logger);
}

void say_to_stderr(const std::string& line) {
  std::cerr.flush();  // what std::cerr holds first (it is unit-buffered: normally nothing)
  std::fflush(stderr);
  std::string text = line;
  if (text.empty() || text.back() != '\n') text += '\n';
  const char* at = text.data();
  size_t left = text.size();
  while (left > 0) {
    const ssize_t n = ::write(STDERR_FILENO, at, left);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return;  // a standard error that takes nothing: nowhere left to say it
    at += n;
    left -= static_cast<size_t>(n);
  }
}

}  // namespace pendular
