// run.xdmf must describe run.h5 exactly: every non-empty frame a Polyvertex grid whose
// DataItems name datasets that exist, with the dims and number types HDF5 reports.
#include <gtest/gtest.h>

#include "temp_dir.hpp"
#include <hdf5.h>
#include <unistd.h>

#include <boost/property_tree/ptree.hpp>
#include <boost/property_tree/xml_parser.hpp>
#include <filesystem>
#include <sstream>

#include "core/config.hpp"
#include "io/run_file.hpp"
#include "io/xdmf.hpp"

namespace {
namespace fs = std::filesystem;
namespace pt = boost::property_tree;

struct H5Info {
  std::vector<hsize_t> dims;
  H5T_class_t cls;
  std::size_t size;
};
H5Info h5_info(const std::string& file, const std::string& dataset) {
  const hid_t f = H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  const hid_t d = H5Dopen2(f, dataset.c_str(), H5P_DEFAULT);
  EXPECT_GE(d, 0) << dataset;
  const hid_t s = H5Dget_space(d), t = H5Dget_type(d);
  H5Info info{std::vector<hsize_t>(H5Sget_simple_extent_ndims(s)), H5Tget_class(t), H5Tget_size(t)};
  H5Sget_simple_extent_dims(s, info.dims.data(), nullptr);
  H5Tclose(t);
  H5Sclose(s);
  H5Dclose(d);
  H5Fclose(f);
  return info;
}

std::string dims_text(const std::vector<hsize_t>& dims) {
  std::ostringstream os;
  for (std::size_t i = 0; i < dims.size(); ++i) os << (i ? " " : "") << dims[i];
  return os.str();
}

std::string trimmed(std::string s) {
  s.erase(0, s.find_first_not_of(" \n\t"));
  s.erase(s.find_last_not_of(" \n\t") + 1);
  return s;
}

// Checks one DataItem against the dataset it names; returns the dataset path.
std::string check_item(const pt::ptree& item, const fs::path& dir, const std::string& h5_name) {
  const std::string ref = trimmed(item.data());
  const auto colon = ref.find(':');
  EXPECT_EQ(ref.substr(0, colon), h5_name);  // relative: the pair can be moved together
  const std::string dataset = ref.substr(colon + 1);
  const H5Info info = h5_info((dir / h5_name).string(), dataset);
  EXPECT_EQ(item.get<std::string>("<xmlattr>.Format"), "HDF");
  EXPECT_EQ(item.get<std::string>("<xmlattr>.Dimensions"), dims_text(info.dims)) << dataset;
  EXPECT_EQ(item.get<std::size_t>("<xmlattr>.Precision"), info.size) << dataset;
  EXPECT_EQ(item.get<std::string>("<xmlattr>.NumberType"), info.cls == H5T_FLOAT ? "Float" : "UInt") << dataset;
  return dataset;
}

void check_xdmf_matches(const fs::path& dir, const std::vector<double>& nonempty_times) {
  pt::ptree tree;
  pt::read_xml((dir / "run.xdmf").string(), tree);
  const auto& collection = tree.get_child("Xdmf.Domain.Grid");
  EXPECT_EQ(collection.get<std::string>("<xmlattr>.GridType"), "Collection");
  EXPECT_EQ(collection.get<std::string>("<xmlattr>.CollectionType"), "Temporal");
  std::vector<double> times;
  for (const auto& [tag, grid] : collection) {
    if (tag != "Grid") continue;
    times.push_back(grid.get<double>("Time.<xmlattr>.Value"));
    const std::string group = "/frames/" + grid.get<std::string>("<xmlattr>.Name").substr(6);  // "frame_NNNNNN"
    const auto& topo = grid.get_child("Topology");
    EXPECT_EQ(topo.get<std::string>("<xmlattr>.TopologyType"), "Polyvertex");
    const std::size_t n = h5_info((dir / "run.h5").string(), group + "/id").dims.at(0);
    EXPECT_EQ(topo.get<std::size_t>("<xmlattr>.NumberOfElements"), n);
    EXPECT_EQ(grid.get<std::string>("Geometry.<xmlattr>.GeometryType"), "XYZ");
    EXPECT_EQ(check_item(grid.get_child("Geometry.DataItem"), dir, "run.h5"), group + "/position");
    std::map<std::string, std::string> kinds;
    for (const auto& [atag, attr] : grid) {
      if (atag != "Attribute") continue;
      const std::string name = attr.get<std::string>("<xmlattr>.Name");
      kinds[name] = attr.get<std::string>("<xmlattr>.AttributeType");
      EXPECT_EQ(attr.get<std::string>("<xmlattr>.Center"), "Node");
      EXPECT_EQ(check_item(attr.get_child("DataItem"), dir, "run.h5"), group + "/" + name);
    }
    EXPECT_EQ(kinds, (std::map<std::string, std::string>{{"velocity", "Vector"},
                                                         {"angular_velocity", "Vector"},
                                                         {"coordination", "Scalar"},
                                                         {"id", "Scalar"},
                                                         {"diameter", "Scalar"}}));
  }
  EXPECT_EQ(times, nonempty_times);
}

TEST(Xdmf, DescribesEveryNonEmptyFrameOfTheRunFile) {
  for (const char* precision : {"float32", "float64"}) {
    SCOPED_TRACE(precision);
    TempDir tmp;
    hf::Config cfg;
    cfg.set("output.precision", precision);
    hf::Particles p;
    for (int i = 0; i < 7; ++i) p.add(hf::Vec3(i, 0, 0), 1.0);
    hf::RunFileWriter w((tmp.path / "run.h5").string(), cfg, p);
    check_xdmf_matches(tmp.path, {});  // written at creation, no frames yet
    w.append_frame(0.5, p, std::vector<std::uint16_t>(p.size(), 1));
    check_xdmf_matches(tmp.path, {0.5});  // rewritten after each frame
    p.compact({1, 0, 1, 0, 1, 1, 0});
    w.append_frame(1.0 / 3.0 + 1, p, std::vector<std::uint16_t>(p.size(), 2));
    p.compact(std::vector<char>(p.size(), 0));
    w.append_frame(2.0, p, {});  // empty: left out of the XDMF
    w.close();
    check_xdmf_matches(tmp.path, {0.5, 1.0 / 3.0 + 1});
    for (const auto& e : fs::directory_iterator(tmp.path))  // temporaries renamed away
      EXPECT_EQ(e.path().string().find(".tmp-"), std::string::npos) << e.path();
  }
}

TEST(Xdmf, PathBesideTheRunFile) {
  EXPECT_EQ(hf::xdmf_path_for("out/run.h5"), "out/run.xdmf");
  EXPECT_EQ(hf::xdmf_path_for("/a/b/case.1.h5"), "/a/b/case.1.xdmf");
}

TEST(Xdmf, EscapesXmlInNames) {
  TempDir tmp;
  const auto path = (tmp.path / "x.xdmf").string();
  hf::write_xdmf(path, "a&b<c>.h5", {{"/frames/000000", 1.0, 3, 4}});
  pt::ptree tree;
  pt::read_xml(path, tree);
  EXPECT_EQ(trimmed(tree.get<std::string>("Xdmf.Domain.Grid.Grid.Geometry.DataItem")), "a&b<c>.h5:/frames/000000/position");
}

}  // namespace
