#pragma once
// The paper's directional statistics (Appendices 2 and 3) and the stress-force-fabric
// relationship (Eqs. 4-15), shared by the statistics modules, `pendular sff` and the
// verification suite.
//
// Samples: every particle-particle interaction gives two, one per particle, each a
// unit direction n = v/|v| (v from the point of action to that particle's centre),
// the length |v| and the force f on that particle (DESIGN.md). So N omega = number of
// samples, the sample directions are centrosymmetric, f_cont0 > 0 and f_cap0 < 0.
// Particle-wall contacts enter the stress (Eq. 4) but not the statistics.
//
// Index order: a vector-valued directional function is F_j(n) = f0 (n_j + G_ji n_i
// + G_ji1i2i3 n_i1 n_i2 n_i3) (Eq. 9), so the first index of G (and of K, Eq. 21) is
// the component of the force and the second the direction.
#include <array>
#include <atomic>
#include <string>
#include <vector>

#include "pendular/interaction_state.hpp"
#include "pendular/internal_stress.hpp"
#include "pendular/statistics_module.hpp"
#include "pendular/tensor.hpp"

namespace pendular::statistics {

struct DirectionalSample {
  Vec3 n{};         // unit vector from the point of action to the particle centre
  double length = 0.0;  // |v| [m]
  Vec3 force{};     // on the particle [N]
};

struct SampleSets {
  std::vector<DirectionalSample> contact;    // particle pairs in contact
  std::vector<DirectionalSample> capillary;  // particle pairs with a bridge
};
// Made once per state (InteractionState::shared) and shared by every module that asks.
const SampleSets& directional_samples(const InteractionState& state);

// Eqs. (17)/(19): N = <n n>; Eqs. (18)/(20): D = 15/2 (N - I/3).
Tensor3 moment_tensor(const std::vector<DirectionalSample>& samples);
Tensor3 direction_tensor(const Tensor3& moment);

// The weight 1 / (E0 E(n)) = 1 / (1 + D:nn) of Eqs. (21) and (24). The 2nd-rank
// density of Eq. (6) (or 7) is negative wherever D:nn < -1, which a state with few or
// strongly aligned samples reaches (one contact along z: D = diag(-2.5, -2.5, 5)); the
// paper's weight is then negative or infinite and K, f0 and G have no meaning. The
// weight is capped at 1/kMinimumDensity there, a floor that keeps the numbers finite
// but is not the paper's: DirectionalFit::capped counts the samples it touched, the
// outputs report them with the density's minimum (E_s_min, K_sf_capped_samples, ...),
// and warn_if_density_capped says so on the log. Realistic packings stay far above
// it (a 300-particle wet run's 30-contact early state has 1 + D:nn >= 0.33), and
// there the weights are exactly the paper's.
inline constexpr double kMinimumDensity = 0.05;
double inverse_density(const Tensor3& D, const Vec3& n);
// min over the sphere of E0 E(n) = 1 + D:nn, i.e. 1 + the smallest eigenvalue of D
// (D is symmetric); negative where Eq. (6)'s density is.
double density_minimum(const Tensor3& D);
// A tensor that no sample defines (no contacts, no bridges): NaN in every component,
// written null in JSON (DESIGN.md), never a zero tensor that reads as a measurement.
Tensor3 undefined_tensor();
// The principal axes of `t`, or NaN values and directions where `t` is undefined.
PrincipalAxes principal_axes_where_defined(const Tensor3& t);

using Tensor4 = std::array<double, 81>;  // T_jabc at j*27 + a*9 + b*3 + c
inline int index4(int j, int a, int b, int c) { return ((j * 3 + a) * 3 + b) * 3 + c; }

enum class Quantity { force, vector };  // the directional function of f, or of v = |v| n

struct DirectionalFit {
  Tensor3 K{};      // Eq. (21): K_ji = (1/E0)(1/N) sum f_j n_i / E(n)
  double mean = 0.0;  // Eq. (22): f0 = K_ii (v0 for vectors)
  Tensor3 G{};      // Eq. (23): G_ji = 3 K_ji / K_kk - delta_ij
  Tensor4 K3{};     // Eq. (24)
  Tensor4 G3{};     // Eq. (25)
  long samples = 0;
  long capped = 0;  // samples whose weight hit the density cap
};
DirectionalFit directional_fit(const std::vector<DirectionalSample>& samples, const Tensor3& D, Quantity q);

// Everything Appendices 2 and 3 fit for one state: the sample sets, D^s and D^w, and
// the directional fits of the contact forces (sf), contact vectors (sv), capillary
// forces (wf) and capillary vectors (wv), each weighted by its own density.
struct DirectionalSummary {
  size_t contact_samples = 0, capillary_samples = 0;  // of directional_samples(state)
  Tensor3 D_s{}, D_w{};
  double E_s_min = 0.0, E_w_min = 0.0;  // density_minimum of D_s, D_w; NaN without samples
  DirectionalFit sf, sv, wf, wv;
};
// Made once per state (InteractionState::shared), like the samples.
const DirectionalSummary& directional_summary(const InteractionState& state);

// A warning on the log where this state's fits leave the paper's Eqs. (21)-(25):
// a weight capped at 1/kMinimumDensity, or a density of Eq. (6)/(7) negative
// somewhere (E_min < 0, the smallest eigenvalue of D below -1). Said once per `said`
// (a module's own flag: the rows of a run repeat the condition) and once per state
// (force-fabric and sff read the same fits). True when it warned.
bool warn_if_density_capped(const InteractionState& state, std::atomic<bool>& said);

// times_transposed (the joint tensor D_im G_jm of Eq. 11) and transposed: pendular/tensor.hpp.

// Principal values and directions for the statistics output (pendular/tensor.hpp,
// principal_axes: of the symmetric part, major first). Columns <name>_1, _2, _3 and
// the tensor <name>_principal_directions, whose row k is the unit direction of
// <name>_k (z component >= 0).
std::vector<StatisticsColumn> principal_columns(const std::string& name, const std::string& unit, bool timeseries);
void append_principal(StatisticsResult& r, const std::string& name, const PrincipalAxes& axes);
double frobenius(const Tensor4& t);

// Equal-area partition of the unit sphere: `bands` bands equal in cos(polar angle
// about z), each cut into `sectors` equal azimuth sectors.
class SpherePartition {
 public:
  SpherePartition(int bands, int sectors) : bands_(bands), sectors_(sectors) {}
  int size() const { return bands_ * sectors_; }
  int cell(const Vec3& n) const;

