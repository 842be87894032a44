// ParaView snapshots: the XML structure of the .vtu files and the .pvd collection,
// checked by parsing the text that was written.
#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
// GCC 12 reports a false -Wmaybe-uninitialized inside libstdc++'s <regex> when building
// with the sanitizers; the header is not ours.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#include <regex>
#pragma GCC diagnostic pop
#include <sstream>

#include "file_helpers.hpp"
#include "pendular/vtk_output.hpp"
#include "sim_helpers.hpp"

using namespace pendular;
using namespace test_support;
namespace fs = std::filesystem;

namespace {
constexpr double R = 1e-5, RHO = 2500.0;

fs::path scratch_dir(const std::string& name) {
  return test_support::fresh_temp_dir("pendular_test_vtk_" + name);
}

using test_support::slurp;

std::string attribute(const std::string& tag, const std::string& name) {
  const std::regex re(name + "=\"([^\"]*)\"");
  std::smatch m;
  return std::regex_search(tag, m, re) ? m[1].str() : "";
}

struct Array {
  std::string type;
  int components = 1;
  std::vector<double> values;
};

// Every named DataArray inside the section `<section ...>...</section>`.
std::map<std::string, Array> arrays_in(const std::string& xml, const std::string& section) {
  std::map<std::string, Array> out;
  const size_t begin = xml.find("<" + section);
  const size_t end = xml.find("</" + section + ">");
  if (begin == std::string::npos || end == std::string::npos) return out;
  const std::string body = xml.substr(begin, end - begin);
  const std::regex re(R"(<DataArray([^>]*)>([^<]*)</DataArray>)");
  for (auto it = std::sregex_iterator(body.begin(), body.end(), re); it != std::sregex_iterator(); ++it) {
    const std::string tag = (*it)[1].str();
    Array a;
    a.type = attribute(tag, "type");
    const std::string nc = attribute(tag, "NumberOfComponents");
    a.components = nc.empty() ? 1 : std::stoi(nc);
    std::istringstream values((*it)[2].str());
    for (double v; values >> v;) a.values.push_back(v);
    std::string name = attribute(tag, "Name");
    out[name.empty() ? "(unnamed)" : name] = a;
  }
  return out;
}

// Three spheres: 0-1 in contact (and bridged), 0-2 bridged across a gap, 0 and 2 on a wall.
std::unique_ptr<Simulation> tiny_scene() {
  SceneSpec s;
  s.bridge = "toroidal";
  s.walls = true;
  s.lo[0] = -R + 1e-8;  // particles 0 and 2 press on the lower x wall
  s.options.time_step = 0.1 * rayleigh_time_step(s.material, R);
  Particles p;
  p.add(0, 0, 0, R, RHO, 11);
  p.add(2 * R - 1e-8, 0, 0, R, RHO, 12);
  p.add(0, 2 * R + 0.5e-6, 0, R, RHO, 13);
  p.velocity.y[2] = 0.01;
  auto sim = make_simulation(p, s);
  // Not on the first step: its initial force computation would take the request.
  sim->step();
  sim->request_interactions();
  sim->step();
  return sim;
}

}  // namespace

TEST(VtkOutput, ParticleSnapshotHasOneVertexPerParticleAndItsArrays) {
  const fs::path dir = scratch_dir("particles");
  auto sim = tiny_scene();
  const auto& rec = sim->interactions();
  ASSERT_EQ(rec.size(), 4u);  // two pairs, and 0 and 2 on the lower x wall
  const std::vector<int> z = contact_coordination(rec, 3);
  EXPECT_EQ(z, (std::vector<int>{1, 1, 0}));
  const fs::path file = dir / "particles_000001.vtu";
  write_particles_vtu(file.string(), *sim, z);
  EXPECT_FALSE(fs::exists(file.string() + ".tmp"));
  const std::string xml = slurp(file);
  EXPECT_EQ(xml.rfind("<?xml", 0), 0u);
  EXPECT_NE(xml.find("<VTKFile type=\"UnstructuredGrid\""), std::string::npos);
  EXPECT_NE(xml.find("NumberOfPoints=\"3\" NumberOfCells=\"3\""), std::string::npos);
  EXPECT_NE(xml.find("</VTKFile>"), std::string::npos);

  const auto pd = arrays_in(xml, "PointData");
  for (const char* name : {"id", "radius", "velocity", "angular_velocity", "force", "coordination"})
    EXPECT_EQ(pd.count(name), 1u) << name;
  EXPECT_EQ(pd.at("id").values, (std::vector<double>{11, 12, 13}));
  EXPECT_EQ(pd.at("coordination").values, (std::vector<double>{1, 1, 0}));
  for (const char* name : {"velocity", "angular_velocity", "force"}) {
    EXPECT_EQ(pd.at(name).components, 3) << name;
    EXPECT_EQ(pd.at(name).values.size(), 9u) << name;
  }
  const auto& p = sim->particles();
  // Values read back exactly (17 significant digits).
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(pd.at("radius").values[i], p.radius[i]);
    EXPECT_EQ(pd.at("velocity").values[3 * i + 1], p.velocity.y[i]);
    EXPECT_EQ(pd.at("force").values[3 * i], p.force.x[i]);
  }
  const auto pts = arrays_in(xml, "Points");
  ASSERT_EQ(pts.count("(unnamed)"), 1u);
  EXPECT_EQ(pts.at("(unnamed)").components, 3);
  EXPECT_EQ(pts.at("(unnamed)").values[3], p.position.x[1]);
  const auto cells = arrays_in(xml, "Cells");
  EXPECT_EQ(cells.at("connectivity").values, (std::vector<double>{0, 1, 2}));
  EXPECT_EQ(cells.at("offsets").values, (std::vector<double>{1, 2, 3}));
  EXPECT_EQ(cells.at("types").values, (std::vector<double>{1, 1, 1}));  // VTK_VERTEX

  // Without coordination numbers the array is left out; a wrong count is refused.
  write_particles_vtu(file.string(), *sim, {});
  EXPECT_EQ(arrays_in(slurp(file), "PointData").count("coordination"), 0u);
  EXPECT_THROW(write_particles_vtu(file.string(), *sim, {1, 2}), RunError);
  fs::remove_all(dir);
}

