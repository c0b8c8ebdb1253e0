// The malformed-input contract of the `hopperflow` binary (docs/RELIABILITY.md, "Malformed
// inputs", lists the same table): each bad config, grain CSV, packing, mesh or sweep file ends
// the command with one message naming the file, the key or line, the value and what is
// accepted, a non-zero exit, and every file already in the output folder byte for byte as it was.
// Every case fails in the checks before any simulation.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include "command_output.hpp"
#include "sim/fill_state.hpp"
#include "read_text_file.hpp"
#include "temp_dir.hpp"

namespace {

namespace fs = std::filesystem;

// The other inputs a case leaves good: a run of two free grains, and a sweep of it.
const char* kBaseConfig =
    "[sample]\nsource = {dir}/grains.csv\n[world]\nwalls = none\n[time]\ndt = 1e-4\nduration = 0.01\n"
    "[output]\ninterval = 0.01\ncoarse_interval = 0.01\nwindow_start = 0\nwindow_end = 0\n[run]\nthreads = 1\n";
const char* kGoodGrains = "x,y,z,vx,vy,vz,wx,wy,wz,diameter\n0,0,0,0,0,0,0,0,0,1\n2,0,0,0,0,0,0,0,0,1\n";

// The command each kind of case runs; {file} is the case's file, {dir} its folder.
const std::vector<std::string> kRunConfig = {"run", "{file}", "--out", "{dir}/out", "--quiet"};
const std::vector<std::string> kRunGrains = {"run", "{dir}/base.ini", "--set", "sample.source={file}", "--out",
                                             "{dir}/out", "--quiet"};
const std::vector<std::string> kRunMesh = {"run",   "{dir}/base.ini",     "--set", "sample.source=generate",
                                           "--set", "world.walls=hopper", "--set", "sample.grains=100",
                                           "--set", "hopper.mesh={file}", "--out", "{dir}/out", "--quiet"};
const std::vector<std::string> kSweep = {"sweep", "{file}"};

struct MalformedCase {
  std::string name;                // the test's name
  std::string file;                // written into the case's folder
  std::string content;             // {dir} is replaced
  std::vector<std::string> command;
  std::vector<std::string> message;  // fragments the message must hold ({dir}, {file} replaced)
  int exit_code;
  void (*write)(const std::string& path) = nullptr;  // instead of `content`, for binary formats
};

std::ostream& operator<<(std::ostream& os, const MalformedCase& c) { return os << c.name; }

std::string replaced(std::string s, const std::string& dir, const std::string& file) {
  for (const auto& [from, to] : {std::pair<std::string, std::string>{"{dir}", dir}, {"{file}", file}})
    for (std::size_t at; (at = s.find(from)) != std::string::npos;) s.replace(at, from.size(), to);
  return s;
}

// Bytes no text editor writes: NUL, high bytes, a lone CR, no final newline.
std::string binary_garbage() {
  std::string s;
  unsigned x = 12345;
  for (int k = 0; k < 600; ++k) {
    x = x * 1103515245u + 12345u;
    s.push_back(static_cast<char>(x >> 16));
  }
  return s;
}

// An OBJ cone from radius 1.5 at z = 0 to 4.4 at z = 5, 24 x 4 quads; `skip` leaves out the two
// triangles of quad (ring 2, segment 5): a hole in the wall.
std::string cone_obj(bool skip) {
  std::ostringstream os;
  os.precision(17);
  const int around = 24, rings = 5;
  for (int i = 0; i < rings; ++i)
    for (int k = 0; k < around; ++k) {
      const double z = 5.0 * i / (rings - 1), r = 1.5 + (4.4 - 1.5) * i / (rings - 1);
      const double a = 2 * std::numbers::pi * k / around;
      os << "v " << r * std::cos(a) << ' ' << r * std::sin(a) << ' ' << z << '\n';
    }
  for (int i = 0; i + 1 < rings; ++i)
    for (int k = 0; k < around; ++k) {
      if (skip && i == 2 && k == 5) continue;
      const int a = i * around + k + 1, b = i * around + (k + 1) % around + 1, c = a + around, d = b + around;
      os << "f " << a << ' ' << b << ' ' << d << "\nf " << a << ' ' << d << ' ' << c << '\n';
    }
  return os.str();
}

const std::string kHeader = "x,y,z,vx,vy,vz,wx,wy,wz,diameter\n";

// A packing file (the layout of fill.h5) whose second grain has x = NaN.
void write_packing_with_a_nan(const std::string& path) {
  hf::Particles p;
  p.add(hf::Vec3(0, 0, 0), 1.0);
  p.add(hf::Vec3(std::numeric_limits<double>::quiet_NaN(), 0, 0), 1.0);
  hf::write_packing(path, p, {}, 1.0);
}

// Expected exit codes: 2 for bad input everywhere (run --help and sweep --help say so).
const std::vector<MalformedCase> kCases = {
    // Configs.
    {"ConfigEmpty", "c.ini", "", kRunConfig, {"config: {file}: the file is empty", "accepted: an INI file"}, 2},
    {"ConfigBinaryGarbage", "c.ini", binary_garbage(), kRunConfig,
     {"config: {file}: line 1: '\\xdc\\x04e\\xaa", "' is neither [section] nor key = value; accepted: an INI file"}, 2},
    {"ConfigLineWithoutEquals", "c.ini", "[time]\ndt\n", kRunConfig,
     {"config: {file}: line 2: 'dt' is neither [section] nor key = value"}, 2},
    {"ConfigKeyOutsideASection", "c.ini", "dt = 1e-4\n", kRunConfig, {"config: dt = '1e-4': unknown key", "time.dt"}, 2},
    {"ConfigTypoInAKey", "c.ini", "[contact]\nfricton = 0.4\n", kRunConfig,
     {"contact.fricton = '0.4': unknown key (in {file})", "closest known key: contact.friction"}, 2},
    {"ConfigDuplicateKey", "c.ini", "[time]\ndt = 1e-4\ndt = 2e-4\n", kRunConfig,
     {"time.dt = '2e-4': key given twice (in {file})"}, 2},
    {"ConfigTextForAReal", "c.ini", "[contact]\nkn = soft\n", kRunConfig,
     {"contact.kn = 'soft': a real number in (0, inf) (in {file})"}, 2},
    {"ConfigRealForAnInteger", "c.ini", "[sample]\ngrains = 12.5\n", kRunConfig,
     {"sample.grains = '12.5': an integer in [1, 20000000]"}, 2},
    {"ConfigIntegerBeyondInt64", "c.ini", "[sample]\nseed = 99999999999999999999\n", kRunConfig,
     {"sample.seed = '99999999999999999999': an integer in [0, 9223372036854775807]"}, 2},
    {"ConfigUnknownChoice", "c.ini", "[broadphase]\nstrategy = octree\n", kRunConfig,
     {"broadphase.strategy = 'octree': one of dbvt | sap | brute | grid"}, 2},
    {"ConfigNaN", "c.ini", "[time]\ndt = nan\n", kRunConfig, {"time.dt = 'nan': a real number in (0, inf)"}, 2},
    {"ConfigInf", "c.ini", "[contact]\nkn = inf\n", kRunConfig, {"contact.kn = 'inf': a real number in (0, inf)"}, 2},
    {"ConfigHugeNumber", "c.ini", "[hopper]\nheight = 1e400\n", kRunConfig,
     {"hopper.height = '1e400': a real number in (0, inf)"}, 2},
    {"ConfigNegativeDuration", "c.ini", "[time]\nduration = -1\n", kRunConfig,
     {"time.duration = '-1': a real number in [0, inf)"}, 2},
    {"ConfigAngleAtItsOpenBound", "c.ini", "[hopper]\nangle = 90\n", kRunConfig,
     {"hopper.angle = '90': a real number in (0, 90)"}, 2},
    {"ConfigVectorOfTwo", "c.ini", "[world]\ngravity = 0 -10\n", kRunConfig,
     {"world.gravity = '0 -10': three numbers"}, 2},
    {"ConfigBoxInsideOut", "c.ini", "[world]\nwalls = box\nbox = 0 0 0 -1 1 1\n", kRunConfig,
     {"world.box = '0 0 0 -1 1 1': six numbers xmin ymin zmin xmax ymax zmax with each min < max"}, 2},
    {"ConfigWindowEndsBeforeItStarts", "c.ini", "[output]\nwindow_start = 3\nwindow_end = 2\n", kRunConfig,
     {"output.window_start = '3': must be <= output.window_end = '2'"}, 2},
    {"ConfigWatchdogFractionZero", "c.ini", "[watchdog]\nmax_overlap_fraction = 0\n", kRunConfig,
     {"watchdog.max_overlap_fraction = '0': a real number in (0, 2]"}, 2},
    {"ConfigMissingFile", "c.ini", "", {"run", "{dir}/no_such.ini", "--out", "{dir}/out", "--quiet"},
     {"config: cannot read config file '{dir}/no_such.ini'"}, 2},
    // Grain CSVs (sample.source).
    {"GrainsEmptyFile", "g.csv", "", kRunGrains, {"sample.source = '{file}': no grains in it"}, 2},
    {"GrainsHeaderOnly", "g.csv", kHeader, kRunGrains, {"sample.source = '{file}': no grains in it"}, 2},
    {"GrainsMissingColumn", "g.csv", kHeader + "0,0,0,0,0,0,0,0,1\n", kRunGrains,
     {"grain CSV {file}:2: only 9 fields, expected 10 fields x,y,z,vx,vy,vz,wx,wy,wz,diameter"}, 2},
    {"GrainsExtraColumn", "g.csv", kHeader + "0,0,0,0,0,0,0,0,0,1,7\n", kRunGrains,
     {"grain CSV {file}:2: more than 10 fields"}, 2},
    {"GrainsTextForANumber", "g.csv", kHeader + "0,0,0,fast,0,0,0,0,0,1\n", kRunGrains,
     {"grain CSV {file}:2: field 4 (vx) = 'fast': not a finite number"}, 2},
    {"GrainsNaN", "g.csv", kHeader + "0,0,0,0,0,0,0,0,0,1\nnan,0,0,0,0,0,0,0,0,1\n", kRunGrains,
     {"grain CSV {file}:3: field 1 (x) = 'nan': not a finite number"}, 2},
    {"GrainsInf", "g.csv", kHeader + "0,0,0,0,0,-inf,0,0,0,1\n", kRunGrains,
     {"grain CSV {file}:2: field 6 (vz) = '-inf': not a finite number"}, 2},
    {"GrainsHugeNumber", "g.csv", kHeader + "0,0,0,0,0,0,0,0,0,1e400\n", kRunGrains,
     {"grain CSV {file}:2: field 10 (diameter) = '1e400': not a finite number"}, 2},
    {"GrainsNegativeDiameter", "g.csv", kHeader + "0,0,0,0,0,0,0,0,0,-1\n", kRunGrains,
     {"grain CSV {file}:2: field 10 (diameter) = '-1': must be > 0"}, 2},
    {"GrainsBinaryGarbage", "g.csv", "\n" + binary_garbage(), kRunGrains, {"grain CSV {file}:3: only 2 fields, expected 10 fields"}, 2},
    {"GrainsOverlappingByMoreThanARadius", "g.csv",
     kHeader + "0,0,0,0,0,0,0,0,0,1\n5,0,0,0,0,0,0,0,0,1\n0.4,0,0,0,0,0,0,0,0,1\n", kRunGrains,
     {"sample.source = '{file}': the grains of lines 2 and 4 (centres (0, 0, 0) and (0.4, 0, 0), diameters 1 and 1) "
      "overlap by 1.2 of the smaller radius",
      "accepted: overlaps up to watchdog.max_overlap_fraction = 1 of the smaller radius"},
     2},
    {"GrainsSharingACentre", "g.csv", kHeader + "1,2,3,0,0,0,0,0,0,1\n1,2,3,0,0,0,0,0,0,0.5\n", kRunGrains,
     {"sample.source = '{file}': the grains of lines 2 and 3 have one centre (1, 2, 3); accepted: grains with "
      "distinct centres"},
     2},
    {"PackingNotHdf5", "p.h5", "x,y,z\n", kRunGrains,
     {"config: sample.source = '{file}': {file}: opening: unable to open file (file signature not found); accepted: a packing file (*.h5 with "
      "/grains/diameter, position, velocity, angular_velocity, as fill.h5) or a grain CSV"},
     2},
    {"PackingNaNPosition", "p.h5", "", kRunGrains,
     {"config: sample.source = '{file}': {file}: /grains/position[1] = (nan, 0, 0) is not finite"}, 2,
     &write_packing_with_a_nan},
    // Hopper meshes (hopper.mesh).
    {"MeshEmptyObj", "m.obj", "", kRunMesh, {"hopper.mesh = '{file}': mesh '{file}': no triangles"}, 2},
    {"MeshVerticesOnly", "m.obj", "v 0 0 0\nv 1 0 0\nv 0 1 1\n", kRunMesh, {"mesh '{file}': no triangles"}, 2},
    {"MeshFaceIndexBeyondTheVertices", "m.obj", "v 0 0 0\nv 1 0 0\nv 0 1 1\nf 1 2 9\n", kRunMesh,
     {"mesh '{file}': line 4: face index 9 outside 1..3"}, 2},
    {"MeshNaNVertex", "m.obj", "v 0 0 0\nv nan 0 0\nv 0 1 1\nf 1 2 3\n", kRunMesh,
     {"mesh '{file}': line 2: bad vertex 'v nan 0 0' (accepted: v x y z, three finite numbers)"}, 2},
    {"MeshHugeVertex", "m.obj", "v 0 0 0\nv 1e400 0 0\nv 0 1 1\nf 1 2 3\n", kRunMesh,
     {"mesh '{file}': line 2: bad vertex 'v 1e400 0 0' (accepted: v x y z, three finite numbers)"}, 2},
    {"MeshZeroAreaTriangle", "m.obj", "v 0 0 0\nv 1 0 0\nv 2 0 0\nf 1 2 3\n", kRunMesh,
     {"mesh '{file}': a triangle has zero area"}, 2},
    {"MeshOutletAboveZero", "m.obj", "v 1 0 1\nv 0 1 1\nv 2 2 3\nf 1 2 3\n", kRunMesh,
     {"mesh '{file}': its outlet (lowest z) must be at z = 0"}, 2},
    {"MeshHoleInTheWall", "m.obj", cone_obj(true), kRunMesh,
     {"mesh '{file}': open edge from (", "is on neither the outlet rim (z = 0) nor the inlet rim (z = 5), a hole in the "
      "wall (4 such edges); accepted: a surface open only at its outlet and inlet"},
     2},
    {"MeshBinaryGarbageStl", "m.stl", binary_garbage(), kRunMesh,
     {"mesh '{file}': neither binary STL (size 84 + 50 n) nor ASCII STL"}, 2},
    {"MeshTruncatedBinaryStl", "m.stl", std::string(80, ' ') + std::string("\x02\0\0\0", 4) + std::string(50, '\0'),
     kRunMesh, {"mesh '{file}': neither binary STL (size 84 + 50 n) nor ASCII STL"}, 2},
    {"MeshUnknownExtension", "m.ply", "ply\n", kRunMesh, {"mesh '{file}': unknown extension '.ply'"}, 2},
    // Sweep files.
    {"SweepEmpty", "s.ini", "", kSweep, {"sweep file '{file}': sweep.base is missing"}, 2},
    {"SweepBinaryGarbage", "s.ini", binary_garbage(), kSweep,
     {"sweep file '{file}': line 1: '\\xdc\\x04e\\xaa", "' is neither [section] nor key = value; accepted: a [sweep] section"},
     2},
    {"SweepDuplicateKey", "s.ini", "[sweep]\nbase = base.ini\nkey = time.dt\nvalues = 1e-4\nvalues = 2e-4\nout = {dir}/out\n",
     kSweep, {"sweep file '{file}': sweep.values given twice"}, 2},
    {"SweepDuplicateValue", "s.ini", "[sweep]\nbase = base.ini\nkey = time.dt\nvalues = 1e-4 2e-4 1e-4\nout = {dir}/out\n",
     kSweep, {"sweep file '{file}': sweep.values = '1e-4 2e-4 1e-4': 1e-4 is listed twice"}, 2},
    {"SweepKeyNotInTheSchema", "s.ini", "[sweep]\nbase = base.ini\nkey = time.step\nvalues = 1 2\nout = {dir}/out\n",
     kSweep, {"sweep file '{file}': sweep.key = 'time.step' is not a config key"}, 2},
    {"SweepValueOfTheWrongType", "s.ini", "[sweep]\nbase = base.ini\nkey = time.dt\nvalues = 1e-4 small\nout = {dir}/out\n",
     kSweep, {"sweep point time.dt = small", "time.dt = 'small': a real number in (0, inf)"}, 2},
    {"SweepHugeValue", "s.ini", "[sweep]\nbase = base.ini\nkey = contact.kn\nvalues = 1e4 1e400\nout = {dir}/out\n",
     kSweep, {"sweep point contact.kn = 1e400", "contact.kn = '1e400': a real number in (0, inf)"}, 2},
};

class MalformedInput : public ::testing::TestWithParam<MalformedCase> {};

TEST_P(MalformedInput, OneClearMessageANonZeroExitAndEarlierOutputUntouched) {
  const MalformedCase& c = GetParam();
  TempDir dir("malformed");
  const std::string d = dir.path.string(), file = dir.file(c.file);
  std::ofstream(dir.path / "base.ini") << replaced(kBaseConfig, d, file);
  std::ofstream(dir.path / "grains.csv") << kGoodGrains;
  if (c.write)
    c.write(file);
  else
    std::ofstream(file, std::ios::binary) << replaced(c.content, d, file);
  // An earlier run's files in the output folder.
  fs::create_directories(dir.path / "out");
  const std::string earlier_log = "earlier log\n", earlier_result = binary_garbage();
  std::ofstream(dir.path / "out" / "run.log") << earlier_log;
  std::ofstream(dir.path / "out" / "earlier.h5", std::ios::binary) << earlier_result;

  std::vector<std::string> args;
  for (const auto& a : c.command) args.push_back(replaced(a, d, file));
  const CommandOutput r = command_output(hopperflow_command(args));
  EXPECT_EQ(r.code, c.exit_code) << r.out;
  for (const auto& part : c.message) {
    const std::string expected = replaced(part, d, file);
    EXPECT_NE(r.out.find(expected), std::string::npos) << "'" << expected << "' in: " << r.out;
  }
  // One message: one line, not a cascade.
  EXPECT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 1) << r.out;
  EXPECT_EQ(read_text_file(dir.path / "out" / "run.log"), earlier_log);
  EXPECT_EQ(read_text_file(dir.path / "out" / "earlier.h5"), earlier_result);
  std::vector<std::string> left;
  for (const auto& e : fs::directory_iterator(dir.path / "out")) left.push_back(e.path().filename().string());
  std::sort(left.begin(), left.end());
  EXPECT_EQ(left, (std::vector<std::string>{"earlier.h5", "run.log"}));
}

INSTANTIATE_TEST_SUITE_P(Table, MalformedInput, ::testing::ValuesIn(kCases),
                         [](const ::testing::TestParamInfo<MalformedCase>& row) { return row.param.name; });

// The hole check is a check of holes: the same cone without the missing quad is a hopper.
TEST(MalformedInputControl, TheIntactConeOfTheHoleCaseIsAccepted) {
  TempDir dir("malformed_control");
  const std::string d = dir.path.string(), mesh = dir.file("m.obj");
  std::ofstream(dir.path / "base.ini") << replaced(kBaseConfig, d, mesh);
  std::ofstream(mesh) << cone_obj(false);
  std::vector<std::string> args;
  for (const auto& a : kRunMesh) args.push_back(replaced(a, d, mesh));
  args.push_back("--set");
  args.push_back("fill.max_time=1e-3");  // only to get past the checks: the fill then gives up
  const CommandOutput r = command_output(hopperflow_command(args));
  EXPECT_EQ(r.out.find("mesh '"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("fill.max_time"), std::string::npos) << r.out;
}

}  // namespace
