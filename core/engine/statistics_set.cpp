#include "pendular/statistics_set.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <nlohmann/json.hpp>

#include "pendular/error.hpp"
#include "pendular/registry.hpp"

namespace pendular {

namespace {
bool in_timeseries(const StatisticsColumn& c, bool wet) { return c.timeseries && (wet || !c.capillary); }
}  // namespace

std::vector<std::string> StatisticsSet::headers(bool wet) const {
  std::vector<std::string> h;
  for (const auto& m : modules)
    for (const auto& c : m->columns())
      if (in_timeseries(c, wet)) h.push_back(c.unit.empty() ? c.name : c.name + " [" + c.unit + "]");
  return h;
}

std::string StatisticsSet::describe(size_t k) const {
  const Registry& reg = Registry::global();
  return "statistics module '" + names[k] + "' (" +
         (reg.contains("statistics", names[k]) ? reg.info("statistics", names[k]).origin_phrase() : "built-in") + ")";
}

StatisticsResult StatisticsSet::compute_one(size_t k, const InteractionState& state) const {
  // The module by name and origin in any failure of its own: a library's exception
  // came out as a bare sentence, and one that is not a std::exception ended the program.
  const auto who = [&] { return describe(k); };
  StatisticsResult r;
  try {
    r = modules[k]->compute(state);
  } catch (const std::exception& e) {
    throw RunError(who() + " failed: " + e.what());
  } catch (...) {
    throw RunError(who() + " failed: it threw an exception that is not a std::exception");
  }
  const size_t n = modules[k]->columns().size();
  if (r.scalars.size() != n)
    throw RunError(who() + " gave " + std::to_string(r.scalars.size()) + " values for " + std::to_string(n) +
                   " columns");
  return r;
}

std::vector<StatisticsResult> StatisticsSet::compute(const InteractionState& state) const {
  std::vector<StatisticsResult> out;
  out.reserve(modules.size());
  for (size_t k = 0; k < modules.size(); ++k) out.push_back(compute_one(k, state));
  return out;
}

std::vector<std::string> StatisticsSet::row_cells(const InteractionState& state, long row, bool wet) const {
  std::vector<std::string> out;
  for (size_t k = 0; k < modules.size(); ++k) {
    const auto cols = modules[k]->columns();
    const bool due = row % every[k] == 0;
    const StatisticsResult r = due ? compute_one(k, state) : StatisticsResult{};
    for (size_t c = 0; c < cols.size(); ++c) {
      if (!in_timeseries(cols[c], wet)) continue;
      char buf[32] = "";
      if (due && std::isfinite(r.scalars[c])) std::snprintf(buf, sizeof buf, "%.10g", r.scalars[c]);
      out.emplace_back(buf);
    }
  }
  return out;
}

std::vector<NamedTensor> StatisticsSet::tensors(const std::vector<StatisticsResult>& results) const {
  std::vector<NamedTensor> t;
  // An undefined tensor (a component NaN: no bridges in a dry state, say) is left out:
  // VTK's ASCII reader cannot read "nan", and the JSON beside the VTU has it as null.
  for (const auto& r : results)
    for (const auto& n : r.tensors)
      if (std::all_of(n.values.begin(), n.values.end(), [](double v) { return std::isfinite(v); })) t.push_back(n);
  return t;
}

namespace {
nlohmann::json number(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }
nlohmann::json tensor_json(const NamedTensor& t) {
  // A tensor that no sample defines (every component NaN: D_w without bridges) is one
  // null, as an undefined scalar is; a single undefined component is a null in place.
  if (std::none_of(t.values.begin(), t.values.end(), [](double v) { return std::isfinite(v); })) return nullptr;
  if (t.shape == std::vector<int>{3, 3}) {
    nlohmann::json rows = nlohmann::json::array();
    for (int a = 0; a < 3; ++a) rows.push_back({number(t.values[a * 3]), number(t.values[a * 3 + 1]), number(t.values[a * 3 + 2])});
    return rows;
  }
  nlohmann::json flat = nlohmann::json::array();
  for (double v : t.values) flat.push_back(number(v));
  return {{"shape", t.shape}, {"values", flat}};
}
}  // namespace

std::string StatisticsSet::json(const InteractionState& state, const std::vector<StatisticsResult>& results) const {
  nlohmann::json j;
  j["source"] = state.source;
  j["V"] = state.volume;
  j["N"] = state.particle_count;
  j["modules"] = names;
  for (size_t k = 0; k < modules.size(); ++k) {
    const auto cols = modules[k]->columns();
    for (size_t c = 0; c < cols.size(); ++c) j[cols[c].name] = number(results[k].scalars[c]);
    for (const auto& t : results[k].tensors) j[t.name] = tensor_json(t);
  }
  return j.dump(2);
}

StatisticsSet make_statistics_set(const YAML::Node& list, const std::string& file, YAML::Node* resolved) {
  StatisticsSet set;
  YAML::Node res(YAML::NodeType::Sequence);
  if (list) {
    if (!list.IsSequence())
      throw InputError(locate(file, list, "statistics").describe() +
                       " must be a list of modules (a name, or a map with type: and its parameters); "
                       "available: " + [] {
                         std::string s;
                         for (const auto& n : Registry::global().names("statistics")) s += (s.empty() ? "" : ", ") + n;
                         return s;
                       }() + ".");
    for (size_t i = 0; i < list.size(); ++i) {
      const std::string path = "statistics[" + std::to_string(i) + "]";
      YAML::Node item = list[i];
      if (item.IsScalar()) {
        YAML::Node m(YAML::NodeType::Map);
        m["type"] = item;  // the node itself, with its place in the file (a copy of its text was blamed on --set)
        item = m;
      }
      // `every` belongs to the schedule, not to the module's own table.
      long every = 1;
      if (item.IsMap() && item["every"]) {
        const std::string text = item["every"].Scalar();
        char* end = nullptr;
        every = std::strtol(text.c_str(), &end, 10);
        if (text.empty() || *end != '\0' || every < 1)
          throw InputError(locate(file, item["every"], path + ".every").describe() + " = '" + text +
                           "' is refused; allowed: a whole number of rows >= 1.");
      }
      ParameterSet params;
      // (`every` reserved: the schedule's, not the module's table; still an allowed key)
      set.modules.push_back(
          Registry::global().create_from_yaml<StatisticsModule>(item, file, path, "type", &params, {"every"}));
      set.every.push_back(every);
      set.names.push_back(item["type"].as<std::string>());
      for (const auto& other : std::vector<std::string>(set.names.begin(), set.names.end() - 1))
        if (other == set.names.back())
          throw InputError(locate(file, list[i], path).describe() + ": the module '" + other +
                           "' is named twice; allowed: each module once.");
      YAML::Node n(YAML::NodeType::Map);
      n["type"] = set.names.back();
      for (const auto& [k, v] : params.values()) n[k] = params.to_text(k);
      n["every"] = every;
      res.push_back(n);
    }
  }
  if (resolved) *resolved = res;
  return set;
}

ParameterSpec statistics_every_parameter() {
  return ParameterSpec::integer("every")
      .defaults_to(1.0)
      .at_least(1)
      .described("the module computes every Nth row of timeseries.csv (its cells empty in the rows between)");
}

StatisticsSet all_statistics_modules() {
  // The paper's order first (each builds on the one before), then any others.
  const std::vector<std::string> order = {"stress-decomposition", "coordination", "fabric", "force-fabric",
                                          "independence", "sff"};
  YAML::Node list(YAML::NodeType::Sequence);
  for (const auto& n : order)
    if (Registry::global().contains("statistics", n)) list.push_back(n);
  for (const auto& n : Registry::global().names("statistics"))
    if (std::find(order.begin(), order.end(), n) == order.end()) list.push_back(n);
  return make_statistics_set(list, "(all statistics modules)", nullptr);
}

}  // namespace pendular
