#include "sweep/study_plan.hpp"

#include <boost/program_options.hpp>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "core/config.hpp"

namespace po = boost::program_options;
namespace fs = std::filesystem;

namespace hf {

namespace {
// Two folders that are one, however they are spelled.
std::string folder_id(const std::string& dir) { return fs::weakly_canonical(fs::absolute(dir)).string(); }
}  // namespace

StudyPlan read_study_plan(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw ConfigError("study file '" + path + "' cannot be read");
  const std::string where = "study file '" + path + "': ";
  std::map<std::string, std::string> kv;
  try {
    for (const auto& o : po::parse_config_file(in, po::options_description(), /*allow_unregistered=*/true).options) {
      if (o.string_key != "study.series" && o.string_key != "study.out")
        throw ConfigError(where + "unknown key '" + o.string_key + "'; accepted: [study] series, out");
      kv[o.string_key.substr(6)] = o.value.empty() ? "" : o.value.front();
    }
  } catch (const po::error& e) {
    throw ConfigError(where + e.what());
  }
  std::istringstream words(kv["series"]);
  std::vector<std::string> files;
  for (std::string w; words >> w;) files.push_back(w);
  if (files.empty()) throw ConfigError(where + "study.series is missing or empty; accepted: one or more sweep files");
  StudyPlan plan;
  plan.out_root = kv.count("out") && !kv["out"].empty() ? kv["out"] : "runs/study_" + fs::path(path).stem().string();
  std::map<std::string, std::string> name_of_out = {{folder_id(plan.out_root), "the study (study.out)"}};
  std::map<std::string, std::string> name_of_key;
  for (const auto& f : files) {
    StudySeries s;
    s.file = (fs::path(path).parent_path() / f).lexically_normal().string();
    s.name = fs::path(f).stem().string();
    for (const auto& other : plan.series)
      if (other.name == s.name)
        throw ConfigError(where + "study.series lists '" + s.name + "' twice (" + other.file + ", " + s.file +
                          "); accepted: each series once, by a file name of its own");
    try {
      s.plan = read_sweep_plan(s.file);
    } catch (const std::exception& e) {
      throw ConfigError(where + "series '" + s.name + "': " + e.what());
    }
    const auto [it, fresh] = name_of_out.emplace(folder_id(s.plan.out_root), "series '" + s.name + "'");
    if (!fresh)
      throw ConfigError(where + "series '" + s.name + "' writes into " + s.plan.out_root + ", as " + it->second +
                        " does; accepted: an output folder (sweep.out, study.out) of its own for each");
    if (s.plan.key == "contact.kn" || s.plan.key == "hopper.height") {
      const auto [k, first] = name_of_key.emplace(s.plan.key, s.name);
      if (!first)
        throw ConfigError(where + "series '" + k->second + "' and '" + s.name + "' both vary " + s.plan.key +
                          "; accepted: one series of each of contact.kn and hopper.height (the period fit takes one of each)");
    }
    plan.series.push_back(std::move(s));
  }
  return plan;
}

}  // namespace hf
