// SPDX-License-Identifier: MIT
// Bounded reads of users' files (issue 12: a FIFO hung `run` and `list`, a symlink to /dev/zero read until bad_alloc).
#include "crosscheck/scene/input_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

namespace pba::crosscheck {
namespace {
// What a file that is not a regular one is, as the message says it ("" for a regular file).
std::string kindProblem(mode_t mode) {
  if (S_ISREG(mode)) return "";
  if (S_ISDIR(mode)) return "is a directory, not a file";
  if (S_ISFIFO(mode)) return "is a FIFO, not a regular file";
  if (S_ISSOCK(mode)) return "is a socket, not a regular file";
  if (S_ISCHR(mode)) return "is a character device (like /dev/zero), not a regular file";
  if (S_ISBLK(mode)) return "is a block device, not a regular file";
  return "is not a regular file";
}

// Reads at most limit + 1 bytes: one more than allowed is enough to know the file is too large.
bool readAtMost(int fd, std::uintmax_t limit, std::string& text) {
  char buf[65536];
  while (text.size() <= limit) {
    const ssize_t n = ::read(fd, buf, sizeof buf);
    if (n == 0) return true;
    if (n < 0) {
      if (errno == EINTR) continue;
      return false;
    }
    text.append(buf, static_cast<std::size_t>(n));
  }
  return true;
}
}  // namespace

InputFile readInputFile(const std::string& path, std::uintmax_t maxBytes) {
  InputFile f;
  struct stat st {};
  // stat first: a device or a FIFO is refused without being opened at all (opening one can have effects).
  if (::stat(path.c_str(), &st) != 0) return f.problem = std::strerror(errno), f;
  if (!(f.problem = kindProblem(st.st_mode)).empty()) return f;
  // O_NONBLOCK: should the path become a FIFO between stat and open, the open returns at once instead of waiting.
  const int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC | O_NOCTTY);
  if (fd < 0) return f.problem = std::strerror(errno), f;
  if (::fstat(fd, &st) != 0) f.problem = std::strerror(errno);
  else f.problem = kindProblem(st.st_mode);
  f.size = static_cast<std::uintmax_t>(st.st_size);
  if (f.problem.empty() && f.size > maxBytes) f.tooLarge = true, f.problem = "too large";
  if (f.problem.empty() && !readAtMost(fd, maxBytes, f.text)) f.problem = std::strerror(errno);
  if (f.problem.empty() && f.text.size() > maxBytes) {  // it grew while being read
    f.size = f.text.size();
    f.tooLarge = true, f.problem = "too large";
  }
  ::close(fd);
  if (!f.problem.empty()) f.text.clear();
  return f;
}

}  // namespace pba::crosscheck
