#pragma once
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/vec3.hpp"

namespace hf {

// Bad input: the message names the key, the value given and what is accepted.
struct ConfigError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// One key of the schema: `section.key`, its default, what it accepts, what it means (with units).
struct ConfigKey {
  enum class Kind { Real, Integer, Choice, Vector, Text, Path };  // Vector: three numbers
  std::string name;
  Kind kind;
  std::string default_value;
  std::string help;
  double min = 0, max = 0;          // Real/Integer: accepted closed range
  bool min_open = false;            // Real: (min, ...] instead of [min, ...]
  bool max_open = false;            // Real: [..., max) instead of [..., max] (added: angle, damping_ratio)
  std::vector<std::string> choices; // Choice
};

// The resolved configuration of a run: every key of the schema with a value,
// from defaults < INI file < --set overrides, each validated on the way in.
// Its values() are what goes into /config of every output file.
class Config {
 public:
  Config();  // all defaults

  // Reads an INI file (sections as in DESIGN.md) then applies `section.key=value` overrides.
  // Throws ConfigError on an unknown key, an unreadable file or a value outside its range.
  static Config load(const std::string& ini_path, const std::vector<std::string>& overrides = {});

  void set(const std::string& key, const std::string& value);   // validates; throws ConfigError
  void apply_override(const std::string& assignment);           // "section.key=value"

  const std::string& str(const std::string& key) const;
  double real(const std::string& key) const;
  long long integer(const std::string& key) const;
  Vec3 vec3(const std::string& key) const;

  const std::map<std::string, std::string>& values() const { return values_; }
  std::string to_ini() const;  // round-trips through load()

  static const std::vector<ConfigKey>& schema();
  static std::string help_text();  // every key: default, accepted range, meaning

 private:
  std::map<std::string, std::string> values_;
};

}  // namespace hf
