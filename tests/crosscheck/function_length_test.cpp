// SPDX-License-Identifier: MIT
// Functions fit a screen: every function defined in core/, adapters/ and crosscheck/ (crosscheck/scenes/ holds no
// code; tests/ is not scanned) is at most kMaxFunctionLines lines long. A function's length is counted from the line
// of its body's opening brace to the line of its closing brace, both included: `void f() {` ... `}` on lines 10 and
// 70 is 61 lines. Lambdas and local tables inside a function count as part of it; namespaces, classes, structs,
// enums and initializers at namespace or class scope (a long `const std::vector<X> table = {...};`) are no function.
// The scan matches braces after blanking comments, string and character literals and preprocessor lines, so it does
// not rely on the tree's formatting.
#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace {
namespace fs = std::filesystem;

constexpr int kMaxFunctionLines = 60;

struct FunctionSpan {
  std::string name;   // the identifier before the parameter list ("lambda" for one at namespace or class scope)
  int headLine = 0;   // 1-based line where the function's declaration starts
  int openLine = 0;   // line of the body's `{`
  int closeLine = 0;  // line of the body's `}`
  int lines() const { return closeLine - openLine + 1; }
};

bool isIdentChar(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; }

/// Where a raw string literal starts at `i` (R"delim( with an optional u8/u/U/L prefix), the length of its opening
/// up to and including `(`; 0 if none starts there.
std::size_t rawStringOpening(const std::string& s, std::size_t i, std::string& delimiter) {
  if (i > 0 && isIdentChar(s[i - 1])) return 0;
  std::size_t j = i;
  if (s.compare(j, 2, "u8") == 0) j += 2;
  else if (s[j] == 'u' || s[j] == 'U' || s[j] == 'L') j += 1;
  if (j + 1 >= s.size() || s[j] != 'R' || s[j + 1] != '"') return 0;
  const std::size_t paren = s.find('(', j + 2);
  if (paren == std::string::npos || paren - (j + 2) > 16) return 0;
  delimiter = s.substr(j + 2, paren - (j + 2));
  return paren + 1 - i;
}

/// `text` with comments, string and character literals and preprocessor directives replaced by spaces; newlines
/// are kept, so a position's line is the same in both.
std::string codeOnly(const std::string& text) {
  std::string out = text;
  auto blank = [&](std::size_t from, std::size_t to) {
    for (std::size_t k = from; k < to && k < out.size(); ++k)
      if (out[k] != '\n') out[k] = ' ';
  };
  bool lineStart = true;                        // only whitespace since the last newline
  std::size_t numberStart = std::string::npos;  // start of the number being read (for 1'000 digit separators)
  for (std::size_t i = 0; i < text.size();) {
    const char c = text[i];
    std::string delimiter;
    if (lineStart && c == '#') {  // a directive, with its continuation lines
      std::size_t end = i;
      while (end < text.size() && !(text[end] == '\n' && text[end - 1] != '\\')) ++end;
      blank(i, end);
      i = end;
    } else if (text.compare(i, 2, "//") == 0) {
      const std::size_t end = text.find('\n', i);
      blank(i, end);
      i = end == std::string::npos ? text.size() : end;
    } else if (text.compare(i, 2, "/*") == 0) {
      const std::size_t end = std::min(text.find("*/", i + 2), text.size() - 2) + 2;
      blank(i, end);
      i = end;
    } else if (const std::size_t opening = rawStringOpening(text, i, delimiter); opening > 0) {
      const std::size_t close = text.find(")" + delimiter + "\"", i + opening);
      const std::size_t end = close == std::string::npos ? text.size() : close + delimiter.size() + 2;
      blank(i, end);
      i = end;
    } else if (c == '"' || (c == '\'' && numberStart == std::string::npos)) {
      std::size_t end = i + 1;
      while (end < text.size() && text[end] != c && text[end] != '\n') end += text[end] == '\\' ? 2 : 1;
      blank(i, end + 1);
      i = end + 1;
    } else {
      if (!isIdentChar(c) && c != '\'') numberStart = std::string::npos;
      else if (numberStart == std::string::npos && std::isdigit(static_cast<unsigned char>(c)) &&
               (i == 0 || !isIdentChar(text[i - 1])))
        numberStart = i;
      ++i;
    }
    if (i > 0 && i <= text.size()) {
      const char last = text[i - 1];
      lineStart = last == '\n' || (lineStart && (last == ' ' || last == '\t'));
    }
  }
  return out;
}

/// What a `{` at namespace or class scope opens, judged from the declaration before it (`head`, code only).
enum class BraceKind { Container, Function, Other };

