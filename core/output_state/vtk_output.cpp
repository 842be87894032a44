#include "pendular/vtk_output.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iterator>
// GCC 12 reports a false -Wmaybe-uninitialized inside libstdc++'s <regex> when building
// with the sanitizers; the header is not ours.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#include <regex>
#pragma GCC diagnostic pop

#include "pendular/atomic_file.hpp"
#include "pendular/error.hpp"

namespace pendular {
namespace {

constexpr int kPerLine = 9;  // values per line in the ASCII arrays

void append_double(std::string& out, double v) {
  char buf[32];
  const int k = std::snprintf(buf, sizeof buf, "%.17g", v);
  out.append(buf, static_cast<size_t>(k));
}

template <class Int>
void append_int(std::string& out, Int v) {
  out += std::to_string(v);
}

// <DataArray ...> with `count` tuples of `components` values given by get(tuple, component).
template <class Get>
void data_array(std::string& out, const char* type, const std::string& name, int components, size_t count, Get get) {
  out += "        <DataArray type=\"";
  out += type;
  out += '"';
  if (!name.empty()) out += " Name=\"" + name + '"';
  if (components > 1) out += " NumberOfComponents=\"" + std::to_string(components) + '"';
  out += " format=\"ascii\">\n";
  size_t k = 0;
  for (size_t t = 0; t < count; ++t) {
    for (int c = 0; c < components; ++c, ++k) {
      out += (k % kPerLine == 0) ? "          " : " ";
      get(out, t, c);
      if (k % kPerLine == kPerLine - 1) out += '\n';
    }
  }
  if (k % kPerLine != 0) out += '\n';
  out += "        </DataArray>\n";
}

void vec3_array(std::string& out, const std::string& name, const Vec3Array& v) {
  data_array(out, "Float64", name, 3, v.size(), [&](std::string& o, size_t i, int c) {
    append_double(o, c == 0 ? v.x[i] : c == 1 ? v.y[i] : v.z[i]);
  });
}

void header(std::string& out, const Simulation& sim, size_t points, size_t cells,
            const std::vector<NamedTensor>& field_data = {}) {
  out += "<?xml version=\"1.0\"?>\n";
  out += "<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" byte_order=\"LittleEndian\" header_type=\"UInt64\">\n";
  out += "  <UnstructuredGrid>\n";
  out += "    <FieldData>\n";
  out += "      <DataArray type=\"Float64\" Name=\"TIME\" NumberOfTuples=\"1\" format=\"ascii\">";
  append_double(out, sim.time());
  out += "</DataArray>\n";
  out += "      <DataArray type=\"Int64\" Name=\"STEP\" NumberOfTuples=\"1\" format=\"ascii\">";
  append_int(out, sim.step_count());
  out += "</DataArray>\n";
  for (const NamedTensor& t : field_data) {
    out += "      <DataArray type=\"Float64\" Name=\"" + t.name + "\" NumberOfTuples=\"1\" NumberOfComponents=\"" +
           std::to_string(t.values.size()) + "\" format=\"ascii\">";
    for (size_t k = 0; k < t.values.size(); ++k) {
      if (k) out += ' ';
      append_double(out, t.values[k]);
    }
    out += "</DataArray>\n";
  }
  out += "    </FieldData>\n";
  out += "    <Piece NumberOfPoints=\"" + std::to_string(points) + "\" NumberOfCells=\"" + std::to_string(cells) + "\">\n";
}

void points_and_cells(std::string& out, const Particles& p, size_t cells, int points_per_cell, int vtk_type,
                      const std::vector<std::int64_t>& connectivity) {
  out += "      <Points>\n";
  vec3_array(out, "", p.position);
  out += "      </Points>\n";
  out += "      <Cells>\n";
  data_array(out, "Int64", "connectivity", 1, connectivity.size(),
             [&](std::string& o, size_t k, int) { append_int(o, connectivity[k]); });
  data_array(out, "Int64", "offsets", 1, cells,
             [&](std::string& o, size_t k, int) { append_int(o, static_cast<std::int64_t>(k + 1) * points_per_cell); });
  data_array(out, "UInt8", "types", 1, cells, [&](std::string& o, size_t, int) { append_int(o, vtk_type); });
  out += "      </Cells>\n";
}

void footer(std::string& out) {
  out += "    </Piece>\n";
  out += "  </UnstructuredGrid>\n";
  out += "</VTKFile>\n";
}

double norm(const double v[3]) { return std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]); }

