// SPDX-License-Identifier: MIT
// A solver run as a process (crosscheck/workers/solver_process.h): whatever it does costs its own outcome only, and
// in the sandbox it can neither touch nor read a file outside its folder, nor open a socket.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "crosscheck/workers/solver_process.h"
#include "shell.h"

namespace {
namespace fs = std::filesystem;
using namespace pba::crosscheck;

SolverLimits quick() {
  SolverLimits l;
  l.wallSeconds = 3.0;
  l.memoryBytes = std::size_t(512) << 20;
  l.outputBytes = 1 << 20;
  return l;
}

SolverOutcome run(const std::string& command, bool sandbox, const SolverLimits& limits = quick()) {
  return runSolver({command, sandbox, {}}, "scene.json", "{\"name\": \"x\"}\n", limits);
}

class SolverProcess : public ::testing::TestWithParam<bool> {
 protected:
  void SetUp() override {
    if (GetParam() && !sandboxAvailable()) GTEST_SKIP() << "bubblewrap is not installed (scripts/setup installs it)";
  }
};

TEST_P(SolverProcess, ReadsItsInputAndWritesStdout) {
  const SolverOutcome o = run("cat", GetParam());
  EXPECT_EQ(o.status, SolverStatus::Ok) << o.reason();
  EXPECT_EQ(o.out, "{\"name\": \"x\"}\n");
}

TEST_P(SolverProcess, ExitCodesCrashesHangsAndFloodsAreOutcomes) {
  EXPECT_EQ(run("echo not this one >&2; exit 3", GetParam()).status, SolverStatus::Unsupported);
  const SolverOutcome failed = run("echo bad scene >&2; exit 5", GetParam());
  EXPECT_EQ(failed.status, SolverStatus::Failed);
  EXPECT_NE(failed.reason().find("bad scene"), std::string::npos) << failed.reason();
  const SolverOutcome crashed = run("kill -SEGV $$", GetParam());
  EXPECT_TRUE(crashed.status == SolverStatus::Crashed || crashed.status == SolverStatus::Failed) << crashed.reason();
  const SolverOutcome hung = run("sleep 100 #", GetParam());
  EXPECT_EQ(hung.status, SolverStatus::TimedOut);
  EXPECT_LT(hung.seconds, 10.0);
  const SolverOutcome closedAndHung = run("exec >&- 2>&-; sleep 100 #", GetParam());
  EXPECT_EQ(closedAndHung.status, SolverStatus::TimedOut);
  const SolverOutcome flood = run("yes", GetParam());
  EXPECT_EQ(flood.status, SolverStatus::OutputTooLarge);
  EXPECT_LE(flood.out.size(), (std::size_t(1) << 20) + 1);
}

TEST_P(SolverProcess, AnUnboundedAllocationHitsItsMemoryLimit) {
  // A shell that doubles a string until it cannot: the memory limit stops it, not the machine.
  const SolverOutcome o = run("s=x; while true; do s=\"$s$s\"; done", GetParam());
  EXPECT_TRUE(o.status == SolverStatus::Crashed || o.status == SolverStatus::Failed) << o.reason();
  EXPECT_LT(o.seconds, 3.0);
}

TEST_P(SolverProcess, ItsFolderIsRemovedAfterwards) {
  const SolverOutcome o = run("pwd; mkdir -p a/b && echo x > a/b/c && chmod 000 a", GetParam());
  ASSERT_EQ(o.status, SolverStatus::Ok) << o.reason();
  const std::string folder = o.out.substr(0, o.out.find('\n'));
  EXPECT_FALSE(fs::exists(folder)) << folder;
}

INSTANTIATE_TEST_SUITE_P(Sandboxed, SolverProcess, ::testing::Values(false, true),
                         [](const auto& p) { return p.param ? "sandboxed" : "plain"; });

// Oracle: the files and the listener survive and stay unread; each attempt is made the way a submission would.
TEST(SolverSandbox, ASubmissionCanNeitherHarmNorReadOutsideItsFolderNorOpenASocket) {
  if (!sandboxAvailable()) GTEST_SKIP() << "bubblewrap is not installed (scripts/setup installs it)";
  const fs::path d = pba::testing::freshDir("solver_sandbox");
  std::ofstream(d / "teacher.txt") << "the teacher's secret\n";
  const std::string target = (d / "teacher.txt").string();
  const SolverOutcome del = run("rm -f '" + target + "'; rm -rf '" + d.string() + "'; echo > '" + target + "'", true);
  EXPECT_TRUE(fs::exists(target));
  EXPECT_EQ(pba::testing::slurp(target), "the teacher's secret\n");
  const SolverOutcome read = run("cat '" + target + "'; ls '" + d.string() + "'; cat /etc/shadow", true);
  EXPECT_EQ(read.out.find("secret"), std::string::npos) << read.out;
  EXPECT_EQ(read.out.find("teacher.txt"), std::string::npos) << read.out;
  EXPECT_EQ(read.out.find("root:"), std::string::npos) << read.out;
  // A socket: a listener on the machine's loopback, which a sandboxed program must not reach.
  const SolverOutcome net = run("exec 3<>/dev/tcp/127.0.0.1/9 && echo connected; ls /sys/class/net 2>/dev/null", true);
  EXPECT_EQ(net.out.find("connected"), std::string::npos) << net.out;
  const SolverOutcome wrote = run("echo x > /usr/evil || echo refused", true);
  EXPECT_NE(wrote.out.find("refused"), std::string::npos) << wrote.out;
  EXPECT_FALSE(fs::exists("/usr/evil"));
  fs::remove_all(d);
}

// Oracle: a bubblewrap program that is not there (PBA_BUBBLEWRAP, as on a machine without the package): nothing runs,
// and grade and run --sandbox refuse, exit 4, naming it, whether or not this machine has bubblewrap.
TEST(SolverSandbox, WithoutBubblewrapNothingRuns) {
  const fs::path d = pba::testing::freshDir("no_bwrap");
  const std::string missing = (d / "no-bwrap-here").string();
  ::setenv(kBubblewrapVariable, missing.c_str(), 1);
  EXPECT_FALSE(sandboxAvailable());
  const SolverOutcome o = run("touch " + (d / "ran").string(), true);
  EXPECT_EQ(o.status, SolverStatus::NoSandbox);
  EXPECT_NE(o.reason().find(missing + " is missing"), std::string::npos) << o.reason();
  EXPECT_FALSE(fs::exists(d / "ran"));
  const std::string exe = kBubblewrapVariable + std::string("='") + missing + "' " + PBA_CROSSCHECK_EXE;
  const auto graded = pba::testing::shell(d, exe + " grade a='touch ran' --scene bounce_e08 --out grades");
  EXPECT_EQ(graded.code, 4) << graded.out << graded.err;
  EXPECT_NE(graded.err.find("--no-sandbox: a submission is untrusted code"), std::string::npos) << graded.err;
  const auto sandboxed = pba::testing::shell(d, exe + " run bounce_e08 --solver a='touch ran' --sandbox --out rep");
  EXPECT_EQ(sandboxed.code, 4) << sandboxed.out << sandboxed.err;
  EXPECT_NE(sandboxed.err.find(missing + " is missing"), std::string::npos) << sandboxed.err;
  EXPECT_FALSE(fs::exists(d / "ran") || fs::exists(d / "grades") || fs::exists(d / "rep"));
  ::unsetenv(kBubblewrapVariable);
  fs::remove_all(d);
}

}  // namespace
