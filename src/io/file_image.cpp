#include "io/file_image.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <vector>

namespace hf::file_image {
namespace {

// Memory grows by this much at a time; a checkpoint of the reference run is about 10 MB.
constexpr std::size_t kIncrement = 1 << 20;

// HDF5's own metadata checksum (Jenkins' lookup3), exported by the library though not declared in
// its public headers.
extern "C" std::uint32_t H5_checksum_metadata(const void* data, std::size_t len, std::uint32_t initval);

// HDF5 1.10's H5Fget_file_image clears the image's "open for writing" flags in a superblock of
// version 2 or 3 but leaves the checksum computed with them set, so the image would not open
// ("incorrect metadata checksum"). The superblock's checksum is made again over its 44 bytes
// (signature 8, version, offset and length sizes, flags, then 4 addresses of 8 bytes).
void reseal_superblock(std::vector<char>& image, const std::string& path) {
  constexpr std::size_t kSealed = 44;
  if (image.size() < kSealed + 4 || std::memcmp(image.data(), "\x89HDF\r\n\x1a\n", 8) != 0 ||
      (image[8] != 2 && image[8] != 3) || image[9] != 8 || image[10] != 8)
    throw IoError(path + ": the in-memory file does not start with a superblock of version 2 or 3");
  const std::uint32_t sum = H5_checksum_metadata(image.data(), kSealed, 0);
  std::memcpy(image.data() + kSealed, &sum, 4);  // stored little-endian, as on this machine
}

void fsync_path(const std::string& p, int flags) {
  const int fd = ::open(p.c_str(), flags);
  if (fd >= 0) {
    ::fsync(fd);
    ::close(fd);
  }
}

[[noreturn]] void fail_saving(const std::string& path, const std::string& tmp, const std::string& what, int error) {
  std::remove(tmp.c_str());
  throw IoError(path + ": " + what + ": " + std::strerror(error) + "; not written (the file it would replace is kept)");
}

}  // namespace

h5::Id create(const std::string& name) {
  h5::Id fapl(h5::check(H5Pcreate(H5P_FILE_ACCESS), name, "file access list"), H5Pclose);
  if (H5Pset_fapl_core(fapl, kIncrement, 0) < 0) h5::fail(name, "in-memory file driver");
  if (H5Pset_libver_bounds(fapl, H5F_LIBVER_V18, H5F_LIBVER_V18) < 0) h5::fail(name, "file format bounds");
  return h5::Id(h5::check(H5Fcreate(name.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, fapl), name, "creating in memory"),
                H5Fclose);
}

std::string save_temporary(hid_t file, const std::string& path) {
  if (H5Fflush(file, H5F_SCOPE_GLOBAL) < 0) h5::fail(path, "building in memory");
  const ssize_t size = H5Fget_file_image(file, nullptr, 0);
  if (size < 0) h5::fail(path, "size of the in-memory file");
  std::vector<char> bytes(static_cast<std::size_t>(size));
  if (H5Fget_file_image(file, bytes.data(), bytes.size()) != size) h5::fail(path, "copying the in-memory file");
  reseal_superblock(bytes, path);

  const std::string tmp = path + ".tmp-" + std::to_string(::getpid());
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) fail_saving(path, tmp, "creating " + tmp, errno);
  std::size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      const int error = n < 0 ? errno : EIO;
      ::close(fd);
      fail_saving(path, tmp,
                  "writing " + tmp + " (" + std::to_string(done) + " of " + std::to_string(bytes.size()) + " bytes)",
                  error);
    }
    done += static_cast<std::size_t>(n);
  }
  // A full disk can also show only here, on file systems that allocate on flush.
  if (::fsync(fd) != 0) {
    const int error = errno;
    ::close(fd);
    fail_saving(path, tmp, "flushing " + tmp + " to disk", error);
  }
  if (::close(fd) != 0) fail_saving(path, tmp, "closing " + tmp, errno);
  return tmp;
}

void commit(const std::string& temporary, const std::string& path) {
  if (std::rename(temporary.c_str(), path.c_str()) != 0) {
    const int error = errno;
    std::remove(temporary.c_str());
    throw IoError(path + ": cannot rename " + temporary + " onto it: " + std::strerror(error));
  }
  const auto dir = std::filesystem::path(path).parent_path();
  fsync_path(dir.empty() ? "." : dir.string(), O_RDONLY | O_DIRECTORY);
}

}  // namespace hf::file_image