std::string xml_escape(const std::string& s) {
  std::string o;
  for (char c : s) {
    switch (c) {
      case '&': o += "&amp;"; break;
      case '"': o += "&quot;"; break;
      case '<': o += "&lt;"; break;
      case '>': o += "&gt;"; break;
      default: o += c;
    }
  }
  return o;
}

std::string xml_unescape(const std::string& s) {
  std::string o = s;
  const std::pair<const char*, const char*> map[] = {{"&quot;", "\""}, {"&lt;", "<"}, {"&gt;", ">"}, {"&amp;", "&"}};
  for (const auto& [from, to] : map) {
    for (size_t at = o.find(from); at != std::string::npos; at = o.find(from, at + 1)) o.replace(at, std::strlen(from), to);
  }
  return o;
}

}  // namespace

std::vector<int> contact_coordination(const std::vector<Interaction>& interactions, size_t particles) {
  std::vector<int> z(particles, 0);
  for (const auto& it : interactions) {
    if (!it.contact || it.j < 0) continue;
    if (static_cast<size_t>(it.i) < particles) ++z[it.i];
    if (static_cast<size_t>(it.j) < particles) ++z[it.j];
  }
  return z;
}

void write_particles_vtu(const std::string& path, const Simulation& sim, const std::vector<int>& coordination,
                         const std::vector<NamedTensor>& field_data) {
  const Particles& p = sim.particles();
  const size_t n = p.size();
  if (!coordination.empty() && coordination.size() != n)
    throw RunError("snapshot " + path + ": " + std::to_string(coordination.size()) + " coordination numbers for " +
                   std::to_string(n) + " particles");
  std::string out;
  out.reserve(n * 400 + 2048);
  header(out, sim, n, n, field_data);
  out += "      <PointData Scalars=\"radius\" Vectors=\"velocity\">\n";
  data_array(out, "Int64", "id", 1, n, [&](std::string& o, size_t i, int) { append_int(o, p.id[i]); });
  data_array(out, "Float64", "radius", 1, n, [&](std::string& o, size_t i, int) { append_double(o, p.radius[i]); });
  vec3_array(out, "velocity", p.velocity);
  vec3_array(out, "angular_velocity", p.angular_velocity);
  vec3_array(out, "force", p.force);
  if (!coordination.empty())
    data_array(out, "Int32", "coordination", 1, n, [&](std::string& o, size_t i, int) { append_int(o, coordination[i]); });
  out += "      </PointData>\n";
  std::vector<std::int64_t> conn(n);
  for (size_t i = 0; i < n; ++i) conn[i] = static_cast<std::int64_t>(i);
  points_and_cells(out, p, n, 1, 1 /* VTK_VERTEX */, conn);
  footer(out);
  write_file_atomically(path, out, false);
}

