#include "pendular/study_file.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <cctype>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>

#include "pendular/error.hpp"
#include "pendular/run_summary.hpp"
#include "pendular/statistics_set.hpp"
#include "pendular/timeseries_writer.hpp"
#include "pendular/scene_file.hpp"

namespace fs = std::filesystem;

namespace pendular {
namespace {

std::string at_line(const std::string& file, const YAML::Node& n) {
  return file + ":" + std::to_string(n.Mark().line + 1);
}

std::string flow(const YAML::Node& n) {
  YAML::Emitter e;
  e.SetMapFormat(YAML::Flow);
  e.SetSeqFormat(YAML::Flow);
  e << n;
  return e.c_str();
}

// Words of a value for a case name: scalars as written, the values of a section.
void name_words(const YAML::Node& v, std::vector<std::string>& out) {
  if (v.IsScalar()) {
    out.push_back(v.Scalar());
  } else if (v.IsMap()) {
    for (const auto& kv : v) name_words(kv.second, out);
  } else if (v.IsSequence()) {
    for (const auto& x : v) name_words(x, out);
  }
}

std::string safe(const std::string& s) {
  std::string r;
  for (char c : s) {
    if (c == ' ' || c == '\t') continue;
    const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '.' || c == '-' ||
                    c == '_';
    r.push_back(ok ? c : '_');
  }
  return r;
}

std::string short_key(const std::string& path) {
  std::vector<std::string> parts;
  size_t start = 0;
  for (size_t dot; (dot = path.find('.', start)) != std::string::npos; start = dot + 1) parts.push_back(path.substr(start, dot - start));
  parts.push_back(path.substr(start));
  for (auto it = parts.rbegin(); it != parts.rend(); ++it)
    if (it->find_first_not_of("0123456789") != std::string::npos) return *it;
  return path;
}

struct Axis {
  std::string path;
  std::vector<YAML::Node> values;
  std::string where;  // "vary.grid.material.friction", for the origins of its values
};

// One axis value of a combination, with where it was given.
struct Setting {
  std::string path;
  YAML::Node value;
  std::string origin;  // "study.yaml:5: vary.grid.material.friction"
};

std::vector<Axis> axes_of(const YAML::Node& block, const std::string& file, const std::string& yaml_path) {
  std::vector<Axis> axes;
  if (!block.IsMap())
    throw InputError(at_line(file, block) + ": " + yaml_path + " = " + flow(block) +
                     " is refused; allowed: a map of path.to.key: [values, ...].");
  for (const auto& kv : block) {
    const std::string path = kv.first.as<std::string>();
    const std::string where = at_line(file, kv.first) + ": " + yaml_path + "." + path;
    if (!kv.second.IsSequence() || kv.second.size() == 0)
      throw InputError(where + " = " + flow(kv.second) + " is refused; allowed: a non-empty list of values.");
    if (path.empty() || path.front() == '.' || path.back() == '.' || path.find("..") != std::string::npos)
      throw InputError(where + " is refused; allowed: a path.to.key of the scene.");
    Axis a{path, {}, yaml_path + "." + path};
    for (const auto& v : kv.second) {
      // A value given twice would make one case for both, in silence (session 29's audit).
      for (size_t j = 0; j < a.values.size(); ++j)
        if (value_text(a.values[j]) == value_text(v))
          throw InputError(at_line(file, v) + ": " + where.substr(where.find(": ") + 2) + "[" +
                           std::to_string(a.values.size()) + "] = " + flow(v) + " is refused: it repeats [" +
                           std::to_string(j) + "] (one case would run for both); allowed: distinct values.");
      a.values.push_back(v);
    }
    axes.push_back(a);
  }
  return axes;
}

std::vector<long> seeds_of(const YAML::Node& n, const std::string& file, const std::string& yaml_path) {
  std::vector<long> seeds;
  if (!n.IsSequence() || n.size() == 0)
    throw InputError(at_line(file, n) + ": " + yaml_path + " = " + flow(n) +
                     " is refused; allowed: a non-empty list of integer seeds.");
  for (size_t i = 0; i < n.size(); ++i) {
    long s = 0;
    try {
      s = n[i].as<long>();
    } catch (const YAML::Exception&) {
      throw InputError(at_line(file, n[i]) + ": " + yaml_path + "[" + std::to_string(i) + "] = " + flow(n[i]) +
                       " is refused; allowed: an integer seed.");
    }
    for (size_t j = 0; j < seeds.size(); ++j)
      if (seeds[j] == s)
        throw InputError(at_line(file, n[i]) + ": " + yaml_path + "[" + std::to_string(i) + "] = " + flow(n[i]) +
                         " is refused: it repeats [" + std::to_string(j) +
                         "] (one case would run for both); allowed: distinct seeds.");
    seeds.push_back(s);
  }
  return seeds;
}

void require_keys(const YAML::Node& map, const std::vector<std::string>& allowed, const std::string& file,
                  const std::string& yaml_path) {
  for (const auto& kv : map) {
    const std::string key = kv.first.as<std::string>();
    bool ok = false;
    for (const auto& a : allowed) ok = ok || a == key;
    if (ok) continue;
    std::string list;
    for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
    throw InputError(at_line(file, kv.first) + ": " + (yaml_path.empty() ? key : yaml_path + "." + key) +
                     " is not a known key of a study; allowed: " + list + ".");
  }
}

// A dotted path with list indices as words: "stages[2].friction" -> "stages.2.friction".
std::string dotted(const std::string& path) {
  std::string r;
  for (char c : path) {
    if (c == '[') {
      r += '.';
    } else if (c != ']') {
      r += c;
    }
  }
  return r;
}

}  // namespace

std::string shortened_case_name(const std::string& full) {
  if (full.size() <= kMaxCaseNameBytes) return full;
  std::uint64_t h = 14695981039346656037ull;  // FNV-1a: the same bits on every platform and build
  for (unsigned char ch : full) {
    h ^= ch;
    h *= 1099511628211ull;
  }
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(h));
  const std::string tail = std::string("+...+") + hex;
  std::string head = full.substr(0, kMaxCaseNameBytes - tail.size());
  // Cut after the last whole `path=value` where that keeps most of the room.
  const size_t plus = head.rfind('+');
  if (plus != std::string::npos && plus >= head.size() / 2) head.resize(plus);
  return head + tail;
}

