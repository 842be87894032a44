#include "pendular/scene.hpp"

#include <spdlog/spdlog.h>

#include <filesystem>

#include "pendular/error.hpp"
#include "pendular/lammps_data.hpp"
#include "pendular/packing_generator.hpp"
#include "pendular/registry.hpp"

namespace pendular {
namespace {

std::vector<ParameterSpec> particles_parameters() {
  return {ParameterSpec::text("data_file").defaults_to("").described(
      "LAMMPS/LIGGGHTS data file (atom_style sphere/granular), relative to the scene file")};
}

std::vector<ParameterSpec> walls_parameters() {
  return {ParameterSpec::boolean("enabled").defaults_to(true).described(
      "six smooth rigid planes on the data file's box bounds")};
}

std::vector<ParameterSpec> time_step_parameters() {
  return {
      ParameterSpec::real("value", "s").defaults_to(0.0).at_least(0).described(
          "time step; 0: rayleigh_fraction x the Rayleigh time step of the smallest particle"),
      ParameterSpec::real("rayleigh_fraction", "1")
          .defaults_to(0.2)
          .above(0)
          .at_most(1)
          .described("time step as a fraction of the Rayleigh time step (stability limit: 1)"),
  };
}

std::vector<ParameterSpec> neighbor_parameters() {
  return {ParameterSpec::real("skin", "m").defaults_to(0.0).at_least(0).described(
      "Verlet skin; 0: 0.1 x the mean particle diameter")};
}

YAML::Node to_yaml(const ParameterSet& p, const std::string& model = "") {
  YAML::Node n(YAML::NodeType::Map);
  if (!model.empty()) n["model"] = model;
  for (const auto& [k, v] : p.values()) n[k] = p.to_text(k);
  return n;
}

YAML::Node section_or_empty(const SceneFile& f, const std::string& key) {
  return f.has(key) ? f.section(key) : YAML::Node(YAML::NodeType::Map);
}

template <class Interface>
std::unique_ptr<Interface> create_plugin(const SceneFile& f, const std::string& key, const std::string& default_model,
                                         std::string& name, YAML::Node& resolved) {
  if (!f.has(key) && default_model.empty())
    throw InputError(f.path() + ": " + key + " is required and missing; allowed: a map with model: and its parameters.");
  // A missing section is the default model with default parameters (a fresh node: a
  // missing key of a const yaml-cpp map is an invalid node that cannot be assigned).
  YAML::Node node = f.has(key) ? f.section(key) : YAML::Node(YAML::NodeType::Map);
  if (!f.has(key)) node["model"] = default_model;
  if (node.IsScalar()) {
    // `bridge: none`, `contact: linear`: the model by name, with default parameters.
    YAML::Node m(YAML::NodeType::Map);
    m["model"] = node.Scalar();
    node = m;
  }
  ParameterSet params;
  auto plugin = Registry::global().create_from_yaml<Interface>(node, f.path(), key, "model", &params);
  name = node["model"].template as<std::string>();
  resolved[key] = to_yaml(params, name);
  return plugin;
}

}  // namespace

std::vector<std::string> engine_sections() {
  return {"plugins", "particles", "material", "contact", "bridge", "capillary",
          "integrator", "walls", "time_step", "neighbor", "threads"};
}

BuiltScene build_scene(const SceneFile& f, const std::vector<std::string>& extra_sections) {
  std::vector<std::string> allowed = engine_sections();
  allowed.insert(allowed.end(), extra_sections.begin(), extra_sections.end());
  f.require_known_keys(allowed);
  f.load_plugins();
  BuiltScene out;
  out.resolved = YAML::Node(YAML::NodeType::Map);

  const ParameterSet mp = parse_parameters(material_parameters(), section_or_empty(f, "material"), f.path(), "material");
  const Material material = material_from(mp);
  out.resolved["material"] = to_yaml(mp);

  // Particles: a data file, or generated at reduced size for radius expansion.
  DataFile df;
  RadiusRange bridge_radii;
  const YAML::Node psec = section_or_empty(f, "particles");
  if (psec.IsMap() && psec["generate"]) {
    for (const auto& kv : psec) {
      if (kv.first.as<std::string>() != "generate")
        throw InputError(f.path() + ":" + std::to_string(kv.first.Mark().line + 1) + ": particles." +
                         kv.first.as<std::string>() + " cannot be combined with particles.generate; allowed: generate or data_file.");
    }
    const ParameterSet gp = parse_parameters(generator_parameters(), psec["generate"], f.path(), "particles.generate");
    GeneratedPacking g = generate_packing(gp, material.density);
    df.particles = std::move(g.particles);
    for (int a = 0; a < 3; ++a) {
      df.lo[a] = g.lo[a];
      df.hi[a] = g.hi[a];
    }
    out.full_radius = std::move(g.full_radius);
    // The bridge model is prepared for every radius a stage meets: radius expansion
    // grows the radii from initial_scale x full size (and may act with bridges).
    bridge_radii = {0.5 * gp.real("initial_scale") * gp.real("diameter_min"), 0.5 * gp.real("diameter_max")};
    out.resolved["particles"]["generate"] = to_yaml(gp);
  } else {
    const ParameterSet pp = parse_parameters(particles_parameters(), psec, f.path(), "particles");
    if (pp.text("data_file").empty())
      throw InputError(f.path() + ": particles.data_file is required and missing; allowed: a data file path, or "
                       "particles.generate with its parameters.");
    std::filesystem::path data = pp.text("data_file");
    if (data.is_relative()) data = std::filesystem::path(f.path()).parent_path() / data;
    df = read_lammps_data(data.string());
    out.resolved["particles"] = to_yaml(pp);
  }
  // One material per scene: the particles' masses follow its density.
  df.particles.update_mass(material.density);
  // Memory order along a space-filling curve (ids are kept; outputs are by id).
  {
    const std::vector<size_t> order = spatial_order(df.particles);
    df.particles.permute(order);
    if (!out.full_radius.empty()) {
      std::vector<double> fr(order.size());
      for (size_t k = 0; k < order.size(); ++k) fr[k] = out.full_radius[order[k]];
      out.full_radius.swap(fr);
    }
  }

  SimulationModels models;
  models.contact = create_plugin<ContactLaw>(f, "contact", "hertz-mindlin", out.contact_model, out.resolved);
  models.bridge = create_plugin<BridgeModel>(f, "bridge", "none", out.bridge_model, out.resolved);
  models.integrator = create_plugin<Integrator>(f, "integrator", "velocity-verlet", out.integrator_model, out.resolved);

  CapillaryConditions cap;
  if (models.bridge->wet()) {
    if (!f.has("capillary"))
      throw InputError(f.path() + ": capillary is required and missing for bridge model '" + out.bridge_model +
                       "'; allowed: a map with suction (and surface_tension, contact_angle).");
    const ParameterSet cp = parse_parameters(capillary_parameters(), f.section("capillary"), f.path(), "capillary");
    cap = capillary_conditions(cp);
    out.resolved["capillary"] = to_yaml(cp);
  } else if (f.has("capillary")) {
    spdlog::warn("{}: capillary is ignored: the scene is dry (bridge: none)", f.path());
  }

  const ParameterSet wp = parse_parameters(walls_parameters(), section_or_empty(f, "walls"), f.path(), "walls");
  WallBox walls = WallBox::cube(df.lo, df.hi);
  walls.enabled = wp.boolean("enabled");
  out.resolved["walls"] = to_yaml(wp);

  // The time step of the run follows the full-size particles; a generated packing is
  // grown from smaller radii, whose own Rayleigh step must not be exceeded either.
  double r_min = 1e300, r_now = 1e300;
  for (double r : df.particles.radius) r_now = std::min(r_now, r);
  for (double r : out.full_radius) r_min = std::min(r_min, r);
  if (out.full_radius.empty()) r_min = r_now;
  out.rayleigh_time_step = rayleigh_time_step(material, r_min);
  const ParameterSet tp = parse_parameters(time_step_parameters(), section_or_empty(f, "time_step"), f.path(), "time_step");
  double dt = tp.real("value");
  if (dt == 0.0) dt = tp.real("rayleigh_fraction") * out.rayleigh_time_step;
  if (dt > out.rayleigh_time_step) {
    throw InputError(f.path() + ": time_step.value = " + tp.to_text("value") + " s exceeds the stability limit " +
                     std::to_string(out.rayleigh_time_step) +
                     " s (the Rayleigh time step of the smallest particle); allowed: (0, " +
                     std::to_string(out.rayleigh_time_step) + "] s.");
  }
  if (dt > rayleigh_time_step(material, r_now))
    throw InputError(f.path() + ": time_step gives " + std::to_string(dt) +
                     " s, above the Rayleigh time step of the particles as generated (" +
                     std::to_string(rayleigh_time_step(material, r_now)) +
                     " s); allowed: a larger particles.generate.initial_scale or a smaller time_step.");
  out.resolved["time_step"] = to_yaml(tp);
  out.resolved["time_step"]["resolved_value"] = dt;

  const ParameterSet np = parse_parameters(neighbor_parameters(), section_or_empty(f, "neighbor"), f.path(), "neighbor");
  out.resolved["neighbor"] = to_yaml(np);
  SimulationOptions opt;
  opt.time_step = dt;
  opt.skin = np.real("skin");
  opt.bridge_radii = bridge_radii;
  opt.bridges_initially_active = out.full_radius.empty();
  if (f.has("threads")) {
    const auto spec = ParameterSpec::integer("threads").at_least(0).at_most(1024);
    opt.threads = static_cast<int>(std::get<long long>(parse_parameter_value(
        spec, f.section("threads").Scalar(), InputLocation{f.path(), f.section("threads").Mark().line + 1, "threads"})));
  }
  out.resolved["threads"] = opt.threads;
  spdlog::info("scene {}: {} particles, contact {}, bridge {}, time step {:.4g} s ({:.3g} x Rayleigh)", f.path(),
               df.particles.size(), out.contact_model, out.bridge_model, dt, dt / out.rayleigh_time_step);
  out.simulation = std::make_unique<Simulation>(std::move(df.particles), walls, material, std::move(models), cap, opt);
  return out;
}

}  // namespace pendular
