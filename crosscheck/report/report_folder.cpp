// SPDX-License-Identifier: MIT
// The report folder: the marker, the checks before a run, checked writes, the swap, the leftovers (report.cpp: design).
#include "crosscheck/report/report_folder.h"

#include <fcntl.h>
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <iostream>
#include <iterator>
#include <optional>
#include <sstream>
#include <stdexcept>

#include "crosscheck/scene/loader.h"

namespace fs = std::filesystem;

namespace pba::crosscheck {

const std::vector<std::string>& benchFiles() {
  static const std::vector<std::string> files = {"bench.md",        "bench.csv",        "bench_boxes.md",
                                                 "bench_boxes.csv", "bench_grading.md", "bench_grading.csv"};
  return files;
}

const char* const kReportMarker = ".crosscheck-report";
const char* const kMutantsFile = "mutants.md";

namespace {
const char* const kMarkerHeader =
    "crosscheck report: the files crosscheck wrote in this folder; a later run removes only these";
constexpr std::uintmax_t kMaxMarkerBytes = 16u << 20;
const char* const kTmpPrefix = ".crosscheck-tmp-";
const char* const kOldPrefix = ".crosscheck-old-";

[[noreturn]] void failWriting(const fs::path& p, int err) {
  throw std::runtime_error("writing the report: " + p.string() + ": " + std::strerror(err));
}

// `out` as an absolute, normalized path without a trailing slash ("reports/" and "reports" are the same folder).
fs::path targetOf(const std::string& out) {
  fs::path t = fs::absolute(out).lexically_normal();
  if (!t.has_filename() && t.has_relative_path()) t = t.parent_path();
  return t;
}

// Writes `text` into a new file `p` (never through a link, never over a file), every call checked: a short write
// goes on, ENOSPC, EDQUOT and EFBIG (SIGXFSZ is ignored in main) are reported, and so is close's own error (NFS).
void writeNewFile(const fs::path& p, const std::string& text) {
  const int fd = ::open(p.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0666);
  if (fd < 0) failWriting(p, errno);
  for (std::size_t done = 0; done < text.size();) {
    const ssize_t n = ::write(fd, text.data() + done, text.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      const int err = n < 0 ? errno : EIO;
      ::close(fd);
      failWriting(p, err);
    }
    done += static_cast<std::size_t>(n);
  }
  if (::close(fd) != 0) failWriting(p, errno);
}

// A path a marker may list: relative, normalized, inside the folder ("a/b.csv"; never "/x", "../x", "a/./b", "").
bool safeRelative(const std::string& s) {
  if (s.empty() || s.front() == '/' || s == kReportMarker) return false;
  const fs::path p(s);
  if (p.lexically_normal().string() != s || !p.has_filename()) return false;
  for (const fs::path& part : p)
    if (part == ".." || part == ".") return false;
  return true;
}

// The files a marker lists, or nothing when it is not one crosscheck wrote (a link, too large, another text).
std::optional<std::set<std::string>> readMarker(const fs::path& folder) {
  std::error_code ec;
  const fs::path m = folder / kReportMarker;
  if (!fs::is_regular_file(fs::symlink_status(m, ec)) || fs::file_size(m, ec) > kMaxMarkerBytes || ec)
    return std::nullopt;
  std::ifstream f(m, std::ios::binary);
  std::string line;
  if (!std::getline(f, line) || line != kMarkerHeader) return std::nullopt;
  std::set<std::string> files;
  while (std::getline(f, line)) {
    if (!safeRelative(line)) return std::nullopt;
    files.insert(line);
  }
  if (f.bad()) return std::nullopt;
  return files;
}

// Every entry under a folder, relative and sorted; a link is an entry, never a way in.
struct Walk {
  std::vector<std::string> files, dirs, others;  // regular files and links; folders; FIFOs, sockets, devices
  std::string error;
};

Walk walk(const fs::path& folder) {
  Walk w;
  std::error_code ec;
  for (fs::recursive_directory_iterator it(folder, ec), end; !ec && it != end; it.increment(ec)) {
    const fs::file_status st = it->symlink_status(ec);
    if (ec) break;
    const std::string rel = it->path().lexically_relative(folder).string();
    if (fs::is_directory(st)) w.dirs.push_back(rel);
    else if (fs::is_regular_file(st) || fs::is_symlink(st)) w.files.push_back(rel);
    else w.others.push_back(rel);
  }
  if (ec) w.error = "cannot read it: " + ec.message();
  for (std::vector<std::string>* v : {&w.files, &w.dirs, &w.others}) std::sort(v->begin(), v->end());
  return w;
}

bool contains(const std::vector<std::string>& sorted, const std::string& s) {
  return std::binary_search(sorted.begin(), sorted.end(), s);
}

std::string notOurs(const std::string& entry, bool marked) {
  return "it holds '" + entry + "', which crosscheck did not write" +
         (marked
              ? "; a report is replaced only when it holds nothing else (move that out, or give another folder)"
              : std::string(", and it is not a report (no ") + kReportMarker + " in it); give a new or empty folder");
}

// Whether the existing folder may receive a report, and its own files: empty, or a report crosscheck wrote (its
// marker lists every file in it). Everything else holds a file of the user's: a folder without the marker is never
// replaced, whatever it looks like (a report from before the marker included: it is to be removed by hand).
std::string judgeFolder(const fs::path& folder, std::vector<std::string>* ours) {
  const Walk w = walk(folder);
  if (!w.error.empty()) return w.error;
  if (!w.others.empty()) return "it holds '" + w.others.front() + "', which is not a regular file crosscheck wrote";
  std::vector<std::string> files = w.files;
  const bool marked = contains(files, kReportMarker);
  if (marked) files.erase(std::find(files.begin(), files.end(), kReportMarker));
  std::set<std::string> listed(files.begin(), files.end());
  if (marked) {
    const std::optional<std::set<std::string>> m = readMarker(folder);
    if (!m)
      return std::string("its ") + kReportMarker + " is not one crosscheck wrote, so nothing in the folder is replaced";
    listed = *m;
    listed.insert(kMutantsFile);  // scripts/mutants' file: carried over, never written by crosscheck
  } else if (!w.files.empty()) {
    return notOurs(w.files.front(), false);
  } else if (w.files.empty() && !w.dirs.empty()) {
    return notOurs(w.dirs.front() + "/", false);
  }
  std::set<std::string> folders;  // the folders on the way to a listed file: crosscheck made them
  for (const std::string& f : listed)
    for (fs::path d = fs::path(f).parent_path(); !d.empty(); d = d.parent_path()) folders.insert(d.string());
  for (const std::string& f : files)
    if (!listed.count(f)) return notOurs(f, marked);
  for (const std::string& d : w.dirs) {
    if (!folders.count(d)) return notOurs(d + "/", marked);
    if (::access((folder / d).c_str(), W_OK) != 0) return "no permission to write in '" + (folder / d).string() + "'";
  }
  *ours = files;
  return "";
}

// Removes crosscheck's own files (a link itself, never what it points to), the folders that leaves empty, the marker,
// and the folder when nothing else is left in it. Returns whether the folder is gone.
bool removeOwnFiles(const fs::path& folder, const std::vector<std::string>& files) {
  std::error_code ec;
  std::set<fs::path> dirs;
  for (const std::string& f : files) {
    fs::remove(folder / f, ec);
    for (fs::path d = fs::path(f).parent_path(); !d.empty(); d = d.parent_path()) dirs.insert(d);
  }
  for (auto d = dirs.rbegin(); d != dirs.rend(); ++d) ::rmdir((folder / *d).c_str());  // deepest first; non-empty stays
  fs::remove(folder / kReportMarker, ec);
  return ::rmdir(folder.c_str()) == 0;
}

// The pid in ".crosscheck-tmp-<pid>" or ".crosscheck-old-<pid>" (exactly: digits, no leading zero), else 0.
pid_t leftoverPid(const std::string& name, bool* tmp) {
  *tmp = name.rfind(kTmpPrefix, 0) == 0;
  if (!*tmp && name.rfind(kOldPrefix, 0) != 0) return 0;
  const std::string digits = name.substr(std::strlen(kTmpPrefix));  // both prefixes have 16 characters
  if (digits.empty() || digits.size() > 9 || digits[0] == '0' ||
      digits.find_first_not_of("0123456789") != std::string::npos)
    return 0;
  return static_cast<pid_t>(std::stol(digits));
}

// The files of `folder` its marker lists; none in a folder without a marker crosscheck wrote.
std::vector<std::string> ownFiles(const fs::path& folder) {
  const Walk w = walk(folder);
  std::vector<std::string> own;
  if (!w.error.empty()) return own;
  if (const std::optional<std::set<std::string>> listed = readMarker(folder)) {
    for (const std::string& f : w.files)
      if (listed->count(f)) own.push_back(f);
  }
  return own;
}

// A former report moved aside: only its own files go; a file of the user's keeps the folder (and is said).
void removeOldReport(const fs::path& old, const std::vector<std::string>& files) {
  if (removeOwnFiles(old, files)) return;
  std::cerr << "crosscheck: '" << old.string() << "' holds files crosscheck did not write; they were left there\n";
}
}  // namespace

std::string reportMarkerText(const std::set<std::string>& files) {
  std::string s = std::string(kMarkerHeader) + "\n";
  for (const std::string& f : files) s += f + "\n";
  return s;
}

std::optional<std::set<std::string>> reportFolderFiles(const std::string& folder) {
  std::error_code ec;
  if (!fs::is_directory(folder, ec)) return std::nullopt;
  return readMarker(folder);
}

OutputFolder inspectOutputFolder(const std::string& out) {
  OutputFolder f;
  f.target = targetOf(out);
  std::error_code ec;
  const fs::file_status st = fs::symlink_status(f.target, ec);
  const fs::path parent = f.target.parent_path();
  if (fs::is_symlink(st)) {
    f.problem = "it is a symbolic link, and links are never followed: give the folder itself";
  } else if (fs::exists(st) && !fs::is_directory(st)) {
    f.problem = "it is a file, not a folder";
  } else if (fs::exists(st)) {
    f.exists = true;
    if (::access(f.target.c_str(), W_OK) != 0) f.problem = "no permission to write in '" + f.target.string() + "'";
    else if (::access(parent.c_str(), W_OK) != 0)
      f.problem = "no permission to write in '" + parent.string() + "' (the new report is written there first)";
    else f.problem = judgeFolder(f.target, &f.files);
  } else {  // the nearest existing folder on the way must be one, and writable
    fs::path p = parent;
    while (!fs::exists(fs::symlink_status(p, ec)) && p.has_parent_path() && p != p.parent_path()) p = p.parent_path();
    if (!fs::is_directory(p, ec)) f.problem = "'" + p.string() + "' is not a folder";
    else if (::access(p.c_str(), W_OK) != 0) f.problem = "no permission to write in '" + p.string() + "'";
  }
  return f;
}

std::string outputFolderProblem(const std::string& out, const std::string& flag) {
  const OutputFolder f = inspectOutputFolder(out);
  return f.problem.empty() ? ""
                           : "(command line):1:1: " + flag + ": cannot write the report in '" + out + "': " + f.problem;
}

void checkOutputFolder(const std::string& out, const std::string& flag) {
  const std::string problem = outputFolderProblem(out, flag);
  if (!problem.empty()) throw InputError({problem});
}

void removeLeftovers(const std::string& out) {
  const fs::path parent = targetOf(out).parent_path();
  std::error_code ec;
  std::vector<std::pair<fs::path, bool>> dead;  // collected first: the folder is not changed while it is read
  for (fs::directory_iterator it(parent, ec), end; !ec && it != end; it.increment(ec)) {
    bool tmp = false;
    const pid_t pid = leftoverPid(it->path().filename().string(), &tmp);
    if (pid <= 0 || pid == ::getpid() || !fs::is_directory(it->symlink_status(ec))) continue;
    if (::kill(pid, 0) != 0 && errno == ESRCH) dead.emplace_back(it->path(), tmp);
  }
  for (const auto& [folder, tmp] : dead) {
    if (tmp) fs::remove_all(folder, ec);  // a temporary folder holds only what its run wrote
    else removeOldReport(folder, ownFiles(folder));
  }
}

StagedReport::StagedReport(const std::string& out)
    : target_(targetOf(out)), tmp_(target_.parent_path() / (kTmpPrefix + std::to_string(::getpid()))) {
  std::error_code ec;
  fs::create_directories(target_.parent_path(), ec);
  if (ec) failWriting(target_.parent_path(), ec.value());
  fs::remove_all(tmp_, ec);  // the name is this process's: a dead process of the same pid left it
  if (::mkdir(tmp_.c_str(), 0777) != 0) failWriting(tmp_, errno);
}

StagedReport::~StagedReport() {
  std::error_code ec;
  fs::remove_all(tmp_, ec);
}

void StagedReport::write(const std::string& relative, const std::string& text) {
  const fs::path p = tmp_ / relative;
  std::error_code ec;
  fs::create_directories(p.parent_path(), ec);
  if (ec) failWriting(p.parent_path(), ec.value());
  writeNewFile(p, text);
  files_.insert(relative);
}

void StagedReport::carryOver(const std::string& relative) {
  const fs::path from = target_ / relative, to = tmp_ / relative;
  std::error_code ec;
  const fs::file_status st = fs::symlink_status(from, ec);
  if (fs::is_symlink(st)) {  // a link stays a link: what it points to is neither read nor copied
    const fs::path link = fs::read_symlink(from, ec);
    if (!ec) fs::create_symlink(link, to, ec);
    if (ec) failWriting(to, ec.value());
    files_.insert(relative);
  } else if (fs::is_regular_file(st)) {
    std::ifstream f(from, std::ios::binary);
    std::stringstream text;
    text << f.rdbuf();
    if (!f.is_open() || f.bad()) throw std::runtime_error("writing the report: cannot read " + from.string());
    write(relative, text.str());
  }
}

void StagedReport::writeMarker(const std::set<std::string>& files) {
  writeNewFile(tmp_ / kReportMarker, reportMarkerText(files));
}

void StagedReport::replace(const std::vector<std::string>& carried) {
  const OutputFolder now = inspectOutputFolder(target_.string());  // again: the folder may have changed during the run
  if (!now.problem.empty())
    throw std::runtime_error("writing the report: cannot replace " + target_.string() + ": " + now.problem);
  for (const std::string& f : carried)
    if (contains(now.files, f)) carryOver(f);
  writeMarker(files_);
  const fs::path old = target_.parent_path() / (kOldPrefix + std::to_string(::getpid()));
  if (fs::exists(fs::symlink_status(old))) removeOldReport(old, ownFiles(old));  // a dead process of this pid left it
  if (now.exists && ::rename(target_.c_str(), old.c_str()) != 0) failWriting(target_, errno);
  if (::rename(tmp_.c_str(), target_.c_str()) != 0) {
    const int err = errno;
    if (now.exists) ::rename(old.c_str(), target_.c_str());
    failWriting(target_, err);
  }
  if (now.exists) removeOldReport(old, now.files);
}

void StagedReport::add() {
  const OutputFolder now = inspectOutputFolder(target_.string());
  if (!now.problem.empty())
    throw std::runtime_error("writing the report: cannot add to " + target_.string() + ": " + now.problem);
  std::set<std::string> all(now.files.begin(), now.files.end());
  all.insert(files_.begin(), files_.end());
  writeMarker(all);
  if (!now.exists) {
    if (::rename(tmp_.c_str(), target_.c_str()) != 0) failWriting(target_, errno);
    return;
  }
  // The marker first: a file is in the folder only once the marker lists it. A rename replaces a link, not its target.
  std::vector<std::string> order = {kReportMarker};
  order.insert(order.end(), files_.begin(), files_.end());
  for (const std::string& f : order)
    if (::rename((tmp_ / f).c_str(), (target_ / f).c_str()) != 0) failWriting(target_ / f, errno);
}

}  // namespace pba::crosscheck