std::string attribute_case_error(const Study& study, const StudyCase& c, const std::string& config_path,
                                 const std::string& error) {
  // "CONFIG:LINE: PATH rest" (InputLocation::describe()).
  const std::string prefix = config_path + ":";
  if (error.rfind(prefix, 0) != 0) return error;
  size_t k = prefix.size();
  const size_t digits = k;
  while (k < error.size() && std::isdigit(static_cast<unsigned char>(error[k]))) ++k;
  if (k == digits || error.compare(k, 2, ": ") != 0) return error;
  const std::string rest = error.substr(k + 2);
  const std::string error_path = rest.substr(0, rest.find_first_of(" :="));
  const std::string p = dotted(error_path);
  // What the study wrote into the case's config, and where it was given.
  std::vector<std::pair<std::string, std::string>> settings;
  for (size_t i = 0; i < study.set.size(); ++i) settings.emplace_back(study.set[i].first, study.set_origins[i]);
  for (size_t a = 0; a < study.axes.size() && a < c.values.size(); ++a)
    if (!c.values[a].IsNull() && a < c.origins.size()) settings.emplace_back(study.axes[a], c.origins[a]);
  if (c.seed) settings.emplace_back("particles.generate.seed", c.seed_origin);
  // The last writer wins in the composed scene: search from the end.
  for (auto it = settings.rbegin(); it != settings.rend(); ++it) {
    const std::string q = dotted(it->first);
    if (it->second.empty()) continue;
    const bool same = p == q, below = p.rfind(q + ".", 0) == 0, above = q.rfind(p + ".", 0) == 0;
    if (!same && !below && !above) continue;
    // Its origin ends with its own path: the sentence goes on after it where the error
    // names that path, and names the error's path where that is a key in it (or above).
    // (Not the composed config's line: --check writes that file into a folder it removes.)
    if (same) return it->second + rest.substr(error_path.size());
    return it->second + ": " + rest;
  }
  return error;
}

