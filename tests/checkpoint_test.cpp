// A checkpoint must give back exactly the state written (bit for bit), and replacing one must
// never leave a half-written file under its name.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include "temp_dir.hpp"
#include <unistd.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <numbers>

#include "contact/tangential_history.hpp"
#include "io/checkpoint.hpp"
#include "io/io_error.hpp"

namespace {
namespace fs = std::filesystem;

template <class T>
bool same_bits(const std::vector<T>& a, const std::vector<T>& b) {
  return a.size() == b.size() && (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0);
}

hf::Checkpoint sample_checkpoint() {
  hf::Checkpoint c;
  hf::Particles& p = c.particles;
  for (int i = 0; i < 6; ++i)
    p.add(hf::Vec3(i / 3.0, -std::sqrt(2.0) * i, 1e-310 * i), 0.7 + i / 7.0, 1.0, hf::Vec3(-0.0, i * 1e300, 1.0 / 9.0),
          hf::Vec3(std::numbers::pi, -i, 0.1));
  for (std::size_t i = 0; i < p.size(); ++i) {
    p.force[i] = hf::Vec3(1.0 / (i + 3), 2, -3);
    p.torque[i] = hf::Vec3(0, 1e-20 * i, -1.0 / 11.0);
  }
  p.permute({5, 3, 1, 0, 2, 4});
  p.compact({1, 1, 0, 1, 1, 1});  // next_id (6) is now above the count (5)
  c.time = 7.0 / 3.0;
  c.step = 123456789012345ULL;
  c.stage = "discharge";
  c.config_ini = "[hopper]\nangle = 60\n# a comment with ünïcode\n" + std::string(100000, 'x');  // > 64 KiB
  c.history_keys = {hf::pair_key(0, 1), hf::pair_key(3, 5), std::numeric_limits<std::uint64_t>::max()};
  c.history_values = {hf::Vec3(1e-9, -2e-9, 0), hf::Vec3(-0.0, 1.0 / 3.0, 5), hf::Vec3(0, 0, 0)};
  c.extra = {{"rng_state", "12345 67890"}, {"grains_passed", "17"}};
  double payload_nan;
  const std::uint64_t bits = 0x7ff8000000abcdefULL;
  std::memcpy(&payload_nan, &bits, sizeof bits);
  c.real_arrays = {{"accumulator", {0.1, payload_nan, -std::numeric_limits<double>::infinity(), 4.9e-324}},
                   {"empty", {}}};
  c.int_arrays = {{"wall_keys", {1, 2, std::numeric_limits<std::uint64_t>::max()}}};
  c.vec3_arrays = {{"wall_shear", {hf::Vec3(1, 2, 3), hf::Vec3(-1e-12, 0, 1)}}};
  return c;
}

TEST(Checkpoint, RoundTripIsBitExact) {
  TempDir tmp;
  const auto path = (tmp.path / "state.h5").string();
  const hf::Checkpoint a = sample_checkpoint();
  hf::write_checkpoint(path, a);
  const hf::Checkpoint b = hf::read_checkpoint(path);
  EXPECT_EQ(std::memcmp(&a.time, &b.time, sizeof(double)), 0);
  EXPECT_EQ(b.step, a.step);
  EXPECT_EQ(b.stage, a.stage);
  EXPECT_EQ(b.config_ini, a.config_ini);
  EXPECT_EQ(b.particles.next_id, 6u);
  EXPECT_EQ(b.particles.next_id, a.particles.next_id);
  EXPECT_EQ(b.particles.size(), 5u);
  EXPECT_TRUE(same_bits(b.particles.position, a.particles.position));
  EXPECT_TRUE(same_bits(b.particles.velocity, a.particles.velocity));
  EXPECT_TRUE(same_bits(b.particles.angular_velocity, a.particles.angular_velocity));
  EXPECT_TRUE(same_bits(b.particles.force, a.particles.force));
  EXPECT_TRUE(same_bits(b.particles.torque, a.particles.torque));
  EXPECT_TRUE(same_bits(b.particles.radius, a.particles.radius));
  EXPECT_TRUE(same_bits(b.particles.mass, a.particles.mass));
  EXPECT_TRUE(same_bits(b.particles.inv_mass, a.particles.inv_mass));
  EXPECT_TRUE(same_bits(b.particles.inv_inertia, a.particles.inv_inertia));
  EXPECT_EQ(b.particles.id, a.particles.id);
  EXPECT_EQ(b.history_keys, a.history_keys);
  EXPECT_TRUE(same_bits(b.history_values, a.history_values));
  EXPECT_EQ(b.extra, a.extra);
  ASSERT_EQ(b.real_arrays.size(), 2u);
  EXPECT_TRUE(same_bits(b.real_arrays.at("accumulator"), a.real_arrays.at("accumulator")));  // NaN payload too
  EXPECT_TRUE(b.real_arrays.at("empty").empty());
  EXPECT_EQ(b.int_arrays, a.int_arrays);
  ASSERT_EQ(b.vec3_arrays.size(), 1u);
  EXPECT_TRUE(same_bits(b.vec3_arrays.at("wall_shear"), a.vec3_arrays.at("wall_shear")));
  // A grain added after the restore gets the id the original would have given.
  hf::Particles q = b.particles;
  q.add(hf::Vec3::Zero(), 1.0);
  EXPECT_EQ(q.id.back(), 6u);
}

TEST(Checkpoint, EmptyStateRoundTrips) {
  TempDir tmp;
  const auto path = (tmp.path / "empty.h5").string();
  hf::Checkpoint a;
  a.stage = "fill";
  hf::write_checkpoint(path, a);
  const auto b = hf::read_checkpoint(path);
  EXPECT_EQ(b.particles.size(), 0u);
  EXPECT_EQ(b.stage, "fill");
  EXPECT_TRUE(b.history_keys.empty());
}

TEST(Checkpoint, ReplacingIsAtomicAndLeavesNoTemporary) {
  TempDir tmp;
  const auto path = (tmp.path / "state.h5").string();
  hf::Checkpoint a = sample_checkpoint();
  hf::write_checkpoint(path, a);
  a.time = 9.5;
  a.step = 1;
  hf::write_checkpoint(path, a);  // replaces
  EXPECT_EQ(hf::read_checkpoint(path).time, 9.5);
  // A write that fails leaves the previous checkpoint as it was.
  hf::Checkpoint bad = a;
  bad.time = 11;
  bad.real_arrays["a/b"] = {1.0};
  EXPECT_THROW(hf::write_checkpoint(path, bad), hf::IoError);
  EXPECT_EQ(hf::read_checkpoint(path).time, 9.5);
  hf::Checkpoint inconsistent = a;
  inconsistent.history_values.pop_back();
  EXPECT_THROW(hf::write_checkpoint(path, inconsistent), hf::IoError);
  std::size_t files = 0;
  for (const auto& e : fs::directory_iterator(tmp.path)) {
    ++files;
    EXPECT_EQ(e.path().string().find(".tmp-"), std::string::npos) << e.path();
  }
  EXPECT_EQ(files, 1u);
}

// A writer SIGKILLed before its rename leaves `state.h5.tmp-PID`; the next checkpoint written
// removes those of processes that have ended, never one of a process still running.
TEST(Checkpoint, TemporariesOfEndedWritersAreRemovedByTheNextCheckpoint) {
  TempDir tmp;
  const auto path = (tmp.path / "state.h5").string();
  const pid_t ended = fork();
  ASSERT_GE(ended, 0);
  if (ended == 0) _exit(0);
  ASSERT_EQ(waitpid(ended, nullptr, 0), ended);
  const std::string of_ended = path + ".tmp-" + std::to_string(ended);
  const std::string of_running = path + ".tmp-" + std::to_string(getppid());  // this test's parent
  const std::string not_a_temporary = path + ".tmp-notes";
  for (const auto& f : {of_ended, of_running, not_a_temporary}) std::ofstream(f) << "left by a kill";
  hf::write_checkpoint(path, sample_checkpoint());
  EXPECT_FALSE(fs::exists(of_ended));
  EXPECT_TRUE(fs::exists(of_running));
  EXPECT_TRUE(fs::exists(not_a_temporary));
}

TEST(Checkpoint, ReadingSomethingElseIsAnErrorNamingTheFile) {
  TempDir tmp;
  const auto text = (tmp.path / "notes.h5").string();
  std::ofstream(text) << "not hdf5";
  try {
    hf::read_checkpoint(text);
    FAIL();
  } catch (const hf::IoError& e) {
    EXPECT_EQ(std::string(e.what()).rfind(text + ": ", 0), 0u) << e.what();
  }
  try {
    hf::read_checkpoint((tmp.path / "missing.h5").string());
    FAIL();
  } catch (const hf::IoError& e) {
    EXPECT_EQ(std::string(e.what()), (tmp.path / "missing.h5").string() + ": no such checkpoint");
  }
}

}  // namespace
