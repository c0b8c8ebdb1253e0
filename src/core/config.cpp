#include "core/config.hpp"

#include <boost/program_options.hpp>
#include <charconv>
#include <cmath>
#include <fstream>
#include <limits>
#include <set>
#include <sstream>

#include "core/config_checks.hpp"
#include "core/ini_lines.hpp"
#include "core/printable_text.hpp"

namespace hf {
namespace po = boost::program_options;

namespace {

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r\n");
  if (b == std::string::npos) return "";
  const auto e = s.find_last_not_of(" \t\r\n");
  return s.substr(b, e - b + 1);
}

// A double spelled completely by s (optional leading '+'), finite.
bool parse_real(const std::string& s, double& out) {
  std::string_view v = s;
  if (!v.empty() && v.front() == '+') v.remove_prefix(1);
  if (v.empty() || v.front() == '+') return false;
  const auto [ptr, ec] = std::from_chars(v.data(), v.data() + v.size(), out);
  return ec == std::errc() && ptr == v.data() + v.size() && std::isfinite(out);
}

bool parse_integer(const std::string& s, long long& out) {
  std::string_view v = s;
  if (!v.empty() && v.front() == '+') v.remove_prefix(1);
  if (v.empty() || v.front() == '+') return false;
  const auto [ptr, ec] = std::from_chars(v.data(), v.data() + v.size(), out);
  return ec == std::errc() && ptr == v.data() + v.size();
}

// Three numbers separated by spaces and/or commas.
bool parse_vec3(const std::string& s, Vec3& out) {
  std::string t = s;
  for (char& c : t)
    if (c == ',') c = ' ';
  std::istringstream in(t);
  std::string tok;
  int n = 0;
  while (in >> tok) {
    if (n == 3 || !parse_real(tok, out[n])) return false;
    ++n;
  }
  return n == 3;
}

std::string format_bound(double x, bool integer) {
  if (std::isinf(x)) return x > 0 ? "inf" : "-inf";
  if (integer && x >= 9.2e18) return "9223372036854775807";
  std::ostringstream os;
  if (integer || (x == std::floor(x) && std::abs(x) < 1e15))
    os << static_cast<long long>(x);
  else
    os << x;
  return os.str();
}

std::string section_of(const std::string& name) { return name.substr(0, name.find('.')); }
std::string key_part(const std::string& name) {
  const auto dot = name.find('.');
  return dot == std::string::npos ? name : name.substr(dot + 1);
}

// Optimal string alignment distance (Levenshtein plus adjacent transpositions).
std::size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::vector<std::size_t>> d(a.size() + 1, std::vector<std::size_t>(b.size() + 1));
  for (std::size_t i = 0; i <= a.size(); ++i) d[i][0] = i;
  for (std::size_t j = 0; j <= b.size(); ++j) d[0][j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i)
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t cost = a[i - 1] == b[j - 1] ? 0 : 1;
      d[i][j] = std::min({d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + cost});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1]) d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
    }
  return d[a.size()][b.size()];
}

// A name longer than this is no misspelling of a schema key (the longest has 31 characters), and its edit
// distance to every key would cost its length times theirs: a line of binary garbage read as a key
// took the fuzzer's build 0.3 s at 663 bytes, and grows with the line.
constexpr std::size_t kLongestSuggestible = 64;
// How much of a key or value an error message quotes: a runaway line stays a one-line message.
constexpr std::size_t kQuotedChars = 200;

// The known key nearest to an unknown one ("" for a name too long to be a misspelling); a right key
// in the wrong section counts as near.
std::string closest_key(const std::string& name) {
  if (name.size() > kLongestSuggestible) return "";
  std::string best;
  std::size_t best_d = std::numeric_limits<std::size_t>::max();
  for (const auto& k : Config::schema()) {
    const std::size_t d = std::min(edit_distance(name, k.name), edit_distance(key_part(name), key_part(k.name)) + 1);
    if (d < best_d) best_d = d, best = k.name;
  }
  return best;
}

const ConfigKey* find_key(const std::string& name) {
  for (const auto& k : Config::schema())
    if (k.name == name) return &k;
  return nullptr;
}