/// The head's name (identifier before its first top-level parenthesis) and kind. Parentheses and `=` count only
/// outside template angle brackets (`std::function<void(int)> f{...}` is no function); an `operator` token is
/// skipped, so `bool operator<(...)` and `operator==` are functions.
BraceKind classify(const std::string& head, std::string& name) {
  int angles = 0;
  int parens = 0;
  bool sawAssign = false;
  std::string word;
  std::string lastWord;
  bool container = false;  // a namespace, class, struct, union or extern "C" block, unless a parameter list follows
  bool isNamespace = false;
  for (std::size_t i = 0; i < head.size(); ++i) {
    const char c = head[i];
    if (isIdentChar(c)) {
      word += c;
      continue;
    }
    if (!word.empty()) {
      if (angles == 0 && parens == 0 &&
          (word == "namespace" || word == "class" || word == "struct" || word == "union" || word == "extern") &&
          lastWord != "enum")
        container = true;
      if (word == "namespace") isNamespace = true;
      if (word == "enum" && angles == 0 && parens == 0) return BraceKind::Other;
      if (word == "operator") {  // the operator's symbols up to its parameter list
        std::size_t j = i;
        while (j < head.size() && std::isspace(static_cast<unsigned char>(head[j]))) ++j;
        if (head.compare(j, 2, "()") == 0) j += 2;
        while (j < head.size() && head[j] != '(') ++j;
        lastWord = word;
        word.clear();
        i = j - 1;
        continue;
      }
      lastWord = word;
      word.clear();
    }
    if (std::isspace(static_cast<unsigned char>(c))) continue;
    if (parens == 0) {
      if (c == '<') ++angles;
      else if (c == '>' && angles > 0 && !(i > 0 && head[i - 1] == '-')) --angles;
    }
    if (angles > 0) continue;
    if (c == '(') {
      if (parens == 0 && !sawAssign && !isNamespace) {  // `struct tm* now() {` is a function
        name = lastWord;
        return BraceKind::Function;
      }
      ++parens;
    } else if (c == ')') {
      --parens;
    } else if (c == '=' && parens == 0) {
      sawAssign = true;
    } else if (c == '[' && sawAssign && parens == 0) {
      name = "lambda";
      return BraceKind::Function;
    }
  }
  return container ? BraceKind::Container : BraceKind::Other;
}

/// True when the `{` at `pos` of a function's head belongs to a constructor's member initializer (`x_{a}` after
/// `) :`), not to the body: it follows an identifier or `>` and the head has `) :`.
bool isMemberInitializerBrace(const std::string& head) {
  std::size_t end = head.find_last_not_of(" \t\n");
  if (end == std::string::npos) return false;
  if (!isIdentChar(head[end]) && head[end] != '>') return false;
  const std::size_t close = head.find(')');
  if (close == std::string::npos) return false;
  for (std::size_t k = close + 1; k < head.size(); ++k) {
    if (head[k] == ':' && (k + 1 >= head.size() || head[k + 1] != ':') && head[k - 1] != ':') return true;
  }
  return false;
}

int lineAt(const std::vector<std::size_t>& lineStarts, std::size_t pos) {
  return static_cast<int>(std::upper_bound(lineStarts.begin(), lineStarts.end(), pos) - lineStarts.begin());
}

/// Every function defined at namespace or class scope in `text` (a source file), with its span.
std::vector<FunctionSpan> functionsIn(const std::string& text) {
  const std::string code = codeOnly(text);
  std::vector<std::size_t> lineStarts{0};
  for (std::size_t i = 0; i < code.size(); ++i)
    if (code[i] == '\n') lineStarts.push_back(i + 1);
  struct Open {
    BraceKind kind;
    FunctionSpan span;
  };
  std::vector<Open> stack;  // the braces open at this point
  std::vector<FunctionSpan> found;
  std::string head;           // code since the last `;`, `{` or `}` at namespace or class scope
  std::size_t headStart = 0;  // where it starts
  int depthInFunction = 0;    // braces open inside the current function body
  auto inFunction = [&] { return !stack.empty() && stack.back().kind == BraceKind::Function; };
  for (std::size_t i = 0; i < code.size(); ++i) {
    const char c = code[i];
    if (inFunction()) {
      if (c == '{') ++depthInFunction;
      if (c == '}' && depthInFunction-- == 0) {
        stack.back().span.closeLine = lineAt(lineStarts, i);
        found.push_back(stack.back().span);
        stack.pop_back();
        depthInFunction = 0;
        head.clear();
        headStart = i + 1;
      }
      continue;
    }
    if (!stack.empty() && stack.back().kind == BraceKind::Other) {  // an initializer or enum body: skipped whole
      if (c == '{') stack.push_back({BraceKind::Other, {}});
      if (c == '}') stack.pop_back();
      if (c == '}' && (stack.empty() || stack.back().kind != BraceKind::Other)) head += "{}";
      continue;
    }
    if (c == '{') {
      std::string name;
      const bool inParentheses = std::count(head.begin(), head.end(), '(') > std::count(head.begin(), head.end(), ')');
      BraceKind kind = inParentheses ? BraceKind::Other : classify(head, name);  // `f(std::vector<int> v = {})`
      if (kind == BraceKind::Function && isMemberInitializerBrace(head)) kind = BraceKind::Other;
      FunctionSpan span;
      if (kind == BraceKind::Function) {
        const std::size_t first = code.find_first_not_of(" \t\n", headStart);
        span = {name, lineAt(lineStarts, std::min(first, i)), lineAt(lineStarts, i), 0};
      }
      stack.push_back({kind, span});
      if (kind == BraceKind::Container) head.clear();
      if (kind != BraceKind::Other) headStart = i + 1;
      continue;
    }
    if (c == '}' || c == ';') {
      if (c == '}' && !stack.empty()) stack.pop_back();
      head.clear();
      headStart = i + 1;
      continue;
    }
    if (c == ':' && (head == "public" || head == "private" || head == "protected")) {  // an access specifier
      head.clear();
      headStart = i + 1;
      continue;
    }
    if (head.empty() && std::isspace(static_cast<unsigned char>(c))) {
      headStart = i + 1;
      continue;
    }
    head += c;
  }
  return found;
}

