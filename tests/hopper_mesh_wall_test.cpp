// Mesh walls: one contact at a shared edge or vertex of a smooth wall (a grain
// resting there feels exactly its weight), one per face in a real crease, and
// the OBJ / ASCII STL / binary STL readers agreeing.
#include <gtest/gtest.h>
#include <omp.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>

#include "sim/simulation.hpp"
#include "walls/mesh_loader.hpp"
#include "walls/mesh_wall.hpp"

namespace hf {
namespace {

// A flat n x n square of side `size` in the plane z = 0, two triangles per cell:
// vertex (i, j) at (i, j) * size / n, centred on the origin.
TriangleMesh flat_grid(int n, double size) {
  TriangleMesh m;
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) m.vertices.emplace_back(i * size / n - size / 2, j * size / n - size / 2, 0.0);
  auto v = [&](int i, int j) { return static_cast<std::uint32_t>(j * (n + 1) + i); };
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      m.triangles.push_back({v(i, j), v(i + 1, j), v(i + 1, j + 1)});
      m.triangles.push_back({v(i, j), v(i + 1, j + 1), v(i, j + 1)});
    }
  return m;
}

struct OneGrainTouches {
  int count;
  WallTouch first;
};

OneGrainTouches touches_of(const MeshWall& wall, const Vec3& x, double r) {
  std::vector<Vec3> pos = {x};
  std::vector<double> rad = {r};
  WallCandidates c;
  wall.find_candidates(pos, rad, 0.1, c);
  if (c.grain.empty()) return {0, {}};
  std::vector<WallTouch> t(kMaxWallTouches);
  std::vector<std::uint8_t> count(1);
  wall.find_touches(pos, rad, c, t, count);
  return {count[0], t[0]};
}

TEST(HopperMeshWall, GrainOverASharedEdgeOrVertexHasOneContactOfTheTrueDepth) {
  const MeshWall wall("floor", flat_grid(4, 4.0));  // vertices every 1.0; (0,0) is shared by 6 triangles
  const double r = 0.5, depth = 2e-3;
  const Vec3 at_vertex(0, 0, r - depth), on_edge(0.5, 0, r - depth), on_diagonal(0.25, 0.25, r - depth),
      inside(0.7, 0.2, r - depth);
  for (const Vec3& x : {at_vertex, on_edge, on_diagonal, inside}) {
    const auto t = touches_of(wall, x, r);
    ASSERT_EQ(t.count, 1) << x.transpose();
    EXPECT_NEAR(t.first.overlap, depth, 1e-12) << x.transpose();
    EXPECT_NEAR((t.first.normal - Vec3(0, 0, 1)).norm(), 0, 1e-12) << x.transpose();
  }
}

// Resting on a vertex: the equilibrium overlap m g / kn gives exactly the weight,
// so the grain stays put; two contacts there would throw it up.
TEST(HopperMeshWall, GrainRestingOnAMeshVertexFeelsExactlyItsWeight) {
  omp_set_num_threads(1);
  const double r = 0.5, m = std::numbers::pi / 6, kn = 1e5, g = 10;
  for (const Vec3& spot : {Vec3(0, 0, 0), Vec3(0.5, 0, 0)}) {
    Particles p;
    p.add(spot + Vec3(0, 0, r - m * g / kn), 1.0);
    SimulationSettings s;
    s.grain_law = {kn, kn, 0.2, 0.4};
    s.wall_law = s.grain_law;
    Simulation sim(std::move(p), s);
    sim.add_wall(std::make_unique<MeshWall>("floor", flat_grid(4, 4.0)));
    sim.advance(2000);
    EXPECT_LT(sim.grains().force[0].norm(), 1e-9 * m * g) << spot.transpose();
    EXPECT_NEAR(sim.grains().position[0].z(), r - m * g / kn, 1e-12) << spot.transpose();
    EXPECT_EQ(sim.stats().wall_touching, 1u);
  }
}

