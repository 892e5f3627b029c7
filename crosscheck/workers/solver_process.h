// SPDX-License-Identifier: MIT
// Someone else's solver run as a process (docs/solver-protocol.md): one command per scene, in a temporary folder of
// its own, under a wall-time limit, a memory limit and an output limit, optionally in a bubblewrap sandbox (the
// system read-only, no network, no view of any other file). Whatever the program does (crash, hang, garbage, an
// unbounded allocation, a reach outside its folder), the caller gets an outcome, never an exception or a kill.
#pragma once
#include <cstddef>
#include <string>
#include <vector>

namespace pba::crosscheck {

/// The limits of one solver run.
struct SolverLimits {
  double wallSeconds = 60.0;                         ///< killed (with its whole process group) after this
  std::size_t memoryBytes = std::size_t(4) << 30;    ///< RLIMIT_AS of every process it starts
  std::size_t outputBytes = std::size_t(512) << 20;  ///< stdout kept up to this; beyond it the run is killed
  std::size_t errorBytes = 64 << 10;                 ///< stderr kept up to this (the rest is read and dropped)
};

/// How to run it.
struct SolverCommand {
  std::string command;  ///< a shell command line (/bin/sh -c), given the input file's path as its one argument and
                        ///< on its standard input
  bool sandbox = true;  ///< in bubblewrap (bubblewrapProgram()): refused, not run, when it is missing
  /// Folders the sandbox shows read-only at their own path (a submission's folder); the system folders always are.
  std::vector<std::string> readOnly;
  /// Where it starts outside a sandbox ("": its own temporary folder, as in a sandbox always).
  std::string workingDir = {};
};

/// The documented exit code of a solver that does not support a scene (docs/solver-protocol.md).
constexpr int kSolverUnsupported = 3;
/// Where the sandbox is expected (Debian's bubblewrap package).
inline constexpr const char* kBubblewrap = "/usr/bin/bwrap";
/// The variable that names another bubblewrap program instead of kBubblewrap: a test sets it to a path with nothing
/// there to see what a machine without bubblewrap does (the refusals of grade and run --sandbox).
inline constexpr const char* kBubblewrapVariable = "PBA_BUBBLEWRAP";
/// The bubblewrap program: $PBA_BUBBLEWRAP when set and not empty, else kBubblewrap.
std::string bubblewrapProgram();

enum class SolverStatus {
  Ok,              ///< exit 0: `out` holds its stdout
  Unsupported,     ///< exit kSolverUnsupported: the scene is not supported (its stderr says why)
  Failed,          ///< another exit code
  Crashed,         ///< killed by a signal it did not get from us (its memory limit may be the cause)
  TimedOut,        ///< still running after wallSeconds: killed
  OutputTooLarge,  ///< more than outputBytes on stdout: killed
  NoSandbox,       ///< a sandbox was asked for and bubblewrap is missing: nothing was run
  NotStarted,      ///< the temporary folder, the input file or the process could not be made
};

struct SolverOutcome {
  SolverStatus status = SolverStatus::NotStarted;
  int exitCode = -1;  ///< when it exited
  int signal = 0;     ///< when a signal ended it
  double seconds = 0.0;
  std::string out, err;  ///< stdout (up to outputBytes), stderr (up to errorBytes)
  /// One line for an error row: what happened, with the end of its stderr.
  std::string reason() const;
};

/// Whether bubblewrapProgram() is there and can make a sandbox on this machine (runs it once per program).
bool sandboxAvailable();

/// The folders a sandboxed `command` needs to see: the folder of each of its words that is an absolute path to an
/// existing file (`/home/t/alice/solve`, `python3 /home/t/bob/solve.py`), in the command's order, once each. A
/// relative path cannot be shown: the sandbox starts in its own temporary folder.
std::vector<std::string> foldersNamedBy(const std::string& command);

/// Writes `input` to a file of a fresh temporary folder (removed afterwards, with whatever the solver wrote there),
/// runs the command there with that file's name as its argument, and collects the outcome.
SolverOutcome runSolver(const SolverCommand& command, const std::string& inputName, const std::string& input,
                        const SolverLimits& limits);

}  // namespace pba::crosscheck
