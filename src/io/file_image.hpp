#pragma once
// Files written whole (checkpoints, packings) are built in memory by HDF5 and then saved by us:
// a full disk or any other write error then fails one plain write() with its errno, named in
// the message, and never leaves HDF5 holding a half-flushed file (HDF5 1.10 crashes at exit
// after a close whose flush failed).
#include <string>

#include "io/h5.hpp"

namespace hf::file_image {

// An HDF5 file that lives in memory, its metadata with HDF5's own checksums (superblock v2 and
// newer object headers, HDF5 1.8 and later), so that a flipped bit there fails the read.
// `name` is for messages.
h5::Id create(const std::string& name);

// Writes the file's bytes to `path.tmp-PID` and fsyncs it; returns that path. On any error the
// temporary is removed and IoError names `path`, what failed and why (e.g. "No space left on
// device"). `file` stays open; the caller closes it.
std::string save_temporary(hid_t file, const std::string& path);

// Renames `temporary` onto `path` and makes the rename durable (fsync of the folder).
void commit(const std::string& temporary, const std::string& path);

}  // namespace hf::file_image
