#pragma once
// MPI, wrapped once: initialised by the constructor, finalised by the destructor;
// text messages between ranks. Built in when CMake finds MPI (PENDULAR_HAVE_MPI);
// without it, constructing one throws InputError saying so.
#include <string>

namespace pendular {

// The environment variables in which MPI launchers give each rank its number (OpenMPI,
// PMIx, MPICH's PMI): readable before MPI_Init (main.cpp: a bad input said by rank 0
// only), and what a study's case, which is no rank, must not inherit (study_runner.cpp).
inline constexpr const char* kLauncherRankVariables[] = {"OMPI_COMM_WORLD_RANK", "PMIX_RANK", "PMI_RANK"};

class MpiWorld {
 public:
  static bool built_in();
  MpiWorld();
  ~MpiWorld();
  MpiWorld(const MpiWorld&) = delete;
  MpiWorld& operator=(const MpiWorld&) = delete;

  int rank() const { return rank_; }
  int size() const { return size_; }
  void send(int to, const std::string& message) const;
  // Waits (asleep, polling every 20 ms) until a message from any rank arrives; sets `from`.
  std::string receive(int& from) const;

 private:
  int rank_ = 0, size_ = 1;
};

}  // namespace pendular
