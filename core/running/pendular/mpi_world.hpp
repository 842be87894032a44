#pragma once
// MPI, wrapped once: initialised by the constructor, finalised by the destructor;
// text messages between ranks. Built in when CMake finds MPI (PENDULAR_HAVE_MPI);
// without it, constructing one throws InputError saying so.
#include <string>

namespace pendular {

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
