#pragma once
// `pendular study`: runs a study's cases (study_file.hpp), each an ordinary
// `pendular run` output directory DIR/cases/<case>/, run as a child process of the
// same program so that a crash of one case never stops the others. The composed scene
// of every case is DIR/configs/<case>.yaml; the children's stderr DIR/logs/<case>.txt.
//
// Before anything runs, each case is checked with `run CFG --check`: a finished case
// (summary.json present, resolved config unchanged) is skipped, an interrupted one
// (checkpoint.bin present, config unchanged) resumed with --resume, a changed one
// refused (exit 2) unless `force`, which starts it again from scratch. The study
// never oversubscribes the CPUs: jobs x threads <= usable_cpus(), children get
// OMP_NUM_THREADS=threads, OMP_WAIT_POLICY=PASSIVE and --set threads=T.
#include <string>

namespace pendular {

struct StudyOptions {
  std::string study;
  std::string out_dir;
  int jobs = 0;     // 0: the default split
  int threads = 0;  // 0: the default split
  bool list = false, check = false, force = false, mpi = false;
  std::string program = "/proc/self/exe";  // the pendular binary run for each case
};

// The CPUs this process may use: the affinity mask, capped by a cgroup v2 quota
// (/sys/fs/cgroup/cpu.max), as scripts/cpu-count.sh computes it.
int usable_cpus();

// The progress line's ETA: "25 min", "0 s" for a negative or zero estimate (never "-0 s").
std::string eta_text(double seconds);

// Returns the exit code: 0 every case done, 1 some case failed (the others ran),
// 2 bad study file or a changed case refused. Throws InputError for bad input.
int run_study(const StudyOptions& options);

}  // namespace pendular