std::string nearest_key_text(const std::string& name) {
  const std::string near = closest_key(name);
  return near.empty() ? "no known key is near it" : "closest known key: " + near;
}

[[noreturn]] void unknown_key(const std::string& name, const std::string& value, const std::string& where) {
  throw ConfigError("config: " + printable(name, kQuotedChars) + " = '" + printable(value, kQuotedChars) +
                    "': unknown key" + where + "; " + nearest_key_text(name) + " (--help lists every key)");
}

const ConfigKey& key_or_throw(const std::string& name) {
  if (const ConfigKey* k = find_key(name)) return *k;
  throw ConfigError("config: " + printable(name, kQuotedChars) + ": not a key of the schema; " + nearest_key_text(name));
}

std::string accepted(const ConfigKey& k) {
  switch (k.kind) {
    case ConfigKey::Kind::Real:
      return std::string("a real number in ") + (k.min_open ? "(" : "[") + format_bound(k.min, false) + ", " +
             format_bound(k.max, false) + (k.max_open || std::isinf(k.max) ? ")" : "]");
    case ConfigKey::Kind::Integer:
      return "an integer in [" + format_bound(k.min, true) + ", " + format_bound(k.max, true) + "]";
    case ConfigKey::Kind::Choice: {
      std::string s = "one of ";
      for (std::size_t i = 0; i < k.choices.size(); ++i) s += (i ? " | " : "") + k.choices[i];
      return s;
    }
    case ConfigKey::Kind::Vector:
      return "three numbers separated by spaces or commas, e.g. '0 0 -10'";
    case ConfigKey::Kind::Text:
      return "text";
    case ConfigKey::Kind::Path:
      return "a file path (empty allowed)";
  }
  return "";
}

// "" when the value is accepted, else what is accepted.
std::string check(const ConfigKey& k, const std::string& v) {
  if (v.find_first_of("#\n\r") != std::string::npos) return accepted(k) + ", without '#' or line breaks";
  const auto& extra = config_value_checks();
  if (const auto it = extra.find(k.name); it != extra.end())
    if (std::string e = it->second(v); !e.empty()) return e;
  switch (k.kind) {
    case ConfigKey::Kind::Real: {
      double x;
      const bool ok = parse_real(v, x) && (k.min_open ? x > k.min : x >= k.min) && (k.max_open ? x < k.max : x <= k.max);
      return ok ? "" : accepted(k);
    }
    case ConfigKey::Kind::Integer: {
      long long x;
      const bool ok = parse_integer(v, x) && static_cast<double>(x) >= k.min && static_cast<double>(x) <= k.max;
      return ok ? "" : accepted(k);
    }
    case ConfigKey::Kind::Choice:
      for (const auto& c : k.choices)
        if (v == c) return "";
      return accepted(k);
    case ConfigKey::Kind::Vector: {
      Vec3 x;
      return parse_vec3(v, x) ? "" : accepted(k);
    }
    case ConfigKey::Kind::Text:
    case ConfigKey::Kind::Path:
      return "";
  }
  return "";
}

// INI values may be written in double quotes (needed for nothing, accepted for habit).
std::string unquote(const std::string& v) {
  if (v.size() >= 2 && v.front() == '"' && v.back() == '"') return v.substr(1, v.size() - 2);
  return v;
}

// A value as to_ini() writes it: one that load() would unquote (a path "a.obj" in quotes, say)
// gets a pair of quotes more, so that it loads back as it was.
std::string ini_value(const std::string& v) { return unquote(v) == v ? v : '"' + v + '"'; }

void set_checked(std::map<std::string, std::string>& values, const std::string& name, const std::string& raw,
                 const std::string& where) {
  const std::string v = unquote(trim(raw));
  const ConfigKey* k = find_key(name);
  if (!k) unknown_key(name, v, where);
  if (std::string e = check(*k, v); !e.empty())
    throw ConfigError("config: " + name + " = '" + printable(v, kQuotedChars) + "': " + e + where);
  values[name] = v;
}

}  // namespace

Config::Config() {
  for (const auto& k : schema()) values_[k.name] = k.default_value;
}

