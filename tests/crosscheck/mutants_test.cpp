// SPDX-License-Identifier: MIT
// scripts/mutants (docs/tests.md, "Mutants"): --check names a patch that no longer applies, one that changes a file
// outside core/ and a report that lists other patches; bad options are refused in the project's form before anything
// is built, and --out never overwrites a file the script did not write.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <set>
#include <string>

#include "shell.h"

namespace fs = std::filesystem;

namespace {
using pba::testing::freshDir;
using pba::testing::Result;
using pba::testing::slurp;

const fs::path kSource = PBA_SOURCE_DIR;

// A copy of what --check reads (the script, core/, the patches and the report) in a fresh folder.
fs::path copyOfTree(const std::string& name) {
  const fs::path d = freshDir(name);
  for (const char* part : {"scripts", "core", "tests/mutants"}) {
    fs::create_directories((d / part).parent_path());
    fs::copy(kSource / part, d / part, fs::copy_options::recursive);
  }
  // A report that lists exactly these patches (the committed one, or one written here while none is committed).
  fs::create_directories(d / "reports");
  std::set<std::string> names;  // in the order of the patches' names, as the script lists them
  for (const fs::directory_entry& e : fs::directory_iterator(d / "tests/mutants"))
    if (e.path().extension() == ".patch") names.insert(e.path().stem().string());
  std::ofstream report(d / "reports/mutants.md");
  for (const std::string& name : names) report << "| " << name << " | F0 | x | killed | x | 1 |\n";
  return d;
}

void replaceIn(const fs::path& file, const std::string& from, const std::string& to) {
  std::string text = slurp(file);
  const std::size_t at = text.find(from);
  ASSERT_NE(at, std::string::npos) << file << " has no '" << from << "'";
  text.replace(at, from.size(), to);
  std::ofstream(file, std::ios::trunc) << text;
}

TEST(Mutants, CheckPassesOnTheTree) {
  const fs::path d = copyOfTree("mut_ok");
  const Result r = pba::testing::shell(d, "scripts/mutants --check");
  EXPECT_EQ(r.code, 0) << r.out << r.err;
}

TEST(Mutants, CheckNamesAPatchThatDrifted) {
  const fs::path d = copyOfTree("mut_drift");
  replaceIn(d / "core/response/point_plane.cpp", "  return vT - restitution * vN;", "  return vT - vN * restitution;");
  const Result r = pba::testing::shell(d, "scripts/mutants --check");
  EXPECT_EQ(r.code, 4) << r.out << r.err;
  EXPECT_NE(r.err.find("tests/mutants/01-"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find(".patch:1:1: patch: does not apply to the tree"), std::string::npos) << r.err;
}

TEST(Mutants, CheckRefusesAPatchOutsideCore) {
  const fs::path d = copyOfTree("mut_outside");
  fs::create_directories(d / "crosscheck");
  std::ofstream(d / "crosscheck/x.cpp") << "int x = 1;\n";
  std::ofstream(d / "tests/mutants/99-outside.patch")
      << "defect: not in core\nformula: F1\ndiff --git a/crosscheck/x.cpp b/crosscheck/x.cpp\n--- a/crosscheck/x.cpp\n"
         "+++ b/crosscheck/x.cpp\n@@ -1 +1 @@\n-int x = 1;\n+int x = 2;\n";
  const Result r = pba::testing::shell(d, "scripts/mutants --check");
  EXPECT_EQ(r.code, 4) << r.out << r.err;
  EXPECT_NE(r.err.find("99-outside.patch:1:1: patch: it changes 'crosscheck/x.cpp'"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("reports/mutants.md:1:1: mutants: it does not list exactly the patches"), std::string::npos)
      << r.err;
}

TEST(Mutants, BadOptionsAreRefusedAndNoFileOverwritten) {
  const fs::path d = freshDir("mut_options");
  std::ofstream(d / "mine.md") << "mine\n";
  const std::string script = "'" + (kSource / "scripts/mutants").string() + "'";
  const struct {
    std::string args, says;
  } cases[] = {{"--jobs 0", "(command line):1:1: --jobs: '0' is not a whole number in [1, 999]"},
               {"--only 7", "(command line):1:1: --only: '7' is not a two-digit mutant number"},
               {"--only 99", "(command line):1:1: --only: there is no mutant 99"},
               {"--out mine.md", "(command line):1:1: --out: 'mine.md' exists and is not a report this script wrote"},
               {"--frobnicate", "(command line):1:1: --frobnicate: unknown option"}};
  for (const auto& c : cases) {
    const Result r = pba::testing::shell(d, script + " " + c.args);
    EXPECT_EQ(r.code, 4) << c.args << "\n" << r.err;
    EXPECT_NE(r.err.find(c.says), std::string::npos) << c.args << "\n" << r.err;
    EXPECT_NE(r.err.find("nothing was run or written"), std::string::npos) << r.err;
  }
  EXPECT_EQ(slurp(d / "mine.md"), "mine\n");
}
}  // namespace
