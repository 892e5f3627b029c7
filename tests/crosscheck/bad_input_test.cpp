// SPDX-License-Identifier: MIT
// The README's table of bad inputs, run row by row: every row is a test case (BadInput.Row/N), so the table a user
// reads is exactly what the harness does. Each command runs in a fresh copy of tests/bad_inputs/.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <ostream>
#include <string>
#include <vector>

#include "shell.h"

namespace {
namespace fs = std::filesystem;

struct BadInputRow {
  int number = 0;
  std::string what, command, message;
  int exit = 0;
};

std::string unquote(std::string s) {
  const std::size_t a = s.find_first_not_of(' '), b = s.find_last_not_of(' ');
  s = a == std::string::npos ? "" : s.substr(a, b - a + 1);
  if (s.size() >= 2 && s.front() == '`' && s.back() == '`') s = s.substr(1, s.size() - 2);
  return s;
}

// The rows between the README's bad-inputs markers: | # | bad input | command | exit | message |.
std::vector<BadInputRow> readmeRows() {
  std::ifstream f(PBA_README);
  std::vector<BadInputRow> rows;
  bool inside = false;
  for (std::string line; std::getline(f, line);) {
    if (line.find("<!-- bad-inputs:begin -->") != std::string::npos) inside = true;
    if (line.find("<!-- bad-inputs:end -->") != std::string::npos) inside = false;
    if (!inside || line.size() < 3 || line[0] != '|' || !std::isdigit(static_cast<unsigned char>(line[2]))) continue;
    std::vector<std::string> cells;
    for (std::size_t a = 1, b; (b = line.find(" |", a)) != std::string::npos; a = b + 2) cells.push_back(unquote(line.substr(a, b - a)));
    if (cells.size() != 5) continue;  // malformed: the count test below notices
    rows.push_back({std::stoi(cells[0]), cells[1], cells[2], cells[4], std::stoi(cells[3])});
  }
  return rows;
}

void PrintTo(const BadInputRow& r, std::ostream* os) { *os << "README row " << r.number << " (" << r.what << ")"; }

class BadInput : public ::testing::TestWithParam<BadInputRow> {};

TEST_P(BadInput, Row) {
  const BadInputRow& row = GetParam();
  SCOPED_TRACE("README row " + std::to_string(row.number) + ": " + row.what);
  ASSERT_EQ(row.command.rfind("crosscheck ", 0), 0u) << row.command;
  const fs::path dir = pba::testing::freshDir("bad_input_" + std::to_string(row.number));
  fs::copy(PBA_BAD_INPUTS_DIR, dir, fs::copy_options::recursive);  // sub-folders too (user_folder/: a folder of the user's)
  {  // a file over the 16 MiB limit, sparse: nothing of it is written to disk
    std::ofstream(dir / "huge.toml") << "name = \"huge\"\n";
    fs::resize_file(dir / "huge.toml", (16u << 20) + 1);
  }
  const pba::testing::Result r =
      pba::testing::shell(dir, std::string("'") + PBA_CROSSCHECK_EXE + "' --scenes '" + PBA_SCENES_DIR + "'" + row.command.substr(10));
  EXPECT_EQ(r.code, row.exit) << r.out << r.err;
  EXPECT_NE((r.err + r.out).find(row.message), std::string::npos) << "expected to see:\n" << row.message << "\ngot:\n" << r.err << r.out;
  if (row.exit == 4) {
    EXPECT_NE(r.err.find("crosscheck: bad input, nothing was run or written"), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(dir / "reports")) << "bad input must write nothing";
  }
  fs::remove_all(dir);
}

INSTANTIATE_TEST_SUITE_P(Readme, BadInput, ::testing::ValuesIn(readmeRows()),
                         [](const ::testing::TestParamInfo<BadInputRow>& i) { return std::to_string(i.param.number); });

// The floor: at least 20 kinds, numbered 1..n without a gap (a row the parser skipped would leave one).
TEST(BadInputTable, HasAtLeastTwentyRowsNumberedInOrder) {
  const std::vector<BadInputRow> rows = readmeRows();
  ASSERT_GE(rows.size(), 20u);
  for (std::size_t i = 0; i < rows.size(); ++i) EXPECT_EQ(rows[i].number, static_cast<int>(i + 1));
}
}  // namespace
