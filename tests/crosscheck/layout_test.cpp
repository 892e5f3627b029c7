// SPDX-License-Identifier: MIT
// The layout of crosscheck/: one folder per pipeline stage, and a stage includes only itself and the stages before
// it (their order is crosscheck/CMakeLists.txt's, PBA_CROSSCHECK_STAGES); core/ and adapters/ include no stage.
// GCC 12 at -O1 (the asan preset) warns "may be used uninitialized" inside <regex>'s own std::function moves, a false
// positive that -Werror would make fatal; the warning is off for this file only.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

namespace {
namespace fs = std::filesystem;

std::vector<std::string> stageOrder() {
  std::vector<std::string> out;
  std::stringstream list(PBA_CROSSCHECK_STAGES);  // "oracle,metrics,...", in the order of crosscheck/CMakeLists.txt
  for (std::string stage; std::getline(list, stage, ',');) out.push_back(stage);
  return out;
}

/// Place of a stage in `order`; order.size() for a folder that is no stage.
std::size_t rank(const std::vector<std::string>& order, const std::string& stage) {
  return static_cast<std::size_t>(std::find(order.begin(), order.end(), stage) - order.begin());
}

/// The includes of `text` (the file `path`, of stage `stage`; "" outside crosscheck/) that break the rule, one
/// "path:line: message" each: a header of a later stage, or a crosscheck header in no stage folder.
std::vector<std::string> includeProblems(const std::string& path, const std::string& stage, const std::string& text,
                                         const std::vector<std::string>& order) {
  static const std::regex include(R"(^\s*#\s*include\s*["<]crosscheck/([^">]*)[">])");
  std::vector<std::string> problems;
  std::istringstream lines(text);
  int number = 0;
  for (std::string line; std::getline(lines, line);) {
    ++number;
    std::smatch m;
    if (!std::regex_search(line, m, include)) continue;
    const std::string header = m[1];
    const std::string used = header.substr(0, header.find('/'));
    const std::string where = path + ":" + std::to_string(number) + ": #include \"crosscheck/" + header + "\": ";
    if (header.find('/') == std::string::npos || rank(order, used) == order.size())
      problems.push_back(where + "a header of no stage (crosscheck/<stage>/...)");
    else if (stage.empty()) problems.push_back(where + "core/ and adapters/ come before every stage of crosscheck/");
    else if (rank(order, used) > rank(order, stage))
      problems.push_back(where + "stage " + stage + " includes the later stage " + used);
  }
  return problems;
}

std::string readFile(const fs::path& p) {
  std::ifstream in(p);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

bool isSource(const fs::path& p) { return p.extension() == ".h" || p.extension() == ".cpp"; }

std::string joined(const std::vector<std::string>& lines) {
  std::string s;
  for (const std::string& l : lines) s += l + "\n";
  return s;
}

TEST(Layout, StagesAreTheFoldersOfCrosscheck) {
  const std::vector<std::string> order = stageOrder();
  ASSERT_GE(order.size(), 5u);
  std::vector<std::string> problems;
  for (const fs::directory_entry& e : fs::directory_iterator(fs::path(PBA_SOURCE_DIR) / "crosscheck")) {
    const std::string name = e.path().filename().string();
    if (e.is_directory() && name != "scenes" && rank(order, name) == order.size())
      problems.push_back("crosscheck/" + name + "/: a folder that is no stage of crosscheck/CMakeLists.txt");
    if (e.is_regular_file() && isSource(e.path()))
      problems.push_back("crosscheck/" + name + ": a source outside the stage folders");
  }
  EXPECT_TRUE(problems.empty()) << joined(problems);
}

TEST(Layout, NoIncludeFromAStageToALaterOne) {
  const std::vector<std::string> order = stageOrder();
  const fs::path root = PBA_SOURCE_DIR;
  std::vector<std::string> problems;
  std::size_t scanned = 0;
  for (const char* top : {"crosscheck", "core", "adapters"}) {
    for (const fs::directory_entry& e : fs::recursive_directory_iterator(root / top)) {
      if (!e.is_regular_file() || !isSource(e.path())) continue;
      const fs::path relative = fs::relative(e.path(), root);
      // A file of crosscheck/ belongs to the stage of its first folder; core/ and adapters/ to none.
      const std::string stage = std::string(top) == "crosscheck" ? std::next(relative.begin())->string() : "";
      const std::vector<std::string> found = includeProblems(relative.string(), stage, readFile(e.path()), order);
      problems.insert(problems.end(), found.begin(), found.end());
      ++scanned;
    }
  }
  EXPECT_GT(scanned, 50u);
  EXPECT_TRUE(problems.empty()) << joined(problems);
}

// The rule itself, on made-up files: a later stage, a flat header and core including a stage are caught; the
// stage's own and earlier headers are not.
TEST(Layout, IncludeRuleCatchesWhatItShould) {
  const std::vector<std::string> order = {"scene", "run", "report"};
  const std::string text =
      "#include \"crosscheck/scene/loader.h\"\n#include \"crosscheck/run/runner.h\"\n"
      "#include <string>\n  #  include \"crosscheck/report/report.h\"  // formatNumber\n#include "
      "\"crosscheck/flat.h\"\n";
  const std::vector<std::string> problems = includeProblems("crosscheck/run/runner.cpp", "run", text, order);
  ASSERT_EQ(problems.size(), 2u) << joined(problems);
  EXPECT_EQ(problems[0],
            "crosscheck/run/runner.cpp:4: #include \"crosscheck/report/report.h\": stage run includes "
            "the later stage report");
  EXPECT_NE(problems[1].find("runner.cpp:5: #include \"crosscheck/flat.h\": a header of no stage"), std::string::npos);
  const std::string earlier = "#include \"crosscheck/scene/loader.h\"\n#include \"crosscheck/report/plots.h\"\n";
  EXPECT_TRUE(includeProblems("crosscheck/report/html.cpp", "report", earlier, order).empty());
  EXPECT_EQ(includeProblems("core/api/scene.h", "", "#include \"crosscheck/scene/loader.h\"\n", order).size(), 1u);
}

}  // namespace
