#include "pendular/interaction_state.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>
#include <utility>
#include <vector>

#include <spdlog/spdlog.h>

#include "pendular/atomic_file.hpp"
#include "pendular/error.hpp"
#include "pendular/internal_stress.hpp"
#include "pendular/simulation.hpp"
#include "pendular/statistics_module.hpp"
#include "pendular/walls.hpp"

namespace pendular {

NamedTensor named_tensor(const std::string& name, const Tensor3& t) {
  NamedTensor n{name, {3, 3}, {}};
  for (const auto& row : t)
    for (double v : row) n.values.push_back(v);
  return n;
}

Vec3 pair_point_of_action(const Vec3& xi, const Vec3& xj, double ri, double rj) {
  Vec3 d{xj[0] - xi[0], xj[1] - xi[1], xj[2] - xi[2]};
  const double dist = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
  const double gap = dist - ri - rj;
  const double a = dist > 0 ? (ri + 0.5 * gap) / dist : 0.0;
  return {xi[0] + a * d[0], xi[1] + a * d[1], xi[2] + a * d[2]};
}

InteractionState interaction_state(const Simulation& sim) {
  InteractionState s;
  const Particles& p = sim.particles();
  const WallBox& w = sim.walls();
  s.volume = w.volume();
  s.particle_count = static_cast<long>(p.size());
  if (w.enabled) {
    Tensor3 b{};
    for (int a = 0; a < 3; ++a) b[a][a] = w.boundary_stress(a);
    s.boundary_stress = b;
  }
  s.records.reserve(sim.interactions().size());
  auto centre = [&p](int k) { return Vec3{p.position.x[k], p.position.y[k], p.position.z[k]}; };
  for (const Interaction& it : sim.interactions()) {
    InteractionRecord r;
    r.i = it.i;
    r.j = it.j;
    r.xi = centre(it.i);
    r.ri = p.radius[it.i];
    if (it.j >= 0) {
      r.xj = centre(it.j);
      r.rj = p.radius[it.j];
    }
    for (int a = 0; a < 3; ++a) {
      r.point[a] = it.point[a];
      r.fc[a] = it.contact_force[a];
      r.fw[a] = it.capillary_force[a];
    }
    r.in_contact = it.contact;
    r.bridge = it.bridge;
    s.records.push_back(r);
  }
  return s;
}

namespace {

const char* kRequired[] = {"i", "j", "xi", "yi", "zi", "xj", "yj", "zj", "ri", "rj", "in_contact",
                           "fcx", "fcy", "fcz", "fwx", "fwy", "fwz"};

std::string g(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

std::string trim(const std::string& s) {
  const auto a = s.find_first_not_of(" \t\r");
  if (a == std::string::npos) return "";
  return s.substr(a, s.find_last_not_of(" \t\r") - a + 1);
}

}  // namespace

void write_interactions_csv(const std::string& path, const InteractionState& s) {
  // Written whole and renamed into place (write_file_atomically): a failed write or
  // rename is an error, and no half-written state is left under the name.
  {
    std::ostringstream out;
    out << "# Pendular interactions: particle pairs within interaction range and particle-wall contacts\n";
    out << "# V = " << g(s.volume) << "\n";
    out << "# N = " << s.particle_count << "\n";
    if (s.boundary_stress) {
      const Tensor3& b = *s.boundary_stress;
      out << "# boundary_stress = " << g(b[0][0]) << " " << g(b[1][1]) << " " << g(b[2][2]) << "\n";
    }
    out << "i,j,xi,yi,zi,xj,yj,zj,ri,rj,in_contact,fcx,fcy,fcz,fwx,fwy,fwz,px,py,pz\n";
    for (const auto& r : s.records) {
      out << r.i << ',' << r.j;
      for (double v : r.xi) out << ',' << g(v);
      for (double v : r.xj) out << ',' << g(v);
      out << ',' << g(r.ri) << ',' << g(r.rj) << ',' << (r.in_contact ? 1 : 0);
      for (double v : r.fc) out << ',' << g(v);
      for (double v : r.fw) out << ',' << g(v);
      for (double v : r.point) out << ',' << g(v);
      out << '\n';
    }
    write_file_atomically(path, out.str(), false);
  }
}

namespace {

// The cells of one CSV line, trimmed. Unlike getline on ',', a trailing empty cell
// ("...,1e-5,") is kept: the format allows empty px, py, pz on a pair row.
std::vector<std::string> split_cells(const std::string& line) {
  std::vector<std::string> cells;
  size_t from = 0;
  for (;;) {
    const size_t comma = line.find(',', from);
    cells.push_back(trim(line.substr(from, comma == std::string::npos ? std::string::npos : comma - from)));
    if (comma == std::string::npos) return cells;
    from = comma + 1;
  }
}

// The whole text as one finite number (no trailing characters: '1e-13abc' is not one).
bool parse_finite(const std::string& text, double& v) {
  if (text.empty()) return false;
  char* end = nullptr;
  v = std::strtod(text.c_str(), &end);
  return *end == '\0' && std::isfinite(v);
}

// A particle index or count: a whole number of magnitude at most kMaxParticles (the
// packing generator's maximum count). Written as an integer or as a whole float
// ("3", "3.0", "1e2"); never cast from 1e30 to a wrapped long.
constexpr double kMaxParticles = 1e8;
bool parse_whole(const std::string& text, long& v) {
  double d = 0.0;
  if (!parse_finite(text, d) || d != std::floor(d) || std::fabs(d) > kMaxParticles) return false;
  v = static_cast<long>(d);
  return true;
}

// One particle as the rows give it: a state has one centre and one radius per
// particle, so every row naming the particle must agree. "Agree" allows 1e-9 of its
// radius: far below any overlap that Eq. (4) or the fabric could feel (1e-6..1e-2 of
// R), far above the rounding of a converter that recomputes a centre as x_i + d.
struct ParticleSeen {
  Vec3 centre{};
  double radius = 0.0;
  long line = 0;
};
constexpr double kParticleAgreement = 1e-9;

// The shortest text that reads back as v: a value in a message as the file wrote it
// (9.95e-06, not 9.9500000000000013e-06).
std::string shortest(double v) {
  char buf[32];
  for (int digits = 1; digits < 17; ++digits) {
    std::snprintf(buf, sizeof buf, "%.*g", digits, v);
    if (std::strtod(buf, nullptr) == v) return buf;
  }
  return g(v);
}

std::string vec_text(const Vec3& v) {
  std::string s = "(";  // appended, not "(" + ...: g++ 12 warns falsely (-Wrestrict) on that form
  for (int a = 0; a < 3; ++a) s.append(shortest(v[a])).append(a < 2 ? ", " : ")");
  return s;
}

// A row whose in_contact flag disagrees with its own force or geometry, kept to be
// said once with the count and the first line (see read_interactions_csv).
struct FlagDisagreement {
  long rows = 0, first_line = 0;
  std::string first;
  template <class Describe>
  void add(long line, Describe describe) {  // the text made for the first row only
    if (rows++ == 0) first_line = line, first = describe();
  }
};

}  // namespace

InteractionState read_interactions_csv(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path + " cannot be read; expected an interactions CSV (see `pendular sff --help`).");
  InteractionState s;
  s.source = path;
  long v_line = 0, n_line = 0, b_line = 0;
  std::map<std::string, size_t> col;
  std::string line;
  long lineno = 0;
  std::map<long, ParticleSeen> seen;  // index -> its centre, radius and first line
  std::vector<long> record_line;      // the line of each record, for errors found after the rows
  FlagDisagreement force_off_contact, contact_at_gap;
  long max_index = -1, max_index_line = 0;
  std::map<std::pair<long, long>, long> pairs;  // (min, max) or (i, wall) -> first line
  auto fail = [&](const std::string& why) { throw InputError(path + ":" + std::to_string(lineno) + ": " + why); };
  auto once = [&](long& where, const std::string& key) {
    if (where)
      fail("'# " + key + " = ' is given again (first at line " + std::to_string(where) + "); allowed: once.");
    where = lineno;
  };
  const std::string index_rule = "a whole particle index 0 <= index < N, N <= " + g(kMaxParticles);
  while (std::getline(in, line)) {
    ++lineno;
    const std::string t = trim(line);
    if (t.empty()) continue;
    if (t[0] == '#') {
      const auto eq = t.find('=');
      if (eq == std::string::npos) continue;
      const std::string key = trim(t.substr(1, eq - 1)), value = trim(t.substr(eq + 1));
      // A key is one word before '='; text with spaces before its first '=' is a free
      // comment (a converter's "# converted from cases/friction=0.3/dump"). A one-word
      // key that is not known is refused: '# n = 1000' or '# boundary-stress = ...'
      // would otherwise change N or drop the boundary stress without a word.
      // Except the known key with spaces in place of its underscore ('# boundary stress
      // = ...'), which as a comment would drop the boundary stress without a word.
      if (key.find_first_of(" \t") != std::string::npos) {
        std::string joined;
        for (char c : key) {
          const bool blank = c == ' ' || c == '\t';
          if (blank && (joined.empty() || joined.back() == '_')) continue;
          joined += blank ? '_' : static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
        }
        if (joined == "boundary_stress")
          fail("'# " + key + " = " + value + "' is refused: the key is boundary_stress, one word; allowed: '# "
               "boundary_stress = sxx syy szz' (a comment whose text before its first '=' has spaces is free text).");
        continue;
      }
      if (key == "V") {
        once(v_line, key);
        if (!parse_finite(value, s.volume) || !(s.volume > 0))
          fail("# V = '" + value + "' is refused; allowed: one finite volume > 0 in m^3.");
      } else if (key == "N") {
        once(n_line, key);
        if (!parse_whole(value, s.particle_count) || s.particle_count <= 0)
          fail("# N = '" + value + "' is refused; allowed: a whole particle count 1.." + g(kMaxParticles) + ".");
      } else if (key == "boundary_stress") {
        once(b_line, key);
        Tensor3 b{};
        std::istringstream vs(value);
        std::string cell[4];
        vs >> cell[0] >> cell[1] >> cell[2] >> cell[3];
        if (!cell[3].empty() || !parse_finite(cell[0], b[0][0]) || !parse_finite(cell[1], b[1][1]) ||
            !parse_finite(cell[2], b[2][2]))
          fail("# boundary_stress = '" + value + "' is refused; allowed: three finite normal stresses sxx syy szz in Pa.");
        s.boundary_stress = b;
      } else {
        fail("'# " + key + " = " + value + "' names the unknown key '" + key +
             "'; allowed: the keys V, N and boundary_stress (a comment line without '=' is free text).");
      }
      continue;
    }
    const std::vector<std::string> cells = split_cells(t);
    if (col.empty()) {
      for (size_t k = 0; k < cells.size(); ++k) {
        if (cells[k].empty())
          fail("header column " + std::to_string(k + 1) + " has no name; allowed: each column named once.");
        if (!col.emplace(cells[k], k).second)
          fail("the header names the column '" + cells[k] + "' twice; allowed: each column once.");
      }
      for (const char* name : kRequired)
        if (!col.count(name))
          fail(std::string("the header lacks the column '") + name +
               "'; required: i, j, xi, yi, zi, xj, yj, zj, ri, rj, in_contact, fcx, fcy, fcz, fwx, fwy, fwz "
               "(and px, py, pz for wall rows).");
      continue;
    }
    if (cells.size() != col.size())
      fail("has " + std::to_string(cells.size()) + " cells, the header " + std::to_string(col.size()) +
           "; allowed: one cell per column (an empty cell where a value is unused).");
    auto num = [&](const char* name) {
      const std::string& c = cells[col.at(name)];
      double v = 0.0;
      if (!parse_finite(c, v)) fail(std::string(name) + " = '" + c + "' is refused; allowed: a finite number.");
      return v;
    };
    auto index = [&](const char* name, bool wall_allowed) {
      const std::string& c = cells[col.at(name)];
      long v = 0;
      if (!parse_whole(c, v) || (v < 0 && !wall_allowed))
        fail(std::string(name) + " = '" + c + "' is refused; allowed: " + index_rule +
             (wall_allowed ? " (or a negative whole number for a wall)." : "."));
      if (v >= 0 && n_line && v >= s.particle_count)
        fail(std::string(name) + " = '" + c + "' is refused; allowed: " + index_rule + ", here N = " +
             std::to_string(s.particle_count) + " (line " + std::to_string(n_line) + ").");
      if (v > max_index) max_index = v, max_index_line = lineno;
      return v;
    };
    InteractionRecord r;
    r.i = index("i", false);
    r.j = index("j", true);
    if (r.i == r.j)
      fail("i = j = " + std::to_string(r.i) + " pairs a particle with itself; allowed: two different particles.");
    r.xi = {num("xi"), num("yi"), num("zi")};
    r.ri = num("ri");
    if (!(r.ri > 0)) fail("ri = '" + cells[col.at("ri")] + "' is refused; allowed: a radius > 0 in m.");
    const double contact = num("in_contact");
    if (contact != 0.0 && contact != 1.0)
      fail("in_contact = '" + cells[col.at("in_contact")] + "' is refused; allowed: 0 or 1.");
    r.in_contact = contact == 1.0;
    r.fc = {num("fcx"), num("fcy"), num("fcz")};
    r.fw = {num("fwx"), num("fwy"), num("fwz")};
    // Conflicting particle data has no reading under which the state exists (which
    // centre does Eq. 4's branch vector start from?): refused, naming both lines.
    auto particle = [&](long k, const Vec3& centre, double radius) {
      const auto [it, fresh] = seen.emplace(k, ParticleSeen{centre, radius, lineno});
      if (fresh) return;
      const ParticleSeen& first = it->second;
      const double d = std::hypot(centre[0] - first.centre[0], centre[1] - first.centre[1], centre[2] - first.centre[2]);
      if (d > kParticleAgreement * first.radius || std::fabs(radius - first.radius) > kParticleAgreement * first.radius)
        fail("particle " + std::to_string(k) + " has the centre " + vec_text(centre) + " m and the radius " + shortest(radius) +
             " m here but " + vec_text(first.centre) + " m and " + shortest(first.radius) + " m at line " +
             std::to_string(first.line) + "; allowed: one centre and one radius per particle (to 1e-9 of its radius).");
    };
    particle(r.i, r.xi, r.ri);
    if (r.j >= 0) {
      r.xj = {num("xj"), num("yj"), num("zj")};
      r.rj = num("rj");
      if (!(r.rj > 0)) fail("rj = '" + cells[col.at("rj")] + "' is refused; allowed: a radius > 0 in m for a particle pair.");
      if (r.xi == r.xj)
        fail("particles " + std::to_string(r.i) + " and " + std::to_string(r.j) +
             " have the same centre (a zero branch vector, no direction for Eq. 4); allowed: distinct centres.");
      r.point = pair_point_of_action(r.xi, r.xj, r.ri, r.rj);
      particle(r.j, r.xj, r.rj);
    } else {
      if (!col.count("px") || !col.count("py") || !col.count("pz"))
        fail("a wall row (j < 0) needs the point of action in the columns px, py, pz, which the header lacks.");
      r.point = {num("px"), num("py"), num("pz")};
      if (r.point == r.xi)
        fail("the wall contact of particle " + std::to_string(r.i) +
             " acts at its centre (a zero branch vector); allowed: a point of action px, py, pz off the centre.");
    }
    const auto key = r.j >= 0 ? std::make_pair(std::min(r.i, r.j), std::max(r.i, r.j)) : std::make_pair(r.i, r.j);
    if (const auto [it, fresh] = pairs.emplace(key, lineno); !fresh)
      fail("the interaction " + std::to_string(r.i) + "-" + std::to_string(r.j) + " is listed again (first at line " +
           std::to_string(it->second) + "); allowed: each interaction once.");
    r.bridge = r.fw[0] != 0.0 || r.fw[1] != 0.0 || r.fw[2] != 0.0;
    // The flag against the row's own force and geometry. Eq. (4) sums fc whatever the
    // flag, while coordination and the contact statistics (Eqs. 17-25) take the flag:
    // a disagreement makes sff_*_error compare two different sets of contacts. Yet it
    // is warned about, not refused: codes differ in what "in contact" means (a contact
    // kept until its force vanishes, a detection skin, cohesive forces beyond touch, a
    // converter that sets the flag from printed, rounded positions), so the row has a
    // reading, and the user is the one to decide which. The gap allows 1e-12 of the
    // radii, the rounding of |x_j - x_i| - R_i - R_j on exact centres.
    if (!r.in_contact && (r.fc[0] != 0.0 || r.fc[1] != 0.0 || r.fc[2] != 0.0))
      force_off_contact.add(lineno, [&] { return "in_contact = 0 with the contact force " + vec_text(r.fc) + " N"; });
    if (r.in_contact && r.j >= 0) {
      const double gap = std::hypot(r.xj[0] - r.xi[0], r.xj[1] - r.xi[1], r.xj[2] - r.xi[2]) - r.ri - r.rj;
      if (gap > 1e-12 * (r.ri + r.rj))
        contact_at_gap.add(lineno, [&] { return "in_contact = 1 at the gap " + shortest(gap) + " m"; });
    }
    s.records.push_back(r);
    record_line.push_back(lineno);
  }
  if (col.empty()) throw InputError(path + " has no header row; expected an interactions CSV.");
  if (!v_line) throw InputError(path + " lacks the line '# V = <volume in m^3>', which is required.");
  if (s.records.empty())
    throw InputError(path + ":" + std::to_string(lineno) +
                     ": the file holds a header and no interaction rows; allowed: at least one interaction.");
  if (n_line && max_index >= s.particle_count)  // an index read before the '# N' line
    throw InputError(path + ":" + std::to_string(max_index_line) + ": the particle index " + std::to_string(max_index) +
                     " is refused; allowed: indices below # N = " + std::to_string(s.particle_count) + " (line " +
                     std::to_string(n_line) + ").");
  if (!n_line) {
    s.particle_count = static_cast<long>(seen.size());
    if (max_index >= s.particle_count)
      throw InputError(path + ":" + std::to_string(max_index_line) + ": the particle index " +
                       std::to_string(max_index) + " is refused: without a '# N = <particles>' line N is the " +
                       std::to_string(s.particle_count) +
                       " distinct indices, and indices must lie in 0..N-1; add the '# N' line.");
  }
  // A finite force can still give a stress beyond the largest double (1e308 N over a
  // 1e-5 m branch in 1e-12 m^3): refused like a non-finite value in the file (exit 2),
  // for the file is what is wrong and no run could give another answer; written as
  // null with exit 0 it passed for an undefined quantity.
  if (const auto k = first_nonfinite_stress_record(s))
    throw InputError(path + ":" + std::to_string(record_line[*k]) +
                     ": the stress of Eq. (4) (v f / V summed up to this row) overflows the largest number, 1.8e308 Pa; "
                     "allowed: forces, branch vectors and a volume whose stress is finite.");
  const std::pair<const FlagDisagreement*, const char*> disagreements[] = {
      {&force_off_contact,
       "Eq. (4) counts the contact force, the coordination and the contact statistics (Eqs. 17-25) do not, so "
       "sff_*_error compares two sets of contacts"},
      {&contact_at_gap, "the coordination and the contact statistics count as a contact two spheres that do not touch"}};
  for (const auto& [d, why] : disagreements)
    if (d->rows > 0)
      spdlog::warn("{}:{}: {} row{} with an in_contact flag that {} force or geometry contradicts (the first: {}): {}; "
                   "check how the flag was made.",
                   path, d->first_line, d->rows, d->rows == 1 ? "" : "s", d->rows == 1 ? "its" : "their", d->first, why);
  return s;
}

}  // namespace pendular
