#include "fuzz_input.hpp"

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <stdexcept>

namespace hf::fuzz {

namespace {
std::string& dir_name() {
  static std::string dir;
  return dir;
}
// At libFuzzer's normal end (exit()). A sanitizer's report ends the process without it, which is
// why scripts/fuzz.sh points TMPDIR into a scratch folder of its own, which it removes.
void remove_dir() {
  std::error_code ec;
  std::filesystem::remove_all(dir_name(), ec);
}
}  // namespace

std::string scratch_dir() {
  std::string& dir = dir_name();
  if (dir.empty()) {
    std::string pattern = (std::filesystem::temp_directory_path() / "hopperflow-fuzz-XXXXXX").string();
    if (!mkdtemp(pattern.data())) throw std::runtime_error("fuzz: cannot create a scratch folder");
    dir = pattern;
    std::atexit(remove_dir);
  }
  return dir;
}

std::string write_input(const std::string& name, const std::uint8_t* data, std::size_t size) {
  const std::string path = scratch_dir() + "/" + name;
  std::filesystem::create_directories(std::filesystem::path(path).parent_path());
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (!f || (size && std::fwrite(data, 1, size, f) != size) || std::fclose(f) != 0)
    throw std::runtime_error("fuzz: cannot write " + path);
  return path;
}

}  // namespace hf::fuzz
