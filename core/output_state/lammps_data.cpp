#include "pendular/lammps_data.hpp"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <memory>
#include <numeric>
#include <optional>
#include <string_view>
#include <unordered_map>

#include "pendular/error.hpp"

namespace pendular {

namespace {

constexpr const char* kAtomsColumns = "'id type diameter density x y z [ix iy iz]'";
constexpr const char* kVelocitiesColumns = "'id vx vy vz wx wy wz'";

std::string trim(std::string_view s) {
  const auto b = s.find_first_not_of(" \t\r\n\f\v");
  if (b == std::string_view::npos) return {};
  const auto e = s.find_last_not_of(" \t\r\n\f\v");
  return std::string(s.substr(b, e - b + 1));
}

std::vector<std::string> split(std::string_view s) {
  std::vector<std::string> out;
  size_t i = 0;
  while (i < s.size()) {
    while (i < s.size() && std::isspace(static_cast<unsigned char>(s[i]))) ++i;
    size_t j = i;
    while (j < s.size() && !std::isspace(static_cast<unsigned char>(s[j]))) ++j;
    if (j > i) out.emplace_back(s.substr(i, j - i));
    i = j;
  }
  return out;
}

std::optional<double> to_real(std::string_view t) {
  if (!t.empty() && t.front() == '+') t.remove_prefix(1);
  double v = 0.0;
  const auto [p, ec] = std::from_chars(t.data(), t.data() + t.size(), v);
  if (ec != std::errc() || p != t.data() + t.size() || !std::isfinite(v)) return std::nullopt;
  return v;
}

template <class Int>
std::optional<Int> to_int(std::string_view t) {
  if (!t.empty() && t.front() == '+') t.remove_prefix(1);
  Int v = 0;
  const auto [p, ec] = std::from_chars(t.data(), t.data() + t.size(), v);
  if (ec != std::errc() || p != t.data() + t.size()) return std::nullopt;
  return v;
}

bool starts_like_number(const std::string& t) {
  const char c = t.empty() ? '\0' : t.front();
  return std::isdigit(static_cast<unsigned char>(c)) || c == '-' || c == '+' || c == '.';
}

std::string lines(size_t n) { return std::to_string(n) + (n == 1 ? " line" : " lines"); }

std::string join(const std::vector<std::string>& tokens) {
  std::string s;
  for (const auto& t : tokens) s += (s.empty() ? "" : " ") + t;
  return s;
}

struct AtomLine {
  size_t line;
  std::int64_t id;
  int type;
  double diameter, density, x[3];
  std::array<int, 3> image;
};

struct VelocityLine {
  size_t line;
  double v[6];
};

class Reader {
 public:
  explicit Reader(std::string path) : path_(std::move(path)) {}

  DataFile read() {
    std::ifstream in(path_);
    if (!in) throw InputError("LAMMPS data file '" + path_ + "' cannot be read; give the path of an existing data file.");
    DataFile out;
    std::string raw;
    size_t number = 0;
    while (std::getline(in, raw)) {
      ++number;
      if (!raw.empty() && raw.back() == '\r') raw.pop_back();
      if (number == 1) {
        out.title = trim(raw);
        continue;
      }
      line_ = number;
      text_ = trim(raw);
      const auto hash = raw.find('#');
      const std::string comment = hash == std::string::npos ? std::string() : trim(raw.substr(hash + 1));
      const auto tokens = split(std::string_view(raw).substr(0, hash));
      if (tokens.empty()) continue;
      if (section_.empty() && header_line(tokens)) continue;
      // A section keyword is words only; inside a section a line with numbers after a
      // word is a malformed data line, not a keyword.
      const bool keyword = !starts_like_number(tokens.front()) &&
                           (section_.empty() || std::none_of(tokens.begin(), tokens.end(), starts_like_number));
      if (keyword) {
        begin_section(tokens, comment, out);
        continue;
      }
      if (section_.empty())
        refuse("a header line ('N atoms', 'N atom types', 'lo hi xlo xhi', ...) or a section keyword such as 'Atoms'");
      if (section_ == "Atoms")
        atom_line(tokens);
      else if (section_ == "Velocities")
        velocity_line(tokens);
      // Masses, Pair Coeffs, PairIJ Coeffs: skipped.
    }
    if (in.bad()) throw InputError("LAMMPS data file '" + path_ + "' could not be read to the end.");
    end_section();
    return finish(std::move(out));
  }