TEST(VtkOutput, NetworkSnapshotHasOneLinePerParticlePair) {
  const fs::path dir = scratch_dir("network");
  auto sim = tiny_scene();
  const fs::path file = dir / "network_000001.vtu";
  write_network_vtu(file.string(), *sim, sim->interactions());
  const std::string xml = slurp(file);
  EXPECT_NE(xml.find("NumberOfPoints=\"3\" NumberOfCells=\"2\""), std::string::npos);
  const auto cd = arrays_in(xml, "CellData");
  for (const char* name : {"contact", "bridge", "contact_force", "capillary_force", "normal_contact_force", "gap"}) {
    ASSERT_EQ(cd.count(name), 1u) << name;
    EXPECT_EQ(cd.at(name).values.size(), 2u) << name;
  }
  const auto cells = arrays_in(xml, "Cells");
  EXPECT_EQ(cells.at("types").values, (std::vector<double>{3, 3}));  // VTK_LINE
  EXPECT_EQ(cells.at("offsets").values, (std::vector<double>{2, 4}));
  const auto& conn = cells.at("connectivity").values;
  ASSERT_EQ(conn.size(), 4u);
  for (int k = 0; k < 2; ++k) {
    const bool touching = conn[2 * k + 1] == 1;  // pair 0-1 overlaps, 0-2 has a gap
    EXPECT_EQ(conn[2 * k], 0);
    EXPECT_EQ(cd.at("contact").values[k], touching ? 1 : 0);
    EXPECT_EQ(cd.at("bridge").values[k], 1);
    EXPECT_EQ(cd.at("gap").values[k] < 0, touching);
    EXPECT_GT(cd.at("capillary_force").values[k], 0.0);
    if (touching) {
      EXPECT_GT(cd.at("normal_contact_force").values[k], 0.0);  // compression positive
      EXPECT_NEAR(cd.at("normal_contact_force").values[k], cd.at("contact_force").values[k],
                  1e-6 * cd.at("contact_force").values[k]);
    } else {
      EXPECT_EQ(cd.at("contact_force").values[k], 0.0);
    }
  }
  fs::remove_all(dir);
}

TEST(VtkOutput, CollectionListsEverySnapshotWithItsTime) {
  const fs::path dir = scratch_dir("pvd");
  const std::string pvd = (dir / "particles.pvd").string();
  {
    PvdCollection c(pvd);
    c.add(0.0, "snapshots/particles_000000.vtu");
    c.add(1.5e-6, "snapshots/particles_000100.vtu");
    c.add(1.5e-6, "snapshots/network_000100.vtu", 1);
    c.add(3e-6, "snapshots/particles_000200.vtu");
  }
  EXPECT_FALSE(fs::exists(pvd + ".tmp"));
  const std::string xml = slurp(pvd);
  EXPECT_NE(xml.find("<VTKFile type=\"Collection\""), std::string::npos);
  const std::regex ds(R"re(<DataSet timestep="([^"]*)" part="([^"]*)" file="([^"]*)"/>)re");
  std::vector<std::string> files;
  std::vector<double> times;
  for (auto it = std::sregex_iterator(xml.begin(), xml.end(), ds); it != std::sregex_iterator(); ++it) {
    times.push_back(std::stod((*it)[1].str()));
    files.push_back((*it)[3].str());
  }
  EXPECT_EQ(times, (std::vector<double>{0.0, 1.5e-6, 1.5e-6, 3e-6}));
  EXPECT_EQ(files.back(), "snapshots/particles_000200.vtu");

  // A resumed run keeps the snapshots up to its checkpoint and goes on from there.
  PvdCollection resumed(pvd);
  resumed.load_existing(2e-6);
  ASSERT_EQ(resumed.entries().size(), 3u);
  EXPECT_EQ(resumed.entries()[2].part, 1);
  EXPECT_EQ(resumed.entries()[2].file, "snapshots/network_000100.vtu");
  resumed.add(2.5e-6, "snapshots/particles_000150.vtu");
  PvdCollection again(pvd);
  again.load_existing(1.0);
  EXPECT_EQ(again.entries().size(), 4u);
  EXPECT_EQ(again.entries().back().time, 2.5e-6);
  fs::remove_all(dir);
}
