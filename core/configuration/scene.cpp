#include "pendular/scene.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <filesystem>

#include "pendular/bridge_model_checks.hpp"
#include "pendular/deep_overlaps.hpp"
#include "pendular/error.hpp"
#include "pendular/lammps_data.hpp"
#include "pendular/material.hpp"
#include "pendular/packing_generator.hpp"
#include "pendular/plugin_loader.hpp"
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

// The smallest time step a scene may ask for, as a fraction of the Rayleigh time step.
// Below it a run needs more than a million times the steps of the stability limit to
// cover the same time, and gains nothing: the integration error of velocity Verlet is
// already far below the round-off of the positions. A value like 1e-300 s would never
// end; it is refused with this bound in the sentence.
constexpr double kMinRayleighFraction = 1e-6;
constexpr double kDefaultRayleighFraction = 0.2;

std::vector<ParameterSpec> time_step_parameters() {
  return {
      ParameterSpec::real("value", "s").defaults_to(0.0).at_least(0).at_most(1).described(
          "time step; 0: rayleigh_fraction x the Rayleigh time step of the smallest particle (allowed: 1e-6 to 1 "
          "x that step)"),
      ParameterSpec::real("rayleigh_fraction", "1")
          .defaults_to(kDefaultRayleighFraction)
          .at_least(kMinRayleighFraction)
          .at_most(1)
          .described("time step as a fraction of the Rayleigh time step (stability limit: 1)"),
  };
}

std::vector<ParameterSpec> kernel_parameters() {
  return {ParameterSpec::choice("simd", {"auto", "off", "always"})
              .defaults_to("auto")
              .described("auto: the vector force kernels (Google Highway: the hertz-mindlin batch) where they were "
                         "measured faster on the instruction set this processor has (AVX2, AVX-512); off: the scalar "
                         "reference loops (the same forces, bit for bit); always: the vector kernels on any "
                         "instruction set (tests, benchmarks)")};
}

std::vector<ParameterSpec> neighbor_parameters() {
  return {ParameterSpec::real("skin", "m").defaults_to(0.0).at_least(0).at_most(10).described(
              "Verlet skin; 0: 0.1 x the mean particle diameter"),
          ParameterSpec::integer("resort_interval")
              .defaults_to(1000.0)
              .at_least(0)
              .at_most(1e12)
              .described("steps between re-sorts of the particles along a space-filling curve (with a neighbour "
                         "rebuild), so that neighbours in space stay neighbours in memory as the sample deforms; "
                         "0: never"),
          ParameterSpec::real("resort_disorder", "1")
              .defaults_to(0.005)
              .at_least(0)
              .at_most(1)
              .described("a due re-sort is made only where at least this fraction of neighbouring places in memory "
                         "hold particles out of the curve's order (their curve keys descend); below it the order is "
                         "kept and no neighbour rebuild made (a consolidated sample keeps its order for many "
                         "intervals); 0: a re-sort every resort_interval steps")};
}

// Overlaps in a data file (deep_overlaps.hpp): spheres that interpenetrate deeply, or
// sink into a wall (a face of the box), would explode in their first steps or run on
// forces outside the model: said loudly with the numbers (the file may be meant as a
// stress test; a particle sunk into a wall was fired out at hundreds of m/s without a
// word). Two spheres at one centre have no contact normal: refused (such a file ran
// into a blow-up).
void warn_about_overlaps(const Particles& p, const WallBox& walls, const std::string& path) {
  const DeepOverlaps d = deep_overlaps(p, &walls);
  if (d.coincident) {
    const size_t i = d.coincident_i;
    throw InputError(path + ": atoms " + std::to_string(p.id[i]) + " and " + std::to_string(p.id[d.coincident_j]) +
                     " have the same centre (" + number_text(p.position.x[i]) + ", " + number_text(p.position.y[i]) +
                     ", " + number_text(p.position.z[i]) + ") m; allowed: distinct centres.");
  }
  if (d.pairs > 0)
    spdlog::warn("{}: {} of {} particles ({:.3g} %) overlap a neighbour by more than {:g} % of the smaller radius ({} "
                 "pairs; deepest {:.3g} % between ids {} and {}): Hertz-Mindlin is not meant for such overlaps and the "
                 "first steps will push them apart violently; check the file's units and diameters",
                 path, d.particles, p.size(), 100.0 * d.particles / static_cast<double>(p.size()), 100 * kDeepOverlap,
                 d.pairs, 100 * d.worst_pair, p.id[d.pair_i], p.id[d.pair_j]);
  if (d.wall_overlaps > 0)
    spdlog::warn("{}: {} particle-wall overlaps of more than {:g} % of the radius (deepest {:.3g} %, id {}): the walls "
                 "are the box's faces, and the first steps will push these particles out violently; check the box and "
                 "the diameters",
                 path, d.wall_overlaps, 100 * kDeepOverlap, 100 * d.worst_wall, p.id[d.wall_i]);
}