 private:
  [[noreturn]] void refuse(const std::string& expected) const {
    std::string shown = text_.size() > 160 ? text_.substr(0, 157) + "..." : text_;
    throw InputError(path_ + ":" + std::to_string(line_) + ": '" + shown + "' is refused; expected " + expected + ".");
  }
  [[noreturn]] void fail(const std::string& sentence) const { throw InputError(path_ + ": " + sentence); }

  std::string at(size_t line) const { return path_ + ":" + std::to_string(line); }

  // Returns true when the tokens are a header line it understood.
  bool header_line(const std::vector<std::string>& t) {
    const size_t n = t.size();
    auto count = [&]() -> std::int64_t {
      const auto v = to_int<std::int64_t>(t[0]);
      if (!v || *v < 0) refuse("a non-negative whole number before '" + join({t.begin() + 1, t.end()}) + "'");
      return *v;
    };
    if (n == 2 && t[1] == "atoms") {
      if (atoms_line_) refuse("a single 'N atoms' line (line " + std::to_string(atoms_line_) + " already gave it)");
      atoms_ = count();
      atoms_line_ = line_;
      return true;
    }
    if (n == 3 && t[1] == "atom" && t[2] == "types") {
      const auto v = count();
      if (v > 1000000) refuse("a number of atom types up to 1000000");
      types_ = static_cast<int>(v);
      types_line_ = line_;
      return true;
    }
    for (int d = 0; d < 3; ++d) {
      const std::string lo = std::string(1, "xyz"[d]) + "lo", hi = std::string(1, "xyz"[d]) + "hi";
      if (n == 4 && t[2] == lo && t[3] == hi) {
        const auto a = to_real(t[0]), b = to_real(t[1]);
        if (!a || !b) refuse("two numbers before '" + lo + " " + hi + "'");
        if (!(*a < *b)) refuse(lo + " < " + hi);
        if (box_line_[d]) refuse("a single '" + lo + " " + hi + "' line");
        lo_[d] = *a;
        hi_[d] = *b;
        box_line_[d] = line_;
        return true;
      }
    }
    if (n == 6 && t[3] == "xy" && t[4] == "xz" && t[5] == "yz")
      refuse("an orthogonal box (tilt factors 'xy xz yz' are not supported)");
    // Topology and other particle kinds: only a count of zero makes sense for spheres.
    static const std::vector<std::string> zero_only = {
        "bonds",          "angles",        "dihedrals",       "impropers",  "bond types",  "angle types",
        "dihedral types", "improper types", "ellipsoids",     "lines",      "triangles",   "bodies",
        "extra bond per atom", "extra angle per atom", "extra dihedral per atom", "extra improper per atom",
        "extra special per atom"};
    if (n >= 2) {
      const std::string rest = join({t.begin() + 1, t.end()});
      for (const auto& k : zero_only) {
        if (rest != k) continue;
        if (count() != 0) refuse("'0 " + k + "' (only spheres without topology are supported)");
        return true;
      }
    }
    return false;
  }

  void begin_section(const std::vector<std::string>& t, const std::string& comment, DataFile& out) {
    end_section();
    const std::string name = join(t);
    if (name == "Atoms") {
      if (atoms_section_line_) refuse("a single Atoms section (line " + std::to_string(atoms_section_line_) + " began one)");
      if (!comment.empty()) {
        const std::string style = split(comment).front();
        if (style != "sphere" && style != "granular")
          refuse("'Atoms', 'Atoms # sphere' or 'Atoms # granular' (atom style '" + style + "' is not supported)");
        out.atom_style = style;
      }
      atoms_section_line_ = line_;
    } else if (name == "Velocities") {
      if (velocities_section_line_)
        refuse("a single Velocities section (line " + std::to_string(velocities_section_line_) + " began one)");
      velocities_section_line_ = line_;
    } else if (name != "Masses" && name != "Pair Coeffs" && name != "PairIJ Coeffs") {
      refuse("a header line or one of the sections Atoms, Velocities (Masses, Pair Coeffs and PairIJ Coeffs are "
             "skipped)");
    }
    section_ = name;
  }

  void end_section() {
    if (section_ == "Atoms" && static_cast<std::int64_t>(atoms.size()) != atoms_)
      fail("the Atoms section (line " + std::to_string(atoms_section_line_) + ") has " + std::to_string(atoms.size()) +
           (atoms.size() == 1 ? " atom line" : " atom lines") + " but the header " +
           (atoms_line_ ? "(line " + std::to_string(atoms_line_) + ") says " + std::to_string(atoms_) + " atoms"
                        : "has no 'N atoms' line") +
           "; make them agree.");
    if (section_ == "Velocities" && static_cast<std::int64_t>(velocities.size()) != atoms_)
      fail("the Velocities section (line " + std::to_string(velocities_section_line_) + ") has " +
           lines(velocities.size()) + " but the header says " + std::to_string(atoms_) +
           " atoms; give one line per atom.");
    section_.clear();
  }

