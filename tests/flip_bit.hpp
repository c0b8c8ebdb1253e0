#pragma once
// Damage made on purpose: one bit of a dataset's stored bytes flipped in place, where HDF5 keeps
// them (a contiguous dataset), as a disk or a copy would.
#include <gtest/gtest.h>
#include <hdf5.h>

#include <fstream>
#include <string>

inline void flip_a_bit_of_dataset(const std::string& path, const std::string& dataset, std::size_t byte = 3) {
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
  std::fstream io(path, std::ios::in | std::ios::out | std::ios::binary);
  io.seekg(static_cast<std::streamoff>(at + byte));
  char value = 0;
  io.get(value);
  io.seekp(static_cast<std::streamoff>(at + byte));
  io.put(static_cast<char>(value ^ 0x10));
}
