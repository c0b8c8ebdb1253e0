// Contract of hf::Config: defaults, INI + --set precedence, one error message form
// ("config: <key> = '<value>': <what is accepted>") for every kind of bad input.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "core/config.hpp"
#include "core/config_checks.hpp"

namespace {
namespace fs = std::filesystem;

struct TempIni {
  fs::path path;
  explicit TempIni(const std::string& text) {
    static int counter = 0;
    path = fs::temp_directory_path() / ("hf_config_test_" + std::to_string(getpid()) + "_" + std::to_string(counter++) + ".ini");
    std::ofstream(path) << text;
  }
  ~TempIni() { fs::remove(path); }
};

// The message of the ConfigError thrown by f, or "" when none is thrown.
template <class F>
std::string error_of(F&& f) {
  try {
    f();
  } catch (const hf::ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(Config, DefaultsAreTheDocumentedValues) {
  const hf::Config c;
  EXPECT_EQ(c.str("sample.source"), "generate");
  EXPECT_EQ(c.integer("sample.grains"), 50000);
  EXPECT_EQ(c.str("sample.distribution"), "uniform");
  EXPECT_EQ(c.real("sample.cov_diameter"), 0.4);
  EXPECT_EQ(c.integer("sample.seed"), 1);
  EXPECT_EQ(c.vec3("world.gravity"), hf::Vec3(0, 0, -10));
  EXPECT_EQ(c.str("world.walls"), "hopper");
  EXPECT_EQ(c.real("hopper.outlet_diameter"), 10.0);
  EXPECT_EQ(c.real("hopper.angle"), 70.0);
  EXPECT_EQ(c.real("hopper.height"), 64.0);
  EXPECT_EQ(c.str("hopper.mesh"), "");
  EXPECT_EQ(c.real("contact.kn"), 1e5);
  EXPECT_EQ(c.real("contact.damping_ratio"), 0.2);
  EXPECT_EQ(c.real("time.dt"), 1e-5);
  EXPECT_EQ(c.real("fill.ke_threshold"), 1e-3);
  EXPECT_EQ(c.str("broadphase.strategy"), "dbvt");
  EXPECT_EQ(c.str("output.file"), "run.h5");
  EXPECT_EQ(c.real("output.window_start"), 5.0);
  EXPECT_EQ(c.str("output.precision"), "float32");
  EXPECT_EQ(c.integer("run.threads"), 2);
  // One value per schema key, nothing else.
  EXPECT_EQ(c.values().size(), hf::Config::schema().size());
  for (const auto& k : hf::Config::schema()) EXPECT_EQ(c.str(k.name), k.default_value) << k.name;
}

TEST(Config, EveryDefaultPassesItsOwnValidation) {
  hf::Config c;
  for (const auto& k : hf::Config::schema()) EXPECT_NO_THROW(c.set(k.name, k.default_value)) << k.name;
  EXPECT_NO_THROW(hf::validate_cross_keys(c));
}

TEST(Config, SchemaNamesAreUniqueAndSectioned) {
  std::set<std::string> names;
  for (const auto& k : hf::Config::schema()) {
    EXPECT_TRUE(names.insert(k.name).second) << k.name;
    EXPECT_NE(k.name.find('.'), std::string::npos) << k.name;
    EXPECT_FALSE(k.help.empty()) << k.name;
  }
}

TEST(Config, IniFileThenOverridesTakePrecedence) {
  TempIni ini(
      "# comment\n[hopper]\nangle = 60\noutlet_diameter = 6.5  # trailing comment\n"
      "[sample]\ngrains = 1000\nsource = \"generate\"\n[world]\ngravity = 0, 0, -9.81\n");
  const auto c = hf::Config::load(ini.path.string(), {"hopper.angle=45", "run.threads = 4"});
  EXPECT_EQ(c.real("hopper.angle"), 45.0);         // --set beats the file
  EXPECT_EQ(c.real("hopper.outlet_diameter"), 6.5);  // file beats the default
  EXPECT_EQ(c.integer("sample.grains"), 1000);
  EXPECT_EQ(c.str("sample.source"), "generate");   // quotes stripped
  EXPECT_EQ(c.vec3("world.gravity"), hf::Vec3(0, 0, -9.81));
  EXPECT_EQ(c.integer("run.threads"), 4);
  EXPECT_EQ(c.real("contact.kn"), 1e5);            // untouched default
}

TEST(Config, IniRoundTripReproducesEveryValue) {
  hf::Config a;
  a.set("hopper.angle", "62.5");
  a.set("hopper.mesh", "geometry/cone 70.obj");
  a.set("world.gravity", "0.5,0,-10");
  a.set("sample.seed", "9223372036854775807");
  a.set("output.precision", "float64");
  a.set("fill.state", "");
  TempIni ini(a.to_ini());
  const auto b = hf::Config::load(ini.path.string());
  EXPECT_EQ(b.values(), a.values());
  EXPECT_EQ(b.integer("sample.seed"), 9223372036854775807LL);
  // And the defaults alone (empty paths included) survive too.
  TempIni ini0(hf::Config().to_ini());
  EXPECT_EQ(hf::Config::load(ini0.path.string()).values(), hf::Config().values());
}

// The round-trip check of fuzz/config_fuzz.cpp: a value in two pairs of quotes is kept in one pair,
// which to_ini() wrote bare, so the written file loaded back without them.
TEST(Config, ValueInQuotesRoundTripsThroughIni) {
  TempIni ini("[hopper]\nmesh = \"\"a.obj\"\"\n");
  const auto a = hf::Config::load(ini.path.string());
  EXPECT_EQ(a.str("hopper.mesh"), "\"a.obj\"");
  TempIni again(a.to_ini());
  EXPECT_EQ(hf::Config::load(again.path.string()).str("hopper.mesh"), "\"a.obj\"");
}

TEST(Config, RealErrorsNameKeyValueAndRange) {
  hf::Config c;
  EXPECT_EQ(error_of([&] { c.set("hopper.angle", "90"); }), "config: hopper.angle = '90': a real number in (0, 90)");
  EXPECT_EQ(error_of([&] { c.set("hopper.angle", "0"); }), "config: hopper.angle = '0': a real number in (0, 90)");
  EXPECT_EQ(error_of([&] { c.set("contact.damping_ratio", "1"); }),
            "config: contact.damping_ratio = '1': a real number in [0, 1)");
  EXPECT_EQ(error_of([&] { c.set("sample.cov_diameter", "0.81"); }),
            "config: sample.cov_diameter = '0.81': a real number in [0, 0.8]");
  EXPECT_EQ(error_of([&] { c.set("contact.kn", "0"); }), "config: contact.kn = '0': a real number in (0, inf)");
  EXPECT_EQ(error_of([&] { c.set("contact.kn", "1e5x"); }), "config: contact.kn = '1e5x': a real number in (0, inf)");
  EXPECT_EQ(error_of([&] { c.set("contact.kn", "inf"); }), "config: contact.kn = 'inf': a real number in (0, inf)");
  EXPECT_EQ(error_of([&] { c.set("contact.kn", "nan"); }), "config: contact.kn = 'nan': a real number in (0, inf)");
  EXPECT_EQ(error_of([&] { c.set("contact.kn", ""); }), "config: contact.kn = '': a real number in (0, inf)");
  EXPECT_EQ(error_of([&] { c.set("time.duration", "-1"); }), "config: time.duration = '-1': a real number in [0, inf)");
  // Boundaries that are included are accepted; the value is kept as written.
  EXPECT_NO_THROW(c.set("sample.cov_diameter", "0.8"));
  EXPECT_NO_THROW(c.set("contact.damping_ratio", "0"));
  EXPECT_NO_THROW(c.set("time.duration", "0"));
  EXPECT_NO_THROW(c.set("contact.kn", " +2.5e5 "));
  EXPECT_EQ(c.str("contact.kn"), "+2.5e5");
  EXPECT_EQ(c.real("contact.kn"), 2.5e5);
}

TEST(Config, IntegerErrorsNameKeyValueAndRange) {
  hf::Config c;
  EXPECT_EQ(error_of([&] { c.set("sample.grains", "0"); }), "config: sample.grains = '0': an integer in [1, 20000000]");
  EXPECT_EQ(error_of([&] { c.set("sample.grains", "20000001"); }),
            "config: sample.grains = '20000001': an integer in [1, 20000000]");
  EXPECT_EQ(error_of([&] { c.set("sample.grains", "1.5"); }), "config: sample.grains = '1.5': an integer in [1, 20000000]");
  EXPECT_EQ(error_of([&] { c.set("sample.grains", "1e3"); }), "config: sample.grains = '1e3': an integer in [1, 20000000]");
  EXPECT_EQ(error_of([&] { c.set("sample.seed", "-1"); }),
            "config: sample.seed = '-1': an integer in [0, 9223372036854775807]");
  EXPECT_EQ(error_of([&] { c.set("sample.seed", "9223372036854775808"); }),
            "config: sample.seed = '9223372036854775808': an integer in [0, 9223372036854775807]");
  EXPECT_EQ(error_of([&] { c.set("run.threads", "257"); }), "config: run.threads = '257': an integer in [1, 256]");
  EXPECT_NO_THROW(c.set("sample.grains", "20000000"));
  EXPECT_EQ(c.integer("sample.grains"), 20000000);
}

TEST(Config, ChoiceErrorListsTheChoices) {
  hf::Config c;
  EXPECT_EQ(error_of([&] { c.set("broadphase.strategy", "octree"); }),
            "config: broadphase.strategy = 'octree': one of dbvt | sap | brute | grid");
  EXPECT_EQ(error_of([&] { c.set("sample.distribution", "Uniform"); }),
            "config: sample.distribution = 'Uniform': one of uniform | lognormal | uniform_volume");
  EXPECT_NO_THROW(c.set("world.walls", "box"));
}

TEST(Config, Vec3AcceptsSpacesOrCommasAndExactlyThreeNumbers) {
  hf::Config c;
  c.set("world.gravity", "1 2 3");
  EXPECT_EQ(c.vec3("world.gravity"), hf::Vec3(1, 2, 3));
  c.set("world.gravity", "1,2, -3.5e-1");
  EXPECT_EQ(c.vec3("world.gravity"), hf::Vec3(1, 2, -0.35));
  const std::string accepted = "three numbers separated by spaces or commas, e.g. '0 0 -10'";
  EXPECT_EQ(error_of([&] { c.set("world.gravity", "0 -10"); }), "config: world.gravity = '0 -10': " + accepted);
  EXPECT_EQ(error_of([&] { c.set("world.gravity", "0 0 -10 1"); }), "config: world.gravity = '0 0 -10 1': " + accepted);
  EXPECT_EQ(error_of([&] { c.set("world.gravity", "0 0 g"); }), "config: world.gravity = '0 0 g': " + accepted);
}

TEST(Config, BoxNeedsSixNumbersWithMinBelowMax) {
  hf::Config c;
  c.set("world.box", "-1,-2,-3, 1,2,3");
  const std::string accepted = "six numbers xmin ymin zmin xmax ymax zmax with each min < max";
  EXPECT_EQ(error_of([&] { c.set("world.box", "0 0 0 1 1"); }), "config: world.box = '0 0 0 1 1': " + accepted);
  EXPECT_EQ(error_of([&] { c.set("world.box", "0 0 0 1 -1 1"); }), "config: world.box = '0 0 0 1 -1 1': " + accepted);
}

TEST(Config, ValuesThatCannotRoundTripThroughIniAreRejected) {
  hf::Config c;
  EXPECT_EQ(error_of([&] { c.set("output.file", "a#b.h5"); }),
            "config: output.file = 'a#b.h5': a file path (empty allowed), without '#' or line breaks");
}

TEST(Config, UnknownKeyInFileNamesFileKeyAndClosestKey) {
  TempIni ini("[hopper]\nangel = 60\n");
  const std::string e = error_of([&] { hf::Config::load(ini.path.string()); });
  EXPECT_EQ(e, "config: hopper.angel = '60': unknown key (in " + ini.path.string() +
                   "); closest known key: hopper.angle (--help lists every key)");
  // A right key in the wrong section points to the right section.
  TempIni ini2("[hopper]\nfriction = 0.5\n");
  EXPECT_NE(error_of([&] { hf::Config::load(ini2.path.string()); }).find("closest known key: contact.friction"),
            std::string::npos);
  // A key before any section has no section.
  TempIni ini3("grains = 10\n");
  EXPECT_NE(error_of([&] { hf::Config::load(ini3.path.string()); }).find("config: grains = '10': unknown key"),
            std::string::npos);
}

// Found by the config fuzzer (a timeout, session 12): a line of binary garbage read as a key of
// hundreds of bytes cost an edit distance to every schema key, and the message quoted it whole.
TEST(Config, AKeyTooLongToBeAMisspellingGetsNoSuggestionAndARunawayLineAShortMessage) {
  const std::string garbage(100000, 'x');
  TempIni ini("[sample]\n" + garbage + " = 1\n");
  EXPECT_EQ(error_of([&] { hf::Config::load(ini.path.string()); }),
            "config: " + ("sample." + garbage).substr(0, 200) + "... = '1': unknown key (in " + ini.path.string() +
                "); no known key is near it (--help lists every key)");
  // Up to 64 characters a name may still be a misspelling; from 65 on it is not taken for one.
  hf::Config c;
  const std::string near = "hopper.angle" + std::string(64 - 12, 'e');
  EXPECT_NE(error_of([&] { c.apply_override(near + "=1"); }).find("; closest known key: "), std::string::npos);
  EXPECT_NE(error_of([&] { c.apply_override(near + "e=1"); }).find("; no known key is near it"), std::string::npos);
  // A known key's runaway value is quoted to 200 characters too.
  TempIni value("[run]\nthreads = " + std::string(100000, '9') + "\n");
  EXPECT_EQ(error_of([&] { hf::Config::load(value.path.string()); }),
            "config: run.threads = '" + std::string(200, '9') + "...': an integer in [1, 256] (in " +
                value.path.string() + ")");
}

TEST(Config, BadValueInFileNamesTheFile) {
  TempIni ini("[run]\nthreads = 0\n");
  EXPECT_EQ(error_of([&] { hf::Config::load(ini.path.string()); }),
            "config: run.threads = '0': an integer in [1, 256] (in " + ini.path.string() + ")");
}

TEST(Config, DuplicateKeyAndBadSyntaxAndMissingFileAreErrors) {
  TempIni dup("[run]\nthreads = 2\nthreads = 3\n");
  EXPECT_NE(error_of([&] { hf::Config::load(dup.path.string()); }).find("config: run.threads = '3': key given twice"),
            std::string::npos);
  TempIni bad("[run]\nthreads 2\n");
  const std::string e = error_of([&] { hf::Config::load(bad.path.string()); });
  EXPECT_EQ(e.rfind("config: " + bad.path.string() + ": ", 0), 0u) << e;
  EXPECT_EQ(error_of([&] { hf::Config::load("/nonexistent/x.ini"); }),
            "config: cannot read config file '/nonexistent/x.ini'");
}

TEST(Config, OverrideErrors) {
  hf::Config c;
  EXPECT_EQ(error_of([&] { c.apply_override("hopper.angle"); }), "config: --set 'hopper.angle': expected section.key=value");
  EXPECT_EQ(error_of([&] { c.apply_override("hopper.angl=3"); }),
            "config: hopper.angl = '3': unknown key (in --set); closest known key: hopper.angle (--help lists every key)");
  EXPECT_EQ(error_of([&] { c.apply_override("hopper.angle=100"); }),
            "config: hopper.angle = '100': a real number in (0, 90) (in --set)");
  c.apply_override("hopper.mesh=geometry/a=b.obj");  // only the first '=' separates
  EXPECT_EQ(c.str("hopper.mesh"), "geometry/a=b.obj");
}

TEST(Config, CrossKeyChecksRunAfterOverrides) {
  TempIni ini("[output]\nwindow_start = 8\n");
  EXPECT_EQ(error_of([&] { hf::Config::load(ini.path.string()); }),
            "config: output.window_start = '8': must be <= output.window_end = '7'");
  EXPECT_NO_THROW(hf::Config::load(ini.path.string(), {"output.window_end=9"}));
}

TEST(Config, TypedAccessorsRefuseTheWrongKind) {
  const hf::Config c;
  EXPECT_THROW(c.real("world.walls"), hf::ConfigError);
  EXPECT_THROW(c.integer("hopper.angle"), hf::ConfigError);
  EXPECT_THROW(c.vec3("hopper.angle"), hf::ConfigError);
  EXPECT_THROW(c.str("hopper.nope"), hf::ConfigError);
  EXPECT_EQ(c.real("run.threads"), 2.0);  // an integer is also a real
}

TEST(Config, HelpListsEveryKeyWithDefaultAndRange) {
  const std::string h = hf::Config::help_text();
  for (const auto& k : hf::Config::schema()) {
    EXPECT_NE(h.find("  " + k.name + " = "), std::string::npos) << k.name;
    EXPECT_NE(h.find(k.help), std::string::npos) << k.name;
  }
  EXPECT_NE(h.find("hopper.angle = 70\n"), std::string::npos);
  EXPECT_NE(h.find("accepts: a real number in (0, 90)"), std::string::npos);
  EXPECT_NE(h.find("accepts: one of dbvt | sap | brute | grid"), std::string::npos);
  EXPECT_NE(h.find("[contact]"), std::string::npos);
}

}  // namespace
