// `pendular bridge`: one bridge model, one particle pair, JSON out (DESIGN.md).
#include <nlohmann/json.hpp>

#include <spdlog/spdlog.h>

#include <chrono>
#include <cmath>
#include <iomanip>
#include <iostream>
#include <numbers>
#include <optional>
#include <sstream>

#include "commands.hpp"
#include "flag_value.hpp"
#include "pendular/bridge_model.hpp"
#include "pendular/bridge_model_checks.hpp"
#include "pendular/error.hpp"
#include "pendular/registry.hpp"
#include "pendular/scene_file.hpp"
#include "pendular/units.hpp"

namespace pendular::app {
namespace {

struct BridgeArgs {
  std::string model;
  std::string r1, r2, suction, tension, theta;
  std::vector<std::string> gaps;
  std::string curve;  // --curve N, read as the scene file's integers are (1e3 is 1000)
  bool json = false;
  std::vector<std::string> sets;
  std::string config;
};

// The flags share the scene's parameter tables (capillary: suction, surface_tension,
// contact_angle) through flag_value, so that they accept and refuse exactly what a
// scene does.
const ParameterSpec& capillary_spec(const std::string& name) {
  static const std::vector<ParameterSpec> specs = capillary_parameters();
  for (const auto& s : specs)
    if (s.name == name) return s;
  throw std::logic_error("no capillary parameter " + name);
}

// Sphere radii from 0.5 nm to 5 m, the scene's diameter range.
ParameterSpec radius_spec() { return ParameterSpec::real("radius", "m").at_least(0.5e-9).at_most(5); }
// Gaps: any finite distance up to 10 m (D < 0 is evaluated at D = 0).
ParameterSpec gap_spec() { return ParameterSpec::real("gap", "m").at_least(-10).at_most(10); }
// --curve: each point is a few hundred bytes of JSON; a million is a 1e-6 resolution.
constexpr int kMaxCurvePoints = 1000000;

nlohmann::json point_json(const BridgeState& s, double gap) {
  nlohmann::json j;
  j["gap"] = gap;
  j["bridge"] = s.exists;
  j["force"] = s.exists ? s.force : 0.0;
  // A model of forces only (tabulated) has no shape to give: null, not 0.
  auto shape = [&](double v) { return !s.has_geometry && s.exists ? nlohmann::json() : nlohmann::json(s.exists ? v : 0.0); };
  j["r_int"] = shape(s.r_int);
  j["r_ext"] = shape(s.r_ext);
  j["volume"] = shape(s.volume);
  j["filling_angle_1"] = shape(s.filling_angle_1);
  j["filling_angle_2"] = shape(s.filling_angle_2);
  j["iterations"] = s.iterations;
  j["converged"] = s.converged;
  return j;
}

}  // namespace

Command add_bridge_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("bridge", "evaluate one bridge model for one particle pair");
  auto a = std::make_shared<BridgeArgs>();
  cmd->add_option("--model", a->model, "bridge model (pendular plugins --kind bridge)");
  cmd->add_option("--r1", a->r1, "radius of sphere 1 [m] (or with a unit: 0.01 mm)")->required();
  cmd->add_option("--r2", a->r2, "radius of sphere 2 [m]")->required();
  cmd->add_option("--suction", a->suction, "suction S = u_a - u_w [Pa] (or 20 kPa)");
  cmd->add_option("--tension", a->tension, "surface tension T [N/m]");
  cmd->add_option("--theta", a->theta, "contact angle [deg]");
  cmd->add_option("--config", a->config,
                  "scene YAML: its plugins:, bridge: and capillary: sections supply what the flags do not");
  cmd->add_option("--gap", a->gaps, "gap D [m] (repeatable; D < 0 is evaluated at D = 0)");
  cmd->add_option("--curve", a->curve, "add N gaps evenly spaced from 0 to 1.05 x the rupture distance");
  cmd->add_flag("--json", a->json, "print JSON");
  cmd->add_option("--set", a->sets, "model parameter key=value (repeatable), e.g. solver=paper")
      ->allow_extra_args(false);  // one value per --set: `--set k=v CONFIG` leaves CONFIG positional
  return [a]() {
    const double r1 = flag_value("--r1", a->r1, radius_spec());
    const double r2 = flag_value("--r2", a->r2, radius_spec());
    // A scene file, if given, supplies the model, its parameters and the capillary
    // conditions; flags given as well take precedence.
    std::optional<SceneFile> scene;
    YAML::Node bridge_node;
    CapillaryConditions c;
    bool have_capillary = false;
    if (!a->config.empty()) {
      scene = SceneFile::load(a->config);
      scene->load_plugins();
      bridge_node = scene->section("bridge");
      if (bridge_node && bridge_node.IsMap() && bridge_node["model"] && a->model.empty())
        a->model = bridge_node["model"].as<std::string>();
      if (scene->has("capillary")) {
        c = capillary_conditions(
            parse_parameters(capillary_parameters(), scene->section("capillary"), a->config, "capillary"));
        have_capillary = true;
      }
    }
    auto need = [&](const std::string& flag, const std::string& value) {
      if (value.empty() && !have_capillary)
        throw InputError(flag + " is required (or a capillary: section in --config); allowed: a number with its unit.");
      return !value.empty();
    };
    if (a->model.empty()) throw InputError("--model is required (or a bridge: section with model: in --config).");
    if (need("--suction", a->suction)) c.suction = flag_value("--suction", a->suction, capillary_spec("suction"));
    if (need("--tension", a->tension))
      c.surface_tension = flag_value("--tension", a->tension, capillary_spec("surface_tension"));
    if (!a->theta.empty() || !have_capillary)
      c.contact_angle = flag_value("--theta", a->theta.empty() ? "0" : a->theta, capillary_spec("contact_angle")) *
                        std::numbers::pi / 180.0;
    const double theta_deg = c.contact_angle * 180.0 / std::numbers::pi;
    int curve = 0;
    if (!a->curve.empty()) {
      curve = static_cast<int>(
          flag_integer("--curve", a->curve, ParameterSpec::integer("--curve").at_least(0).at_most(kMaxCurvePoints)));
    }
    std::vector<double> gaps;
    for (const auto& g : a->gaps) gaps.push_back(flag_value("--gap", g, gap_spec()));

    const Registry& reg = Registry::global();
    const PluginInfo& info = reg.info("bridge", a->model);
    ParameterSet params;
    if (bridge_node && bridge_node.IsMap() && bridge_node["model"] && bridge_node["model"].as<std::string>() == a->model) {
      YAML::Node merged = YAML::Clone(bridge_node);
      for (const auto& kv : a->sets) {
        const auto eq = kv.find('=');
        if (eq == std::string::npos || eq == 0) throw InputError("--set '" + kv + "' is refused; expected key=value.");
        merged[kv.substr(0, eq)] = kv.substr(eq + 1);
      }
      params = parse_parameters(info.parameters, merged, a->config, "bridge", {"model"});
    } else {
      params = parse_parameter_overrides(info.parameters, a->sets, "--set");
    }
    auto model = reg.create<BridgeModel>(a->model, params);
    model->prepare(c, RadiusRange{std::min(r1, r2), std::max(r1, r2)});
    const std::string report = model->preparation_report();

    nlohmann::json out;
    out["model"] = a->model;
    nlohmann::json pj = nlohmann::json::object();
    for (const auto& [k, v] : params.values()) pj[k] = params.to_text(k);
    out["parameters"] = pj;
    out["r1"] = r1;
    out["r2"] = r2;
    out["suction"] = c.suction;
    out["tension"] = c.surface_tension;
    out["theta_deg"] = theta_deg;
    const BridgePair pair = model->pair(r1, r2);
    // A distance the model could not compute is a failure, never a number passed on.
    if (!std::isfinite(pair.rupture_distance) || pair.rupture_distance < 0) {
      std::ostringstream os;
      os << "bridge model '" << a->model << "' gave the rupture distance " << pair.rupture_distance << " m for R1 = " << r1
         << " m, R2 = " << r2 << " m, S = " << c.suction << " Pa, T = " << c.surface_tension
         << " N/m; it has no answer for these conditions";
      throw BridgeError(os.str());
    }
    {
      const PluginInfo& info = reg.info("bridge", a->model);
      check_bridge_model(*model, "bridge model '" + a->model + "'" + (info.built_in() ? "" : " (" + info.origin_phrase() + ")"),
                         RadiusRange{std::min(r1, r2), std::max(r1, r2)});
    }
    out["rupture_distance"] = pair.rupture_distance;
    if (!report.empty()) out["preparation"] = report;
    if (curve > 0) {
      for (int i = 0; i < curve; ++i)
        gaps.push_back(curve == 1 ? 0.0 : 1.05 * pair.rupture_distance * i / (curve - 1));
    }
    nlohmann::json points = nlohmann::json::array();
    bool shapeless = false;  // a bridge the model gave no shape (point_json writes it as null)
    // A model that integrates the meniscus (young-laplace: ~2 ms a point) takes minutes
    // over a long curve: the time it will take said on stderr once the first points
    // show it (more than 10 s), and the progress every 10 s after.
    const auto start = std::chrono::steady_clock::now();
    auto last_said = start;
    bool estimated = false;
    for (size_t k = 0; k < gaps.size(); ++k) {
      const double g = gaps[k];
      const BridgeState st = model->evaluate(pair, g);
      if (st.exists && !std::isfinite(st.force)) {
        std::ostringstream os;
        os << "bridge model '" << a->model << "' gave the force " << st.force << " N at the gap " << g
           << " m for R1 = " << r1 << " m, R2 = " << r2 << " m; it has no answer there";
        throw BridgeError(os.str());
      }
      shapeless = shapeless || (st.exists && !st.has_geometry);
      points.push_back(point_json(st, g));
      const auto now = std::chrono::steady_clock::now();
      const double spent = std::chrono::duration<double>(now - start).count();
      const double left = spent / static_cast<double>(k + 1) * static_cast<double>(gaps.size() - k - 1);
      if (!estimated && (spent > 0.5 || k + 1 == 64)) {
        estimated = true;
        if (left > 10.0)
          spdlog::info("bridge: {} points of {} at {:.3g} ms each: about {:.0f} s", gaps.size(), a->model,
                       1e3 * spent / static_cast<double>(k + 1), spent + left);
      }
      if (estimated && left > 10.0 && std::chrono::duration<double>(now - last_said).count() > 10.0) {
        spdlog::info("bridge: {} of {} points, about {:.0f} s left", k + 1, gaps.size(), left);
        last_said = now;
      }
    }
    out["points"] = points;
    if (shapeless)
      out["note"] = "model '" + a->model + "' holds forces only: r_int, r_ext, volume and the filling angles are null "
                    "(its source model gives them)";
    if (a->json) {
      std::cout << std::setprecision(17) << out.dump(2) << "\n";
      return 0;
    }
    std::cout << "model " << a->model << ", rupture distance " << pair.rupture_distance << " m\n";
    std::cout << std::setw(14) << "gap [m]" << std::setw(14) << "force [N]" << std::setw(14) << "r_int [m]"
              << std::setw(14) << "r_ext [m]" << std::setw(14) << "volume [m3]" << "\n";
    auto cell = [](const nlohmann::json& v) {
      std::ostringstream os;
      if (v.is_null())
        os << "-";
      else
        os << v.get<double>();
      return os.str();
    };
    for (const auto& p : points) {
      std::cout << std::setw(14) << p["gap"].get<double>() << std::setw(14) << p["force"].get<double>()
                << std::setw(14) << cell(p["r_int"]) << std::setw(14) << cell(p["r_ext"]) << std::setw(14)
                << cell(p["volume"]) << (p["bridge"].get<bool>() ? "" : "  (no bridge)") << "\n";
    }
    if (out.contains("note")) std::cout << out["note"].get<std::string>() << "\n";
    return 0;
  };
}

}  // namespace pendular::app
