#pragma once
// A study without running anything: two series files over a small base config, and points whose
// analysis.h5 and summary.json are synthetic, their period T = c k_n^a H^b exactly (c = 2,
// a = -0.5, b = 0.25) where they are periodic, so that the study step's fit has a known answer.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "analysis_output.hpp"

constexpr double kStudyC = 2, kStudyA = -0.5, kStudyB = 0.25;

inline double study_period(double kn, double h) { return kStudyC * std::pow(kn, kStudyA) * std::pow(h, kStudyB); }

// base.ini (a 300-grain cone, H = 9, k_n = 1e4), stiffness.ini (contact.kn = 1e4 2e4 4e4) and
// height.ini (hopper.height = 7 9 11), outputs under dir/out_*, and study.ini listing both.
inline std::filesystem::path write_small_study(const std::filesystem::path& dir) {
  std::ofstream(dir / "base.ini") << "[sample]\ngrains = 300\ndistribution = uniform\ncov_diameter = 0.3\nseed = 3\n"
                                  << "[hopper]\noutlet_diameter = 3\nangle = 60\nheight = 9\nremoval_depth = 2\n"
                                  << "[contact]\nkn = 1e4\nkt = 1e4\ndamping_ratio = 0.3\n"
                                  << "[time]\ndt = 1e-4\nduration = 2\n[run]\nthreads = 1\n";
  std::ofstream(dir / "stiffness.ini") << "[sweep]\nbase = base.ini\nkey = contact.kn\nvalues = 1e4 2e4 4e4\nout = "
                                       << (dir / "out_stiffness").string() << "\n";
  std::ofstream(dir / "height.ini") << "[sweep]\nbase = base.ini\nkey = hopper.height\nvalues = 7 9 11\nout = "
                                    << (dir / "out_height").string() << "\n";
  std::ofstream(dir / "study.ini") << "[study]\nseries = stiffness.ini height.ini\nout = " << (dir / "out_study").string()
                                   << "\n";
  return dir / "study.ini";
}

// The finished point of a series at `dir`: a synthetic analysis.h5 and summary.json.
inline void write_study_point(const std::filesystem::path& dir, double kn, double h, const std::string& status) {
  std::filesystem::create_directories(dir);
  hf::analysis::AnalysisResult r;
  const double t = status == "periodic" ? study_period(kn, h) : NAN;
  r.summary["period_velocity"] = t;
  r.summary["peak_lag_velocity"] = status == "periodic" ? t : 0.3;
  r.summary["max_autocorrelation_velocity"] = status == "periodic" ? 0.6 : 0.15;
  r.summary["band_velocity"] = 0.1;
  r.summary_text["period_velocity_status"] = status;
  std::ostringstream k, hh;
  k << kn;
  hh << h;
  r.run_config["contact.kn"] = k.str();
  r.run_config["hopper.height"] = hh.str();
  hf::analysis::write_analysis_h5(r, (dir / "analysis.h5").string());
  hf::analysis::write_summary_json(r, (dir / "summary.json").string());
}

// Every point of write_small_study finished; the height series' 11 aperiodic.
inline void write_small_study_points(const std::filesystem::path& dir) {
  for (const auto& [value, kn] : {std::pair{"1e4", 1e4}, {"2e4", 2e4}, {"4e4", 4e4}})
    write_study_point(dir / "out_stiffness" / (std::string("contact.kn=") + value), kn, 9, "periodic");
  write_study_point(dir / "out_height" / "hopper.height=7", 1e4, 7, "periodic");
  write_study_point(dir / "out_height" / "hopper.height=9", 1e4, 9, "periodic");
  write_study_point(dir / "out_height" / "hopper.height=11", 1e4, 11, "not_significant");
}
