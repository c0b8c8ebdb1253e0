#pragma once
// Two run files hold the same trajectory bit for bit: every frame (time, id, position, velocity,
// angular_velocity, diameter, coordination) and every discharge record (time, grains_passed,
// mass_passed), compared as bytes, so that -0.0 against 0.0 or a NaN's payload would show too.
#include <gtest/gtest.h>

#include <cstring>
#include <string>
#include <vector>

#include "io/run_file.hpp"

template <class T>
::testing::AssertionResult same_bytes(const std::vector<T>& a, const std::vector<T>& b) {
  if (a.size() != b.size())
    return ::testing::AssertionFailure() << "lengths " << a.size() << " and " << b.size();
  if (!a.empty() && std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) != 0)
    return ::testing::AssertionFailure() << "same length " << a.size() << ", different bytes";
  return ::testing::AssertionSuccess();
}

inline void expect_same_run_file(const std::string& a_path, const std::string& b_path) {
  hf::RunFileReader a(a_path), b(b_path);
  const auto fa = a.frames(), fb = b.frames();
  ASSERT_EQ(fa.size(), fb.size()) << a_path << " and " << b_path;
  ASSERT_FALSE(fa.empty()) << a_path << " has no frame";
  for (std::size_t k = 0; k < fa.size(); ++k) {
    const auto x = a.frame(fa[k].index), y = b.frame(fb[k].index);
    ASSERT_EQ(std::memcmp(&x.time, &y.time, sizeof x.time), 0) << "frame " << k << ": t = " << x.time << " and " << y.time;
    ASSERT_TRUE(same_bytes(x.id, y.id)) << "id at t = " << x.time;
    ASSERT_TRUE(same_bytes(x.position, y.position)) << "position at t = " << x.time;
    ASSERT_TRUE(same_bytes(x.velocity, y.velocity)) << "velocity at t = " << x.time;
    ASSERT_TRUE(same_bytes(x.angular_velocity, y.angular_velocity)) << "angular_velocity at t = " << x.time;
    ASSERT_TRUE(same_bytes(x.diameter, y.diameter)) << "diameter at t = " << x.time;
    ASSERT_TRUE(same_bytes(x.coordination, y.coordination)) << "coordination at t = " << x.time;
  }
  const auto da = a.discharge(), db = b.discharge();
  EXPECT_TRUE(same_bytes(da.time, db.time)) << "/discharge/time";
  EXPECT_TRUE(same_bytes(da.grains_passed, db.grains_passed)) << "/discharge/grains_passed";
  EXPECT_TRUE(same_bytes(da.mass_passed, db.mass_passed)) << "/discharge/mass_passed";
}
