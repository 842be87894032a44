#include "pendular/logging.hpp"

#include <spdlog/sinks/basic_file_sink.h>
#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

#include <filesystem>

#include "pendular/error.hpp"

namespace pendular {

void setup_logging(const std::string& level, const std::string& file) {
  const auto lvl = spdlog::level::from_str(level);
  if (lvl == spdlog::level::off && level != "off")
    throw InputError("--log-level '" + level + "' is refused; allowed: trace, debug, info, warn, error, off.");
  std::vector<spdlog::sink_ptr> sinks;
  auto console = std::make_shared<spdlog::sinks::stderr_color_sink_mt>();
  console->set_level(lvl);
  sinks.push_back(console);
  if (!file.empty()) {
    // Refused as bad input (exit 2) with a sentence, not spdlog's raw exception: a
    // directory, or a path whose folder does not exist or cannot be written.
    std::error_code ec;
    const std::filesystem::path path(file);
    if (std::filesystem::is_directory(path, ec))
      throw InputError("--log-file '" + file + "' is a directory; allowed: a file path in an existing, writable folder.");
    const std::filesystem::path folder = path.has_parent_path() ? path.parent_path() : std::filesystem::path(".");
    if (!std::filesystem::is_directory(folder, ec))
      throw InputError("--log-file '" + file + "' is refused: its folder '" + folder.string() +
                       "' does not exist; allowed: a file path in an existing, writable folder.");
    std::shared_ptr<spdlog::sinks::basic_file_sink_mt> f;
    try {
      f = std::make_shared<spdlog::sinks::basic_file_sink_mt>(file, false);
    } catch (const spdlog::spdlog_ex& e) {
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

}  // namespace pendular