// A sphere wider than the box, or more solid than box, is no state (e < 0 from the
// first row: 17.6 GPa for one sphere twice the box's side, the physics audit).
void refuse_spheres_the_box_cannot_hold(const Particles& p, const double lo[3], const double hi[3],
                                        const std::string& path) {
  double solid = 0.0;
  for (size_t i = 0; i < p.size(); ++i) {
    const double r = p.radius[i];
    solid += sphere_volume(r);
    for (int a = 0; a < 3; ++a)
      if (2.0 * r > hi[a] - lo[a])
        throw InputError(path + ": atom id " + std::to_string(p.id[i]) + " has the diameter " + number_text(2.0 * r) +
                         " m, wider than the box (" + number_text(hi[a] - lo[a]) + " m along " + "xyz"[a] +
                         "), whose faces are the walls; allowed: spheres that fit the box.");
  }
  const double box = (hi[0] - lo[0]) * (hi[1] - lo[1]) * (hi[2] - lo[2]);
  // A box so much larger than its spheres that the void ratio overflows a double (a
  // side of 1e100 m: e = inf in every row) has no measure the run could report.
  if (!std::isfinite(box) || !std::isfinite(box / solid - 1.0))
    throw InputError(path + ": the box's volume " + number_text(box) + " m^3 against the spheres' " + number_text(solid) +
                     " m^3 gives a void ratio that overflows a double; allowed: a box whose volume is a finite "
                     "multiple of its spheres' (every side finite).");
  if (solid >= box)
    throw InputError(path + ": the spheres' volume " + number_text(solid) + " m^3 is not below the box's " +
                     number_text(box) + " m^3 (a void ratio of " + number_text(box / solid - 1.0) +
                     "); allowed: a box that holds its spheres.");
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
  if (node.IsSequence())  // (`--set 'bridge=[toroidal]'` was refused as a model "required and missing")
    throw InputError(locate(f.path(), node, key).describe() + " = a list is refused; allowed: a model name or a map "
                     "with model: and its parameters.");
  if (node.IsScalar()) {
    // `bridge: none`, `contact: linear`: the model by name, with default parameters.
    YAML::Node m(YAML::NodeType::Map);
    m["model"] = node.Scalar();
    node = m;
  } else if (node.IsMap() && !static_cast<const YAML::Node&>(node)["model"] && !default_model.empty()) {
    // Parameters without a model (`--set contact.damping=liggghts` over a scene with no
    // contact section, or `contact: {damping: liggghts}`): the default model's. A fresh
    // map, so that the scene file's own stays as written; the values keep their lines.
    YAML::Node m(YAML::NodeType::Map);
    m["model"] = default_model;
    for (const auto& kv : node) m[kv.first.Scalar()] = kv.second;
    node = m;
  }
  ParameterSet params;
  auto plugin = Registry::global().create_from_yaml<Interface>(node, f.path(), key, "model", &params);
  name = node["model"].template as<std::string>();
  resolved[key] = to_yaml(params, name);
  return plugin;
}

}  // namespace

std::vector<SectionTable> scene_section_tables() {
  return {
      {"particles", "the particles from a LAMMPS/LIGGGHTS data file (or particles.generate)", particles_parameters()},
      {"particles.generate", "a random packing at reduced radii, for radius expansion", generator_parameters()},
      {"material", "one material for every particle (paper Table 1)", material_parameters()},
      {"capillary", "constant-suction conditions of the bridges (required when the bridge model is wet)",
       capillary_parameters()},
      {"walls", "six rigid planes on the box bounds", walls_parameters()},
      {"time_step", "the integration time step", time_step_parameters()},
      {"neighbor", "the Verlet list", neighbor_parameters()},
      {"kernels", "how the force loop computes", kernel_parameters()},
      {"threads", "a number, not a map: the engine's threads for the run",
       {ParameterSpec::integer("threads").defaults_to(0.0).at_least(0).at_most(1024).described(
           "the engine's threads (their idle wait: PENDULAR_WAIT_POLICY); 0: OpenMP's default count (OMP_NUM_THREADS, else the CPUs)")}},
  };
}

