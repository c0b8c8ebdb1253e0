// Contract of run.h5 (DESIGN.md "Output contract"): layout, dtypes, shapes, values, refusal to
// overwrite, survival of kill -9, truncation on resume.
#include <gtest/gtest.h>

#include "temp_dir.hpp"
#include <hdf5.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <map>

#include "core/config.hpp"
#include "core/version.hpp"
#include "io/io_error.hpp"
#include "io/run_file.hpp"
#include "io/xdmf.hpp"
#include "run_file.hpp"  // the analysis' reader

namespace {
namespace fs = std::filesystem;

// n grains whose state is a known function of (slot, frame), so any frame can be predicted.
hf::Particles make_grains(std::size_t n) {
  hf::Particles p;
  for (std::size_t i = 0; i < n; ++i) p.add(hf::Vec3(0.1 * i, -0.2 * i, 1.0 / (i + 1)), 0.8 + 0.01 * i);
  return p;
}
void set_state(hf::Particles& p, int frame) {
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double id = p.id[i];
    p.position[i] = hf::Vec3(id / 3.0 + frame, -id / 7.0, frame / 11.0);
    p.velocity[i] = hf::Vec3(frame, id * 1e-3, -1.0 / 3.0);
    p.angular_velocity[i] = hf::Vec3(1e-7 * id, 2.0 / 3.0, -frame);
  }
}
std::vector<std::uint16_t> coordination_of(const hf::Particles& p) {
  std::vector<std::uint16_t> c(p.size());
  for (std::size_t i = 0; i < p.size(); ++i) c[i] = static_cast<std::uint16_t>((p.id[i] * 7) % 13);
  return c;
}
// x rounded to float32 as the writer stores it. The volatile keeps GCC 12 -O3 -march=native from
// folding the round trip away (observed: it returned x unrounded here).
double as_float(double x) {
  volatile float f = static_cast<float>(x);
  return f;
}

// Raw HDF5 view of one dataset: class, element size, dims.
struct Shape {
  H5T_class_t cls;
  std::size_t size;
  H5T_sign_t sign;
  std::vector<hsize_t> dims;
};
Shape shape_of(const std::string& file, const std::string& dataset) {
  const hid_t f = H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  const hid_t d = H5Dopen2(f, dataset.c_str(), H5P_DEFAULT);
  EXPECT_GE(d, 0) << dataset;
  const hid_t t = H5Dget_type(d), s = H5Dget_space(d);
  Shape out{H5Tget_class(t), H5Tget_size(t), H5T_SGN_ERROR, {}};
  if (out.cls == H5T_INTEGER) out.sign = H5Tget_sign(t);
  out.dims.resize(H5Sget_simple_extent_ndims(s));
  H5Sget_simple_extent_dims(s, out.dims.data(), nullptr);
  H5Sclose(s);
  H5Tclose(t);
  H5Dclose(d);
  H5Fclose(f);
  return out;
}

