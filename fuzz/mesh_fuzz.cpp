// The wall mesh loader on arbitrary bytes. load_mesh picks the format by the file's extension,
// so this file builds twice (CMakeLists.txt): HOPPERFLOW_FUZZ_MESH_EXT is ".obj" or ".stl".
// std::runtime_error naming the file is the documented refusal.
#include <stdexcept>

#include "fuzz_input.hpp"
#include "walls/mesh_loader.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    const hf::TriangleMesh mesh = hf::load_mesh(hf::fuzz::write_input("mesh" HOPPERFLOW_FUZZ_MESH_EXT, data, size));
    for (const auto& t : mesh.triangles)
      for (const std::uint32_t v : t)
        if (v >= mesh.vertices.size()) __builtin_trap();  // the wall would index past its vertices
  } catch (const std::runtime_error&) {
  }
  return 0;
}