std::vector<std::string> engine_sections() {
  return {"plugins", "particles", "material", "contact", "bridge", "capillary",
          "integrator", "walls", "time_step", "neighbor", "kernels", "threads"};
}

BuiltScene build_scene(const SceneFile& f, const std::vector<std::string>& extra_sections) {
  std::vector<std::string> allowed = engine_sections();
  allowed.insert(allowed.end(), extra_sections.begin(), extra_sections.end());
  f.require_known_keys(allowed);
  f.load_plugins();
  BuiltScene out;
  out.resolved = YAML::Node(YAML::NodeType::Map);
  // Every library loaded (the scene's and --plugin's), absolute: the resolved file runs
  // as it is, from any folder, and says whose code its models are.
  if (!loaded_plugin_libraries().empty()) {
    YAML::Node libs(YAML::NodeType::Sequence);
    for (const auto& l : loaded_plugin_libraries()) libs.push_back(l);
    out.resolved["plugins"] = libs;
  }

  const ParameterSet mp = parse_parameters(material_parameters(), section_or_empty(f, "material"), f.path(), "material");
  const Material material = material_from(mp);
  out.resolved["material"] = to_yaml(mp);

  // Particles: a data file, or generated at reduced size for radius expansion.
  DataFile df;
  std::string data_path;  // the data file read, if the particles come from one
  RadiusRange bridge_radii;
  const YAML::Node psec = section_or_empty(f, "particles");
  if (psec.IsMap() && psec["generate"]) {
    for (const auto& kv : psec) {
      if (kv.first.Scalar() != "generate")
        throw InputError(locate(f.path(), kv.first, "particles." + kv.first.Scalar()).describe() +
                         " cannot be combined with particles.generate; allowed: generate or data_file.");
    }
    const ParameterSet gp = parse_parameters(generator_parameters(), psec["generate"], f.path(), "particles.generate");
    if (gp.real("diameter_max") < gp.real("diameter_min")) {
      // Named by the one the user gave (a --set one before a file's): a diameter_min
      // given alone above the default diameter_max is the diameter_min's fault.
      const YAML::Node g = psec["generate"], given_min = g["diameter_min"], given_max = g["diameter_max"];
      const InputLocation min_at = locate(f.path(), given_min ? given_min : g, "particles.generate.diameter_min");
      const InputLocation max_at = locate(f.path(), given_max ? given_max : g, "particles.generate.diameter_max");
      const bool blame_min = given_min && (!given_max || (min_at.file.empty() && !max_at.file.empty()));
      if (blame_min)
        throw InputError(min_at.describe() + " = " + gp.to_text("diameter_min") + " m is above diameter_max = " +
                         gp.to_text("diameter_max") + " m" + (given_max ? "" : " (its default)") +
                         "; allowed: diameter_min <= diameter_max.");
      throw InputError(max_at.describe() + " = " + gp.to_text("diameter_max") + " m is below diameter_min = " +
                       gp.to_text("diameter_min") + " m" + (given_min ? "" : " (its default)") +
                       "; allowed: diameter_max >= diameter_min.");
    }
    refuse_unaffordable_count(gp.integer("count"), locate(f.path(), psec["generate"]["count"] ? psec["generate"]["count"]
                                                                                         : psec["generate"],
                                                          "particles.generate.count"));
    GeneratedPacking g = generate_packing(gp, material.density);
    df.particles = std::move(g.particles);
    for (int a = 0; a < 3; ++a) {
      df.lo[a] = g.lo[a];
      df.hi[a] = g.hi[a];
    }
    // The drawn (full-size) radii, which radius expansion grows to: they travel with
    // their particles (Particles::full_radius).
    df.particles.full_radius = std::move(g.full_radius);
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
    data_path = data.string();
    df = read_lammps_data(data.string());
    // The same physical range as particles.generate (1 nm to 10 m): a diameter of 1e300
    // gives an infinite mass, one of 1e-300 a time step that never ends a stage.
    const ParameterSpec dspec = generator_parameters()[1];
    for (size_t i = 0; i < df.particles.size(); ++i) {
      const double d = 2.0 * df.particles.radius[i];
      if (!(d >= dspec.min && d <= dspec.max))
        throw InputError(data.string() + ": atom id " + std::to_string(df.particles.id[i]) + " has the diameter " +
                         number_text(d) + " m; allowed: a diameter in m in " + dspec.range_text() + ".");
    }
    out.resolved["particles"] = to_yaml(pp);
  }
  // One material per scene: the particles' masses follow its density.
  df.particles.update_mass(material.density);
  // Memory order along a space-filling curve (ids are kept; outputs are by id).
  {
    const std::vector<size_t> order = spatial_order(df.particles);
    df.particles.permute(order);  // full_radius with them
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
  if (!data_path.empty()) {
    if (walls.enabled) refuse_spheres_the_box_cannot_hold(df.particles, df.lo, df.hi, data_path);
    warn_about_overlaps(df.particles, walls, data_path);
  }

  // The time step of the run follows the full-size particles; a generated packing is
  // grown from smaller radii, whose own Rayleigh step must not be exceeded either.
  double r_min = 1e300, r_now = 1e300;
  for (double r : df.particles.radius) r_now = std::min(r_now, r);
  for (double r : df.particles.full_radius) r_min = std::min(r_min, r);
  if (df.particles.full_radius.empty()) r_min = r_now;
  out.rayleigh_time_step = rayleigh_time_step(material, r_min);
  // Every input is finite and in its physical range; a Rayleigh step that is not a
  // positive finite number would still be a bug of ours, named as such.
  if (!(out.rayleigh_time_step > 0.0) || !std::isfinite(out.rayleigh_time_step))
    throw InputError(f.path() + ": the Rayleigh time step of the material and the smallest radius (" + number_text(r_min) +
                     " m) is " + number_text(out.rayleigh_time_step) +
                     " s, not a positive finite time; allowed: material and particle sizes within their ranges.");
  const YAML::Node tsec = section_or_empty(f, "time_step");
  // `resolved_value` is what config.resolved.yaml writes beside the keys that set the
  // step: read back (a resolved file run again), it is the step those keys give here
  // or it is said to differ (an edited fraction, another material), never used.
  const ParameterSet tp = parse_parameters(time_step_parameters(), tsec, f.path(), "time_step", {"resolved_value"});
  double dt = tp.real("value");
  const InputLocation dt_at = locate(f.path(), tsec["value"] ? tsec["value"] : tsec, "time_step.value");
  const double dt_lo = kMinRayleighFraction * out.rayleigh_time_step;
  std::string dt_range = "[";
  dt_range += number_text(dt_lo);
  dt_range += ", ";
  dt_range += number_text(out.rayleigh_time_step);
  dt_range += "] s (1e-6 to 1 x the Rayleigh time step of the smallest particle), or 0";
  if (dt == 0.0) dt = tp.real("rayleigh_fraction") * out.rayleigh_time_step;
  else if (tsec["rayleigh_fraction"] && tp.real("rayleigh_fraction") != kDefaultRayleighFraction)
    // Both given: the value sets the step and the fraction is not used (config.resolved.yaml
    // writes the fraction beside the value, the default where none was given: no word then).
    spdlog::warn("{}: time_step.value = {} s sets the time step ({:.3g} x Rayleigh); time_step.rayleigh_fraction = {} "
                 "is not used (set time_step.value to 0 to step at the fraction)",
                 locate(f.path(), tsec["rayleigh_fraction"], "time_step.rayleigh_fraction").describe(),
                 tp.to_text("value"), dt / out.rayleigh_time_step, tp.to_text("rayleigh_fraction"));
  if (dt > out.rayleigh_time_step)
    throw InputError(dt_at.describe() + " = " + tp.to_text("value") + " s exceeds the stability limit " +
                     number_text(out.rayleigh_time_step) + " s; allowed: " + dt_range + ".");
  if (dt < dt_lo)
    throw InputError(dt_at.describe() + " = " + tp.to_text("value") + " s would need more than 1e6 times the steps of " +
                     "the stability limit to cover the same time; allowed: " + dt_range + ".");
  if (const double generated_limit = rayleigh_time_step(material, r_now); dt > generated_limit) {
    // Named by the key that set the step, with the bound it has here: the generated
    // radii (initial_scale of the full ones) have a Rayleigh step of their own, the
    // full-size one times their ratio (audit session 23: the sentence named neither).
    const bool by_value = tp.real("value") != 0.0;
    const char* key = by_value ? "value" : "rayleigh_fraction";
    const InputLocation at = locate(f.path(), tsec[key] ? tsec[key] : tsec, std::string("time_step.") + key);
    const std::string allowed =
        by_value ? "time_step.value up to " + number_text(generated_limit) + " s"
                 : "time_step.rayleigh_fraction up to " + number_text(generated_limit / out.rayleigh_time_step) +
                       " (the generated radii's Rayleigh step over the full-size particles')";
    throw InputError(at.describe() + " = " + tp.to_text(key) + (by_value ? " s" : "") + " gives " + number_text(dt) +
                     " s, above the Rayleigh time step of the particles as generated (" + number_text(generated_limit) +
                     " s, their radii " + number_text(r_now / r_min) + " of the full ones at the smallest); allowed: " +
                     allowed + ", or a larger particles.generate.initial_scale.");
  }
  if (tsec.IsMap() && tsec["resolved_value"]) {
    const double written = tsec["resolved_value"].as<double>(-1.0);
    if (!(std::fabs(written - dt) <= 1e-12 * dt))
      spdlog::warn("{}: time_step.resolved_value = {} s is not the step the scene gives ({:.17g} s): the run uses the "
                   "latter (resolved_value is an output of config.resolved.yaml, not an input)",
                   locate(f.path(), tsec["resolved_value"], "time_step.resolved_value").describe(),
                   tsec["resolved_value"].Scalar(), dt);
  }
  out.resolved["time_step"] = to_yaml(tp);
  out.resolved["time_step"]["resolved_value"] = dt;

  const ParameterSet np = parse_parameters(neighbor_parameters(), section_or_empty(f, "neighbor"), f.path(), "neighbor");
  out.resolved["neighbor"] = to_yaml(np);
  SimulationOptions opt;
  opt.time_step = dt;
  opt.skin = np.real("skin");
  opt.resort_interval = static_cast<long>(np.integer("resort_interval"));
  opt.resort_disorder = np.real("resort_disorder");
  const ParameterSet kp = parse_parameters(kernel_parameters(), section_or_empty(f, "kernels"), f.path(), "kernels");
  out.resolved["kernels"] = to_yaml(kp);
  opt.simd = parse_simd_mode(kp.choice("simd"));
  opt.bridge_radii = bridge_radii;
  opt.bridges_initially_active = df.particles.full_radius.empty();
  if (f.has("threads")) {
    const auto spec = scene_section_tables().back().parameters.front();
    const YAML::Node t = f.section("threads");
    if (!t.IsScalar())
      throw InputError(locate(f.path(), t, "threads").describe() + " must be a single value; allowed: " + spec.allowed() +
                       ".");
    opt.threads = static_cast<int>(
        std::get<long long>(parse_parameter_value(spec, t.Scalar(), locate(f.path(), t, "threads"))));
  }
  out.resolved["threads"] = opt.threads;
  spdlog::info("scene {}: {} particles, contact {}, bridge {}, time step {:.4g} s ({:.3g} x Rayleigh)", f.path(),
               df.particles.size(), out.contact_model, out.bridge_model, dt, dt / out.rayleigh_time_step);
  out.simulation = std::make_unique<Simulation>(std::move(df.particles), walls, material, std::move(models), cap, opt);
  if (const BridgeModel* bridge = out.simulation->bridge_model()) {
    const PluginInfo& info = Registry::global().info("bridge", out.bridge_model);
    check_bridge_model(*bridge,
                       "bridge model '" + out.bridge_model + "'" + (info.built_in() ? "" : " (" + info.origin_phrase() + ")"),
                       out.simulation->bridge_radii());
  }
  // A law with a stiffness of its own (a linear spring of given kn) against the step,
  // for the smallest (lightest, most rapid) particles: above 2 / omega velocity Verlet
  // is unstable (the run blows up: kn = 1e9 N/m at half the Rayleigh step did in one
  // step), above pi / (20 omega) a contact lasts fewer than 20 steps.
  const double r_small = std::min(r_min, r_now);  // (a generated packing starts smaller)
  const double m_small = material.density * sphere_volume(r_small);
  const double omega = out.simulation->contact_law().contact_frequency(r_small, m_small);
  if (omega > 0.0 && std::isfinite(omega)) {
    if (dt > 2.0 / omega)
      throw InputError(f.path() + ": time_step gives " + number_text(dt) + " s, above the stability limit 2 / omega = " +
                       number_text(2.0 / omega) + " s of contact '" + out.contact_model +
                       "' for the smallest particles (omega = sqrt(kn / m*) = " + number_text(omega) +
                       " rad/s); allowed: a time_step below it (time_step.value, or a smaller rayleigh_fraction) or a "
                       "softer contact");
    if (dt > std::numbers::pi / (20.0 * omega))
      spdlog::warn("{}: time step {:.4g} s resolves contact '{}' of the smallest particles in {:.3g} steps (pi / omega "
                   "= {:.4g} s; 20 or more keep the restitution within a few per cent): a smaller time step is advised",
                   f.path(), dt, out.contact_model, std::numbers::pi / omega / dt, std::numbers::pi / omega);
  }
  return out;
}

}  // namespace pendular
