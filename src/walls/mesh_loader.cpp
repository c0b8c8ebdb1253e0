#include "walls/mesh_loader.hpp"

#include <cstring>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <map>
#include <sstream>
#include <stdexcept>

#include "core/printable_text.hpp"

namespace hf {

namespace {

[[noreturn]] void fail(const std::string& path, const std::string& what) {
  throw std::runtime_error("mesh '" + path + "': " + what);
}

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

void check_mesh(const TriangleMesh& m, const std::string& path) {
  if (m.triangles.empty()) fail(path, "no triangles");
  for (const auto& v : m.vertices)
    if (!v.allFinite()) fail(path, "a vertex coordinate is not a finite number");
  for (const auto& t : m.triangles) {
    const Vec3 n = (m.vertices[t[1]] - m.vertices[t[0]]).cross(m.vertices[t[2]] - m.vertices[t[0]]);
    if (!(n.norm() > 0)) fail(path, "a triangle has zero area");
  }
}

TriangleMesh load_obj(const std::string& path) {
  std::ifstream in(path);
  if (!in) fail(path, "cannot be opened");
  TriangleMesh m;
  std::string line;
  int line_no = 0;
  while (std::getline(in, line)) {
    ++line_no;
    std::istringstream ls(line);
    std::string tag;
    if (!(ls >> tag)) continue;
    if (tag == "v") {
      Vec3 v;
      if (!(ls >> v.x() >> v.y() >> v.z()))
        fail(path, "line " + std::to_string(line_no) + ": bad vertex '" + printable(line) +
                       "' (accepted: v x y z, three finite numbers)");
      m.vertices.push_back(v);
    } else if (tag == "f") {
      std::vector<std::uint32_t> poly;
      std::string tok;
      while (ls >> tok) {
        long idx = 0;
        try {
          idx = std::stol(tok.substr(0, tok.find('/')));
        } catch (...) {
          fail(path, "line " + std::to_string(line_no) + ": bad face index '" + tok + "'");
        }
        const long nv = static_cast<long>(m.vertices.size());
        const long k = idx > 0 ? idx - 1 : nv + idx;
        if (idx == 0 || k < 0 || k >= nv)
          fail(path, "line " + std::to_string(line_no) + ": face index " + tok + " outside 1.." + std::to_string(nv));
        poly.push_back(static_cast<std::uint32_t>(k));
      }
      if (poly.size() < 3) fail(path, "line " + std::to_string(line_no) + ": a face needs 3 vertices");
      for (std::size_t k = 1; k + 1 < poly.size(); ++k) m.triangles.push_back({poly[0], poly[k], poly[k + 1]});
    }
  }
  return m;
}

void add_welded(TriangleMesh& m, std::map<Vec3, std::uint32_t, VertexLess>& index, const Vec3 (&tri)[3]) {
  std::array<std::uint32_t, 3> t;
  for (int c = 0; c < 3; ++c) {
    auto [it, fresh] = index.try_emplace(tri[c], static_cast<std::uint32_t>(m.vertices.size()));
    if (fresh) m.vertices.push_back(tri[c]);
    t[c] = it->second;
  }
  m.triangles.push_back(t);
}

TriangleMesh load_stl(const std::string& path) {
  std::error_code ec;
  const auto size = std::filesystem::file_size(path, ec);
  if (ec) fail(path, "cannot be opened");
  std::ifstream in(path, std::ios::binary);
  if (!in) fail(path, "cannot be opened");
  TriangleMesh m;
  std::map<Vec3, std::uint32_t, VertexLess> index;
  char header[84] = {};
  in.read(header, 84);
  std::uint32_t n = 0;
  std::memcpy(&n, header + 80, 4);
  if (in.gcount() == 84 && size == 84 + 50ull * n) {
    for (std::uint32_t f = 0; f < n; ++f) {
      char rec[50];
      if (!in.read(rec, 50)) fail(path, "binary STL ends early");
      Vec3 tri[3];
      for (int c = 0; c < 3; ++c)
        for (int a = 0; a < 3; ++a) {
          float x;
          std::memcpy(&x, rec + 12 + 12 * c + 4 * a, 4);
          tri[c][a] = x;
        }
      add_welded(m, index, tri);
    }
    return m;
  }
  in.clear();
  in.seekg(0);
  std::string tok;
  if (!(in >> tok) || lower(tok) != "solid") fail(path, "neither binary STL (size 84 + 50 n) nor ASCII STL ('solid ...')");
  Vec3 tri[3];
  int nv = 0;
  while (in >> tok) {
    tok = lower(tok);
    if (tok == "vertex") {
      if (nv == 3) fail(path, "a facet with more than 3 vertices");
      if (!(in >> tri[nv].x() >> tri[nv].y() >> tri[nv].z())) fail(path, "bad vertex in ASCII STL");
      ++nv;
    } else if (tok == "endfacet") {
      if (nv != 3) fail(path, "a facet without 3 vertices");
      add_welded(m, index, tri);
      nv = 0;
    }
  }
  return m;
}

}  // namespace

TriangleMesh load_mesh(const std::string& path) {
  if (!std::filesystem::is_regular_file(path)) fail(path, "does not exist or is not a file");
  const std::string ext = lower(std::filesystem::path(path).extension().string());
  TriangleMesh m;
  if (ext == ".obj")
    m = load_obj(path);
  else if (ext == ".stl")
    m = load_stl(path);
  else
    fail(path, "unknown extension '" + ext + "' (accepted: .obj, .stl)");
  check_mesh(m, path);
  return m;
}

void write_obj(const TriangleMesh& mesh, const std::string& path, const std::string& comment) {
  std::ofstream out(path);
  if (!out) throw std::runtime_error("cannot write '" + path + "'");
  std::istringstream cs(comment);
  for (std::string l; std::getline(cs, l);) out << "# " << l << '\n';
  out << std::setprecision(17);
  for (const auto& v : mesh.vertices) out << "v " << v.x() << ' ' << v.y() << ' ' << v.z() << '\n';
  for (const auto& t : mesh.triangles) out << "f " << t[0] + 1 << ' ' << t[1] + 1 << ' ' << t[2] + 1 << '\n';
  if (!out) throw std::runtime_error("cannot write '" + path + "'");
}

void write_binary_stl(const TriangleMesh& mesh, const std::string& path) {
  std::ofstream out(path, std::ios::binary);
  if (!out) throw std::runtime_error("cannot write '" + path + "'");
  char header[80] = "hopperflow binary STL";
  out.write(header, 80);
  const std::uint32_t n = static_cast<std::uint32_t>(mesh.triangles.size());
  out.write(reinterpret_cast<const char*>(&n), 4);
  for (const auto& t : mesh.triangles) {
    const Vec3 nrm = (mesh.vertices[t[1]] - mesh.vertices[t[0]]).cross(mesh.vertices[t[2]] - mesh.vertices[t[0]]).normalized();
    float rec[12];
    for (int a = 0; a < 3; ++a) rec[a] = static_cast<float>(nrm[a]);
    for (int c = 0; c < 3; ++c)
      for (int a = 0; a < 3; ++a) rec[3 + 3 * c + a] = static_cast<float>(mesh.vertices[t[c]][a]);
    out.write(reinterpret_cast<const char*>(rec), 48);
    const std::uint16_t attr = 0;
    out.write(reinterpret_cast<const char*>(&attr), 2);
  }
  if (!out) throw std::runtime_error("cannot write '" + path + "'");
}

}  // namespace hf