void write_network_vtu(const std::string& path, const Simulation& sim, const std::vector<Interaction>& interactions) {
  const Particles& p = sim.particles();
  const size_t n = p.size();
  std::vector<const Interaction*> pairs;
  pairs.reserve(interactions.size());
  for (const auto& it : interactions) {
    if (it.j < 0) continue;
    if (it.i < 0 || static_cast<size_t>(it.i) >= n || static_cast<size_t>(it.j) >= n)
      throw RunError("snapshot " + path + ": an interaction names particle " +
                     std::to_string(std::max(it.i, it.j)) + " of a scene of " + std::to_string(n));
    pairs.push_back(&it);
  }
  const size_t m = pairs.size();
  std::string out;
  out.reserve(n * 80 + m * 200 + 2048);
  header(out, sim, n, m);
  out += "      <PointData Scalars=\"radius\">\n";
  data_array(out, "Int64", "id", 1, n, [&](std::string& o, size_t i, int) { append_int(o, p.id[i]); });
  data_array(out, "Float64", "radius", 1, n, [&](std::string& o, size_t i, int) { append_double(o, p.radius[i]); });
  out += "      </PointData>\n";
  out += "      <CellData Scalars=\"normal_contact_force\">\n";
  data_array(out, "UInt8", "contact", 1, m, [&](std::string& o, size_t k, int) { append_int(o, pairs[k]->contact ? 1 : 0); });
  data_array(out, "UInt8", "bridge", 1, m, [&](std::string& o, size_t k, int) { append_int(o, pairs[k]->bridge ? 1 : 0); });
  data_array(out, "Float64", "contact_force", 1, m,
             [&](std::string& o, size_t k, int) { append_double(o, norm(pairs[k]->contact_force)); });
  data_array(out, "Float64", "capillary_force", 1, m,
             [&](std::string& o, size_t k, int) { append_double(o, norm(pairs[k]->capillary_force)); });
  data_array(out, "Float64", "normal_contact_force", 1, m, [&](std::string& o, size_t k, int) {
    const Interaction& it = *pairs[k];
    append_double(o, -(it.contact_force[0] * it.normal[0] + it.contact_force[1] * it.normal[1] +
                       it.contact_force[2] * it.normal[2]));
  });
  data_array(out, "Float64", "gap", 1, m, [&](std::string& o, size_t k, int) { append_double(o, pairs[k]->gap); });
  out += "      </CellData>\n";
  std::vector<std::int64_t> conn(2 * m);
  for (size_t k = 0; k < m; ++k) {
    conn[2 * k] = pairs[k]->i;
    conn[2 * k + 1] = pairs[k]->j;
  }
  points_and_cells(out, p, m, 2, 3 /* VTK_LINE */, conn);
  footer(out);
  write_file_atomically(path, out, false);
}

void PvdCollection::load_existing(double up_to_time) {
  entries_.clear();
  std::ifstream in(path_);
  if (!in) return;
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (text.find("<VTKFile") == std::string::npos || text.find("Collection") == std::string::npos)
    throw RunError("snapshot collection " + path_ + " is not a ParaView .pvd file");
  // Only what write() produces: one <DataSet .../> per line with these three attributes.
  static const std::regex dataset(R"re(<DataSet\s+timestep="([^"]*)"\s+part="([^"]*)"\s+file="([^"]*)"\s*/>)re");
  for (auto it = std::sregex_iterator(text.begin(), text.end(), dataset); it != std::sregex_iterator(); ++it) {
    Entry e;
    try {
      e.time = std::stod((*it)[1].str());
      e.part = std::stoi((*it)[2].str());
    } catch (const std::exception&) {
      throw RunError("snapshot collection " + path_ + " has a DataSet with an unreadable timestep or part: " +
                     (*it)[0].str());
    }
    e.file = xml_unescape((*it)[3].str());
    if (e.time <= up_to_time) entries_.push_back(e);
  }
}

void PvdCollection::add(double time, const std::string& file, int part) {
  entries_.push_back(Entry{time, part, file});
  write();
}

void PvdCollection::write() const {
  std::string out;
  out += "<?xml version=\"1.0\"?>\n";
  out += "<VTKFile type=\"Collection\" version=\"1.0\" byte_order=\"LittleEndian\">\n";
  out += "  <Collection>\n";
  for (const auto& e : entries_) {
    out += "    <DataSet timestep=\"";
    append_double(out, e.time);
    out += "\" part=\"" + std::to_string(e.part) + "\" file=\"" + xml_escape(e.file) + "\"/>\n";
  }
  out += "  </Collection>\n";
  out += "</VTKFile>\n";
  write_file_atomically(path_, out, false);
}

}  // namespace pendular