std::vector<std::string> linesOf(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

std::string readFile(const fs::path& p) {
  std::ifstream in(p);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

/// One "path:line: <the function's first line>  -- N lines ..." for each function of `text` (the file `path`)
/// longer than kMaxFunctionLines.
std::vector<std::string> longFunctions(const std::string& path, const std::string& text) {
  std::vector<std::string> problems;
  const std::vector<std::string> lines = linesOf(text);
  for (const FunctionSpan& f : functionsIn(text)) {
    if (f.lines() <= kMaxFunctionLines) continue;
    const std::string first = f.headLine - 1 < static_cast<int>(lines.size()) ? lines[f.headLine - 1] : "";
    problems.push_back(path + ":" + std::to_string(f.headLine) + ": " + first + "  -- " + std::to_string(f.lines()) +
                       " lines (from { to }), at most " + std::to_string(kMaxFunctionLines));
  }
  return problems;
}

// A snippet with a function whose body spans `bodyLines` lines, braces included.
std::string functionOfLines(int bodyLines) {
  std::string s = "int f(int x) {\n";
  for (int k = 0; k < bodyLines - 2; ++k) s += "  x += " + std::to_string(k) + ";\n";
  return s + "}\n";
}

std::vector<int> lengths(const std::string& text) {
  std::vector<int> out;
  for (const FunctionSpan& f : functionsIn(text)) out.push_back(f.lines());
  return out;
}

TEST(FunctionLength, CountsFromOpeningToClosingBraceInclusive) {
  EXPECT_EQ(lengths(functionOfLines(60)), std::vector<int>{60});
  EXPECT_EQ(lengths(functionOfLines(61)), std::vector<int>{61});
  EXPECT_EQ(lengths("void f() {}\n"), std::vector<int>{1});
  EXPECT_EQ(lengths("void f()\n{\n}\n"), std::vector<int>{2});
  const std::vector<FunctionSpan> f = functionsIn("\n\ntemplate <typename T>\nT g(T a,\n  T b) {\n return a;\n}\n");
  ASSERT_EQ(f.size(), 1u);
  EXPECT_EQ(f[0].name, "g");
  EXPECT_EQ(f[0].headLine, 3);
  EXPECT_EQ(f[0].openLine, 5);
  EXPECT_EQ(f[0].closeLine, 7);
}

TEST(FunctionLength, NamespacesClassesEnumsAndTablesAreNoFunctions) {
  std::string table = "namespace a {\nnamespace {\nconst std::vector<Row> table = {\n";
  for (int k = 0; k < 70; ++k) table += "    {\"row\", " + std::to_string(k) + ", [](double x) { return x; }},\n";
  table += "};\nstd::map<int, std::function<double(int)>> m{\n";
  for (int k = 0; k < 70; ++k) table += "  {1, nullptr},\n";
  table += "};\nenum class E : int {\n";
  for (int k = 0; k < 70; ++k) table += "  e" + std::to_string(k) + ",\n";
  table += "};\nstruct S {\n  int x{3};\n  std::vector<int> v = {1, 2};\n";
  for (int k = 0; k < 70; ++k) table += "  int m" + std::to_string(k) + ";\n";
  table +=
      "  int get() const { return x; }\n};\n}  // namespace\n}  // namespace a\nextern \"C\" {\nint c() { return 0; "
      "}\n}\n";
  const std::vector<FunctionSpan> f = functionsIn(table);
  ASSERT_EQ(f.size(), 2u);  // the table's lambdas are part of the table, not functions of their own
  EXPECT_EQ(f[0].name, "get");
  EXPECT_EQ(f[1].name, "c");
}

TEST(FunctionLength, ATableAndLambdasInsideAFunctionArePartOfIt) {
  std::string s = "void f() {\n  static const int t[] = {\n";
  for (int k = 0; k < 70; ++k) s += "    " + std::to_string(k) + ",\n";
  s += "  };\n  auto g = [](int a) {\n    return a;\n  };\n}\n";
  EXPECT_EQ(lengths(s), std::vector<int>{77});
}

TEST(FunctionLength, MembersConstructorsAndOperators) {
  const std::string s =
      "class C : public B<int> {\n"
      " public:\n"
      "  C(int a, int b) : a_{a}, b_(b), v_{{1, 2}} {\n"
      "    a_ += b_;\n"
      "  }\n"
      "  bool operator<(const C& o) const { return a_ < o.a_; }\n"
      "  bool operator()(int) const {\n"
      "    return true;\n"
      "  }\n"
      "  auto h() -> std::vector<int> { return {}; }\n"
      "  std::function<void(int)> cb_{nullptr};\n"
      " private:\n"
      "  int a_ = 0;\n"
      "};\n"
      "C::C() : a_{1} {}\n"
      "struct tm* now() {\n  return nullptr;\n}\n";
  const std::vector<FunctionSpan> f = functionsIn(s);
  ASSERT_EQ(f.size(), 6u);
  EXPECT_EQ(f[0].name, "C");
  EXPECT_EQ(f[0].lines(), 3);
  EXPECT_EQ(f[1].name, "operator");
  EXPECT_EQ(f[2].lines(), 3);
  EXPECT_EQ(f[3].name, "h");
  EXPECT_EQ(f[4].name, "C");
  EXPECT_EQ(f[4].openLine, 15);
  EXPECT_EQ(f[5].name, "now");
  EXPECT_EQ(f[5].lines(), 3);
}

TEST(FunctionLength, BracesInCommentsStringsAndDirectivesAreIgnored) {
  const std::string s =
      "#define OPEN {\n"
      "#define LONG(x) \\\n  { x }\n"
      "int f() {  // }\n"
      "  /* } { */ const char* a = \"}\\\"\";\n"
      "  char b = '}';\n"
      "  int n = 1'000'000;\n"
      "  const char* r = R\"js(function() { })js\";\n"
      "  return n;\n"
      "}\n"
      "int g() { return 0; }\n";
  const std::vector<FunctionSpan> f = functionsIn(s);
  ASSERT_EQ(f.size(), 2u);
  EXPECT_EQ(f[0].name, "f");
  EXPECT_EQ(f[0].openLine, 4);
  EXPECT_EQ(f[0].closeLine, 10);
  EXPECT_EQ(f[1].name, "g");
}

TEST(FunctionLength, AFunctionOver60LinesIsReportedWithItsPlaceAndLength) {
  EXPECT_TRUE(longFunctions("a.cpp", functionOfLines(60)).empty());
  const std::vector<std::string> p = longFunctions("a.cpp", "// x\n" + functionOfLines(61));
  ASSERT_EQ(p.size(), 1u);
  EXPECT_EQ(p[0], "a.cpp:2: int f(int x) {  -- 61 lines (from { to }), at most 60");
}

TEST(FunctionLength, EveryFunctionOfTheTreeFitsAScreen) {
  const fs::path root = PBA_SOURCE_DIR;
  std::vector<std::string> problems;
  std::size_t scanned = 0;
  for (const char* top : {"core", "adapters", "crosscheck"}) {
    for (const fs::directory_entry& e : fs::recursive_directory_iterator(root / top)) {
      const std::string rel = fs::relative(e.path(), root).generic_string();
      const std::string ext = e.path().extension().string();
      if (!e.is_regular_file() || (ext != ".cpp" && ext != ".h") || rel.rfind("crosscheck/scenes/", 0) == 0) continue;
      const std::string text = readFile(e.path());
      scanned += functionsIn(text).size();
      for (const std::string& p : longFunctions(rel, text)) problems.push_back(p);
    }
  }
  EXPECT_GT(scanned, 500u);  // the scan found the tree's functions
  std::string joined;
  for (const std::string& p : problems) joined += p + "\n";
  EXPECT_TRUE(problems.empty()) << problems.size() << " functions over " << kMaxFunctionLines << " lines:\n" << joined;
}

}  // namespace
