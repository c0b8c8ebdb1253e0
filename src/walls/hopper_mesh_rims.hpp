#pragma once
#include <string>

#include "walls/mesh_loader.hpp"

namespace hf {

// A hopper mesh is a funnel, open by design at its outlet (lowest z) and its inlet (highest z);
// every other opening is a hole in the wall through which grains would leave unseen. Throws
// std::runtime_error naming the mesh, one open edge (an edge of one triangle only) that lies on
// neither rim, and how many there are. `rim_tolerance`: how far from zmin / zmax a rim vertex may be.
void check_open_only_at_rims(const TriangleMesh& mesh, const std::string& path, double zmin, double zmax,
                             double rim_tolerance);

}  // namespace hf
