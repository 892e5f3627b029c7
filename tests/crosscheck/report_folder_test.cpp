// SPDX-License-Identifier: MIT
// The report folder (report.cpp, "The report folder"): --out never deletes or overwrites a file crosscheck did not
// write, every write is checked (a file size limit is exit 3 with the old report intact), the leftovers of dead runs
// are removed and those of live ones kept, links are never followed, and bench checks its arguments before it runs.
#include <gtest/gtest.h>

#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <string>

#include "crosscheck/report/report_folder.h"
#include "shell.h"

namespace fs = std::filesystem;

namespace {
using pba::testing::freshDir;
using pba::testing::Result;
using pba::testing::slurp;

Result run(const fs::path& dir, const std::string& args) {
  return pba::testing::shell(dir, "'" PBA_CROSSCHECK_EXE "' --scenes '" PBA_SCENES_DIR "' " + args);
}

// Every entry under `folder` (links not followed) with its content, a link as "-> target": to compare byte for byte.
std::map<std::string, std::string> snapshot(const fs::path& folder) {
  std::map<std::string, std::string> s;
  for (auto it = fs::recursive_directory_iterator(folder); it != fs::recursive_directory_iterator(); ++it) {
    const std::string rel = it->path().lexically_relative(folder).string();
    if (it->is_symlink()) s[rel] = "-> " + fs::read_symlink(it->path()).string();
    else if (it->is_directory()) s[rel + "/"] = "";
    else s[rel] = slurp(it->path());
  }
  return s;
}

bool hasLeftover(const fs::path& dir) {
  for (const fs::directory_entry& e : fs::directory_iterator(dir))
    if (e.path().filename().string().rfind(".crosscheck-", 0) == 0) return true;
  return false;
}

// A pid that no process has: a child that has exited and been reaped.
pid_t deadPid() {
  const pid_t pid = ::fork();
  if (pid == 0) ::_exit(0);
  ::waitpid(pid, nullptr, 0);
  return pid;
}

TEST(ReportFolder, UserFolderIsRefusedAndItsFileKept) {
  const fs::path d = freshDir("rf_user");
  fs::create_directories(d / "x");
  std::ofstream(d / "x" / "precious") << "mine\n";
  const Result r = run(d, "run free_fall --engine core --out x");
  EXPECT_EQ(r.code, 4) << r.out << r.err;
  EXPECT_NE(
      r.err.find("(command line):1:1: --out: cannot write the report in 'x': it holds 'precious', which crosscheck "
                 "did not write"),
      std::string::npos)
      << r.err;
  EXPECT_EQ(snapshot(d / "x"), (std::map<std::string, std::string>{{"precious", "mine\n"}}));
  EXPECT_FALSE(hasLeftover(d));
}

TEST(ReportFolder, ScenesFolderAndWorkingFolderAreRefused) {
  const fs::path d = freshDir("rf_scenes");
  fs::copy(PBA_SCENES_DIR, d / "scenes", fs::copy_options::recursive);
  const auto before = snapshot(d / "scenes");
  EXPECT_EQ(run(d, "run free_fall --engine core --out scenes").code, 4);
  EXPECT_EQ(run(d / "scenes", "run free_fall --engine core --out .").code, 4);
  fs::remove(d / "scenes" / "out.txt"), fs::remove(d / "scenes" / "err.txt");
  EXPECT_EQ(snapshot(d / "scenes"), before);
}

TEST(ReportFolder, FileAndLinkAreRefused) {
  const fs::path d = freshDir("rf_link");
  fs::create_directories(d / "real");
  fs::create_directory_symlink(d / "real", d / "link");
  std::ofstream(d / "file") << "mine\n";
  Result r = run(d, "run free_fall --engine core --out link");
  EXPECT_EQ(r.code, 4);
  EXPECT_NE(r.err.find("--out: cannot write the report in 'link': it is a symbolic link"), std::string::npos) << r.err;
  r = run(d, "run free_fall --engine core --out file");
  EXPECT_EQ(r.code, 4);
  EXPECT_NE(r.err.find("--out: cannot write the report in 'file': it is a file, not a folder"), std::string::npos)
      << r.err;
  EXPECT_TRUE(fs::is_empty(d / "real"));
  EXPECT_EQ(slurp(d / "file"), "mine\n");
}

// A second run replaces the first report, removing only its files; a file the user added is refused, and kept.
TEST(ReportFolder, SecondRunReplacesTheReportAndRefusesAnAddedFile) {
  const fs::path d = freshDir("rf_second");
  ASSERT_EQ(run(d, "run free_fall --engine core --out rep").code, 0);
  const std::string marker = slurp(d / "rep" / pba::crosscheck::kReportMarker);
  EXPECT_NE(marker.find("\ntrajectories/free_fall/core.csv\n"), std::string::npos) << marker;
  std::set<std::string> listed;  // the marker lists exactly the files of the folder
  for (const auto& [path, text] : snapshot(d / "rep"))
    if (path.back() != '/' && path != pba::crosscheck::kReportMarker) listed.insert(path);
  EXPECT_EQ(marker, pba::crosscheck::reportMarkerText(listed));

  std::ofstream(d / "rep" / "plots" / "notes.txt") << "mine\n";
  const auto before = snapshot(d / "rep");
  Result r = run(d, "run bounce_e08 --engine core --out rep");
  EXPECT_EQ(r.code, 4) << r.out << r.err;
  EXPECT_NE(r.err.find("it holds 'plots/notes.txt', which crosscheck did not write"), std::string::npos) << r.err;
  EXPECT_EQ(snapshot(d / "rep"), before);

  fs::remove(d / "rep" / "plots" / "notes.txt");
  r = run(d, "run bounce_e08 --engine core --out rep");
  EXPECT_LE(r.code, 1) << r.out << r.err;
  EXPECT_FALSE(fs::exists(d / "rep" / "trajectories" / "free_fall"));
  EXPECT_TRUE(fs::exists(d / "rep" / "trajectories" / "bounce_e08" / "core.csv"));
  EXPECT_FALSE(hasLeftover(d));
}

// Oracle: issue 12 item 1: a folder without the marker is never replaced, however much it looks like a report: a
// report whose marker was removed, and a look-alike holding the four top-level files, are both refused intact.
TEST(ReportFolder, FolderWithoutMarkerIsRefusedWhateverItHolds) {
  const fs::path d = freshDir("rf_unmarked");
  ASSERT_EQ(run(d, "run free_fall --engine core --out rep").code, 0);
  fs::remove(d / "rep" / pba::crosscheck::kReportMarker);
  const auto before = snapshot(d / "rep");
  const Result r = run(d, "run free_fall --engine core --out rep");
  EXPECT_EQ(r.code, 4) << r.err;
  EXPECT_NE(r.err.find("it is not a report (no .crosscheck-report in it)"), std::string::npos) << r.err;
  EXPECT_EQ(snapshot(d / "rep"), before);

  fs::create_directories(d / "fake");
  for (const char* f : {"checks.csv", "results.json", "summary.md", "index.html"})
    std::ofstream(d / "fake" / f) << "mine\n";
  EXPECT_EQ(run(d, "run free_fall --engine core --out fake").code, 4);
  EXPECT_EQ(slurp(d / "fake" / "summary.md"), "mine\n");
}

// A marker is trusted only for paths inside its folder: one listing "../precious" replaces nothing.
TEST(ReportFolder, MarkerPointingOutsideIsRefused) {
  const fs::path d = freshDir("rf_hostile");
  fs::create_directories(d / "rep");
  std::ofstream(d / "precious") << "mine\n";
  std::ofstream(d / "rep" / pba::crosscheck::kReportMarker) << pba::crosscheck::reportMarkerText({"../precious"});
  const Result r = run(d, "run free_fall --engine core --out rep");
  EXPECT_EQ(r.code, 4) << r.err;
  EXPECT_NE(r.err.find("is not one crosscheck wrote"), std::string::npos) << r.err;
  EXPECT_EQ(slurp(d / "precious"), "mine\n");
}

// Disk full, tested with a file size limit (RLIMIT_FSIZE): exit 3 naming the path and the system's message, the old
// report intact byte for byte, no temporary folder left.
TEST(ReportFolder, FileSizeLimitIsExitThreeAndTheOldReportStays) {
  const fs::path d = freshDir("rf_fsize");
  ASSERT_EQ(run(d, "run free_fall --engine core --out D").code, 0);
  const auto before = snapshot(d / "D");
  const Result r = pba::testing::shell(
      d, "sh -c \"ulimit -f 64; exec '" PBA_CROSSCHECK_EXE "' --scenes '" PBA_SCENES_DIR "' run free_fall --out D\"");
  EXPECT_EQ(r.code, 3) << r.out << r.err;
  EXPECT_NE(r.err.find("crosscheck: internal error: writing the report: " + d.string() + "/.crosscheck-tmp-"),
            std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find(": File too large"), std::string::npos) << r.err;
  EXPECT_EQ(snapshot(d / "D"), before);
  EXPECT_FALSE(hasLeftover(d));
}

// Leftovers: a dead run's temporary and old folders go (an old report keeps a file of the user's), a live run's stay,
// and neither a name that only looks like one nor a link is touched.
TEST(ReportFolder, LeftoversOfDeadRunsAreRemovedAndLiveOnesKept) {
  const fs::path d = freshDir("rf_leftovers");
  const std::string dead = std::to_string(deadPid()), live = std::to_string(::getpid());
  fs::create_directories(d / (".crosscheck-tmp-" + dead) / "trajectories");
  std::ofstream(d / (".crosscheck-tmp-" + dead) / "trajectories" / "big.csv") << "t\n";
  fs::create_directories(d / (".crosscheck-tmp-" + live));
  fs::create_directories(d / (".crosscheck-tmp-" + dead + "x"));
  const fs::path old = d / (".crosscheck-old-" + std::to_string(deadPid()));
  fs::create_directories(old);
  std::ofstream(old / "checks.csv") << "old\n";
  std::ofstream(old / "mine.txt") << "mine\n";
  std::ofstream(old / pba::crosscheck::kReportMarker) << pba::crosscheck::reportMarkerText({"checks.csv"});
  fs::create_directories(d / "target");
  std::ofstream(d / "target" / "keep") << "mine\n";
  fs::create_directory_symlink(d / "target", d / (".crosscheck-tmp-" + std::to_string(deadPid())));

  ASSERT_EQ(run(d, "run free_fall --engine core --out rep").code, 0);
  EXPECT_FALSE(fs::exists(d / (".crosscheck-tmp-" + dead)));
  EXPECT_TRUE(fs::is_directory(d / (".crosscheck-tmp-" + live)));
  EXPECT_TRUE(fs::is_directory(d / (".crosscheck-tmp-" + dead + "x")));
  EXPECT_FALSE(fs::exists(old / "checks.csv"));
  EXPECT_EQ(slurp(old / "mine.txt"), "mine\n");
  EXPECT_EQ(slurp(d / "target" / "keep"), "mine\n");
}

// bench.md a link (in a report bench wrote): a run keeps the link as a link, bench replaces the link, not its target.
TEST(ReportFolder, LinkedBenchFileIsNeverFollowed) {
  const fs::path d = freshDir("rf_benchlink");
  const std::string bench = "bench --sizes 8 --steps 1 --engines core:grid --out rep";
  ASSERT_EQ(run(d, bench).code, 0);
  ASSERT_EQ(run(d, "run free_fall --engine core --out rep").code, 0);
  EXPECT_TRUE(fs::is_regular_file(d / "rep" / "bench.csv"));
  std::ofstream(d / "secret.md") << "secret\n";
  fs::remove(d / "rep" / "bench.md");
  fs::create_symlink(d / "secret.md", d / "rep" / "bench.md");

  ASSERT_EQ(run(d, "run free_fall --engine core --out rep").code, 0);
  EXPECT_TRUE(fs::is_symlink(d / "rep" / "bench.md"));
  EXPECT_EQ(fs::read_symlink(d / "rep" / "bench.md"), d / "secret.md");
  EXPECT_TRUE(fs::exists(d / "rep" / "summary.md"));

  ASSERT_EQ(run(d, bench).code, 0);
  EXPECT_FALSE(fs::is_symlink(d / "rep" / "bench.md"));
  EXPECT_NE(slurp(d / "rep" / "bench.md").find("| core:grid | 8 |"), std::string::npos);
  EXPECT_EQ(slurp(d / "secret.md"), "secret\n");
  EXPECT_TRUE(fs::exists(d / "rep" / "summary.md"));  // bench adds to a report, removes nothing
  EXPECT_FALSE(hasLeftover(d));
}

// bench into a folder of the user's is refused like run, and writes nothing.
TEST(ReportFolder, BenchRespectsTheMarker) {
  const fs::path d = freshDir("rf_benchuser");
  fs::create_directories(d / "x");
  std::ofstream(d / "x" / "precious") << "mine\n";
  const Result r = run(d, "bench --sizes 8 --steps 1 --engines core:grid --out x");
  EXPECT_EQ(r.code, 4) << r.out << r.err;
  EXPECT_NE(r.err.find("(command line):1:1: --out: cannot write the report in 'x': it holds 'precious'"),
            std::string::npos)
      << r.err;
  EXPECT_EQ(snapshot(d / "x"), (std::map<std::string, std::string>{{"precious", "mine\n"}}));
}

// Bad arguments: exit 4 before anything runs (no table, no progress line, no folder).
TEST(ReportFolder, BenchBadArgumentsExitFourWithoutRunning) {
  const fs::path d = freshDir("rf_benchargs");
  std::ofstream(d / "file") << "mine\n";
  const std::string fine = "--engines core:grid --sizes 8 --steps 1 --out rep";
  const std::map<std::string, std::string> cases = {
      {"--engines nonsense --sizes 8 --steps 1 --out rep",
       "--engines: unknown engine 'nonsense'; the engines are core:grid, core:sap, core:brute, bullet, ode, box2d"},
      {"--engines core:nonsense --sizes 8 --steps 1 --out rep", "--engines: unknown engine 'core:nonsense'"},
      {"--engines core:grid --sizes 0 --steps 1 --out rep",
       "--sizes: must be a number of bodies from 1 to 1000000, found 0"},
      {"--engines core:grid --sizes 100,-5 --steps 1 --out rep",
       "--sizes: must be a number of bodies from 1 to 1000000, found -5"},
      {"--engines core:grid --sizes 1000001 --steps 1 --out rep",
       "--sizes: must be a number of bodies from 1 to 1000000, found 1000001"},
      {"--engines core:grid --sizes 8 --steps 0 --out rep",
       "--steps: must be from 1 to 100000 measured steps, found 0"},
      {"--engines core:grid --sizes 8 --steps 100001 --out rep",
       "--steps: must be from 1 to 100000 measured steps, found 100001"},
      {fine + " --scenario nope", "--scenario: expected one of spheres, boxes, grading, found 'nope'"},
      {"--engines core:grid --sizes 8 --steps 1 --out file",
       "--out: cannot write the report in 'file': it is a file, not a folder"}};
  for (const auto& [args, message] : cases) {
    const Result r = run(d, "bench " + args);
    EXPECT_EQ(r.code, 4) << args << "\n" << r.out << r.err;
    EXPECT_NE(r.err.find("(command line):1:1: " + message), std::string::npos) << args << "\n" << r.err;
    EXPECT_EQ(r.err.find("bench:"), std::string::npos) << args << ": it ran\n" << r.err;
    EXPECT_EQ(r.out.find("| engine |"), std::string::npos) << args << ": it ran\n" << r.out;
  }
  EXPECT_FALSE(fs::exists(d / "rep"));
  EXPECT_EQ(slurp(d / "file"), "mine\n");
}

// A read-only --out is bad input before the run. Root may write anywhere: then the command runs as nobody (setpriv).
TEST(ReportFolder, ReadOnlyOutIsExitFourBeforeRunning) {
  std::string as;
  if (::geteuid() == 0) {
    if (std::system("setpriv --version >/dev/null 2>&1") != 0) GTEST_SKIP() << "root, and no setpriv to run as nobody";
    as = "setpriv --reuid=65534 --regid=65534 --clear-groups ";
  }
  const fs::path d = freshDir("rf_readonly");
  fs::create_directories(d / "ro");
  ::chmod((d / "ro").c_str(), 0555);
  const std::string exe = as + "'" PBA_CROSSCHECK_EXE "' --scenes '" PBA_SCENES_DIR "' ";
  const Result bench = pba::testing::shell(d, exe + "bench --sizes 8 --steps 1 --engines core:grid --out ro");
  const Result suite = pba::testing::shell(d, exe + "run free_fall --engine core --out ro");
  ::chmod((d / "ro").c_str(), 0755);
  EXPECT_EQ(bench.code, 4) << bench.err;
  EXPECT_NE(bench.err.find("--out: cannot write the report in 'ro': no permission to write in"), std::string::npos)
      << bench.err;
  EXPECT_EQ(bench.out.find("| engine |"), std::string::npos) << bench.out;
  EXPECT_EQ(suite.code, 4) << suite.err;
  EXPECT_TRUE(fs::is_empty(d / "ro"));
}

// mutants.md, which scripts/mutants writes into the project's report folder without the marker listing it: a run
// keeps it as it is (and bench too), while a folder without the marker that holds one is still not a report.
TEST(ReportFolder, MutantsReportIsCarriedOver) {
  const fs::path d = freshDir("rf_mutants");
  ASSERT_EQ(run(d, "run free_fall --engine core --out rep").code, 0);
  std::ofstream(d / "rep" / "mutants.md") << "score\n";
  const Result again = run(d, "run free_fall --engine core --out rep");
  ASSERT_EQ(again.code, 0) << again.out << again.err;
  EXPECT_EQ(slurp(d / "rep" / "mutants.md"), "score\n");
  EXPECT_TRUE(fs::exists(d / "rep" / "summary.md"));
  ASSERT_EQ(run(d, "bench --sizes 8 --steps 1 --engines core:grid --out rep").code, 0);
  EXPECT_EQ(slurp(d / "rep" / "mutants.md"), "score\n");

  fs::create_directories(d / "mine");
  std::ofstream(d / "mine" / "mutants.md") << "mine\n";
  const Result refused = run(d, "run free_fall --engine core --out mine");
  EXPECT_EQ(refused.code, 4) << refused.out << refused.err;
  EXPECT_NE(refused.err.find("which crosscheck did not write"), std::string::npos) << refused.err;
  EXPECT_EQ(slurp(d / "mine" / "mutants.md"), "mine\n");
  EXPECT_FALSE(hasLeftover(d));
}
}  // namespace
