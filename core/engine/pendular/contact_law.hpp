#pragma once
// The contact slot: the repulsive force between two overlapping spheres (or a sphere
// and a wall), with its tangential history. A contact law is prepared once with the
// material; it then computes per-pair constants once per pair and forces per step.
//
// Sign conventions: n is the unit vector from particle i to particle j (for a wall:
// from the particle to the wall); the force returned acts on i; fn > 0 is repulsive.
//
// The engine knows a law only through this interface: the law declares how many
// doubles of pair constants and of history it keeps per contact (constants_size(),
// history_size()), writes its constants into the engine's block, and computes chunks
// of contacts at once (compute_batch: one virtual call per chunk, not per pair). A law
// written against the per-pair compute() alone (e.g. loaded at run time) gets the
// default batch loop; the built-in laws derive from ContactLawOf below, whose batch
// loop calls the law's own inline force() (no virtual call per pair).
#include <cstring>
#include <type_traits>

#include "pendular/material.hpp"
#include "pendular/plugin.hpp"
#include "pendular/simd.hpp"

namespace pendular {

// Relative motion at the contact point, this step.
struct ContactKinematics {
  double overlap = 0.0;            // delta = -D > 0
  double n[3] = {0, 0, 0};         // unit normal, i -> j
  double v_rel[3] = {0, 0, 0};     // velocity of i relative to j at the contact point (incl. rotation)
  double dt = 0.0;                 // time step (tangential displacement increment)
};

struct ContactForce {
  double fn = 0.0;          // normal force magnitude along -n on i (repulsive > 0), elastic + viscous
  double f[3] = {0, 0, 0};  // total contact force on i (normal + tangential)
};

// A chunk of contacts in structure-of-arrays form: entry k has its kinematics in the
// k-th element of each input array, its constants and history behind the k-th
// pointers, and receives its force in the k-th element of each output array.
struct ContactBatch {
  int size = 0;
  double dt = 0.0;
  const double* overlap = nullptr;
  const double* n[3] = {nullptr, nullptr, nullptr};
  const double* v_rel[3] = {nullptr, nullptr, nullptr};
  const double* const* constants = nullptr;  // constants_size() doubles each
  double* const* history = nullptr;          // history_size() doubles each, updated
  double* fn = nullptr;
  double* f[3] = {nullptr, nullptr, nullptr};
  // The engine's kernels setting (SimulationOptions::simd): a law with a vector
  // kernel may use it (automatic: where it is faster here; always: in any case); it
  // must give the scalar loop's forces to a few ulp.
  SimdMode simd = SimdMode::off;
};

class ContactLaw : public Plugin {
 public:
  static constexpr const char* kind = "contact";