TEST(RunFile, LayoutDtypesAndValuesFollowTheContract) {
  TempDir tmp;
  const std::string path = tmp.file("run.h5");
  hf::Config cfg;
  cfg.set("hopper.angle", "60");
  auto p = make_grains(5);
  {
    hf::RunFileWriter w(path, cfg, p, {{"fill.settled_time", "12.5"}});
    EXPECT_TRUE(fs::exists(path));
    EXPECT_TRUE(fs::exists(tmp.file("run.xdmf")));
    set_state(p, 0);
    w.append_frame(0.0, p, coordination_of(p));
    // Re-order storage and remove a grain: rows must still come out sorted by id.
    p.permute({4, 2, 0, 3, 1});
    p.compact({1, 1, 0, 1, 1});  // drops id 0
    set_state(p, 1);
    w.append_frame(0.25, p, coordination_of(p));
    w.append_discharge(0.0, 0, 0);
    w.append_discharge(0.01, 1, 0.5);
    EXPECT_EQ(w.next_frame_index(), 2u);
  }

  // dtypes and shapes, straight from HDF5.
  auto s = shape_of(path, "/grains/diameter");
  EXPECT_EQ(s.cls, H5T_FLOAT);
  EXPECT_EQ(s.size, 8u);
  EXPECT_EQ(s.dims, (std::vector<hsize_t>{5}));
  s = shape_of(path, "/frames/000001/id");
  EXPECT_EQ(s.cls, H5T_INTEGER);
  EXPECT_EQ(s.size, 4u);
  EXPECT_EQ(s.sign, H5T_SGN_NONE);
  EXPECT_EQ(s.dims, (std::vector<hsize_t>{4}));
  for (const char* name : {"position", "velocity", "angular_velocity"}) {
    s = shape_of(path, std::string("/frames/000001/") + name);
    EXPECT_EQ(s.cls, H5T_FLOAT) << name;
    EXPECT_EQ(s.size, 4u) << name;  // output.precision = float32 by default
    EXPECT_EQ(s.dims, (std::vector<hsize_t>{4, 3})) << name;
  }
  s = shape_of(path, "/frames/000001/coordination");
  EXPECT_EQ(s.cls, H5T_INTEGER);
  EXPECT_EQ(s.size, 2u);
  EXPECT_EQ(s.sign, H5T_SGN_NONE);
  EXPECT_EQ(s.dims, (std::vector<hsize_t>{4}));
  for (const char* name : {"/discharge/time", "/discharge/grains_passed", "/discharge/mass_passed"}) {
    s = shape_of(path, name);
    EXPECT_EQ(s.cls, H5T_FLOAT) << name;
    EXPECT_EQ(s.size, 8u) << name;
    EXPECT_EQ(s.dims, (std::vector<hsize_t>{2})) << name;
  }

  hf::RunFileReader r(path);
  const auto config = r.config();
  for (const auto& [k, v] : cfg.values()) EXPECT_EQ(config.at(k), v) << k;
  EXPECT_EQ(config.at("hopper.angle"), "60");
  EXPECT_EQ(config.at("version"), hf::version());
  EXPECT_EQ(config.at("seed"), "1");
  EXPECT_EQ(config.at("threads"), "2");
  EXPECT_EQ(config.at("fill.settled_time"), "12.5");
  EXPECT_EQ(config.size(), cfg.values().size() + 4);

  const auto d = r.grain_diameters();
  ASSERT_EQ(d.size(), 5u);
  for (std::size_t id = 0; id < 5; ++id) EXPECT_EQ(d[id], 2.0 * (0.5 * (0.8 + 0.01 * id))) << id;

  const auto frames = r.frames();
  ASSERT_EQ(frames.size(), 2u);
  EXPECT_EQ(frames[0].index, 0u);
  EXPECT_EQ(frames[0].time, 0.0);
  EXPECT_EQ(frames[0].grains, 5u);
  EXPECT_EQ(frames[1].index, 1u);
  EXPECT_EQ(frames[1].time, 0.25);
  EXPECT_EQ(frames[1].float_bytes, 4);

  const auto f = r.frame(1);
  EXPECT_EQ(f.id, (std::vector<std::uint32_t>{1, 2, 3, 4}));
  for (std::size_t row = 0; row < 4; ++row) {
    const double id = f.id[row];
    EXPECT_EQ(f.position[row], hf::Vec3(as_float(id / 3.0 + 1), as_float(-id / 7.0), as_float(1 / 11.0)));
    EXPECT_EQ(f.velocity[row], hf::Vec3(1, as_float(id * 1e-3), as_float(-1.0 / 3.0)));
    EXPECT_EQ(f.angular_velocity[row], hf::Vec3(as_float(1e-7 * id), as_float(2.0 / 3.0), -1));
    EXPECT_EQ(f.coordination[row], (f.id[row] * 7) % 13);
    EXPECT_EQ(f.diameter[row], as_float(0.8 + 0.01 * id));
  }
  const auto dis = r.discharge();
  EXPECT_EQ(dis.time, (std::vector<double>{0.0, 0.01}));
  EXPECT_EQ(dis.grains_passed, (std::vector<double>{0, 1}));
  EXPECT_EQ(dis.mass_passed, (std::vector<double>{0, 0.5}));
  EXPECT_THROW(r.frame(2), hf::IoError);
}

