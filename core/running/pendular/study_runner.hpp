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
//
// Under --mpi each worker rank runs one case at a time (--jobs is refused), and tells
// rank 0 its CPU set and host first: rank 0 refuses --threads above a rank's CPU set
// (OpenMPI binds each rank to one core by default) and warns where the ranks on one
// host run more threads than it has CPUs.
#include <string>
#include <vector>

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

// The CPUs of this machine, which all ranks on it share: the online CPUs, capped by
// the cgroup v2 quota (not by this process's affinity mask).
int host_cpus();

// What a worker rank of `study --mpi` reports to rank 0 before any case is dealt.
struct RankCpus {
  int rank = 0;
  std::string host;
  int cpus = 1;       // usable_cpus() of the rank: its CPU set, as mpirun bound it
  int host_cpus = 1;  // host_cpus()
};

// The options `--mpi` refuses, as one sentence; "" when none (--jobs: a rank runs one
// case at a time, the ranks are the jobs).
std::string mpi_option_refusal(const StudyOptions& options);

// --threads T above a worker's CPU set, as one sentence naming the ranks, what their
// CPU sets hold and mpirun's options that give each rank T CPUs; "" when every rank
// holds T.
std::string mpi_cpu_set_refusal(int threads, const std::vector<RankCpus>& workers);

// Per host: the worker ranks x T against its CPUs, as one sentence for each host that
// runs more threads than it has; "" when none does.
std::string mpi_oversubscription_warning(int threads, const std::vector<RankCpus>& workers);

// The progress line's ETA: "25 min", "0 s" for a negative or zero estimate (never "-0 s").
std::string eta_text(double seconds);

// Returns the exit code: 0 every case done, 1 some case failed (the others ran),
// 2 bad study file or a changed case refused. Throws InputError for bad input.
int run_study(const StudyOptions& options);

}  // namespace pendular