  virtual void prepare(const Material& material) = 0;
  // Doubles of constants per pair, and of history per contact (history is zeroed when
  // a contact forms and carried across neighbour-list rebuilds). History is kept for
  // the pair as (lower index i, higher index j), and must be antisymmetric under the
  // exchange of i and j, as a tangential spring of i relative to j is: where the
  // engine re-sorts its particles, or a checkpoint is restored, and a pair's order
  // flips, its history is negated (and its constants written again for the new order).
  virtual int constants_size() const = 0;
  virtual int history_size() const = 0;
  // The constants of a particle pair, written into `out` (constants_size() doubles).
  virtual void write_pair_constants(double ri, double rj, double mi, double mj, double* out) const = 0;
  // A rigid plane against a particle of radius ri, mass mi, with Coulomb coefficient
  // `friction` (0: a smooth wall, the paper's).
  virtual void write_wall_constants(double ri, double mi, double friction, double* out) const = 0;
  // The angular frequency sqrt(k_n / m*) of this law's normal contact between two
  // particles of radius r and mass m, where the law fixes one (a linear spring of a
  // given stiffness); 0 where it has none of its own (Hertz: the stiffness grows with
  // the overlap, and the Rayleigh time step bounds the step). The scene refuses a time
  // step above the velocity-Verlet stability limit 2 / omega and warns above
  // pi / (20 omega) (fewer than 20 steps per contact).
  virtual double contact_frequency(double /*r*/, double /*m*/) const { return 0.0; }
  // Force of one contact; updates `history` (e.g. the tangential spring).
  virtual void compute_pair(const double* constants, const ContactKinematics& k, double* history,
                            ContactForce& out) const = 0;
  // A chunk of contacts. The default loops over compute_pair().
  virtual void compute_batch(const ContactBatch& b) const {
    for (int e = 0; e < b.size; ++e) {
      ContactKinematics k;
      k.overlap = b.overlap[e];
      k.dt = b.dt;
      for (int c = 0; c < 3; ++c) {
        k.n[c] = b.n[c][e];
        k.v_rel[c] = b.v_rel[c][e];
      }
      ContactForce out;
      compute_pair(b.constants[e], k, b.history[e], out);
      b.fn[e] = out.fn;
      for (int c = 0; c < 3; ++c) b.f[c][e] = out.f[c];
    }
  }
};

// The built-in laws' base: Law (the final class deriving from it) defines
//   Constants make_pair(double ri, double rj, double mi, double mj) const;
//   Constants make_wall(double ri, double mi, double friction) const;
//   void force(const Constants&, const ContactKinematics&, double* history, ContactForce&) const;  // inline
// with Constants a trivially copyable struct of doubles; the generic members are
// implemented once here, and compute_batch inlines force() into its loop. A law may
// also define
//   bool vector_batch(const ContactBatch&) const;
// (vector registers, several contacts at a time), which compute_batch calls when the
// batch asks for the vector kernels; it returns false, having done nothing, where its
// vector path does not pay (b.simd automatic on a narrow instruction set), and the
// scalar loop runs.
template <class Law, class Constants, int HistorySize, class Base = ContactLaw>
class ContactLawOf : public Base {
  static_assert(std::is_trivially_copyable_v<Constants> && sizeof(Constants) % sizeof(double) == 0,
                "contact constants must be a plain struct of doubles");

 public:
  static constexpr int kConstants = static_cast<int>(sizeof(Constants) / sizeof(double));
  static constexpr int kHistory = HistorySize;

  int constants_size() const final { return kConstants; }
  int history_size() const final { return kHistory; }
  void write_pair_constants(double ri, double rj, double mi, double mj, double* out) const final {
    const Constants c = law().make_pair(ri, rj, mi, mj);
    std::memcpy(out, &c, sizeof c);
  }
  void write_wall_constants(double ri, double mi, double friction, double* out) const final {
    const Constants c = law().make_wall(ri, mi, friction);
    std::memcpy(out, &c, sizeof c);
  }
  void compute_pair(const double* constants, const ContactKinematics& k, double* history,
                    ContactForce& out) const final {
    law().force(load(constants), k, history, out);
  }
  void compute_batch(const ContactBatch& b) const final {
    const Law& l = law();
    if constexpr (requires { l.vector_batch(b); }) {
      if (b.simd != SimdMode::off && l.vector_batch(b)) return;
    }
    for (int e = 0; e < b.size; ++e) {
      ContactKinematics k;
      k.overlap = b.overlap[e];
      k.dt = b.dt;
      for (int c = 0; c < 3; ++c) {
        k.n[c] = b.n[c][e];
        k.v_rel[c] = b.v_rel[c][e];
      }
      ContactForce out;
      l.force(load(b.constants[e]), k, b.history[e], out);
      b.fn[e] = out.fn;
      for (int c = 0; c < 3; ++c) b.f[c][e] = out.f[c];
    }
  }

 private:
  const Law& law() const { return static_cast<const Law&>(*this); }
  // memcpy, not a cast: the engine's block is an array of doubles (no aliasing
  // question); the compiler turns it into plain loads.
  static Constants load(const double* p) {
    Constants c;
    std::memcpy(static_cast<void*>(&c), p, sizeof c);
    return c;
  }
};

}  // namespace pendular