// HDF5 checksums what it keeps of the file's structure only at format 1.8: every object header
// is of version 2, and /config's attributes are in it, not in dense storage (a fractal heap).
// The one exception is /frames, a symbol-table group (version-1 header), which is how a killed
// run's frames stay safe (run_file.hpp).
TEST(RunFile, EveryObjectButTheFrameIndexHasAChecksummedHeaderHoldingItsAttributes) {
  TempDir tmp;
  const std::string path = tmp.file("run.h5");
  auto p = make_grains(5);
  {
    hf::RunFileWriter w(path, hf::Config(), p);
    w.append_discharge(0, 0, 0);
    for (int k = 0; k < 2; ++k) w.append_frame(0.1 * k, p, coordination_of(p));
  }
  const hid_t f = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  ASSERT_GE(f, 0);
  std::map<std::string, H5O_info_t> objects;
  auto collect = [](hid_t, const char* name, const H5O_info_t* info, void* out) -> herr_t {
    (*static_cast<std::map<std::string, H5O_info_t>*>(out))[name] = *info;
    return 0;
  };
  ASSERT_GE(H5Ovisit2(f, H5_INDEX_NAME, H5_ITER_INC, collect, &objects, H5O_INFO_ALL), 0);
  H5G_info_t frames{};
  ASSERT_GE(H5Gget_info_by_name(f, "/frames", &frames, H5P_DEFAULT), 0);
  H5Fclose(f);
  EXPECT_EQ(frames.storage_type, H5G_STORAGE_TYPE_SYMBOL_TABLE);
  EXPECT_EQ(objects.size(), 1u + 4 + 4 + 1 + 2 * 7);  // root, 4 groups, /discharge/*, /grains/*, 2 frames
  for (const auto& [name, info] : objects) {
    EXPECT_EQ(info.hdr.version, name == "frames" ? 1u : 2u) << name;
    EXPECT_EQ(info.meta_size.attr.heap_size, 0u) << name << ": attributes in dense storage";
  }
  EXPECT_GT(objects.at("config").num_attrs, 40u);  // every config key
}

TEST(RunFile, Float64FramesAreBitExact) {
  TempDir tmp;
  const std::string path = tmp.file("run.h5");
  hf::Config cfg;
  cfg.set("output.precision", "float64");
  auto p = make_grains(3);
  set_state(p, 2);
  {
    hf::RunFileWriter w(path, cfg, p);
    w.append_frame(1.0 / 3.0, p, coordination_of(p));
  }
  EXPECT_EQ(shape_of(path, "/frames/000000/position").size, 8u);
  hf::RunFileReader r(path);
  const auto f = r.frame(0);
  EXPECT_EQ(f.time, 1.0 / 3.0);
  EXPECT_EQ(f.position, p.position);
  EXPECT_EQ(f.velocity, p.velocity);
  EXPECT_EQ(f.angular_velocity, p.angular_velocity);
  EXPECT_EQ(r.frames()[0].float_bytes, 8);
}

TEST(RunFile, DischargeRecordsSpanningSeveralBlocksAreAllWritten) {
  TempDir tmp;
  const std::string path = tmp.file("run.h5");
  auto p = make_grains(2);
  const int n = 2500;  // > two write blocks of 1024
  {
    hf::RunFileWriter w(path, hf::Config(), p);
    for (int i = 0; i < n; ++i) w.append_discharge(0.01 * i, i, 0.5 * i);
  }
  const auto d = hf::RunFileReader(path).discharge();
  ASSERT_EQ(d.time.size(), std::size_t(n));
  for (int i = 0; i < n; ++i) {
    EXPECT_EQ(d.time[i], 0.01 * i);
    EXPECT_EQ(d.grains_passed[i], i);
    EXPECT_EQ(d.mass_passed[i], 0.5 * i);
  }
}

