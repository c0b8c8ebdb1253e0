#include "sweep/sweep_plan.hpp"

#include <boost/program_options.hpp>
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "core/config.hpp"
#include "core/ini_lines.hpp"

namespace po = boost::program_options;
namespace fs = std::filesystem;

namespace hf {

namespace {
std::vector<std::string> split_words(const std::string& s) {
  std::istringstream is(s);
  std::vector<std::string> out;
  for (std::string w; is >> w;) out.push_back(w);
  return out;
}

// "section.key" of a "section.key=value" assignment (the whole text when it has no '=').
std::string assigned_key(const std::string& assignment) {
  std::string k = assignment.substr(0, assignment.find('='));
  const auto b = k.find_first_not_of(" \t"), e = k.find_last_not_of(" \t");
  return b == std::string::npos ? "" : k.substr(b, e - b + 1);
}

std::string point_name(const SweepPlan& plan, const SweepPoint& p) { return "point " + plan.key + " = " + p.value; }

std::string run_file_of(const SweepPoint& p) { return (fs::path(p.out_dir) / "run.h5").string(); }
}  // namespace

SweepPlan read_sweep_plan(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw ConfigError("sweep file '" + path + "' cannot be read");
  if (const std::string bad = first_malformed_ini_line(in); !bad.empty())
    throw ConfigError("sweep file '" + path + "': " + bad + "; accepted: a [sweep] section of key = value lines");
  po::parsed_options parsed(nullptr);
  try {
    parsed = po::parse_config_file(in, po::options_description(), /*allow_unregistered=*/true);
  } catch (const po::error& e) {  // what the line check lets through: the sweep's error, not Boost's
    throw ConfigError("sweep file '" + path + "': " + e.what());
  }
  std::map<std::string, std::string> kv;
  for (const auto& o : parsed.options) {
    if (o.string_key.rfind("sweep.", 0) != 0)
      throw ConfigError("sweep file '" + path + "': unknown key '" + o.string_key + "' (only a [sweep] section)");
    // The later one would win unseen: which of the two was meant is not for the sweep to guess.
    if (!kv.emplace(o.string_key.substr(6), o.value.empty() ? "" : o.value.front()).second)
      throw ConfigError("sweep file '" + path + "': " + o.string_key + " given twice; accepted: each key once");
  }
  auto need = [&](const std::string& k) {
    const auto it = kv.find(k);
    if (it == kv.end() || it->second.empty())
      throw ConfigError("sweep file '" + path + "': sweep." + k + " is missing (base, key, values are required)");
    return it->second;
  };
  const fs::path dir = fs::path(path).parent_path();
  SweepPlan plan;
  plan.base_config = (dir / need("base")).lexically_normal().string();
  plan.key = need("key");
  if (Config().values().count(plan.key) == 0)
    throw ConfigError("sweep file '" + path + "': sweep.key = '" + plan.key + "' is not a config key");
  plan.out_root = kv.count("out") ? kv["out"] : "runs/sweep_" + fs::path(path).stem().string();
  if (kv.count("analyze")) plan.analyze_args = split_words(kv["analyze"]);
  const auto common = kv.count("set") ? split_words(kv["set"]) : std::vector<std::string>{};
  // The sweep gives every point these two itself; an assignment in the file would be replaced unseen.
  auto refuse_sweep_key = [&](const std::string& where, const std::string& assignment) {
    const std::string k = assigned_key(assignment);
    if (k == plan.key || k == "output.file")
      throw ConfigError("sweep file '" + path + "': " + where + " = '" + assignment + "' assigns " + k +
                        ", which the sweep sets for each point (" + plan.key + " from sweep.values, output.file in " +
                        "sweep.out); accepted: assignments of other keys");
  };
  for (const auto& s : common) refuse_sweep_key("sweep.set", s);
  const auto values = split_words(need("values"));
  for (auto v = values.begin(); v != values.end(); ++v)
    if (std::find(values.begin(), v, *v) != v)
      throw ConfigError("sweep file '" + path + "': sweep.values = '" + kv["values"] + "': " + *v +
                        " is listed twice (both points would write " + plan.key + "=" + *v +
                        "/); accepted: each value once");
  for (const auto& value : values) {
    SweepPoint p{value, common, {plan.key, "output.file"}, (fs::path(plan.out_root) / (plan.key + "=" + value)).string()};
    p.sets.push_back(plan.key + "=" + value);
    if (kv.count("set." + value))
      for (const auto& s : split_words(kv["set." + value])) {
        refuse_sweep_key("sweep.set." + value, s);
        p.sets.push_back(s);
        p.own_keys.push_back(assigned_key(s));
      }
    plan.points.push_back(std::move(p));
  }
  for (const auto& entry : kv) {
    const std::string& k = entry.first;  // clang 14 cannot capture a structured binding in the lambda below
    const bool known = k == "base" || k == "key" || k == "values" || k == "out" || k == "set" || k == "analyze" ||
                       (k.rfind("set.", 0) == 0 && std::any_of(plan.points.begin(), plan.points.end(), [&](auto& p) {
                          return "set." + p.value == k;
                        }));
    if (!known) throw ConfigError("sweep file '" + path + "': sweep." + k + " is not a sweep key or a listed value");
  }
  // Every point must resolve to a config the run accepts; checking now fails before hours of runs.
  for (const auto& p : plan.points) resolve_point_config(plan, p, {});
  return plan;
}

std::vector<std::string> point_assignments(const SweepPoint& point, const std::vector<std::string>& common_sets) {
  std::vector<std::string> all = point.sets;
  all.insert(all.end(), common_sets.begin(), common_sets.end());
  return all;
}

Config resolve_point_config(const SweepPlan& plan, const SweepPoint& point, const std::vector<std::string>& common_sets) {
  const std::string name = point_name(plan, point);
  for (const auto& s : common_sets) {
    const std::string key = assigned_key(s);
    if (std::find(point.own_keys.begin(), point.own_keys.end(), key) == point.own_keys.end()) continue;
    std::string why = key == plan.key       ? "the sweep key, which sweep.values gives each point"
                      : key == "output.file" ? "set by the sweep to " + run_file_of(point)
                                             : "given by this point's sweep.set." + point.value + " in the sweep file";
    std::string own;
    for (const auto& k : point.own_keys) own += (own.empty() ? "" : ", ") + k;
    throw ConfigError("sweep " + name + ": --set '" + s + "': " + key + " is " + why +
                      "; a common --set would replace it at every point; accepted: --set of any key but " + own);
  }
  std::vector<std::string> sets = point_assignments(point, common_sets);
  sets.push_back("output.file=" + run_file_of(point));  // what `hopperflow run --out DIR` adds last
  try {
    return Config::load(plan.base_config, sets);
  } catch (const ConfigError& e) {
    throw ConfigError("sweep " + name + " (run " + run_file_of(point) + "): " + e.what());
  }
}

}  // namespace hf
