#pragma once
#include <algorithm>
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "core/vec3.hpp"

namespace hf {

// A triangle soup with shared vertices, in double precision.
struct TriangleMesh {
  std::vector<Vec3> vertices;
  std::vector<std::array<std::uint32_t, 3>> triangles;
};

// Vertices ordered by their coordinates, bit for bit equal ones the same: the key of the maps
// that weld STL vertices and that find an OBJ's repeated vertices.
struct VertexLess {
  bool operator()(const Vec3& a, const Vec3& b) const {
    return std::lexicographical_compare(a.data(), a.data() + 3, b.data(), b.data() + 3);
  }
};

// Reads Wavefront OBJ (v / f records; polygons fanned into triangles; f tokens
// like 3, 3/1, 3//2, 3/1/2 and negative indices) or STL (ASCII or binary: binary
// when the file size is 84 + 50 n for the n in its header). STL vertices that are
// bitwise equal are welded so that neighbouring facets share them.
// Throws std::runtime_error naming the file and what is wrong with it.
TriangleMesh load_mesh(const std::string& path);

// Writers (for the geometry generators): OBJ text, and binary STL.
void write_obj(const TriangleMesh& mesh, const std::string& path, const std::string& comment);
void write_binary_stl(const TriangleMesh& mesh, const std::string& path);

}  // namespace hf