  void atom_line(const std::vector<std::string>& t) {
    if (!types_line_)
      fail("the header has no 'N atom types' line before the Atoms section (line " +
           std::to_string(atoms_section_line_) + "); add one, for example '1 atom types'.");
    if (t.size() != 7 && t.size() != 10) refuse(kAtomsColumns + std::string(" (7 or 10 values)"));
    AtomLine a{};
    a.line = line_;
    const auto id = to_int<std::int64_t>(t[0]);
    if (!id || *id <= 0) refuse(std::string(kAtomsColumns) + " with a positive whole-number id");
    a.id = *id;
    const auto type = to_int<int>(t[1]);
    if (!type || *type < 1 || *type > types_)
      refuse(std::string(kAtomsColumns) + " with a whole-number type from 1 to " + std::to_string(types_) +
             (types_line_ ? " (line " + std::to_string(types_line_) + ": atom types)" : " (no 'N atom types' line)"));
    a.type = *type;
    const auto dia = to_real(t[2]);
    if (!dia || *dia <= 0) refuse(std::string(kAtomsColumns) + " with a positive diameter");
    a.diameter = *dia;
    const auto rho = to_real(t[3]);
    if (!rho || *rho <= 0) refuse(std::string(kAtomsColumns) + " with a positive density");
    a.density = *rho;
    for (int d = 0; d < 3; ++d) {
      const auto v = to_real(t[4 + d]);
      if (!v) refuse(std::string(kAtomsColumns) + " with numbers for x y z");
      a.x[d] = *v;
    }
    a.image = {0, 0, 0};
    if (t.size() == 10)
      for (int d = 0; d < 3; ++d) {
        const auto v = to_int<int>(t[7 + d]);
        if (!v) refuse(std::string(kAtomsColumns) + " with whole numbers for ix iy iz");
        a.image[d] = *v;
      }
    atoms.push_back(a);
  }

  void velocity_line(const std::vector<std::string>& t) {
    if (t.size() != 7) refuse(kVelocitiesColumns + std::string(" (7 values)"));
    const auto id = to_int<std::int64_t>(t[0]);
    if (!id || *id <= 0) refuse(std::string(kVelocitiesColumns) + " with a positive whole-number id");
    VelocityLine v{};
    v.line = line_;
    for (int k = 0; k < 6; ++k) {
      const auto x = to_real(t[1 + k]);
      if (!x) refuse(std::string(kVelocitiesColumns) + " with numbers for the velocities");
      v.v[k] = *x;
    }
    const auto [it, fresh] = velocities.emplace(*id, v);
    if (!fresh) refuse("each id once in the Velocities section (line " + std::to_string(it->second.line) + " has id " +
                       std::to_string(*id) + ")");
  }

  DataFile finish(DataFile out) {
    if (!atoms_line_) fail("the header has no 'N atoms' line; a LAMMPS data file states its number of atoms.");
    if (atoms_ > 0 && !atoms_section_line_)
      fail("there is no Atoms section but the header (line " + std::to_string(atoms_line_) + ") says " +
           std::to_string(atoms_) + " atoms; add 'Atoms # sphere' followed by one line per atom.");
    for (int d = 0; d < 3; ++d)
      if (!box_line_[d])
        fail(std::string("the header has no '") + "xyz"[d] + "lo " + "xyz"[d] + "hi' line; give the box bounds.");
    if (velocities_section_line_ && !atoms_section_line_) fail("there is a Velocities section but no Atoms section.");

    // Walls stand on the box bounds: an atom outside them would be pushed by a wall
    // from the far side (or indexed outside every cell). The box itself must have a
    // finite extent for the same reason.
    for (int d = 0; d < 3; ++d)
      if (!std::isfinite(hi_[d] - lo_[d]))
        fail(std::string("the box (line ") + std::to_string(box_line_[d]) + ") has an extent along " + "xyz"[d] +
             " that is not a finite number; allowed: bounds whose difference is finite.");
    if (!std::isfinite((hi_[0] - lo_[0]) * (hi_[1] - lo_[1]) * (hi_[2] - lo_[2])))
      fail("the box (lines " + std::to_string(box_line_[0]) + " to " + std::to_string(box_line_[2]) +
           ") has a volume that is not a finite number; allowed: a box whose volume is below 1e308 m^3.");
    for (const AtomLine& a : atoms)
      for (int d = 0; d < 3; ++d)
        if (!(a.x[d] >= lo_[d] && a.x[d] <= hi_[d])) {
          char text[160];
          std::snprintf(text, sizeof text, "%c = %.17g is outside the box [%.17g, %.17g] (line %zu)", "xyz"[d], a.x[d],
                        lo_[d], hi_[d], box_line_[d]);
          throw InputError(at(a.line) + ": atom id " + std::to_string(a.id) + " has " + text +
                           "; allowed: a position inside the box bounds.");
        }

    std::vector<size_t> order(atoms.size());
    std::iota(order.begin(), order.end(), size_t{0});
    std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) { return atoms[a].id < atoms[b].id; });
    for (size_t k = 1; k < order.size(); ++k)
      if (atoms[order[k]].id == atoms[order[k - 1]].id)
        fail("atom id " + std::to_string(atoms[order[k]].id) + " appears twice in the Atoms section (lines " +
             std::to_string(atoms[order[k - 1]].line) + " and " + std::to_string(atoms[order[k]].line) +
             "); ids must be unique.");