// What a kill inside the flush that extends the discharge record can leave (see run_file.hpp):
// one dataset longer than the others. Readers cut to the shortest; resume makes them equal.
TEST(RunFile, TornDischargeLengthsAreCutToTheShortest) {
  TempDir tmp;
  const std::string path = tmp.file("run.h5");
  auto p = make_grains(2);
  {
    hf::RunFileWriter w(path, hf::Config(), p);
    for (int i = 0; i < 10; ++i) w.append_discharge(i, i, i);
  }
  {
    const hid_t f = H5Fopen(path.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
    const hid_t d = H5Dopen2(f, "/discharge/mass_passed", H5P_DEFAULT);
    const hsize_t shorter = 7;
    ASSERT_GE(H5Dset_extent(d, &shorter), 0);
    H5Dclose(d);
    H5Fclose(f);
  }
  EXPECT_EQ(hf::RunFileReader(path).discharge().time, (std::vector<double>{0, 1, 2, 3, 4, 5, 6}));
  { auto w = hf::RunFileWriter::reopen_for_resume(path, 100.0); }
  EXPECT_EQ(shape_of(path, "/discharge/time").dims, (std::vector<hsize_t>{7}));
  EXPECT_EQ(shape_of(path, "/discharge/grains_passed").dims, (std::vector<hsize_t>{7}));
}

// A kill can leave the record's extent on disk without the chunk index entry of its newest chunk
// (HDF5 orders neither write): the rows there read as the fill value and were never written.
// Both readers, and a resume, stop where the written chunks end (h5::written_rows).
TEST(RunFile, RecordsPastTheChunksTheIndexHoldsAreNotRead) {
  TempDir tmp;
  const std::string path = tmp.file("run.h5");
  auto p = make_grains(2);
  constexpr hsize_t kWritten = 1024;  // two whole chunks of 512
  {
    hf::RunFileWriter w(path, hf::Config(), p);
    for (hsize_t i = 0; i < kWritten; ++i) w.append_discharge(0.01 * i, i, 0.5 * i);
  }
  {
    const hid_t f = H5Fopen(path.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
    for (const char* name : {"/discharge/time", "/discharge/grains_passed", "/discharge/mass_passed", "/discharge/checksum"}) {
      const hid_t d = H5Dopen2(f, name, H5P_DEFAULT);
      const hsize_t longer = kWritten + 100;  // into a third chunk, which is never written
      ASSERT_GE(H5Dset_extent(d, &longer), 0) << name;
      H5Dclose(d);
    }
    H5Fclose(f);
  }
  const auto d = hf::RunFileReader(path).discharge();
  ASSERT_EQ(d.time.size(), kWritten);
  for (hsize_t i = 0; i < kWritten; ++i) ASSERT_EQ(d.mass_passed[i], 0.5 * i) << i;
  const auto analysed = hf::analysis::RunFile(path).discharge();  // verifies every record's checksum
  EXPECT_EQ(analysed.time.size(), kWritten);
  { auto w = hf::RunFileWriter::reopen_for_resume(path, 1e9); }
  EXPECT_EQ(shape_of(path, "/discharge/checksum").dims, (std::vector<hsize_t>{kWritten}));
}

TEST(RunFile, RefusesToOverwriteAnExistingRunOrXdmf) {
  TempDir tmp;
  const std::string path = tmp.file("run.h5");
  std::ofstream(path) << "earlier output";
  auto p = make_grains(1);
  try {
    hf::RunFileWriter w(path, hf::Config(), p);
    FAIL() << "no error";
  } catch (const hf::IoError& e) {
    EXPECT_EQ(std::string(e.what()), path + ": already exists; not overwritten (choose another output.file)");
  }
  std::ifstream in(path);
  std::string text;
  std::getline(in, text);
  EXPECT_EQ(text, "earlier output");

  const std::string path2 = tmp.file("other.h5");
  std::ofstream(tmp.file("other.xdmf")) << "earlier xdmf";
  EXPECT_THROW(hf::RunFileWriter(path2, hf::Config(), p), hf::IoError);
  EXPECT_FALSE(fs::exists(path2));
  // No temporary left behind either.
  for (const auto& e : fs::directory_iterator(tmp.path))
    EXPECT_EQ(e.path().string().find(".tmp-"), std::string::npos) << e.path();
}

TEST(RunFile, BadFrameInputIsRefused) {
  TempDir tmp;
  auto p = make_grains(3);
  hf::RunFileWriter w(tmp.file("run.h5"), hf::Config(), p);
  EXPECT_THROW(w.append_frame(1.0, p, std::vector<std::uint16_t>(2)), hf::IoError);
  w.append_frame(1.0, p, coordination_of(p));
  EXPECT_THROW(w.append_frame(0.5, p, coordination_of(p)), hf::IoError);  // time went back
  EXPECT_EQ(w.next_frame_index(), 1u);
}

TEST(RunFile, DiametersNeedEveryIdOrAnExplicitList) {
  TempDir tmp;
  auto p = make_grains(3);
  p.compact({1, 0, 1});
  EXPECT_THROW(hf::RunFileWriter(tmp.file("a.h5"), hf::Config(), p), hf::IoError);
  EXPECT_FALSE(fs::exists(tmp.file("a.h5")));
  { hf::RunFileWriter w(tmp.file("b.h5"), hf::Config(), std::vector<double>{1.0, 0.5, 2.0}); }
  EXPECT_EQ(hf::RunFileReader(tmp.file("b.h5")).grain_diameters(), (std::vector<double>{1.0, 0.5, 2.0}));
}

TEST(RunFile, EmptyFrameHasZeroRows) {
  TempDir tmp;
  const std::string path = tmp.file("run.h5");
  auto p = make_grains(2);
  {
    hf::RunFileWriter w(path, hf::Config(), p);
    p.compact({0, 0});
    w.append_frame(3.0, p, {});
  }
  EXPECT_EQ(shape_of(path, "/frames/000000/position").dims, (std::vector<hsize_t>{0, 3}));
  EXPECT_EQ(shape_of(path, "/frames/000000/id").dims, (std::vector<hsize_t>{0}));
  EXPECT_TRUE(hf::RunFileReader(path).frame(0).id.empty());
}

TEST(RunFile, ResumeDropsFramesAndDischargeAfterTheCheckpointAndContinuesNumbering) {
  TempDir tmp;
  const std::string path = tmp.file("run.h5");
  auto p = make_grains(4);
  auto frame_time = [](int k) { return 0.1 * k; };
  auto record_time = [](int i) { return 0.01 * i; };
  {
    hf::RunFileWriter w(path, hf::Config(), p);
    for (int i = 0; i <= 55; ++i) {
      w.append_discharge(record_time(i), i, 2.0 * i);
      if (i % 10 == 0) {
        set_state(p, i / 10);
        w.append_frame(frame_time(i / 10), p, coordination_of(p));
      }
    }
  }
  const double checkpoint = frame_time(3);
  {
    auto w = hf::RunFileWriter::reopen_for_resume(path, checkpoint);
    EXPECT_EQ(w.next_frame_index(), 4u);
    set_state(p, 9);
    w.append_frame(checkpoint + 0.05, p, coordination_of(p));
    w.append_discharge(checkpoint + 0.01, 100, 200);
  }
  hf::RunFileReader r(path);
  const auto frames = r.frames();
  ASSERT_EQ(frames.size(), 5u);
  for (int k = 0; k < 4; ++k) {
    EXPECT_EQ(frames[k].index, std::size_t(k));
    EXPECT_EQ(frames[k].time, frame_time(k));
  }
  EXPECT_EQ(frames[4].index, 4u);
  EXPECT_EQ(frames[4].time, checkpoint + 0.05);
  EXPECT_EQ(r.frame(4).position[0][0], as_float(0 / 3.0 + 9));
  const auto d = r.discharge();
  int kept = 0;
  while (record_time(kept) <= checkpoint) ++kept;
  ASSERT_EQ(d.time.size(), std::size_t(kept + 1));
  for (int i = 0; i < kept; ++i) {
    EXPECT_EQ(d.time[i], record_time(i));
    EXPECT_EQ(d.mass_passed[i], 2.0 * i);
  }
  EXPECT_EQ(d.time[kept], checkpoint + 0.01);
  EXPECT_EQ(d.grains_passed[kept], 100);
  // The XDMF follows the truncated file.
  std::ifstream x(tmp.file("run.xdmf"));
  const std::string xdmf((std::istreambuf_iterator<char>(x)), std::istreambuf_iterator<char>());
  EXPECT_NE(xdmf.find("run.h5:/frames/000004/position"), std::string::npos);
  EXPECT_EQ(xdmf.find("/frames/000005/"), std::string::npos);
  EXPECT_THROW(hf::RunFileWriter::reopen_for_resume(tmp.file("missing.h5"), 1.0), hf::IoError);
}

// A child lowers a frame's link count, flushes it and dies without closing (closed, HDF5 would
// delete the group no link counts any more); returns the count then on disk.
unsigned tear_link_count(const std::string& path, const char* frame) {
  const pid_t child = fork();
  if (child == 0) {
    const hid_t f = H5Fopen(path.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
    const hid_t g = f < 0 ? -1 : H5Gopen2(f, frame, H5P_DEFAULT);
    _exit(g >= 0 && H5Odecr_refcount(g) >= 0 && H5Fflush(f, H5F_SCOPE_GLOBAL) >= 0 ? 0 : 1);
  }
  int status = 0;
  EXPECT_EQ(waitpid(child, &status, 0), child);
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0);
  const hid_t f = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  EXPECT_GE(f, 0);
  H5O_info_t info{};
  EXPECT_GE(H5Oget_info_by_name2(f, frame, &info, H5O_INFO_BASIC, H5P_DEFAULT), 0);
  H5Fclose(f);
  return info.rc;
}

std::vector<double> frame_times(const std::string& path) {
  std::vector<double> t;
  for (const auto& f : hf::RunFileReader(path).frames()) t.push_back(f.time);
  return t;
}

// A resume refused on a damaged record must not have cut anything before it found the damage:
// the frames after the checkpoint, the discharge record and the in-situ rows are what a user
// may still analyse, or resume from an older checkpoint (found by review in session 18: the
// frames went first). Two in-situ groups, the sound one first in the order they are read, so
// that cutting it before reading the other shows.
TEST(RunFile, AResumeRefusedOnADamagedRecordLeavesEveryFrameAndRecordInPlace) {
  auto p = make_grains(3);
  for (const char* missing : {"/discharge/grains_passed", "/probe_b/value"}) {
    TempDir tmp;
    const std::string path = tmp.file("run.h5");
    {
      hf::RunFileWriter w(path, hf::Config(), p);
      for (const char* group : {"/probe_a", "/probe_b"}) w.create_series({group, {}, {}, {{"value", {2}}}});
      for (int i = 0; i <= 50; ++i) {
        w.append_discharge(0.01 * i, i, 2.0 * i);
        const float row[2] = {float(i), -float(i)};
        for (const char* group : {"/probe_a", "/probe_b"}) w.append_series(group, 0.01 * i, {row});
        if (i % 10 == 0) w.append_frame(0.01 * i, p, coordination_of(p));
      }
    }
    {
      const hid_t f = H5Fopen(path.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
      ASSERT_GE(H5Ldelete(f, missing, H5P_DEFAULT), 0) << missing;
      H5Fclose(f);
    }
    const std::vector<double> all_frames{0, 0.1, 0.2, 0.3, 0.4, 0.5};
    ASSERT_EQ(frame_times(path), all_frames);
    EXPECT_THROW(hf::RunFileWriter::reopen_for_resume(path, 0.25), hf::IoError) << missing;
    EXPECT_EQ(frame_times(path), all_frames) << missing;
    for (const char* kept : {"/discharge/time", "/discharge/mass_passed", "/probe_a/time", "/probe_a/value", "/probe_b/time"})
      EXPECT_EQ(shape_of(path, kept).dims.at(0), 51u) << missing << ": " << kept;
  }
}

// The state a kill inside append_frame's second flush left on CI, in a file of the format before
// session 11 (object headers of version 1, which store the count): the newest frame's link on
// disk, its group's link count still 0. Resuming before that frame must delete it; resuming
// after it must keep it, and a later resume before it must still delete it. The file is a fuzz
// seed of that format (fuzz/corpus/README.md), frames at t = 0, 0.01, 0.02.
TEST(RunFile, ResumeDeletesOrKeepsAFrameWhoseLinkCountAKillToreInAFileOfVersion1Headers) {
  TempDir tmp;
  const std::string path = tmp.file("run.h5");
  const fs::path old_format =
      fs::path(HOPPERFLOW_SOURCE_DIR) / "fuzz/corpus/run_file_version_1_headers/tiny_run_frames_sealed_config.h5";
  auto restore = [&] {
    fs::remove(path);
    fs::remove(tmp.file("run.xdmf"));
    fs::copy_file(old_format, path);
  };
  restore();
  ASSERT_EQ(tear_link_count(path, "/frames/000002"), 0u);
  hf::RunFileWriter::reopen_for_resume(path, 0.015).close();
  EXPECT_EQ(frame_times(path), (std::vector<double>{0.0, 0.01}));

  restore();
  ASSERT_EQ(tear_link_count(path, "/frames/000002"), 0u);
  hf::RunFileWriter::reopen_for_resume(path, 0.025).close();
  EXPECT_EQ(frame_times(path), (std::vector<double>{0.0, 0.01, 0.02}));
  hf::RunFileWriter::reopen_for_resume(path, 0.005).close();
  EXPECT_EQ(frame_times(path), (std::vector<double>{0.0}));
}

// Today's frame groups have version-2 headers, which store a count only above 1: the torn state
// above cannot be written, and a frame whose count a kill lowered reads as linked once.
TEST(RunFile, AFrameGroupsLinkCountCannotBeTornToZeroOnDisk) {
  TempDir tmp;
  const std::string path = tmp.file("run.h5");
  auto p = make_grains(4);
  {
    hf::RunFileWriter w(path, hf::Config(), p);
    for (int k = 0; k < 3; ++k) {
      set_state(p, k);
      w.append_frame(0.1 * k, p, coordination_of(p));
    }
  }
  EXPECT_EQ(tear_link_count(path, "/frames/000002"), 1u);
  hf::RunFileWriter::reopen_for_resume(path, 0.15).close();
  EXPECT_EQ(frame_times(path), (std::vector<double>{0.0, 0.1}));
}

// A child writes frames and discharge records as fast as it can and is SIGKILLed at scattered
// points (inside HDF5 calls, between them, during creation). After every kill the file must
// open, hold at least every frame the child had finished, each with exactly the data written,
// and a discharge record of one length whose values are the ones written; and it must resume.
TEST(RunFile, SurvivesKillMinusNineAtAnyPoint) {
  TempDir tmp;
  constexpr std::size_t kGrains = 300;
  // (frames to wait for, extra microseconds before the kill); 0 frames = kill during creation.
  std::vector<std::pair<int, int>> trials = {{0, 0}, {0, 300}, {1, 0},   {2, 150}, {3, 700},
                                             {4, 50}, {5, 1200}, {6, 0}, {8, 400}, {10, 90}};
  // A measurement, not the suite's: HOPPERFLOW_KILL_TRIALS=N adds N kills drawn from seed 1
  // (docs/RELIABILITY.md, "run_file on session 11's format", its kills).
  if (const char* n = std::getenv("HOPPERFLOW_KILL_TRIALS")) {
    std::mt19937 rng(1);
    for (long k = std::stol(n); k > 0; --k)
      trials.push_back({std::uniform_int_distribution<int>(1, 24)(rng), std::uniform_int_distribution<int>(0, 3000)(rng)});
  }
  int survived_creation = 0;
  for (std::size_t trial = 0; trial < trials.size(); ++trial) {
    const std::string path = tmp.file("kill" + std::to_string(trial) + ".h5");
    int fds[2];
    ASSERT_EQ(pipe(fds), 0);
    const pid_t child = fork();
    ASSERT_GE(child, 0);
    if (child == 0) {
      close(fds[0]);
      try {
        auto p = make_grains(kGrains);
        hf::RunFileWriter w(path, hf::Config(), p);
        for (int frame = 0;; ++frame) {
          for (int i = 0; i < 50; ++i) w.append_discharge(frame + 0.02 * i, frame * 50 + i, 0.5 * (frame * 50 + i));
          set_state(p, frame);
          w.append_frame(frame + 1.0, p, coordination_of(p));
          const int done = frame + 1;
          if (write(fds[1], &done, sizeof done) != sizeof done) _exit(3);
        }
      } catch (...) {
        _exit(2);  // never unwind into the test runner in the child
      }
    }
    close(fds[1]);
    const int wait_frames = trials[trial].first;
    int done = 0;
    while (done < wait_frames && read(fds[0], &done, sizeof done) == sizeof done) {
    }
    if (trials[trial].second) usleep(trials[trial].second);
    kill(child, SIGKILL);
    int status = 0;
    waitpid(child, &status, 0);
    close(fds[0]);
    ASSERT_TRUE(WIFSIGNALED(status)) << "trial " << trial;

    if (!fs::exists(path)) {
      EXPECT_EQ(wait_frames, 0) << "trial " << trial;  // only a kill during creation leaves no file
      continue;
    }
    ++survived_creation;
    SCOPED_TRACE("trial " + std::to_string(trial));
    std::vector<hf::RunFileReader::FrameInfo> frames;
    auto expected = make_grains(kGrains);
    {
    hf::RunFileReader r(path);
    frames = r.frames();
    ASSERT_GE(frames.size(), std::size_t(done));
    for (const auto& info : frames) {
      const auto f = r.frame(info.index);
      const int k = static_cast<int>(info.index);
      ASSERT_EQ(f.time, k + 1.0);
      ASSERT_EQ(f.id.size(), kGrains);
      set_state(expected, k);
      for (std::size_t row = 0; row < kGrains; ++row) {
        ASSERT_EQ(f.id[row], row);
        ASSERT_EQ(f.position[row][0], as_float(expected.position[row][0]));
        ASSERT_EQ(f.angular_velocity[row][2], -k);
        ASSERT_EQ(f.coordination[row], (row * 7) % 13);
      }
    }
    const auto d = r.discharge();
    ASSERT_EQ(d.grains_passed.size(), d.time.size());
    // Every frame flushes the records before it: at least 50 per finished frame.
    ASSERT_GE(d.time.size(), 50 * frames.size());
    for (std::size_t i = 0; i < d.time.size(); ++i) {
      ASSERT_EQ(d.grains_passed[i], double(i));
      ASSERT_EQ(d.mass_passed[i], 0.5 * i);
    }
    }  // reader closed: HDF5 refuses a read-write open of a file this process holds read-only
    // And the killed file can be continued.
    auto w = hf::RunFileWriter::reopen_for_resume(path, 1e9);
    EXPECT_EQ(w.next_frame_index(), frames.size());
    set_state(expected, 99);
    w.append_frame(1e9 + 1, expected, coordination_of(expected));
    w.close();
    EXPECT_EQ(hf::RunFileReader(path).frames().size(), frames.size() + 1);
  }
  EXPECT_GE(survived_creation, static_cast<int>(trials.size()) - 2);  // the trials that wait for a frame always find a file
}

}  // namespace
