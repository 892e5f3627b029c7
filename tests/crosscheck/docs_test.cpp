// SPDX-License-Identifier: MIT
// The manual: README.md stays short enough to read in five minutes (at most 200 lines), every relative link of
// README.md and docs/*.md leads to a file or folder of the repository (and to a heading or an anchor there when it
// names one), and nothing cites a file that is not in the repository.
// GCC 12 at -O1 (the asan preset) warns "may be used uninitialized" inside <regex>'s own std::function moves, a false
// positive that -Werror would make fatal; the warning is off for this file only.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace {
namespace fs = std::filesystem;

const fs::path kRoot = PBA_SOURCE_DIR;
constexpr std::size_t kReadmeMaxLines = 200;

std::string readFile(const fs::path& p) {
  std::ifstream f(p, std::ios::binary);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

std::vector<std::string> splitLines(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

// README.md and every docs/*.md, sorted so that failures come in a stable order.
std::vector<fs::path> manualFiles(const fs::path& root) {
  std::vector<fs::path> files{root / "README.md"};
  if (fs::is_directory(root / "docs"))
    for (const fs::directory_entry& e : fs::directory_iterator(root / "docs"))
      if (e.path().extension() == ".md") files.push_back(e.path());
  std::sort(files.begin() + 1, files.end());
  return files;
}

// The lines that markdown renders as text: fenced code blocks are dropped, inline code spans blanked (a `[a](b)`
// in backticks is not a link).
std::vector<std::string> proseLines(const std::string& text) {
  std::vector<std::string> out;
  bool fenced = false;
  for (std::string line : splitLines(text)) {
    if (line.find_first_not_of(' ') != std::string::npos && line.compare(line.find_first_not_of(' '), 3, "```") == 0) {
      fenced = !fenced;
      out.emplace_back();
      continue;
    }
    if (fenced) line.clear();
    for (std::size_t a = line.find('`'), b; a != std::string::npos && (b = line.find('`', a + 1)) != std::string::npos;
         a = line.find('`', b + 1))
      std::fill(line.begin() + static_cast<std::ptrdiff_t>(a), line.begin() + static_cast<std::ptrdiff_t>(b) + 1, ' ');
    out.push_back(line);
  }
  return out;
}

// GitHub's heading anchor: lower case, spaces to '-', every character dropped but letters, digits, '-' and '_'.
// Non-ASCII letters are kept as they are (the manual's anchors are ASCII); other non-ASCII characters (dashes,
// '×', arrows) are dropped as GitHub drops punctuation and symbols.
std::string headingSlug(const std::string& heading) {
  std::string slug;
  for (std::size_t i = 0; i < heading.size(); ++i) {
    const unsigned char c = static_cast<unsigned char>(heading[i]);
    if (c >= 0x80) {
      const std::size_t n = c >= 0xF0 ? 4 : c >= 0xE0 ? 3 : 2;
      const char next = i + 1 < heading.size() ? heading[i + 1] : '\0';
      const bool timesOrDivide = c == 0xC3 && (next == '\x97' || next == '\xB7');
      const bool latinOrGreekLetter = c >= 0xC3 && c <= 0xCF && !timesOrDivide;
      if (latinOrGreekLetter) slug += heading.substr(i, n);
      i += n - 1;
    } else if (std::isalnum(c) || c == '-' || c == '_') {
      slug += static_cast<char>(std::tolower(c));
    } else if (c == ' ') {
      slug += '-';
    }
  }
  return slug;
}

// The anchors a file defines: its headings' slugs (a repeated heading gets -1, -2, ... as on GitHub) and every
// id="..." or name="..." of its HTML. Kept per file: many links lead into reports/summary.md.
const std::set<std::string>& anchorsOf(const fs::path& file) {
  static std::map<fs::path, std::set<std::string>> cache;
  if (const auto known = cache.find(file); known != cache.end()) return known->second;
  std::set<std::string>& anchors = cache[file];
  const std::string text = readFile(file);
  static const std::regex idAttribute(R"re(\b(?:id|name)="([^"]+)")re");
  for (std::sregex_iterator m(text.begin(), text.end(), idAttribute), end; m != end; ++m) anchors.insert((*m)[1]);
  if (file.extension() != ".md") return anchors;
  std::map<std::string, int> seen;
  for (const std::string& line : splitLines(text)) {  // code spans stay: GitHub keeps their text in the slug
    const std::size_t hashes = line.find_first_not_of('#');
    if (hashes == 0 || hashes == std::string::npos || hashes > 6 || line[hashes] != ' ') continue;
    std::string heading = line.substr(hashes + 1);
    heading.erase(std::remove(heading.begin(), heading.end(), '`'), heading.end());
    heading = std::regex_replace(heading, std::regex(R"(\[([^\]]*)\]\([^)]*\))"), "$1");  // a link: its text
    const std::string slug = headingSlug(heading);
    const int n = seen[slug]++;
    anchors.insert(n == 0 ? slug : slug + "-" + std::to_string(n));
  }
  return anchors;
}

bool isExternal(const std::string& target) {
  return target.rfind("http://", 0) == 0 || target.rfind("https://", 0) == 0 || target.rfind("mailto:", 0) == 0;
}

// The problem with one link target of `file`, or "" when it resolves: to a file or folder inside `root` (not the
// build tree, which is not in the repository), and to an anchor that file defines.
std::string linkProblem(const fs::path& root, const fs::path& file, const std::string& target) {
  const std::size_t hash = target.find('#');
  const std::string path = target.substr(0, hash), anchor = hash == std::string::npos ? "" : target.substr(hash + 1);
  if (path.find(':') != std::string::npos)
    return "is not a relative path (only http, https and mailto links may leave the repository)";
  if (!path.empty() && path[0] == '/') return "is an absolute path; links are relative to the file";
  const fs::path resolved = path.empty() ? file : (file.parent_path() / path).lexically_normal();
  const fs::path inRoot = resolved.lexically_relative(root.lexically_normal());
  if (inRoot.empty() || *inRoot.begin() == ".." || *inRoot.begin() == "build" || *inRoot.begin() == ".git")
    return "leads outside the repository";
  if (!fs::exists(resolved)) return "leads to no file: " + inRoot.string() + " does not exist";
  const bool anchorsKnown = resolved.extension() == ".md" || resolved.extension() == ".html";
  if (!anchor.empty() && anchorsKnown && anchorsOf(resolved).count(anchor) == 0)
    return "#" + anchor + " is no heading or anchor of " + inRoot.string();
  return "";
}

// Every link of a markdown file, inline `[text](target)`, image `![alt](target)` or reference `[label]: target`,
// with what is wrong with it: "file:line: [target]: problem".
std::vector<std::string> linkProblems(const fs::path& root, const fs::path& file) {
  static const std::regex inlineLink(R"(\]\(\s*<?([^)\s>]*)>?(?:\s+"[^"]*")?\s*\))");
  static const std::regex referenceLink(R"(^\s{0,3}\[[^\]]+\]:\s*<?(\S+?)>?(?:\s+.*)?$)");
  std::vector<std::string> problems;
  const std::vector<std::string> lines = proseLines(readFile(file));
  for (std::size_t i = 0; i < lines.size(); ++i) {
    std::vector<std::string> targets;
    for (std::sregex_iterator m(lines[i].begin(), lines[i].end(), inlineLink), end; m != end; ++m)
      targets.push_back((*m)[1]);
    std::smatch ref;
    if (std::regex_match(lines[i], ref, referenceLink)) targets.push_back(ref[1]);
    for (const std::string& target : targets) {
      if (isExternal(target)) continue;
      const std::string problem = target.empty() ? "is empty" : linkProblem(root, file, target);
      if (!problem.empty())
        problems.push_back(file.lexically_relative(root).string() + ":" + std::to_string(i + 1) + ": (" + target +
                           "): " + problem);
    }
  }
  return problems;
}

std::string joined(const std::vector<std::string>& items) {
  std::string s;
  for (const std::string& item : items) s += item + "\n";
  return s;
}

TEST(Docs, ReadmeHasAtMost200Lines) {
  const std::size_t lines = splitLines(readFile(kRoot / "README.md")).size();
  ASSERT_GT(lines, 0u) << "README.md is missing or empty";
  EXPECT_LE(lines, kReadmeMaxLines) << "README.md is for a newcomer; the rest belongs in docs/";
}

TEST(Docs, EveryRelativeLinkResolves) {
  const std::vector<fs::path> files = manualFiles(kRoot);
  ASSERT_GT(files.size(), 1u) << "no docs/*.md";
  std::vector<std::string> problems;
  for (const fs::path& f : files)
    for (const std::string& p : linkProblems(kRoot, f)) problems.push_back(p);
  EXPECT_TRUE(problems.empty()) << joined(problems);
}

TEST(Docs, EveryDocIsLinkedFromTheReadme) {
  const std::string readme = readFile(kRoot / "README.md");
  for (const fs::path& f : manualFiles(kRoot)) {
    if (f.filename() == "README.md") continue;
    EXPECT_NE(readme.find("](docs/" + f.filename().string()), std::string::npos) << f.filename() << " not linked";
  }
}

// FORMULAS.md, notes/engines.md and DESIGN.md are the project's private notes, not files of the repository.
TEST(Docs, CitesNoFileOutsideTheRepository) {
  for (const fs::path& f : manualFiles(kRoot)) {
    const std::vector<std::string> lines = splitLines(readFile(f));
    for (std::size_t i = 0; i < lines.size(); ++i)
      for (const char* absent : {"FORMULAS.md", "notes/engines.md", "DESIGN.md"})
        EXPECT_TRUE(lines[i].find(absent) == std::string::npos)
            << f.lexically_relative(kRoot).string() << ":" << i + 1 << ": cites " << absent
            << ", which is not in the repository";
  }
}

// The checker itself, on a small tree: every kind of broken link is found, the good ones are not.
TEST(Docs, TheLinkCheckerFindsBrokenLinks) {
  const fs::path root = fs::temp_directory_path() / ("pba_docs_test_" + std::to_string(::getpid()));
  fs::remove_all(root);
  fs::create_directories(root / "docs");
  fs::create_directories(root / "build");
  std::ofstream(root / "docs" / "a.md") << "# Title\n\n## The `[core]` table: F1–F29\n\n<a id=\"x_1\"></a>\n";
  std::ofstream(root / "README.md")
      << "[ok](docs/a.md) [ok](docs/a.md#title) [ok](docs/a.md#the-core-table-f1f29) [ok](docs/a.md#x_1)\n"
         "[ok](docs/) [ok](#a-heading) [web](https://example.org/x) [mail](mailto:a@b.c) `[code](nope.md)`\n"
         "```\n[fenced](nope.md)\n```\n"
         "# A heading\n"
         "[bad](docs/b.md) [bad](docs/a.md#nope) [bad](../outside.md) [bad](/etc/passwd) [bad](build/)\n"
         "![bad](img.png) [bad](file:///etc/passwd) [bad](#no-such-heading)\n"
         "[ref]: missing.md\n";
  const std::vector<std::string> problems = linkProblems(root, root / "README.md");
  EXPECT_EQ(problems.size(), 9u) << joined(problems);
  for (const char* target : {"docs/b.md", "docs/a.md#nope", "../outside.md", "/etc/passwd", "build/", "img.png",
                             "file:///etc/passwd", "#no-such-heading", "missing.md"})
    EXPECT_NE(joined(problems).find(std::string("(") + target + ")"), std::string::npos) << target;
  fs::remove_all(root);
}

}  // namespace
