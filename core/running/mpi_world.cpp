#include "pendular/mpi_world.hpp"

#include "pendular/error.hpp"

#ifdef PENDULAR_HAVE_MPI
// The C API only (the C++ bindings are deprecated and need another library).
#define OMPI_SKIP_MPICXX 1
#define MPICH_SKIP_MPICXX 1
#include <mpi.h>

#include <chrono>
#include <cstdlib>
#include <thread>
#include <vector>
#endif

namespace pendular {

#ifdef PENDULAR_HAVE_MPI
namespace {
void check(int rc, const char* what) {
  if (rc != MPI_SUCCESS) throw RunError(std::string("MPI: ") + what + " failed (error " + std::to_string(rc) + ")");
}
}  // namespace

bool MpiWorld::built_in() { return true; }

MpiWorld::MpiWorld() {
  // The study forks its cases from the ranks; they never touch MPI themselves.
  ::setenv("OMPI_MCA_mpi_warn_on_fork", "0", 0);
  check(MPI_Init(nullptr, nullptr), "MPI_Init");
  check(MPI_Comm_rank(MPI_COMM_WORLD, &rank_), "MPI_Comm_rank");
  check(MPI_Comm_size(MPI_COMM_WORLD, &size_), "MPI_Comm_size");
}

MpiWorld::~MpiWorld() { MPI_Finalize(); }

void MpiWorld::send(int to, const std::string& message) const {
  check(MPI_Send(message.data(), static_cast<int>(message.size()), MPI_CHAR, to, 0, MPI_COMM_WORLD), "MPI_Send");
}

std::string MpiWorld::receive(int& from) const {
  MPI_Status status;
  // Not MPI_Probe: OpenMPI polls in it, a core at 100 % for as long as it waits, and
  // rank 0 waits the whole study through (the workers before their first case): cores
  // the cases need. A message every few seconds needs no faster answer than 20 ms.
  for (int arrived = 0;;) {
    check(MPI_Iprobe(MPI_ANY_SOURCE, 0, MPI_COMM_WORLD, &arrived, &status), "MPI_Iprobe");
    if (arrived) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  int count = 0;
  check(MPI_Get_count(&status, MPI_CHAR, &count), "MPI_Get_count");
  std::vector<char> buf(static_cast<size_t>(count));
  check(MPI_Recv(buf.data(), count, MPI_CHAR, status.MPI_SOURCE, 0, MPI_COMM_WORLD, MPI_STATUS_IGNORE), "MPI_Recv");
  from = status.MPI_SOURCE;
  return std::string(buf.begin(), buf.end());
}
#else
bool MpiWorld::built_in() { return false; }
MpiWorld::MpiWorld() {
  throw InputError("--mpi: this pendular was built without MPI; allowed: install libopenmpi-dev and openmpi-bin "
                   "(scripts/install-deps.sh) and rebuild, or run the study locally without --mpi.");
}
MpiWorld::~MpiWorld() = default;
void MpiWorld::send(int, const std::string&) const {}
std::string MpiWorld::receive(int&) const { return ""; }
#endif

}  // namespace pendular
