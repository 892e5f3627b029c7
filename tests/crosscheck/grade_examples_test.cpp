// SPDX-License-Identifier: MIT
// Issue 15's acceptance: the example solvers a student starts from (crosscheck/cli/examples/cpp_solver and
// python_solver), correct and with classic mistakes switched on by an `options` file beside `solve`, graded by
// `crosscheck grade -j 2` on the whole suite, sandboxed where bubblewrap can make a sandbox. The correct ones pass
// every scene they take; each mistaken one fails and the gradebook names its mistake. The twelve mistakes are shared
// between the two languages (each once), so the test grades 14 submissions and not 26: a mistake's code is the same
// idea in both, and each language's correct run is checked on the whole suite.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "crosscheck/cli/verify_models.h"
#include "crosscheck/profiles/profile_registry.h"
#include "crosscheck/workers/solver_process.h"
#include "shell.h"

namespace {
namespace fs = std::filesystem;
using namespace pba::crosscheck;

// A submission folder: the example's files, and an `options` file holding `options`.
void submission(const fs::path& folder, const std::vector<fs::path>& files, const std::string& options) {
  fs::create_directories(folder);
  for (const fs::path& f : files) fs::copy(f, folder / (f.filename() == "cpp_solver" ? "solve" : f.filename()));
  std::ofstream(folder / "options") << options << "\n";
}

// The Python example's files: `solve` and every module beside it.
std::vector<fs::path> pythonFiles() {
  std::vector<fs::path> files;
  for (const fs::directory_entry& e : fs::directory_iterator(PBA_PYTHON_SOLVER_DIR))
    if (e.path().filename() == "solve" || e.path().extension() == ".py") files.push_back(e.path());
  return files;
}

struct BookLine {
  int scenes = 0, passed = 0, failed = 0, errors = 0, notApplicable = 0;
  std::string mistakes;
};

std::map<std::string, BookLine> readGradebook(const fs::path& csv) {
  std::map<std::string, BookLine> book;
  std::istringstream lines(pba::testing::slurp(csv));
  std::string line;
  std::getline(lines, line);  // the header
  while (std::getline(lines, line)) {
    std::vector<std::string> cells;
    std::istringstream fields(line);
    for (std::string cell; std::getline(fields, cell, ',');) cells.push_back(cell);
    if (cells.size() < 6) continue;
    book[cells[0]] = {std::stoi(cells[1]), std::stoi(cells[2]), std::stoi(cells[3]),
                      std::stoi(cells[4]), std::stoi(cells[5]), cells.size() > 6 ? cells[6] : ""};
  }
  return book;
}

// What the gradebook must name for a mistake: its hint model after core's scheme, or for new-velocity (the
// semi-implicit update claimed as F4) the other scheme.
std::string expectedName(const std::string& mistake) {
  const std::string core = profilesFor(kVerifyAs).front();
  return mistake == "new-velocity" ? otherScheme(core) : core + "+" + mistake;
}

TEST(GradeExamples, CorrectAndMistakenExampleSolversOnTheWholeSuite) {
  const fs::path d = pba::testing::freshDir("grade_examples");
  const std::vector<fs::path> cpp = {PBA_CPP_SOLVER_EXE}, python = pythonFiles();
  ASSERT_FALSE(python.empty());
  const std::vector<std::string> cppMistakes = {"no-correction", "whole-restitution", "e-for-one-plus-e",
                                                "no-radius",     "angular-sign",      "corner-inertia"},
                                 pyMistakes = {"depth-correction", "separating-impulse", "force-not-over-mass",
                                               "gravity-sign",     "no-inverse-inertia", "new-velocity"};
  std::map<std::string, std::string> mistakeOf;  // submission -> its mistake
  submission(d / "cpp", cpp, "");
  submission(d / "py", python, "");
  std::string args = "cpp py";
  for (const auto& [lang, files, mistakes] : {std::tuple{"cpp", cpp, cppMistakes}, {"py", python, pyMistakes}})
    for (const std::string& m : mistakes) {
      const std::string name = std::string(lang) + "-" + m;
      submission(d / name, files, "--mistake " + m);
      mistakeOf[name] = m, args += " " + name;
    }
  const auto r = pba::testing::shell(d, std::string(PBA_CROSSCHECK_EXE) + " grade " + args + " --out grades -j 2" +
                                            (sandboxAvailable() ? "" : " --no-sandbox"));
  EXPECT_EQ(r.code, 1) << r.out << r.err;  // the mistaken ones fail
  const std::map<std::string, BookLine> book = readGradebook(d / "grades" / "gradebook.csv");
  ASSERT_EQ(book.size(), 2 + mistakeOf.size()) << pba::testing::slurp(d / "grades" / "gradebook.csv");
  for (const char* correct : {"cpp", "py"}) {
    const BookLine& g = book.at(correct);
    SCOPED_TRACE(correct);
    EXPECT_EQ(g.failed, 0);
    EXPECT_EQ(g.errors, 0);
    EXPECT_GE(g.scenes, 40);  // of the suite's 43, the two whose checks no file can pass are not "taken"
    EXPECT_EQ(g.mistakes, "");
  }
  EXPECT_EQ(book.at("cpp").passed, book.at("py").passed);  // the same rows, all passed
  for (const auto& [name, mistake] : mistakeOf) {
    const BookLine& g = book.at(name);
    SCOPED_TRACE(name);
    EXPECT_GT(g.failed, 0);
    EXPECT_EQ(g.errors, 0);
    EXPECT_NE((" " + g.mistakes + " ").find(" " + expectedName(mistake) + " "), std::string::npos) << g.mistakes;
  }
  fs::remove_all(d);
}
}  // namespace
