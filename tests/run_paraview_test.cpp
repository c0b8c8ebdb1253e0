// ParaView opens run.xdmf with its default reader: a frame has the grains alive at its time as
// points with the velocity, angular_velocity, coordination, id and diameter fields and one vertex
// cell per grain, so that the representation ParaView picks by default draws them; and it renders
// to a PNG that shows them (analysis/paraview/render_xdmf_frame.py under pvpython, which reads the
// PNG back and exits non-zero when too few pixels differ from the background). Skipped, with a
// message, only where pvpython or Xvfb is not installed (scripts/test.sh installs both).
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iterator>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "io/run_file.hpp"
#include "read_text_file.hpp"
#include "temp_dir.hpp"
#include "virtual_display.hpp"

namespace hf {
namespace {

namespace fs = std::filesystem;

bool have(const char* tool) { return std::system((std::string("command -v ") + tool + " > /dev/null 2>&1").c_str()) == 0; }

// Debian's pvpython renders through X only: a virtual display when none is set.
bool can_render() { return std::getenv("DISPLAY") || have("Xvfb"); }

// A column of 60 grains falling in a cone, each started with its own downward speed so the
// velocity magnitude, and so the colour, runs along the column. Frames at t = 0, 0.05, 0.1.
struct TinyRun {
  TempDir dir{"paraview"};
  std::size_t grains = 0;               // in frame 1
  double speed_min = 0, speed_max = 0;  // |velocity| over frame 1's grains
  double frame0_speed_min = 0;
  bool ok = false;

