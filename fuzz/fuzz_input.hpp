#pragma once
#include <cstddef>
#include <cstdint>
#include <string>

namespace hf::fuzz {

// The readers under test take a path, not bytes: each input goes to a file in a folder of this
// process's own, so parallel fuzz jobs (-jobs, -fork) never read each other's inputs.
std::string scratch_dir();

// Writes the bytes to scratch_dir()/name (replacing it) and returns its path.
std::string write_input(const std::string& name, const std::uint8_t* data, std::size_t size);

}  // namespace hf::fuzz
