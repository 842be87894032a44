#include "pendular/interaction_state.hpp"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "pendular/error.hpp"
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
  const std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp);
    if (!out) throw RunError("cannot write " + tmp);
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
    if (!out) throw RunError("cannot write " + tmp);
  }
  std::rename(tmp.c_str(), path.c_str());
}

InteractionState read_interactions_csv(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path + " cannot be read; expected an interactions CSV (see `pendular sff --help`).");
  InteractionState s;
  s.source = path;
  bool have_v = false, have_n = false;
  std::map<std::string, size_t> col;
  std::string line;
  long lineno = 0;
  std::set<long> seen;
  auto fail = [&](const std::string& why) { throw InputError(path + ":" + std::to_string(lineno) + ": " + why); };
  while (std::getline(in, line)) {
    ++lineno;
    const std::string t = trim(line);
    if (t.empty()) continue;
    if (t[0] == '#') {
      const auto eq = t.find('=');
      if (eq == std::string::npos) continue;
      const std::string key = trim(t.substr(1, eq - 1)), value = trim(t.substr(eq + 1));
      std::istringstream vs(value);
      if (key == "V") {
        if (!(vs >> s.volume) || !(s.volume > 0)) fail("# V = '" + value + "' is refused; allowed: a volume > 0 in m^3.");
        have_v = true;
      } else if (key == "N") {
        if (!(vs >> s.particle_count) || s.particle_count <= 0)
          fail("# N = '" + value + "' is refused; allowed: a particle count > 0.");
        have_n = true;
      } else if (key == "boundary_stress") {
        Tensor3 b{};
        if (!(vs >> b[0][0] >> b[1][1] >> b[2][2]))
          fail("# boundary_stress = '" + value + "' is refused; allowed: three normal stresses sxx syy szz in Pa.");
        s.boundary_stress = b;
      }
      continue;
    }
    std::vector<std::string> cells;
    {
      std::stringstream ss(t);
      for (std::string c; std::getline(ss, c, ',');) cells.push_back(trim(c));
    }
    if (col.empty()) {
      for (size_t k = 0; k < cells.size(); ++k) col[cells[k]] = k;
      for (const char* name : kRequired)
        if (!col.count(name))
          fail(std::string("the header lacks the column '") + name +
               "'; required: i, j, xi, yi, zi, xj, yj, zj, ri, rj, in_contact, fcx, fcy, fcz, fwx, fwy, fwz "
               "(and px, py, pz for wall rows).");
      continue;
    }
    if (cells.size() < col.size()) fail("has " + std::to_string(cells.size()) + " cells, the header " + std::to_string(col.size()) + ".");
    auto num = [&](const char* name) {
      const std::string& c = cells[col.at(name)];
      char* end = nullptr;
      const double v = std::strtod(c.c_str(), &end);
      if (c.empty() || *end != '\0' || !std::isfinite(v)) fail(std::string(name) + " = '" + c + "' is not a finite number.");
      return v;
    };
    InteractionRecord r;
    r.i = static_cast<long>(num("i"));
    r.j = static_cast<long>(num("j"));
    if (r.i < 0) fail("i = " + std::to_string(r.i) + " is refused; allowed: a particle index >= 0.");
    r.xi = {num("xi"), num("yi"), num("zi")};
    r.ri = num("ri");
    if (!(r.ri > 0)) fail("ri must be > 0.");
    r.in_contact = num("in_contact") != 0.0;
    r.fc = {num("fcx"), num("fcy"), num("fcz")};
    r.fw = {num("fwx"), num("fwy"), num("fwz")};
    seen.insert(r.i);
    if (r.j >= 0) {
      r.xj = {num("xj"), num("yj"), num("zj")};
      r.rj = num("rj");
      if (!(r.rj > 0)) fail("rj must be > 0 for a particle pair.");
      r.point = pair_point_of_action(r.xi, r.xj, r.ri, r.rj);
      seen.insert(r.j);
    } else {
      if (!col.count("px") || !col.count("py") || !col.count("pz"))
        fail("a wall row (j < 0) needs the point of action in the columns px, py, pz, which the header lacks.");
      r.point = {num("px"), num("py"), num("pz")};
    }
    r.bridge = r.fw[0] != 0.0 || r.fw[1] != 0.0 || r.fw[2] != 0.0;
    s.records.push_back(r);
  }
  if (col.empty()) throw InputError(path + " has no header row; expected an interactions CSV.");
  if (!have_v) throw InputError(path + " lacks the line '# V = <volume in m^3>', which is required.");
  if (!have_n) s.particle_count = static_cast<long>(seen.size());
  return s;
}

}  // namespace pendular