  TinyRun() {
    {
      std::ofstream csv(dir.file("grains.csv"));
      csv << std::setprecision(17);
      for (int k = 0; k < 60; ++k) {
        const double a = 2.4 * k;
        csv << 1.2 * std::cos(a) << ',' << 1.2 * std::sin(a) << ',' << 1.0 + 0.5 * k << ",0,0," << -0.1 * k
            << ",0,0,0,0.9\n";
      }
      std::ofstream ini(dir.file("run.ini"));
      ini << "[sample]\nsource = " << dir.file("grains.csv") << "\n[hopper]\noutlet_diameter = 3\nangle = 60\n"
          << "height = 40\n[contact]\nkn = 1e4\nkt = 1e4\n[time]\ndt = 1e-4\nduration = 0.1\n"
          << "[output]\ninterval = 0.05\ncoarse_interval = 0.05\nwindow_start = 0\nwindow_end = 0\n[run]\nthreads = 1\n";
    }
    const std::string run = std::string(HOPPERFLOW_BINARY) + " run '" + dir.file("run.ini") + "' --out '" +
                            dir.file("out") + "' --quiet > /dev/null 2>&1";
    if (std::system(run.c_str()) != 0) return;
    RunFileReader r(dir.file("out/run.h5"));
    if (r.frames().size() < 2) return;
    const auto speeds = [&](std::size_t index) {
      std::vector<double> s;
      for (const auto& v : r.frame(index).velocity) s.push_back(v.norm());
      return s;
    };
    const auto s1 = speeds(1);
    grains = s1.size();
    speed_min = *std::min_element(s1.begin(), s1.end());
    speed_max = *std::max_element(s1.begin(), s1.end());
    const auto s0 = speeds(0);
    frame0_speed_min = *std::min_element(s0.begin(), s0.end());
    ok = grains > 0;
  }
};

const TinyRun& tiny_run() {
  static const auto run = std::make_unique<TinyRun>();
  return *run;
}

struct ScriptResult {
  int rc = -1;
  std::vector<std::string> lines;  // the script's own "render_xdmf_frame: ..." lines
  bool x_refused = false;          // Xvfb turned pvpython away: nothing was rendered
  std::string log;                 // where all its output went
  bool exited_with(int code) const { return WIFEXITED(rc) && WEXITSTATUS(rc) == code; }
  std::string line_starting(const std::string& prefix) const {
    for (const auto& l : lines)
      if (l.rfind("render_xdmf_frame: " + prefix, 0) == 0) return l;
    return "";
  }
};

// Runs the script on frame 1 of the tiny run (of its run.xdmf, or of `xdmf_name` beside it), on
// this process's virtual display when none is set; a run the X server refused is tried again,
// up to three times.
ScriptResult run_script(const std::string& png_name, const std::string& options,
                        const std::string& xdmf_name = "run.xdmf") {
  const TinyRun& t = tiny_run();
  const std::string x = std::getenv("DISPLAY") ? "" : "DISPLAY=" + VirtualDisplay::instance().name() + " ";
  ScriptResult res;
  res.log = t.dir.file(png_name + ".txt");
  const std::string cmd = x + "pvpython '" + std::string(HOPPERFLOW_SOURCE_DIR) +
                          "/analysis/paraview/render_xdmf_frame.py' '" + t.dir.file("out/" + xdmf_name) + "' 1 " +
                          std::to_string(t.grains) + " '" + t.dir.file(png_name) + "' " + options + " > '" +
                          res.log + "' 2>&1";
  for (int attempt = 0; attempt < 3; ++attempt) {
    res.rc = std::system(cmd.c_str());
    res.lines.clear();
    res.x_refused = false;
    std::ifstream log(res.log);
    for (std::string line; std::getline(log, line);) {
      if (line.rfind("render_xdmf_frame:", 0) == 0) res.lines.push_back(line);
      if (line.find("bad X server connection") != std::string::npos) res.x_refused = true;
    }
    if (!res.x_refused) break;
  }
  return res;
}

#define SKIP_WITHOUT_PARAVIEW()                                                                         \
  do {                                                                                                  \
    if (!have("pvpython")) GTEST_SKIP() << "pvpython not installed (Debian package paraview): skipped"; \
    if (!can_render()) GTEST_SKIP() << "no X display and no Xvfb (Debian package xvfb): skipped";       \
    if (!std::getenv("DISPLAY")) {                                                                      \
      ASSERT_TRUE(VirtualDisplay::instance().ok()) << "Xvfb did not start";                             \
    }                                                                                                   \
  } while (0)

TEST(RunParaview, FrameOpensWithItsFieldsAndRendersItsGrainsColouredByVelocityAtItsTime) {
  SKIP_WITHOUT_PARAVIEW();
  const TinyRun& t = tiny_run();
  ASSERT_TRUE(t.ok) << "the tiny run did not produce two frames in " << t.dir.path;
  // The colour range below tells frame 1 from frame 0 only if their speeds differ (by g * 0.05 s).
  ASSERT_GT(t.speed_min - t.frame0_speed_min, 0.1);
  const ScriptResult res = run_script("frame.png", "--color-by velocity");
  ASSERT_FALSE(res.x_refused) << "the X server refused pvpython three times:\n" << read_text_file(res.log);
  std::ostringstream out;
  for (const auto& l : res.lines) out << l << '\n';
  const std::string n = std::to_string(t.grains);
  EXPECT_NE(res.line_starting("checks ok: " + n + " points and " + n + " cells"), "") << out.str() << res.log;
  const std::string ok = res.line_starting("ok: ");
  ASSERT_NE(ok, "") << "no rendered, non-blank PNG:\n" << out.str() << "(full output in " << res.log << ")";
  EXPECT_TRUE(res.exited_with(0)) << out.str();
  EXPECT_TRUE(fs::exists(t.dir.file("frame.png")));
  // The grains are coloured by |velocity| at t = 0.05: ParaView's colour range is frame 1's
  // speed range. Both sides read the same float32 components; 1e-6 relative covers the rounding
  // of the magnitude and the 9 printed digits.
  double lo = 0, hi = 0;
  const auto from = ok.find("coloured by velocity from ");
  ASSERT_NE(from, std::string::npos) << ok;
  ASSERT_EQ(std::sscanf(ok.c_str() + from, "coloured by velocity from %lf to %lf", &lo, &hi), 2) << ok;
  EXPECT_NEAR(lo, t.speed_min, 1e-6 * t.speed_max) << ok;
  EXPECT_NEAR(hi, t.speed_max, 1e-6 * t.speed_max) << ok;
}

// The blank-image check can fail: asked for more grain pixels than a 60-grain column covers
// (about 3 % of the image), the script names the shortfall and exits 1.
TEST(RunParaview, RenderWithTooFewGrainPixelsFails) {
  SKIP_WITHOUT_PARAVIEW();
  const TinyRun& t = tiny_run();
  ASSERT_TRUE(t.ok) << "the tiny run did not produce two frames in " << t.dir.path;
  const ScriptResult res = run_script("sparse.png", "--min-grain-pixels 0.5");
  ASSERT_FALSE(res.x_refused) << "the X server refused pvpython three times:\n" << read_text_file(res.log);
  EXPECT_NE(res.line_starting("checks ok: "), "") << res.log;
  EXPECT_EQ(res.line_starting("ok: "), "") << res.log;
  EXPECT_NE(res.line_starting("PNG " + t.dir.file("sparse.png") + ": only "), "") << res.log;
  EXPECT_TRUE(res.exited_with(1)) << res.log;
}

// What a user sees on opening run.xdmf: the default reader gives grain i the vertex cell {i},
// and the default representation (Surface, which draws vertex cells as points of PointSize
// pixels square) draws every grain. The 60 grains of frame 1 stand 0.5 apart along the column's
// axis, about 8 pixels in the fitted 640-pixel-high image, so their points do not overlap: the
// image has n * PointSize^2 grain pixels when all are drawn. At least half must be (a blank
// render has none), and no more than that (nothing else is drawn).
TEST(RunParaview, DefaultReaderAndRepresentationDrawEveryGrainAsAPoint) {
  SKIP_WITHOUT_PARAVIEW();
  const TinyRun& t = tiny_run();
  ASSERT_TRUE(t.ok) << "the tiny run did not produce two frames in " << t.dir.path;
  const ScriptResult res = run_script("cells.png", "--draw cells");
  ASSERT_FALSE(res.x_refused) << "the X server refused pvpython three times:\n" << read_text_file(res.log);
  const std::string n = std::to_string(t.grains);
  EXPECT_NE(res.line_starting("checks ok: " + n + " points and " + n + " cells"), "") << res.log;
  const std::string ok = res.line_starting("ok: ");
  ASSERT_NE(ok, "") << "no rendered, non-blank PNG (full output in " << res.log << ")";
  EXPECT_TRUE(res.exited_with(0)) << res.log;
  const auto at = ok.find("grains (");
  ASSERT_NE(at, std::string::npos) << ok;
  long pixels = -1;
  ASSERT_EQ(std::sscanf(ok.c_str() + at, "grains (%ld pixels", &pixels), 1) << ok;
  const auto rep = ok.find("drawn as cells (");
  ASSERT_NE(rep, std::string::npos) << ok;
  char representation[32] = {};
  double point_size = 0;
  ASSERT_EQ(std::sscanf(ok.c_str() + rep, "drawn as cells (%31s representation, point size %lf px", representation,
                        &point_size),
            2)
      << ok;
  EXPECT_EQ(std::string(representation), "Surface") << ok;  // ParaView's default for an unstructured grid
  const double all = static_cast<double>(t.grains) * point_size * point_size;
  EXPECT_GE(pixels, 0.5 * all) << ok;
  EXPECT_LE(pixels, all) << ok;
}

// The same check on the frames as written before they had a connectivity list (a Polyvertex
// topology with no DataItem): the default reader gives the points no cells, and the script says
// so and fails, where the representation would have drawn nothing.
TEST(RunParaview, FramesWithoutConnectivityAreRefusedAsCellLess) {
  SKIP_WITHOUT_PARAVIEW();
  const TinyRun& t = tiny_run();
  ASSERT_TRUE(t.ok) << "the tiny run did not produce two frames in " << t.dir.path;
  std::string xdmf;
  {
    std::ifstream in(t.dir.file("out/run.xdmf"));
    xdmf.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  }
  int stripped = 0;
  for (std::size_t at = 0; (at = xdmf.find("<Topology ", at)) != std::string::npos; ++stripped) {
    const std::size_t open_end = xdmf.find('>', at);
    const std::size_t close = xdmf.find("</Topology>", open_end);
    ASSERT_NE(close, std::string::npos);
    xdmf.replace(open_end, close + std::string("</Topology>").size() - open_end, "/>");
    at = open_end;
  }
  ASSERT_GE(stripped, 2);
  ASSERT_EQ(xdmf.find("vertex_index"), std::string::npos);
  std::ofstream(t.dir.file("out/old.xdmf")) << xdmf;
  const ScriptResult res = run_script("old.png", "--draw cells", "old.xdmf");
  ASSERT_FALSE(res.x_refused) << "the X server refused pvpython three times:\n" << read_text_file(res.log);
  const std::string n = std::to_string(t.grains);
  EXPECT_NE(res.line_starting("frame at t = 0.05 has " + n + " points but 0 cells"), "") << res.log;
  EXPECT_EQ(res.line_starting("ok: "), "") << res.log;
  EXPECT_TRUE(res.exited_with(1)) << res.log;
}

}  // namespace
}  // namespace hf
