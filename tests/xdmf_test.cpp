// run.xdmf must describe run.h5 exactly: every non-empty frame a Polyvertex grid whose
// DataItems name datasets that exist, with the dims and number types HDF5 reports, and whose
// connectivity makes grain i the vertex cell {i} (the first n entries of run.xdmf.h5's
// /vertex_index = 0..m-1, taken by a HyperSlab), so that ParaView's default reader gives the
// frame one cell per grain.
#include <gtest/gtest.h>

#include "temp_dir.hpp"
#include <hdf5.h>
#include <unistd.h>

#include <boost/property_tree/ptree.hpp>
#include <boost/property_tree/xml_parser.hpp>
#include <filesystem>
#include <fstream>
#include <numeric>
#include <sstream>

#include "core/config.hpp"
#include "io/run_file.hpp"
#include "io/xdmf.hpp"
#include "io/xdmf_vertex_index.hpp"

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

std::vector<std::uint32_t> read_u32(const std::string& file, const std::string& dataset) {
  const auto n = h5_info(file, dataset).dims.at(0);
  std::vector<std::uint32_t> out(n);
  const hid_t f = H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  const hid_t d = H5Dopen2(f, dataset.c_str(), H5P_DEFAULT);
  EXPECT_GE(H5Dread(d, H5T_NATIVE_UINT32, H5S_ALL, H5S_ALL, H5P_DEFAULT, out.data()), 0) << dataset;
  H5Dclose(d);
  H5Fclose(f);
  return out;
}

std::vector<std::uint32_t> iota_u32(std::size_t n) {
  std::vector<std::uint32_t> v(n);
  std::iota(v.begin(), v.end(), std::uint32_t{0});
  return v;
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

// The Polyvertex topology of a frame of n grains: n cells of one node each, whose
// connectivity is the HyperSlab (start 0, stride 1, count n) of the index file's /vertex_index.
// Returns that dataset's length.
std::size_t check_topology(const pt::ptree& topo, std::size_t n, const fs::path& dir) {
  EXPECT_EQ(topo.get<std::string>("<xmlattr>.TopologyType"), "Polyvertex");
  EXPECT_EQ(topo.get<std::size_t>("<xmlattr>.NumberOfElements"), n);
  EXPECT_EQ(topo.get<std::string>("<xmlattr>.NodesPerElement"), "1");
  EXPECT_EQ(topo.count("DataItem"), 1u);
  const auto& slab = topo.get_child("DataItem");
  EXPECT_EQ(slab.get<std::string>("<xmlattr>.ItemType"), "HyperSlab");
  EXPECT_EQ(slab.get<std::string>("<xmlattr>.Dimensions"), std::to_string(n));
  EXPECT_EQ(slab.get<std::string>("<xmlattr>.NumberType"), "UInt");
  EXPECT_EQ(slab.get<std::string>("<xmlattr>.Precision"), "4");
  std::vector<const pt::ptree*> items;
  for (const auto& [tag, item] : slab)
    if (tag == "DataItem") items.push_back(&item);
  EXPECT_EQ(items.size(), 2u);
  if (items.size() != 2) return 0;
  const pt::ptree& selection = *items[0];
  EXPECT_EQ(selection.get<std::string>("<xmlattr>.Format"), "XML");
  EXPECT_EQ(selection.get<std::string>("<xmlattr>.Dimensions"), "3 1");  // start, stride, count of 1 dim
  EXPECT_EQ(trimmed(selection.data()), "0 1 " + std::to_string(n));
  EXPECT_EQ(check_item(*items[1], dir, "run.xdmf.h5"), "/vertex_index");
  const auto index = read_u32((dir / "run.xdmf.h5").string(), "/vertex_index");
  EXPECT_EQ(index, iota_u32(index.size()));
  EXPECT_GE(index.size(), n);
  return index.size();
}

// `index_length`: the length /vertex_index must have (the largest frame written).
void check_xdmf_matches(const fs::path& dir, const std::vector<double>& nonempty_times,
                        std::size_t index_length = 0) {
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
    const std::size_t n = h5_info((dir / "run.h5").string(), group + "/id").dims.at(0);
    EXPECT_EQ(check_topology(grid.get_child("Topology"), n, dir), index_length);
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
  // No frame, no index file: it is made with the first frame.
  if (nonempty_times.empty()) {
    EXPECT_FALSE(fs::exists(dir / "run.xdmf.h5"));
  }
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
    check_xdmf_matches(tmp.path, {0.5}, 7);  // rewritten after each frame
    p.compact({1, 0, 1, 0, 1, 1, 0});
    w.append_frame(1.0 / 3.0 + 1, p, std::vector<std::uint16_t>(p.size(), 2));
    p.compact(std::vector<char>(p.size(), 0));
    w.append_frame(2.0, p, {});  // empty: left out of the XDMF
    w.close();
    // Both frames (7 and 4 grains) slab the one index list of the largest.
    check_xdmf_matches(tmp.path, {0.5, 1.0 / 3.0 + 1}, 7);
    for (const auto& e : fs::directory_iterator(tmp.path))  // temporaries renamed away
      EXPECT_EQ(e.path().string().find(".tmp-"), std::string::npos) << e.path();
  }
}