 private:
  int bands_, sectors_;
};

// The independence coefficient zeta = int <v.f>|n dO / int <v>|n . <f>|n dO, the
// directional averages taken per cell of the partition (empty cells left out).
double independence_coefficient(const std::vector<DirectionalSample>& samples, const SpherePartition& partition);

struct Coordination {
  double omega_s = 0.0, omega_w = 0.0;  // 2 x pairs / N
  double omega_s_nonrattler = 0.0, omega_w_nonrattler = 0.0;  // among non-rattlers; NaN where there are none
  double rattler_fraction = 0.0;        // particles with fewer than 2 contacts / N
  long contacts = 0, bridges = 0;
};
Coordination coordination(const InteractionState& state);

// Eq. (4) (StressParts, stress_parts) is in core: pendular/internal_stress.hpp.

// Eq. (11), derived from Eqs. (5)-(10) and (23) with G_ji as defined there:
//   sigma_ij = N/(3V) [ w_s v_cont0 f_cont0 (d_ij + G_ji + 2/5 D_ij + 2/5 D_im G_jm)
//                     + w_w v_cap0 f_cap0 (d_ij + 2/5 D^w_ij) ]
// (the paper prints G_ij in the second term: the same only for a symmetric G).
// With capillary_force_anisotropy the capillary part keeps its G^wf terms as well
// (Eq. 10 not assumed).
struct SffInputs {
  double volume = 0.0;
  double contact_samples = 0.0, capillary_samples = 0.0;  // N omega_s, N omega_w
  double v_cont0 = 0.0, f_cont0 = 0.0, v_cap0 = 0.0, f_cap0 = 0.0;
  Tensor3 D_s{}, G_sf{}, D_w{}, G_wf{};
  Tensor4 G3_sf{};
};
struct SffPrediction {
  Tensor3 contact{}, capillary{};
  Tensor3 total() const;
  double p_cont = 0.0, p_cap = 0.0;  // Eqs. (12), (13)
  double q_cont = 0.0, q_cap = 0.0;  // from Eqs. (14), (15)
};
SffPrediction sff_prediction(const SffInputs& in, bool capillary_force_anisotropy);

// The 3rd-rank force term that Eq. (11) drops (assumption 5): its part of the contact
// stress, sigma_ij = N/V w_s v_cont0 f_cont0 (1/E0) int (1 + D:nn) n_i G_jabc n_a n_b n_c dOmega,
// by the isotropic moments of the sphere (4th and 6th rank).
Tensor3 third_rank_stress(const Tensor3& D, const Tensor4& G3, double contact_samples, double v_cont0, double f_cont0,
                          double volume);

// The inputs of Eq. (11) measured from a state.
SffInputs sff_inputs(const InteractionState& state);

}  // namespace pendular::statistics
