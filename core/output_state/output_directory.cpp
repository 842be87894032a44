#include "pendular/output_directory.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <vector>
#include <fstream>
#include <system_error>

#include "pendular/error.hpp"
#include "pendular/snapshot_writer.hpp"
#include "pendular/registry.hpp"

namespace fs = std::filesystem;

namespace pendular {
namespace {

bool present(const fs::path& p) {
  std::error_code ec;
  return fs::exists(p, ec);
}

void remove_path(const fs::path& p) {
  std::error_code ec;
  fs::remove_all(p, ec);
  if (ec) throw RunError("--force: cannot remove " + p.string() + ": " + ec.message());
}

}  // namespace

RunFolderState inspect_run_folder(const std::string& dir) {
  const fs::path d(dir);
  if (present(d / "summary.json")) return RunFolderState::finished;
  if (present(d / "timeseries.csv") || present(d / "checkpoint.bin")) return RunFolderState::interrupted;
  return RunFolderState::no_run;
}

bool refuse_run_folder(const std::string& dir, RunFolderState state, OutputMode mode) {
  switch (mode) {
    case OutputMode::force:
      return false;
    case OutputMode::fresh:
      if (state == RunFolderState::finished)
        throw InputError("--out " + dir + " holds a finished run (summary.json); it is not overwritten: give another "
                         "--out, or --force to delete its outputs and run again.");
      // A run that stopped before its first checkpoint (it failed, or was killed, early)
      // has nothing to resume from: say so, not "--resume continues it", which --resume
      // would then refuse (session 29's audit).
      if (state == RunFolderState::interrupted && !present(fs::path(dir) / "checkpoint.bin"))
        throw InputError("--out " + dir + " holds a run that stopped before its first checkpoint (timeseries.csv, "
                         "no checkpoint.bin nor summary.json): it cannot be resumed; --force deletes its outputs and "
                         "starts again, or give another --out.");
      if (state == RunFolderState::interrupted)
        throw InputError("--out " + dir + " holds an interrupted run (checkpoint.bin, no summary.json); --resume "
                         "continues it, --force deletes its outputs and starts again.");
      return false;
    case OutputMode::resume:
      if (state == RunFolderState::finished) return true;
      if (!present(fs::path(dir) / "checkpoint.bin")) {
        if (state == RunFolderState::interrupted)
          throw InputError("--resume: " + dir + " holds a run that stopped before its first checkpoint (" +
                           (fs::path(dir) / "checkpoint.bin").string() +
                           " does not exist): it cannot be resumed; --force deletes its outputs and starts again.");
        throw InputError("--resume: " + (fs::path(dir) / "checkpoint.bin").string() +
                         " does not exist; run without --resume to start the scene.");
      }
      return false;
  }
  return false;
}

void remove_stale_temporaries(const std::string& dir) {
  std::error_code ec;
  for (fs::recursive_directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string name = it->path().filename().string();
    const auto k = name.rfind(".tmp.");
    if (k != std::string::npos && name.find_first_not_of("0123456789", k + 5) == std::string::npos &&
        it->is_regular_file(ec))
      fs::remove(it->path(), ec);
  }
}

void clear_run_outputs(const std::string& dir) {
  const fs::path d(dir);
  for (const char* name : {"summary.json", "timeseries.csv", "checkpoint.bin", "stage_ends.json", "config.resolved.yaml",
                           "log.txt", "snapshots.pvd"})
    remove_path(d / name);
  // snapshots/: the files a run writes there (kSnapshotFileSuffixes), and the folder once
  // empty; a file of the user's stays (session 29's audit: --force deleted the whole
  // folder).
  const fs::path snaps = d / "snapshots";
  std::error_code ec;
  if (fs::is_directory(snaps, ec)) {
    std::vector<fs::path> ours;
    for (fs::directory_iterator it(snaps, ec), end; !ec && it != end; it.increment(ec)) {
      const std::string name = it->path().filename().string();
      for (const char* tail : kSnapshotFileSuffixes)
        if (name.size() > std::strlen(tail) && name.compare(name.size() - std::strlen(tail), std::string::npos, tail) == 0)
          ours.push_back(it->path());
    }
    for (const auto& p : ours) remove_path(p);
    if (fs::is_empty(snaps, ec)) remove_path(snaps);
  }
  // The state at the end of each stage, named for the stage (`<type>.data`).
  for (const auto& stage : Registry::global().names("stage")) remove_path(d / (stage + ".data"));
  remove_stale_temporaries(dir);
}

void make_out_folder(const std::string& out) {
  std::error_code ec;
  fs::create_directories(out, ec);
  if (ec)
    throw InputError("--out '" + out + "' cannot be created (" + ec.message() +
                     "); allowed: a folder path that exists or can be created and written.");
}

RunFolderLock::RunFolderLock(const std::string& dir) {
  make_out_folder(dir);
  const std::string path = (fs::path(dir) / "pendular.lock").string();
  fd_ = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd_ < 0)
    throw InputError("--out " + dir + ": cannot create its lock file " + path + ": " + std::strerror(errno) +
                     "; allowed: a writable folder.");
  if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
    const int why = errno;
    ::close(fd_);
    fd_ = -1;
    if (why != EWOULDBLOCK) throw RunError("--out " + dir + ": cannot lock " + path + ": " + std::strerror(why));
    std::string pid;
    std::ifstream(path) >> pid;
    throw InputError("--out " + dir + " is in use by another pendular process (pid " + (pid.empty() ? "unknown" : pid) +
                     ", holding " + path + "); wait for it to end, or give another --out.");
  }
  // The holder's pid, for the sentence another process prints.
  const std::string text = std::to_string(::getpid()) + "\n";
  if (::ftruncate(fd_, 0) != 0 || ::pwrite(fd_, text.data(), text.size(), 0) != static_cast<ssize_t>(text.size())) {
    const std::string why = std::strerror(errno);
    ::close(fd_);
    fd_ = -1;
    throw RunError("--out " + dir + ": cannot write the lock file " + path + ": " + why);
  }
}

RunFolderLock::~RunFolderLock() {
  if (fd_ >= 0) ::close(fd_);  // releases the lock; the file stays (removing it would race a waiting process)
}

}  // namespace pendular
