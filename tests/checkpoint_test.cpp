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
#include <iostream>
#include <iterator>
#include <map>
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

template <class V>
bool same_arrays(const std::map<std::string, std::vector<V>>& a, const std::map<std::string, std::vector<V>>& b) {
  if (a.size() != b.size()) return false;
  for (const auto& [k, v] : a)
    if (!b.count(k) || !same_bits(v, b.at(k))) return false;
  return true;
}

// Every field, every double bit for bit (NaN payloads and signed zeros included).
bool same_checkpoint(const hf::Checkpoint& a, const hf::Checkpoint& b) {
  const hf::Particles &p = a.particles, &q = b.particles;
  return std::memcmp(&a.time, &b.time, sizeof(double)) == 0 && a.step == b.step && a.stage == b.stage &&
         a.config_ini == b.config_ini && p.next_id == q.next_id && same_bits(p.position, q.position) &&
         same_bits(p.velocity, q.velocity) && same_bits(p.angular_velocity, q.angular_velocity) &&
         same_bits(p.force, q.force) && same_bits(p.torque, q.torque) && same_bits(p.radius, q.radius) &&
         same_bits(p.mass, q.mass) && same_bits(p.inv_mass, q.inv_mass) && same_bits(p.inv_inertia, q.inv_inertia) &&
         p.id == q.id && a.history_keys == b.history_keys && same_bits(a.history_values, b.history_values) &&
         a.extra == b.extra && same_arrays(a.real_arrays, b.real_arrays) && same_arrays(a.int_arrays, b.int_arrays) &&
         same_arrays(a.vec3_arrays, b.vec3_arrays);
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
  EXPECT_TRUE(same_checkpoint(a, b));
  EXPECT_EQ(b.particles.next_id, 6u);
  EXPECT_EQ(b.particles.size(), 5u);
  ASSERT_EQ(b.real_arrays.size(), 2u);  // "empty" too, and the NaN payload of "accumulator"
  // A grain added after the restore gets the id the original would have given.
  hf::Particles q = b.particles;
  q.add(hf::Vec3::Zero(), 1.0);
  EXPECT_EQ(q.id.back(), 6u);
}

std::string file_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}
void write_bytes(const std::string& path, const std::string& bytes) {
  std::ofstream(path, std::ios::binary | std::ios::trunc) << bytes;
}

// One bit flipped at every other byte of a checkpoint in turn (a different bit each time; every
// byte takes half a minute on a loaded machine): each read either refuses the file with an IoError
// naming it, or (a bit in space the file does not use) gives back the checkpoint exactly. Never a
// different state, never a hang or a crash.
TEST(Checkpoint, FlippedBitsAreRefusedOrHarmless) {
  TempDir tmp;
  const auto path = (tmp.path / "state.h5").string();
  hf::Checkpoint a = sample_checkpoint();
  a.config_ini = "[hopper]\nangle = 60\n";  // a small file, so that every byte can be tried
  hf::write_checkpoint(path, a);
  const std::string sound = file_bytes(path);
  std::size_t refused = 0, harmless = 0;
  for (std::size_t at = 0; at < sound.size(); at += 2) {
    std::string damaged = sound;
    damaged[at] = static_cast<char>(damaged[at] ^ (1 << (at / 2 % 8)));
    write_bytes(path, damaged);
    try {
      const hf::Checkpoint b = hf::read_checkpoint(path);
      EXPECT_TRUE(same_checkpoint(a, b)) << "a flip at byte " << at << " of " << sound.size() << " was loaded";
      ++harmless;
    } catch (const hf::IoError& e) {
      EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
      ++refused;
    }
  }
  std::cout << sound.size() << " bytes: " << refused << " flips refused, " << harmless << " in unused space\n";
  EXPECT_GT(refused, sound.size() / 4);
}

TEST(Checkpoint, TruncatedCheckpointIsRefused) {
  TempDir tmp;
  const auto path = (tmp.path / "state.h5").string();
  hf::write_checkpoint(path, sample_checkpoint());
  const std::string sound = file_bytes(path);
  for (std::size_t k = 0; k < 16; ++k) {
    write_bytes(path, sound.substr(0, sound.size() * k / 16));
    EXPECT_THROW(hf::read_checkpoint(path), hf::IoError) << "cut to " << k << "/16";
  }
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
  const auto previous = (tmp.path / "state.previous.h5").string();
  EXPECT_EQ(hf::previous_checkpoint_path(path), previous);
  hf::Checkpoint a = sample_checkpoint();
  const double first_time = a.time;
  hf::write_checkpoint(path, a);
  EXPECT_FALSE(fs::exists(previous));
  a.time = 9.5;
  a.step = 1;
  hf::write_checkpoint(path, a);  // replaces, and keeps the replaced one
  EXPECT_EQ(hf::read_checkpoint(path).time, 9.5);
  EXPECT_EQ(hf::read_checkpoint(previous).time, first_time);
  // A write that fails leaves both checkpoints as they were.
  hf::Checkpoint bad = a;
  bad.time = 11;
  bad.real_arrays["a/b"] = {1.0};
  EXPECT_THROW(hf::write_checkpoint(path, bad), hf::IoError);
  EXPECT_EQ(hf::read_checkpoint(path).time, 9.5);
  EXPECT_EQ(hf::read_checkpoint(previous).time, first_time);
  hf::Checkpoint inconsistent = a;
  inconsistent.history_values.pop_back();
  EXPECT_THROW(hf::write_checkpoint(path, inconsistent), hf::IoError);
  std::size_t files = 0;
  for (const auto& e : fs::directory_iterator(tmp.path)) {
    ++files;
    EXPECT_EQ(e.path().string().find(".tmp-"), std::string::npos) << e.path();
  }
  EXPECT_EQ(files, 2u);
  hf::remove_checkpoints(path);
  EXPECT_FALSE(hf::checkpoint_exists(path));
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