    std::unordered_map<std::int64_t, size_t> index;
    index.reserve(order.size());
    Particles& p = out.particles;
    for (size_t k = 0; k < order.size(); ++k) {
      const AtomLine& a = atoms[order[k]];
      p.add(a.x[0], a.x[1], a.x[2], 0.5 * a.diameter, a.density, a.id, a.type);
      out.density.push_back(a.density);
      out.image.push_back(a.image);
      index.emplace(a.id, k);
    }
    for (const auto& [id, v] : velocities) {
      const auto it = index.find(id);
      if (it == index.end())
        fail("line " + std::to_string(v.line) + " of the Velocities section names atom id " + std::to_string(id) +
             ", which the Atoms section does not have; give velocities only for listed atoms.");
      const size_t i = it->second;
      p.velocity.x[i] = v.v[0];
      p.velocity.y[i] = v.v[1];
      p.velocity.z[i] = v.v[2];
      p.angular_velocity.x[i] = v.v[3];
      p.angular_velocity.y[i] = v.v[4];
      p.angular_velocity.z[i] = v.v[5];
    }
    for (int d = 0; d < 3; ++d) {
      out.lo[d] = lo_[d];
      out.hi[d] = hi_[d];
    }
    out.atom_types = types_;
    out.has_velocities = velocities_section_line_ != 0;
    return out;
  }

  std::string path_;
  size_t line_ = 0;
  std::string text_;
  std::string section_;
  std::int64_t atoms_ = 0;
  size_t atoms_line_ = 0, types_line_ = 0, atoms_section_line_ = 0, velocities_section_line_ = 0;
  size_t box_line_[3] = {0, 0, 0};
  int types_ = 0;
  double lo_[3] = {0, 0, 0}, hi_[3] = {0, 0, 0};
  std::vector<AtomLine> atoms;
  std::unordered_map<std::int64_t, VelocityLine> velocities;
};

struct FileCloser {
  void operator()(std::FILE* f) const {
    if (f) std::fclose(f);
  }
};