// A floor and a vertical wall meeting at 90 degrees: a grain in the corner touches both.
TEST(HopperMeshWall, GrainInARealCreaseTouchesEachFace) {
  TriangleMesh m;
  m.vertices = {{-2, -2, 0}, {2, -2, 0}, {2, 2, 0}, {-2, 2, 0}, {2, -2, 4}, {2, 2, 4}};
  m.triangles = {{0, 1, 2}, {0, 2, 3}, {1, 4, 5}, {1, 5, 2}};
  const MeshWall wall("corner", m);
  const double r = 0.5;
  const auto t = touches_of(wall, Vec3(2 - r + 1e-3, 0.3, r - 2e-3), r);
  EXPECT_EQ(t.count, 2);
}

// Inside a tessellated cylinder the grain against a fold between two facets is one contact.
TEST(HopperMeshWall, GrainInAShallowFoldOfATessellatedSurfaceIsOneContact) {
  const int n = 64;
  const double R = 10, height = 4;
  TriangleMesh m;
  for (int k = 0; k < n; ++k) {
    const double th = 2 * std::numbers::pi * k / n;
    m.vertices.emplace_back(R * std::cos(th), R * std::sin(th), 0);
    m.vertices.emplace_back(R * std::cos(th), R * std::sin(th), height);
  }
  for (std::uint32_t k = 0; k < static_cast<std::uint32_t>(n); ++k) {
    const std::uint32_t a = 2 * k, b = 2 * k + 1, c = 2 * ((k + 1) % n), d = c + 1;
    m.triangles.push_back({a, c, d});
    m.triangles.push_back({a, d, b});
  }
  const MeshWall wall("cylinder", m, 10.0);
  const double r = 0.5;
  // On the bisector of the fold at vertex column 0, just inside.
  const Vec3 x(R - r + 2e-3, 0, 2.0);
  const auto t = touches_of(wall, x, r);
  ASSERT_EQ(t.count, 1);
  // Both facets' planes are (R - x) cos(pi/n) from the centre.
  EXPECT_NEAR(t.first.overlap, r - (R - x.x()) * std::cos(std::numbers::pi / n), 1e-12);
}

TEST(HopperMeshWall, ObjAsciiStlAndBinaryStlGiveTheSameTriangles) {
  const auto dir = std::filesystem::temp_directory_path() / ("hf_mesh_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const TriangleMesh grid = flat_grid(3, 3.0);  // coordinates exact in float
  write_obj(grid, (dir / "g.obj").string(), "test grid");
  write_binary_stl(grid, (dir / "g.stl").string());
  {
    std::ofstream a(dir / "a.stl");
    a << "solid grid\n";
    for (const auto& t : grid.triangles) {
      a << " facet normal 0 0 1\n  outer loop\n";
      for (auto v : t) a << "   vertex " << grid.vertices[v].x() << ' ' << grid.vertices[v].y() << ' ' << grid.vertices[v].z() << '\n';
      a << "  endloop\n endfacet\n";
    }
    a << "endsolid grid\n";
  }
  for (const char* name : {"g.obj", "g.stl", "a.stl"}) {
    const TriangleMesh m = load_mesh((dir / name).string());
    ASSERT_EQ(m.triangles.size(), grid.triangles.size()) << name;
    EXPECT_EQ(m.vertices.size(), grid.vertices.size()) << name;  // STL vertices welded
    for (std::size_t t = 0; t < m.triangles.size(); ++t)
      for (int c = 0; c < 3; ++c)
        EXPECT_EQ(m.vertices[m.triangles[t][c]], grid.vertices[grid.triangles[t][c]]) << name;
  }
  EXPECT_THROW(load_mesh((dir / "missing.obj").string()), std::runtime_error);
  {
    std::ofstream bad(dir / "bad.obj");
    bad << "v 0 0 0\nf 1 2 3\n";
  }
  try {
    load_mesh((dir / "bad.obj").string());
    ADD_FAILURE() << "a face with indices past the vertices was accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("bad.obj"), std::string::npos);
  }
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace hf