std::string value_text(const YAML::Node& v) {
  if (!v || v.IsNull()) return "";
  if (v.IsScalar()) return v.Scalar();
  return flow(v);
}

StudyMetric parse_metric(const std::string& text, const std::string& where) {
  StudyMetric m;
  m.text = text;
  const auto at = text.find('@');
  const std::string allowed =
      "; allowed: a summary.json key (peak_q) or a timeseries column at an axial strain in (0, 1] (q@0.05), at the "
      "peak (omega_w@peak) or over the critical window (D_s_aniso@critical).";
  if (at == std::string::npos) {
    if (text.empty()) throw InputError(where + " = '' is refused" + allowed);
    // A number summary.json never holds is a misspelling, found now, not as an empty
    // column after the whole study ran.
    if (!summary_may_hold_number(text))
      throw InputError(where + " = '" + text + "' is no number of summary.json; allowed: one of " +
                       summary_numbers_described() +
                       ", or a timeseries column at an axial strain (q@0.05), at the peak (omega_w@peak) or over the "
                       "critical window (D_s_aniso@critical).");
    m.column = text;
    return m;
  }
  m.column = text.substr(0, at);
  const std::string where_at = text.substr(at + 1);
  if (m.column.empty()) throw InputError(where + " = " + text + " is refused" + allowed);
  if (where_at == "peak") {
    m.at = StudyMetric::At::Peak;
  } else if (where_at == "critical") {
    m.at = StudyMetric::At::Critical;
  } else {
    size_t used = 0;
    double s = 0;
    try {
      s = std::stod(where_at, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used != where_at.size() || !(s > 0 && s <= 1)) throw InputError(where + " = " + text + " is refused" + allowed);
    m.at = StudyMetric::At::Strain;
    m.strain = s;
  }
  // A column no built-in output has: loud now (a module loaded from a plugin library
  // may give it, so not refused).
  static const std::vector<std::string> known = [] {
    std::vector<std::string> names;
    for (std::string c : timeseries_columns(true, all_statistics_modules())) names.push_back(c.substr(0, c.find(" [")));
    return names;
  }();
  if (std::find(known.begin(), known.end(), m.column) == known.end())
    spdlog::warn("{} = {}: no built-in timeseries column is named {} (a plugin's statistics module may give it; "
                 "otherwise the metric stays empty in every case)",
                 where, text, m.column);
  return m;
}

Study load_study(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError("study file '" + path + "' cannot be read; give the path of a YAML study file.");
  YAML::Node root = load_yaml_document(in, path);
  if (!root.IsMap()) throw InputError(path + ": the top level of a study must be a map (base:, vary:, metrics:, ...).");
  refuse_repeated_keys(root, path, "");
  require_keys(root, {"base", "set", "vary", "seeds", "reference", "metrics"}, path, "");
  Study st;
  st.path = path;
  const YAML::Node base = root["base"];
  if (!base || !base.IsScalar() || base.Scalar().empty())
    throw InputError(path + (base ? ":" + std::to_string(base.Mark().line + 1) : std::string()) +
                     ": base is required; allowed: the path of a scene file, relative to the study file.");
  fs::path bp(base.Scalar());
  if (bp.is_relative()) bp = fs::path(path).parent_path() / bp;
  if (!fs::exists(bp))
    throw InputError(at_line(path, base) + ": base = " + base.Scalar() + ": " + bp.string() +
                     " does not exist; allowed: the path of a scene file, relative to the study file.");
  st.base_path = bp.lexically_normal().string();

  if (const YAML::Node set = root["set"]) {
    if (!set.IsMap())
      throw InputError(at_line(path, set) + ": set = " + flow(set) + " is refused; allowed: a map of path.to.key: value.");
    for (const auto& kv : set) {
      st.set.emplace_back(kv.first.as<std::string>(), YAML::Clone(kv.second));
      st.set_origins.push_back(at_line(path, kv.first) + ": set." + kv.first.as<std::string>());
    }
  }

  std::vector<long> study_seeds;
  std::string study_seeds_origin;
  if (const YAML::Node s = root["seeds"]) {
    study_seeds = seeds_of(s, path, "seeds");
    study_seeds_origin = at_line(path, s) + ": seeds";
  }

  // The blocks of vary: one map or a list of maps.
  std::vector<std::pair<YAML::Node, std::string>> blocks;
  if (const YAML::Node v = root["vary"]) {
    if (v.IsMap()) {
      blocks.emplace_back(v, "vary");
    } else if (v.IsSequence()) {
      for (size_t i = 0; i < v.size(); ++i) {
        if (!v[i].IsMap())
          throw InputError(at_line(path, v[i]) + ": vary[" + std::to_string(i) + "] = " + flow(v[i]) +
                           " is refused; allowed: a map with grid:, zip:, one_at_a_time: and/or seeds:.");
        blocks.emplace_back(v[i], "vary[" + std::to_string(i) + "]");
      }
    } else {
      throw InputError(at_line(path, v) + ": vary = " + flow(v) +
                       " is refused; allowed: a map with grid:, zip:, one_at_a_time:, seeds:, or a list of such maps.");
    }
  }
  if (blocks.empty()) blocks.emplace_back(YAML::Node(YAML::NodeType::Map), "vary");

  // Every block's combinations: (varied paths in block order, values).
  struct Combo {
    std::vector<Setting> values;
    std::optional<long> seed;
    std::string seed_origin;
  };
  std::vector<Combo> combos;
  for (const auto& [block, yp] : blocks) {
    require_keys(block, {"grid", "zip", "one_at_a_time", "seeds"}, path, yp);
    std::vector<Axis> grid, zip, one;
    if (block["grid"]) grid = axes_of(block["grid"], path, yp + ".grid");
    if (block["zip"]) zip = axes_of(block["zip"], path, yp + ".zip");
    if (block["one_at_a_time"]) one = axes_of(block["one_at_a_time"], path, yp + ".one_at_a_time");
    if (!one.empty() && (!grid.empty() || !zip.empty()))
      throw InputError(at_line(path, block["one_at_a_time"]) + ": " + yp +
                       ".one_at_a_time is refused beside grid or zip in one block; allowed: a list of blocks under vary.");
    for (size_t a = 1; a < zip.size(); ++a)
      if (zip[a].values.size() != zip[0].values.size())
        throw InputError(at_line(path, block["zip"][zip[a].path]) + ": " + yp + ".zip." + zip[a].path + " has " +
                         std::to_string(zip[a].values.size()) + " values; allowed: as many as " + zip[0].path + " (" +
                         std::to_string(zip[0].values.size()) + "), the lists are walked together.");
    auto setting = [&](const Axis& a, const YAML::Node& v) { return Setting{a.path, v, at_line(path, v) + ": " + a.where}; };
    std::vector<std::vector<Setting>> rows{{}};
    for (const auto& a : grid) {
      std::vector<std::vector<Setting>> next;
      for (const auto& r : rows)
        for (const auto& v : a.values) {
          auto r2 = r;
          r2.push_back(setting(a, v));
          next.push_back(r2);
        }
      rows = std::move(next);  // (a copy would assign YAML handles in place)
    }
    if (!zip.empty()) {
      std::vector<std::vector<Setting>> next;
      for (const auto& r : rows)
        for (size_t k = 0; k < zip[0].values.size(); ++k) {
          auto r2 = r;
          for (const auto& a : zip) r2.push_back(setting(a, a.values[k]));
          next.push_back(r2);
        }
      rows = std::move(next);  // (a copy would assign YAML handles in place)
    }
    if (!one.empty()) {
      rows.clear();
      for (const auto& a : one)
        for (const auto& v : a.values) rows.push_back({setting(a, v)});
    }
    std::vector<long> seeds = study_seeds;
    std::string seeds_origin = study_seeds_origin;
    if (block["seeds"]) {
      seeds = seeds_of(block["seeds"], path, yp + ".seeds");
      seeds_origin = at_line(path, block["seeds"]) + ": " + yp + ".seeds";
    }
    for (const auto& r : rows) {
      if (seeds.empty()) {
        combos.push_back({r, std::nullopt, ""});
      } else {
        for (long s : seeds) combos.push_back({r, s, seeds_origin});
      }
    }
    for (const auto* list : {&grid, &zip, &one})
      for (const auto& a : *list)
        if (std::find(st.axes.begin(), st.axes.end(), a.path) == st.axes.end()) st.axes.push_back(a.path);
  }

  // The reference: values of varied paths (and seed).
  std::vector<YAML::Node> ref_values(st.axes.size());
  std::vector<std::string> ref_origins(st.axes.size());
  std::optional<long> ref_seed;
  const YAML::Node ref = root["reference"];
  if (ref) {
    if (!ref.IsMap())
      throw InputError(at_line(path, ref) + ": reference = " + flow(ref) +
                       " is refused; allowed: a map of varied path: value (and seed:).");
    for (const auto& kv : ref) {
      const std::string key = kv.first.as<std::string>();
      if (key == "seed") {
        try {
          ref_seed = kv.second.as<long>();
        } catch (const YAML::Exception&) {
          throw InputError(at_line(path, kv.second) + ": reference.seed = " + flow(kv.second) +
                           " is refused; allowed: an integer seed.");
        }
        continue;
      }
      const auto it = std::find(st.axes.begin(), st.axes.end(), key);
      if (it == st.axes.end()) {
        std::string list;
        for (const auto& a : st.axes) list += (list.empty() ? "" : ", ") + a;
        throw InputError(at_line(path, kv.first) + ": reference." + key +
                         " is not a varied path; allowed: seed" + (list.empty() ? "" : ", " + list) + ".");
      }
      ref_values[it - st.axes.begin()].reset(kv.second);
      ref_origins[it - st.axes.begin()] = at_line(path, kv.first) + ": reference." + key;
    }
  }

  // Short names of the axes (the last word of the path; the whole path where two share it).
  std::vector<std::string> shorts;
  for (const auto& a : st.axes) shorts.push_back(short_key(a));
  for (size_t i = 0; i < shorts.size(); ++i)
    for (size_t j = 0; j < shorts.size(); ++j)
      if (i != j && short_key(st.axes[i]) == short_key(st.axes[j])) shorts[i] = st.axes[i];

  std::set<std::string> seen_values, names, short_names;
  for (const auto& c : combos) {
    StudyCase sc;
    sc.values = ref_values;
    sc.origins = ref_origins;
    sc.seed = c.seed;
    sc.seed_origin = c.seed_origin;
    std::string name;
    for (const auto& [p, v, origin] : c.values) {
      const size_t ax = std::find(st.axes.begin(), st.axes.end(), p) - st.axes.begin();
      sc.values[ax].reset(v);  // rebinds the handle (operator= would write through to the reference's node)
      sc.origins[ax] = origin;
      std::vector<std::string> words;
      name_words(v, words);
      std::string w;
      for (const auto& x : words) w += (w.empty() ? "" : "-") + x;
      name += (name.empty() ? "" : "+") + safe(shorts[ax]) + "=" + safe(w);
    }
    if (name.empty()) name = ref ? "reference" : "base";
    if (c.seed) name += "+seed=" + std::to_string(*c.seed);
    // Identical cases (a one-axis block passing through the reference) are kept once.
    std::string key;
    for (const auto& v : sc.values) key += value_text(v) + "\x1f";
    key += c.seed ? std::to_string(*c.seed) : "";
    if (!seen_values.insert(key).second) continue;
    // Unique among the full names, then shortened (the hash keeps them apart), so a
    // shortened name depends on nothing but the case's own values and its rank among
    // cases of one name.
    std::string unique = name;
    for (int k = 2; names.count(unique); ++k) unique = name + "-" + std::to_string(k);
    names.insert(unique);
    sc.full_name = unique;
    sc.name = shortened_case_name(unique);
    if (!short_names.insert(sc.name).second)
      throw InputError(path + ": cases " + unique + " and another shorten to one name " + sc.name +
                       " (a 64-bit hash collision); allowed: give one of them another value spelling.");
    st.cases.push_back(sc);
    if (c.seed) st.seeds = true;
  }

  if (ref) {
    for (size_t i = 0; i < st.cases.size() && st.reference < 0; ++i) {
      bool match = true;
      for (size_t a = 0; a < st.axes.size(); ++a)
        if (!ref_values[a].IsNull() && value_text(ref_values[a]) != value_text(st.cases[i].values[a])) match = false;
      if (ref_seed && st.cases[i].seed != ref_seed) match = false;
      if (match) st.reference = static_cast<int>(i);
    }
    if (st.reference < 0)
      throw InputError(at_line(path, ref) + ": reference = " + flow(ref) +
                       " matches no case of the study; allowed: values (and a seed) that some case has.");
  }

  if (const YAML::Node m = root["metrics"]) {
    if (!m.IsSequence() || m.size() == 0)
      throw InputError(at_line(path, m) + ": metrics = " + flow(m) + " is refused; allowed: a non-empty list of metrics.");
    for (size_t i = 0; i < m.size(); ++i) {
      const std::string where = at_line(path, m[i]) + ": metrics[" + std::to_string(i) + "]";
      if (!m[i].IsScalar()) throw InputError(where + " = " + flow(m[i]) + " is refused; allowed: a metric name.");
      st.metrics.push_back(parse_metric(m[i].Scalar(), where));
    }
  } else {
    for (const char* n : {"peak_q", "axial_strain_at_peak", "critical_q", "critical_e"}) st.metrics.push_back(parse_metric(n, ""));
  }
  return st;
}

SceneFile compose_case(const Study& study, const StudyCase& c) {
  SceneFile f = SceneFile::load(study.base_path);
  // set: then the case's axis values, as one batch: a model an axis chooses takes the
  // parameters set: gives it (SceneFile::set_values), not a reset that drops them.
  std::vector<SceneFile::Assignment> overrides;
  for (size_t i = 0; i < study.set.size(); ++i)
    overrides.push_back({study.set[i].first, YAML::Clone(study.set[i].second), study.set_origins[i]});
  for (size_t a = 0; a < study.axes.size(); ++a)
    if (!c.values[a].IsNull())
      overrides.push_back({study.axes[a], YAML::Clone(c.values[a]),
                           (a < c.origins.size() && !c.origins[a].empty() ? c.origins[a] : study.path + ": " + study.axes[a]) +
                               " (case " + c.name + ")"});
  f.set_values(overrides);
  if (c.seed) {
    // A seed is particles.generate.seed: over particles read from a data file it would
    // make a generate section beside data_file, which the scene then refuses for a
    // reason that never names the seeds.
    const YAML::Node particles = f.section("particles");
    const YAML::Node generate = particles && particles.IsMap() ? particles["generate"] : YAML::Node();
    if (!generate || !generate.IsMap()) {
      const YAML::Node data = particles && particles.IsMap() ? particles["data_file"] : YAML::Node();
      throw InputError(c.seed_origin + " = " + std::to_string(*c.seed) +
                       " is refused: a seed is particles.generate.seed, and the case's particles " +
                       (data && data.IsScalar() ? "come from data_file " + data.Scalar()
                                                : std::string("have no generate section")) +
                       " (base " + study.base_path +
                       "); allowed: seeds over a base scene with particles.generate, or no seeds.");
    }
    f.set_value("particles.generate.seed", YAML::Node(std::to_string(*c.seed)), c.seed_origin + " (case " + c.name + ")");
  }
  f.make_paths_absolute();
  return f;
}

std::string case_yaml(const Study& study, const StudyCase& c) {
  const SceneFile f = compose_case(study, c);
  YAML::Emitter e;
  e << f.root();
  const std::string full = c.full_name.empty() || c.full_name == c.name
                               ? std::string()
                               : " (its name shortened to fit a file name; in full: " + c.full_name + ")";
  return "# Case " + c.name + full + " of the study " + fs::absolute(study.path).lexically_normal().string() +
         ", composed by `pendular study` (its base " + fs::absolute(study.base_path).lexically_normal().string() +
         " with the study's values); rewritten on every study run.\n" + e.c_str() + "\n";
}

}  // namespace pendular