TEST(Xdmf, PathBesideTheRunFile) {
  EXPECT_EQ(hf::xdmf_path_for("out/run.h5"), "out/run.xdmf");
  EXPECT_EQ(hf::xdmf_path_for("/a/b/case.1.h5"), "/a/b/case.1.xdmf");
  EXPECT_EQ(hf::vertex_index_path_for("out/run.xdmf"), "out/run.xdmf.h5");
}

// A frame larger than every earlier one lengthens the index list; smaller ones reuse it.
TEST(Xdmf, IndexListGrowsToTheLargestFrame) {
  TempDir tmp;
  const auto xdmf = (tmp.path / "run.xdmf").string();
  const auto index = (tmp.path / "run.xdmf.h5").string();
  hf::write_xdmf(xdmf, "run.h5", {{"/frames/000000", 0.0, 5, 4}});
  EXPECT_EQ(read_u32(index, "/vertex_index"), iota_u32(5));
  hf::write_xdmf(xdmf, "run.h5", {{"/frames/000000", 0.0, 5, 4}, {"/frames/000001", 1.0, 9, 4}});
  EXPECT_EQ(read_u32(index, "/vertex_index"), iota_u32(9));
  hf::write_xdmf(xdmf, "run.h5", {{"/frames/000000", 0.0, 3, 4}});  // e.g. after a resume dropped frames
  EXPECT_EQ(read_u32(index, "/vertex_index"), iota_u32(9));
  pt::ptree tree;
  pt::read_xml(xdmf, tree);
  const auto& slab = tree.get_child("Xdmf.Domain.Grid.Grid.Topology.DataItem");
  EXPECT_EQ(slab.get<std::string>("<xmlattr>.Dimensions"), "3");
  auto it = slab.begin();
  while (it != slab.end() && it->first != "DataItem") ++it;
  ASSERT_NE(it, slab.end());
  EXPECT_EQ(trimmed(it->second.data()), "0 1 3");
  while (++it != slab.end() && it->first != "DataItem") {
  }
  ASSERT_NE(it, slab.end());
  EXPECT_EQ(it->second.get<std::string>("<xmlattr>.Dimensions"), "9");  // the file's length, not the frame's
  for (const auto& e : fs::directory_iterator(tmp.path))
    EXPECT_EQ(e.path().string().find(".tmp-"), std::string::npos) << e.path();
}

// Whatever else sits under the index file's name is replaced by a correct list; a correct
// list at least as long as needed is kept byte for byte.
TEST(Xdmf, IndexFileThatIsNotAnIndexListIsReplaced) {
  TempDir tmp;
  const auto index = (tmp.path / "run.xdmf.h5").string();
  { std::ofstream(index) << "not HDF5\n"; }
  EXPECT_EQ(hf::ensure_vertex_index(index, 4), 4u);
  EXPECT_EQ(read_u32(index, "/vertex_index"), iota_u32(4));
  const auto write_values = [&](const std::vector<std::uint32_t>& v) {
    const hid_t f = H5Fcreate(index.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
    const hsize_t n = v.size();
    const hid_t s = H5Screate_simple(1, &n, nullptr);
    const hid_t d = H5Dcreate2(f, "/vertex_index", H5T_STD_U32LE, s, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    H5Dwrite(d, H5T_NATIVE_UINT32, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data());
    H5Dclose(d);
    H5Sclose(s);
    H5Fclose(f);
  };
  write_values({0, 1, 2, 4, 3, 5});  // long enough, wrong values
  EXPECT_EQ(hf::ensure_vertex_index(index, 4), 4u);
  EXPECT_EQ(read_u32(index, "/vertex_index"), iota_u32(4));
  write_values(iota_u32(6));  // long enough and right: kept
  const auto before = fs::last_write_time(index);
  EXPECT_EQ(hf::ensure_vertex_index(index, 4), 6u);
  EXPECT_EQ(fs::last_write_time(index), before);
  EXPECT_EQ(read_u32(index, "/vertex_index"), iota_u32(6));
  for (const auto& e : fs::directory_iterator(tmp.path))
    EXPECT_EQ(e.path().string().find(".tmp-"), std::string::npos) << e.path();
}

TEST(Xdmf, EscapesXmlInNames) {
  TempDir tmp;
  const auto path = (tmp.path / "x.xdmf").string();
  hf::write_xdmf(path, "a&b<c>.h5", {{"/frames/000000", 1.0, 3, 4}});
  pt::ptree tree;
  pt::read_xml(path, tree);
  EXPECT_EQ(trimmed(tree.get<std::string>("Xdmf.Domain.Grid.Grid.Geometry.DataItem")), "a&b<c>.h5:/frames/000000/position");
  // The index file is named after the XDMF, escaped the same way.
  const auto odd = (tmp.path / "p&q.xdmf").string();
  hf::write_xdmf(odd, "run.h5", {{"/frames/000000", 1.0, 3, 4}});
  EXPECT_TRUE(fs::exists(tmp.path / "p&q.xdmf.h5"));
  pt::read_xml(odd, tree);
  std::string ref;
  for (const auto& [tag, item] : tree.get_child("Xdmf.Domain.Grid.Grid.Topology.DataItem"))
    if (tag == "DataItem" && item.count("<xmlattr>") && item.get<std::string>("<xmlattr>.Format") == "HDF")
      ref = trimmed(item.data());
  EXPECT_EQ(ref, "p&q.xdmf.h5:/vertex_index");
}

}  // namespace
