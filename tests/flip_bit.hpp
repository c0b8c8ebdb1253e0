#pragma once
// Damage made on purpose: one bit of a dataset's stored bytes flipped in place, where HDF5 keeps
// them (a contiguous dataset, or a chunk of a chunked one), as a disk or a copy would.
#include <gtest/gtest.h>
#include <hdf5.h>

#include <fstream>
#include <string>

// Flips bit `mask` of the byte at `address` of the file.
inline void flip_a_bit_at(const std::string& path, haddr_t address, char mask = 0x10) {
  std::fstream io(path, std::ios::in | std::ios::out | std::ios::binary);
  io.seekg(static_cast<std::streamoff>(address));
  char value = 0;
  io.get(value);
  io.seekp(static_cast<std::streamoff>(address));
  io.put(static_cast<char>(value ^ mask));
}

// The same in the first place where the file's bytes hold `text`, at its `byte`th byte.
inline void flip_a_bit_of_text(const std::string& path, const std::string& text, std::size_t byte) {
  std::ifstream in(path, std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::size_t at = bytes.find(text);
  ASSERT_NE(at, std::string::npos) << path << " does not hold '" << text << "'";
  ASSERT_LT(byte, text.size());
  flip_a_bit_at(path, at + byte);
}

inline void flip_a_bit_of_dataset(const std::string& path, const std::string& dataset, std::size_t byte = 3,
                                  char mask = 0x10) {
  haddr_t at = HADDR_UNDEF;
  {
    const hid_t f = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
    ASSERT_GE(f, 0) << path;
    const hid_t d = H5Dopen2(f, dataset.c_str(), H5P_DEFAULT);
    ASSERT_GE(d, 0) << path << ": " << dataset;
    at = H5Dget_offset(d);
    H5Dclose(d);
    H5Fclose(f);
  }
  ASSERT_NE(at, HADDR_UNDEF) << path << ": " << dataset << " has no contiguous storage";
  flip_a_bit_at(path, at + byte, mask);
}

// The same in the stored chunk at `coord` of a one-dimensional chunked dataset.
inline void flip_a_bit_of_chunk(const std::string& path, const std::string& dataset, hsize_t coord, std::size_t byte) {
  haddr_t at = HADDR_UNDEF;
  {
    const hid_t f = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
    ASSERT_GE(f, 0) << path;
    const hid_t d = H5Dopen2(f, dataset.c_str(), H5P_DEFAULT);
    ASSERT_GE(d, 0) << path << ": " << dataset;
    const hsize_t offset[1] = {coord};
    unsigned mask = 0;
    hsize_t size = 0;
    ASSERT_GE(H5Dget_chunk_info_by_coord(d, offset, &mask, &at, &size), 0) << dataset << " chunk " << coord;
    ASSERT_LT(byte, size) << dataset << " chunk " << coord;
    H5Dclose(d);
    H5Fclose(f);
  }
  ASSERT_NE(at, HADDR_UNDEF) << path << ": " << dataset << " chunk " << coord << " is not stored";
  flip_a_bit_at(path, at + byte);
}
