// SPDX-License-Identifier: MIT
// IndependentOracle.* (the scans): the reference (crosscheck/oracle) and the measures (crosscheck/metrics) share no
// code with the solver they judge, so a defect in core cannot move `core` and its reference together. Three locks,
// each of which the old tree breaks: the sources include only core's API headers (core/api/), the two stages link
// only core's API library (pba_api, not pba_core), and their archives use no symbol that pba_core defines (which
// catches a function declared by hand as well as an include).
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"  // <regex>'s own std::function moves at -O1 (see layout_test)
#endif
#include <gtest/gtest.h>

#include <cctype>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace {
namespace fs = std::filesystem;

/// The stages whose independence from core's solver is checked (crosscheck/<stage>/ and pba_cc_<stage>).
const std::vector<std::string> kJudgingStages = {"oracle", "metrics"};

std::string readFile(const fs::path& p) {
  std::ifstream in(p);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

std::string joined(const std::vector<std::string>& lines) {
  std::string s;
  for (const std::string& l : lines) s += l + "\n";
  return s;
}

/// The includes of core/ in `text` (file `path`) that are not core's API (core/api/), one "path:line: ..." each.
std::vector<std::string> coreIncludeProblems(const std::string& path, const std::string& text) {
  static const std::regex include(R"(^\s*#\s*include\s*["<]core/([^">]*)[">])");
  std::vector<std::string> problems;
  std::istringstream lines(text);
  int number = 0;
  for (std::string line; std::getline(lines, line);) {
    ++number;
    std::smatch m;
    if (std::regex_search(line, m, include) && m[1].str().rfind("api/", 0) != 0)
      problems.push_back(path + ":" + std::to_string(number) + ": #include \"core/" + m[1].str() +
                         "\": only core's API (core/api/) may be used; the solver's code is what is judged");
  }
  return problems;
}

/// The text of `pba_crosscheck_stage(<stage> ...)` in a CMakeLists, up to its closing parenthesis ("" if absent).
std::string stageCall(const std::string& cmake, const std::string& stage) {
  const std::string head = "pba_crosscheck_stage(" + stage;
  std::size_t at = cmake.find(head);
  while (at != std::string::npos && std::isalnum(static_cast<unsigned char>(cmake[at + head.size()])))
    at = cmake.find(head, at + 1);  // "oracle" must not match "oracles"
  if (at == std::string::npos) return "";
  return cmake.substr(at, cmake.find(')', at) - at + 1);
}

/// Whether a stage's call links core's solver library.
bool linksCoreSolver(const std::string& call) { return std::regex_search(call, std::regex(R"(\bpba_core\b)")); }

/// Output of a shell command ("" if it cannot run).
std::string commandOutput(const std::string& command) {
  std::string out;
  if (FILE* p = popen(command.c_str(), "r")) {
    char buffer[4096];
    for (std::size_t n; (n = std::fread(buffer, 1, sizeof buffer, p)) > 0;) out.append(buffer, n);
    pclose(p);
  }
  return out;
}

/// The symbols of `nm -P` output whose type is in `types` (archive member headers skipped).
std::set<std::string> symbolsOfType(const std::string& nmOutput, const std::string& types) {
  std::set<std::string> out;
  std::istringstream lines(nmOutput);
  for (std::string line; std::getline(lines, line);) {
    std::istringstream fields(line);
    std::string name, type;
    if (fields >> name >> type && type.size() == 1 && types.find(type[0]) != std::string::npos) out.insert(name);
  }
  return out;
}

TEST(IndependentOracle, OracleAndMetricsIncludeOnlyCoreApi) {
  std::vector<std::string> problems;
  std::size_t scanned = 0;
  for (const std::string& stage : kJudgingStages) {
    for (const fs::directory_entry& e : fs::directory_iterator(fs::path(PBA_SOURCE_DIR) / "crosscheck" / stage)) {
      if (e.path().extension() != ".h" && e.path().extension() != ".cpp") continue;
      const std::vector<std::string> found =
          coreIncludeProblems("crosscheck/" + stage + "/" + e.path().filename().string(), readFile(e.path()));
      problems.insert(problems.end(), found.begin(), found.end());
      ++scanned;
    }
  }
  EXPECT_GE(scanned, 15u);  // the folders were found
  EXPECT_TRUE(problems.empty()) << joined(problems);
}

// The rule on made-up text: core's collision, response, rigid2d and engine headers are caught, its API is not.
TEST(IndependentOracle, IncludeRuleCatchesCoreSolverHeaders) {
  const std::string text =
      "#include \"core/api/scene.h\"\n#include \"core/collision/polygon_contact.h\"\n"
      "  #  include \"core/response/rigid_impulse.h\"  // F27\n#include <core/rigid2d/rigid_body.h>\n"
      "#include \"core/engine/rigid_world.h\"\n#include \"crosscheck/oracle/rigid_contact_oracle.h\"\n";
  const std::vector<std::string> problems = coreIncludeProblems("crosscheck/oracle/x.cpp", text);
  ASSERT_EQ(problems.size(), 4u) << joined(problems);
  EXPECT_EQ(problems[0].rfind("crosscheck/oracle/x.cpp:2: #include \"core/collision/polygon_contact.h\"", 0), 0u);
  EXPECT_EQ(problems[3].rfind("crosscheck/oracle/x.cpp:5: #include \"core/engine/rigid_world.h\"", 0), 0u);
}

TEST(IndependentOracle, OracleAndMetricsLinkOnlyCoreApi) {
  const std::string cmake = readFile(fs::path(PBA_SOURCE_DIR) / "crosscheck" / "CMakeLists.txt");
  for (const std::string& stage : kJudgingStages) {
    const std::string call = stageCall(cmake, stage);
    ASSERT_FALSE(call.empty()) << "no pba_crosscheck_stage(" << stage << " ...) in crosscheck/CMakeLists.txt";
    EXPECT_FALSE(linksCoreSolver(call)) << "crosscheck/CMakeLists.txt: stage " << stage
                                        << " links pba_core (core's solver); it may link pba_api only:\n"
                                        << call;
    EXPECT_NE(call.find("pba_api"), std::string::npos) << call;
  }
  EXPECT_TRUE(
      linksCoreSolver(stageCall("pba_crosscheck_stage(oracle\n  SOURCES a.cpp\n  LIBS_PUBLIC pba_core)", "oracle")));
  EXPECT_FALSE(linksCoreSolver("pba_crosscheck_stage(oracle LIBS_PUBLIC pba_api pba_core_tests_data)"));
}

// The link itself: no undefined symbol of the two archives is one that core's solver archive defines (functions
// and data, not the weak inline and template copies every object may carry).
TEST(IndependentOracle, OracleAndMetricsUseNoSymbolOfCoreSolver) {
  const std::string nm = PBA_NM;
  if (nm.empty()) GTEST_SKIP() << "CMake found no nm (CMAKE_NM) to list the archives' symbols";
  const std::set<std::string> core = symbolsOfType(
      commandOutput("'" + nm + "' -P -g --defined-only '" + std::string(PBA_CORE_ARCHIVE) + "'"), "TDBRSG");
  ASSERT_GT(core.size(), 50u) << "nm listed too few symbols of " << PBA_CORE_ARCHIVE;
  std::vector<std::string> problems;
  for (const char* archive : {PBA_ORACLE_ARCHIVE, PBA_METRICS_ARCHIVE}) {
    const std::set<std::string> used =
        symbolsOfType(commandOutput("'" + nm + "' -P -u '" + std::string(archive) + "'"), "U");
    EXPECT_GT(used.size(), 10u) << "nm listed too few undefined symbols of " << archive;
    for (const std::string& s : used)
      if (core.count(s)) problems.push_back(std::string(archive) + " uses " + s + " (c++filt names it)");
  }
  EXPECT_TRUE(problems.empty()) << joined(problems);
}

}  // namespace
