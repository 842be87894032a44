#pragma once
// The output folder of `pendular run`: one process at a time (a lock), and a run's
// outputs are never replaced without being asked to (--force).
//
// A folder holds a *finished run* when summary.json is there, an *interrupted run*
// when timeseries.csv or checkpoint.bin is there without summary.json, and *no run*
// otherwise: input files (a study's case.yaml), a lock file or a log are not a run.
#include <string>

namespace pendular {

enum class OutputMode { fresh, force, resume };

enum class RunFolderState { no_run, interrupted, finished };

// What `dir` holds (nothing is written; a missing folder holds no run).
RunFolderState inspect_run_folder(const std::string& dir);

// Throws InputError, one sentence naming the folder and what to do, where a run in
// `mode` may not start in a folder in `state`: a fresh run into a finished or an
// interrupted run, a resume with no run. Returns true for a resume of a finished run
// (nothing to do), false where the run may go on.
bool refuse_run_folder(const std::string& dir, RunFolderState state, OutputMode mode);

// Removes the outputs of a run from `dir` (timeseries.csv, summary.json,
// checkpoint.bin, config.resolved.yaml, log.txt, snapshots, the stages' data files,
// temporary files), leaving every other file (inputs) as it is.
void clear_run_outputs(const std::string& dir);

// --out made (with its parents), where a command is about to write into it: a folder
// that cannot be made (under /proc, say) is an InputError naming --out (exit 2), not a
// raw "filesystem error" (run's lock, verify, study).
void make_out_folder(const std::string& out);

// Removes temporary files (NAME.tmp.PID) that a killed process left in `dir`; call
// while holding the lock (no other process writes there then).
void remove_stale_temporaries(const std::string& dir);

// An exclusive lock on `dir` (flock on DIR/pendular.lock, which holds the holder's pid),
// held until destruction; the folder is created if missing. A folder already locked by
// another process: InputError naming the folder and that process's pid.
class RunFolderLock {
 public:
  explicit RunFolderLock(const std::string& dir);
  ~RunFolderLock();
  RunFolderLock(const RunFolderLock&) = delete;
  RunFolderLock& operator=(const RunFolderLock&) = delete;

 private:
  int fd_ = -1;
};

}  // namespace pendular
