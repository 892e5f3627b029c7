// SPDX-License-Identifier: MIT
// The report folder (`--out` of run and bench): which folder may receive a report, checked writes, the swap, and the
// leftovers of dead runs. The design (the marker, what is replaced, what is never touched) is at the top of report.cpp.
#pragma once
#include <filesystem>
#include <optional>
#include <set>
#include <string>
#include <vector>

namespace pba::crosscheck {

/// The files `crosscheck bench` writes in a report folder (bench.md, bench.csv, bench_boxes.md, bench_boxes.csv,
/// bench_grading.md, bench_grading.csv): a suite run carries them over.
const std::vector<std::string>& benchFiles();
/// The mutation score `scripts/mutants` writes in the project's report folder (mutants.md). crosscheck never writes
/// it: a run carries it over as it is, and a report folder may hold it although its marker does not list it (the
/// script cannot add to the marker).
extern const char* const kMutantsFile;

/// The marker crosscheck writes in every report folder: the list of the files it wrote there.
extern const char* const kReportMarker;
/// The marker's text for these files (relative paths): a header line, then one path a line, sorted.
std::string reportMarkerText(const std::set<std::string>& files);

/// The files crosscheck wrote in `folder` as its marker lists them (the marker excepted), or nothing when `folder`
/// is not a report folder crosscheck wrote: not a folder, no marker, or a marker it did not write (a link, too
/// large, another text). For reading a report (merge's shards); nothing is checked for writing.
std::optional<std::set<std::string>> reportFolderFiles(const std::string& folder);

/// What `--out` names, as found (links are never followed).
struct OutputFolder {
  std::filesystem::path target;    ///< absolute, normalized, no trailing slash
  bool exists = false;             ///< a folder is there
  std::vector<std::string> files;  ///< crosscheck's own files in it (relative, sorted), the marker excepted
  std::string problem;             ///< why no report may be written there; empty when one may
};
OutputFolder inspectOutputFolder(const std::string& out);

/// Bad input (exit 4) unless a report may be written in `out`: "(command line):1:1: <flag>: cannot write ...".
void checkOutputFolder(const std::string& out, const std::string& flag = "--out");
/// The same, as a message, or "" (for commands that list every problem at once).
std::string outputFolderProblem(const std::string& out, const std::string& flag = "--out");

/// Removes the temporary and old folders next to `out` that runs whose process is gone left (kill -9, power loss).
/// A folder of a live process (a concurrent run) is never touched; an old report only loses crosscheck's own files.
void removeLeftovers(const std::string& out);

/// A new report (or bench's files), written completely in a temporary folder next to `out` before anything in `out`
/// changes. Every write is checked (close included); a failure throws std::runtime_error "writing the report: <path>:
/// <the system's message>" and leaves `out` as it was. The destructor removes the temporary folder.
class StagedReport {
 public:
  explicit StagedReport(const std::string& out);
  ~StagedReport();
  StagedReport(const StagedReport&) = delete;
  StagedReport& operator=(const StagedReport&) = delete;

  void write(const std::string& relative, const std::string& text);
  /// The new report replaces the one in `out`: `carried` files of the old one (bench's) are kept as they are (a link
  /// as a link), then the folders are swapped and only the old report's own files are removed.
  void replace(const std::vector<std::string>& carried);
  /// The new files are added to the report in `out` (created if absent), its marker updated first (bench).
  void add();

 private:
  void carryOver(const std::string& relative);
  void writeMarker(const std::set<std::string>& files);
  std::filesystem::path target_, tmp_;
  std::set<std::string> files_;
};

}  // namespace pba::crosscheck