template <class DensityOf>
void write_impl(const std::string& path, const Particles& p, const double lo[3], const double hi[3],
                DensityOf density_of, const std::vector<std::array<int, 3>>* image, bool velocities) {
  const size_t n = p.size();
  const std::string what = "LAMMPS data file '" + path + "'";
  if (p.id.size() != n || p.type.size() != n || p.position.size() != n ||
      (velocities && (p.velocity.size() != n || p.angular_velocity.size() != n)))
    throw InputError(what + ": the particle arrays have different lengths; give a consistent particle set.");
  for (int d = 0; d < 3; ++d)
    if (!(lo[d] < hi[d]) || !std::isfinite(lo[d]) || !std::isfinite(hi[d]))
      throw InputError(what + ": the box bounds " + std::string(1, "xyz"[d]) + "lo < " + std::string(1, "xyz"[d]) +
                       "hi are required and must be finite.");
  int types = 1;
  std::vector<std::int64_t> ids(p.id.begin(), p.id.end());
  for (size_t i = 0; i < n; ++i) {
    if (p.id[i] <= 0)
      throw InputError(what + ": particle " + std::to_string(i) + " has id " + std::to_string(p.id[i]) +
                       "; LAMMPS ids must be positive.");
    if (p.type[i] < 1)
      throw InputError(what + ": particle id " + std::to_string(p.id[i]) + " has type " + std::to_string(p.type[i]) +
                       "; LAMMPS types start at 1.");
    if (!(p.radius[i] > 0) || !std::isfinite(p.radius[i]))
      throw InputError(what + ": particle id " + std::to_string(p.id[i]) + " has a radius that is not positive.");
    const double rho = density_of(i);
    if (!(rho > 0) || !std::isfinite(rho))
      throw InputError(what + ": particle id " + std::to_string(p.id[i]) + " has a density that is not positive.");
    types = std::max(types, p.type[i]);
  }
  std::sort(ids.begin(), ids.end());
  const auto dup = std::adjacent_find(ids.begin(), ids.end());
  if (dup != ids.end())
    throw InputError(what + ": particle id " + std::to_string(*dup) + " appears twice; ids must be unique.");

  const std::string tmp = path + ".tmp";
  std::unique_ptr<std::FILE, FileCloser> f(std::fopen(tmp.c_str(), "w"));
  if (!f) throw RunError(what + " cannot be written (" + std::strerror(errno) + ").");
  std::FILE* o = f.get();
  std::fprintf(o, "LAMMPS data file written by Pendular (SI units; atom_style sphere in LAMMPS, granular in LIGGGHTS)\n\n");
  std::fprintf(o, "%zu atoms\n%d atom types\n\n", n, types);
  for (int d = 0; d < 3; ++d) std::fprintf(o, "%.17g %.17g %clo %chi\n", lo[d], hi[d], "xyz"[d], "xyz"[d]);
  if (n > 0) {
    std::fprintf(o, "\nAtoms # sphere\n\n");
    for (size_t i = 0; i < n; ++i) {
      const std::array<int, 3> im = image ? (*image)[i] : std::array<int, 3>{0, 0, 0};
      std::fprintf(o, "%lld %d %.17g %.17g %.17g %.17g %.17g %d %d %d\n", static_cast<long long>(p.id[i]), p.type[i],
                   2.0 * p.radius[i], density_of(i), p.position.x[i], p.position.y[i], p.position.z[i], im[0], im[1],
                   im[2]);
    }
    if (velocities) {
      std::fprintf(o, "\nVelocities\n\n");
      for (size_t i = 0; i < n; ++i)
        std::fprintf(o, "%lld %.17g %.17g %.17g %.17g %.17g %.17g\n", static_cast<long long>(p.id[i]),
                     p.velocity.x[i], p.velocity.y[i], p.velocity.z[i], p.angular_velocity.x[i],
                     p.angular_velocity.y[i], p.angular_velocity.z[i]);
    }
  }
  const bool failed = std::fflush(o) != 0 || std::ferror(o) != 0;
  const int saved = errno;
  const bool close_failed = std::fclose(f.release()) != 0;
  if (failed || close_failed) {
    std::remove(tmp.c_str());
    throw RunError(what + " could not be written completely (" + std::strerror(failed ? saved : errno) + ").");
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) {
    std::remove(tmp.c_str());
    throw RunError(what + " could not be put in place from " + tmp + " (" + ec.message() + ").");
  }
}

}  // namespace

DataFile read_lammps_data(const std::string& path) { return Reader(path).read(); }

void write_lammps_data(const std::string& path, const Particles& particles, const double lo[3], const double hi[3],
                       double density, bool velocities) {
  write_impl(path, particles, lo, hi, [density](size_t) { return density; }, nullptr, velocities);
}

void write_lammps_data(const std::string& path, const Particles& particles, const double lo[3], const double hi[3],
                       const std::vector<double>& density, bool velocities) {
  if (density.size() != particles.size())
    throw InputError("LAMMPS data file '" + path + "': " + std::to_string(density.size()) + " densities given for " +
                     std::to_string(particles.size()) + " particles; give one per particle.");
  write_impl(path, particles, lo, hi, [&density](size_t i) { return density[i]; }, nullptr, velocities);
}

void write_lammps_data(const std::string& path, const DataFile& data, bool velocities) {
  const Particles& p = data.particles;
  if (data.density.size() != p.size() || data.image.size() != p.size())
    throw InputError("LAMMPS data file '" + path + "': the data set has " + std::to_string(data.density.size()) +
                     " densities and " + std::to_string(data.image.size()) + " image flags for " +
                     std::to_string(p.size()) + " particles; give one of each per particle.");
  write_impl(path, p, data.lo, data.hi, [&data](size_t i) { return data.density[i]; }, &data.image, velocities);
}

}  // namespace pendular
