// SPDX-License-Identifier: MIT
// Reading a user's input file (a scene, a trajectory CSV) whole, bounded: only a regular file, never past a limit.
#pragma once
#include <cstdint>
#include <string>

namespace pba::crosscheck {

/// The text of a file, or why it was not read.
struct InputFile {
  std::string text;
  std::string problem;      ///< empty: read; otherwise e.g. "is a FIFO, not a regular file"
  std::uintmax_t size = 0;  ///< bytes, as the file system gives them (0 when not a regular file)
  bool tooLarge = false;    ///< the problem is a size over `maxBytes`: the caller says what the limit is
};

/// Reads `path` if it is a regular file of at most `maxBytes` (a symlink is followed to its target). A FIFO, a
/// device (/dev/zero), a socket or a folder is refused at once, never opened for a blocking read: a FIFO with no
/// writer would wait forever and /dev/zero never ends. The size is checked on the open descriptor before reading,
/// and the read stops at maxBytes + 1 should the file grow meanwhile.
InputFile readInputFile(const std::string& path, std::uintmax_t maxBytes);

}  // namespace pba::crosscheck
