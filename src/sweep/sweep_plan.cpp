#include "sweep/sweep_plan.hpp"

#include <boost/program_options.hpp>
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "core/config.hpp"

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
}  // namespace

SweepPlan read_sweep_plan(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw ConfigError("sweep file '" + path + "' cannot be read");
  const auto parsed = po::parse_config_file(in, po::options_description(), /*allow_unregistered=*/true);
  std::map<std::string, std::string> kv;
  for (const auto& o : parsed.options) {
    if (o.string_key.rfind("sweep.", 0) != 0)
      throw ConfigError("sweep file '" + path + "': unknown key '" + o.string_key + "' (only a [sweep] section)");
    kv[o.string_key.substr(6)] = o.value.empty() ? "" : o.value.front();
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
  for (const auto& value : split_words(need("values"))) {
    SweepPoint p{value, common, (fs::path(plan.out_root) / (plan.key + "=" + value)).string()};
    p.sets.push_back(plan.key + "=" + value);
    if (kv.count("set." + value))
      for (const auto& s : split_words(kv["set." + value])) p.sets.push_back(s);
    plan.points.push_back(std::move(p));
  }
  for (const auto& [k, v] : kv) {
    const bool known = k == "base" || k == "key" || k == "values" || k == "out" || k == "set" || k == "analyze" ||
                       (k.rfind("set.", 0) == 0 && std::any_of(plan.points.begin(), plan.points.end(), [&](auto& p) {
                          return "set." + p.value == k;
                        }));
    if (!known) throw ConfigError("sweep file '" + path + "': sweep." + k + " is not a sweep key or a listed value");
  }
  // Every assignment must be one the run accepts; checking now fails before hours of runs.
  for (const auto& p : plan.points) {
    Config c = Config::load(plan.base_config);
    for (const auto& s : p.sets) c.apply_override(s);
  }
  return plan;
}

}  // namespace hf
