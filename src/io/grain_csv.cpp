#include "io/grain_csv.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <numeric>

#include "io/io_error.hpp"

namespace hf {
namespace {

constexpr const char* kFields[10] = {"x", "y", "z", "vx", "vy", "vz", "wx", "wy", "wz", "diameter"};

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r')) s.remove_suffix(1);
  return s;
}

bool parse_number(std::string_view s, double& out) {
  if (!s.empty() && s.front() == '+') s.remove_prefix(1);
  if (s.empty()) return false;
  const auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), out);
  return ec == std::errc() && ptr == s.data() + s.size() && std::isfinite(out);
}

}  // namespace

Particles read_grain_csv(const std::string& path, double density, std::vector<std::size_t>* line_of_grain) {
  std::ifstream in(path);
  if (!in) throw IoError("grain CSV " + path + ": cannot open for reading");
  if (line_of_grain) line_of_grain->clear();
  Particles p;
  std::string line;
  std::size_t line_no = 0;
  bool seen_record = false;
  while (std::getline(in, line)) {
    ++line_no;
    const std::string_view l = trim(line);
    if (l.empty() || l.front() == '#') continue;
    std::string_view fields[10];
    std::size_t n = 0, start = 0;
    bool too_many = false;
    while (true) {
      const auto comma = l.find(',', start);
      const auto f = trim(l.substr(start, comma == std::string_view::npos ? std::string_view::npos : comma - start));
      if (n == 10) {
        too_many = true;
        break;
      }
      fields[n++] = f;
      if (comma == std::string_view::npos) break;
      start = comma + 1;
    }
    double v[10];
    if (!seen_record && !parse_number(fields[0], v[0])) {
      seen_record = true;  // a header line: only the first line may be one
      continue;
    }
    seen_record = true;
    const std::string where = "grain CSV " + path + ":" + std::to_string(line_no) + ": ";
    if (too_many || n != 10)
      throw IoError(where + (too_many ? "more than" : "only " + std::to_string(n) + " fields, expected") +
                    " 10 fields x,y,z,vx,vy,vz,wx,wy,wz,diameter");
    for (std::size_t i = 0; i < 10; ++i)
      if (!parse_number(fields[i], v[i]))
        throw IoError(where + "field " + std::to_string(i + 1) + " (" + kFields[i] + ") = '" + std::string(fields[i]) +
                      "': not a finite number");
    if (!(v[9] > 0))
      throw IoError(where + "field 10 (diameter) = '" + std::string(fields[9]) + "': must be > 0");
    // Grains keep the radius: a diameter whose half rounds to 0 would be a grain of no size, and
    // write_grain_csv would write it back as 0, which this reader refuses.
    if (!(v[9] / 2 > 0))
      throw IoError(where + "field 10 (diameter) = '" + std::string(fields[9]) +
                    "': its radius (half of it) rounds to 0; accepted: at least 1e-323");
    p.add(Vec3(v[0], v[1], v[2]), v[9], density, Vec3(v[3], v[4], v[5]), Vec3(v[6], v[7], v[8]));
    if (line_of_grain) line_of_grain->push_back(line_no);
  }
  if (in.bad()) throw IoError("grain CSV " + path + ": read error after line " + std::to_string(line_no));
  return p;
}

void write_grain_csv(const std::string& path, const Particles& g, bool overwrite) {
  if (!overwrite && std::filesystem::exists(path))
    throw IoError("grain CSV " + path + ": already exists, not overwritten");
  std::vector<std::size_t> order(g.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return g.id[a] < g.id[b]; });
  std::FILE* f = std::fopen(path.c_str(), "w");
  if (!f) throw IoError("grain CSV " + path + ": cannot open for writing");
  std::fputs("x,y,z,vx,vy,vz,wx,wy,wz,diameter\n", f);
  for (std::size_t i : order) {
    const Vec3 &x = g.position[i], &v = g.velocity[i], &w = g.angular_velocity[i];
    // %.17g round-trips every double exactly.
    std::fprintf(f, "%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g\n", x[0], x[1], x[2], v[0], v[1], v[2],
                 w[0], w[1], w[2], 2.0 * g.radius[i]);
  }
  const bool ok = !std::ferror(f);
  if (std::fclose(f) != 0 || !ok) throw IoError("grain CSV " + path + ": write error");
}

}  // namespace hf