void Config::set(const std::string& key, const std::string& value) { set_checked(values_, key, value, ""); }

void Config::apply_override(const std::string& assignment) {
  const auto eq = assignment.find('=');
  if (eq == std::string::npos)
    throw ConfigError("config: --set '" + assignment + "': expected section.key=value");
  set_checked(values_, trim(assignment.substr(0, eq)), assignment.substr(eq + 1), " (in --set)");
}

Config Config::load(const std::string& ini_path, const std::vector<std::string>& overrides) {
  std::ifstream in(ini_path);
  if (!in) throw ConfigError("config: cannot read config file '" + ini_path + "'");
  if (const std::string bad = first_malformed_ini_line(in); !bad.empty())
    throw ConfigError("config: " + ini_path + ": " + bad + "; accepted: an INI file of [section] and key = value lines");
  po::options_description desc;
  for (const auto& k : schema()) desc.add_options()(k.name.c_str(), po::value<std::string>());
  po::parsed_options parsed(&desc);
  try {
    parsed = po::parse_config_file(in, desc, /*allow_unregistered=*/true);
  } catch (const po::error& e) {
    throw ConfigError("config: " + ini_path + ": " + e.what());
  }
  Config c;
  const std::string where = " (in " + ini_path + ")";
  std::set<std::string> seen;
  for (const auto& opt : parsed.options) {
    const std::string value = opt.value.empty() ? "" : opt.value.front();
    if (opt.unregistered || !find_key(opt.string_key)) unknown_key(opt.string_key, value, where);
    if (!seen.insert(opt.string_key).second)
      throw ConfigError("config: " + opt.string_key + " = '" + value + "': key given twice" + where);
    set_checked(c.values_, opt.string_key, value, where);
  }
  for (const auto& o : overrides) c.apply_override(o);
  validate_cross_keys(c);
  return c;
}

const std::string& Config::str(const std::string& key) const {
  const auto it = values_.find(key);
  if (it == values_.end()) key_or_throw(key);
  return it->second;
}

double Config::real(const std::string& key) const {
  const ConfigKey& k = key_or_throw(key);
  double x;
  if ((k.kind != ConfigKey::Kind::Real && k.kind != ConfigKey::Kind::Integer) || !parse_real(str(key), x))
    throw ConfigError("config: " + key + " = '" + str(key) + "': not a real-valued key");
  return x;
}

long long Config::integer(const std::string& key) const {
  const ConfigKey& k = key_or_throw(key);
  long long x;
  if (k.kind != ConfigKey::Kind::Integer || !parse_integer(str(key), x))
    throw ConfigError("config: " + key + " = '" + str(key) + "': not an integer key");
  return x;
}

Vec3 Config::vec3(const std::string& key) const {
  const ConfigKey& k = key_or_throw(key);
  Vec3 x;
  if (k.kind != ConfigKey::Kind::Vector || !parse_vec3(str(key), x))
    throw ConfigError("config: " + key + " = '" + str(key) + "': not a vector key");
  return x;
}

std::string Config::to_ini() const {
  std::ostringstream os;
  os << "# hopperflow configuration: every key with its resolved value\n";
  std::string section;
  for (const auto& k : schema()) {
    if (section_of(k.name) != section) {
      section = section_of(k.name);
      os << "\n[" << section << "]\n";
    }
    os << "# " << k.help << "; " << accepted(k) << "\n" << key_part(k.name) << " = " << ini_value(values_.at(k.name))
       << '\n';
  }
  return os.str();
}

std::string Config::help_text() {
  std::ostringstream os;
  os << "Config keys (INI sections [section] key = value, or --set section.key=value).\n"
        "Units: mean grain diameter D = 1, grain density 1, gravity 10.\n";
  std::string section;
  for (const auto& k : schema()) {
    if (section_of(k.name) != section) {
      section = section_of(k.name);
      os << "\n[" << section << "]\n";
    }
    os << "  " << k.name << " = " << (k.default_value.empty() ? "(empty)" : k.default_value) << "\n      " << k.help
       << "\n      accepts: " << accepted(k) << '\n';
  }
  return os.str();
}

}  // namespace hf
