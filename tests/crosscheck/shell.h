// SPDX-License-Identifier: MIT
// Running the built commands from a test: a fresh folder, a shell command there, its exit code and output.
#pragma once
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace pba::testing {

struct Result {
  int code;
  std::string out, err;
};

inline std::string slurp(const std::filesystem::path& p) {
  std::ifstream f(p);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

/// Runs `cmd` with /bin/sh in `dir`, capturing stdout, stderr (into out.txt, err.txt there) and the exit code.
inline Result shell(const std::filesystem::path& dir, const std::string& cmd) {
  const int status = std::system(("cd '" + dir.string() + "' && " + cmd + " >out.txt 2>err.txt").c_str());
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, slurp(dir / "out.txt"), slurp(dir / "err.txt")};
}

/// An empty folder under the temporary directory, unique to this process.
inline std::filesystem::path freshDir(const std::string& name) {
  const std::filesystem::path d =
      std::filesystem::temp_directory_path() / ("pba_test_" + name + "_" + std::to_string(::getpid()));
  std::filesystem::remove_all(d);
  std::filesystem::create_directories(d);
  return d;
}

}  // namespace pba::testing
