// SPDX-License-Identifier: MIT
// The table of bad inputs of docs/bad-inputs.md, run row by row: every row is a test case (BadInput.Row/N), so the
// table a user reads is exactly what the harness does. Each command runs in a fresh copy of tests/bad_inputs/.
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <chrono>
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

// The rows between the bad-inputs markers of docs/bad-inputs.md: | # | bad input | command | exit | message |.
std::vector<BadInputRow> documentedRows() {
  std::ifstream f(PBA_BAD_INPUTS_DOC);
  std::vector<BadInputRow> rows;
  bool inside = false;
  for (std::string line; std::getline(f, line);) {
    if (line.find("<!-- bad-inputs:begin -->") != std::string::npos) inside = true;
    if (line.find("<!-- bad-inputs:end -->") != std::string::npos) inside = false;
    if (!inside || line.size() < 3 || line[0] != '|' || !std::isdigit(static_cast<unsigned char>(line[2]))) continue;
    std::vector<std::string> cells;
    for (std::size_t a = 1, b; (b = line.find(" |", a)) != std::string::npos; a = b + 2)
      cells.push_back(unquote(line.substr(a, b - a)));
    if (cells.size() != 5) continue;  // malformed: the count test below notices
    rows.push_back({std::stoi(cells[0]), cells[1], cells[2], cells[4], std::stoi(cells[3])});
  }
  return rows;
}

void PrintTo(const BadInputRow& r, std::ostream* os) {
  *os << "bad-inputs.md row " << r.number << " (" << r.what << ")";
}

// Fixtures that cannot be committed files: made in each fresh copy of tests/bad_inputs/.
void makeUncommittableFixtures(const fs::path& dir) {
  {  // a file over the 16 MiB limit, sparse: nothing of it is written to disk
    std::ofstream(dir / "huge.toml") << "name = \"huge\"\n";
    fs::resize_file(dir / "huge.toml", (16u << 20) + 1);
  }
  // A FIFO with no writer (reading it would block forever), /dev/zero (never ends) and a folder, as a scene and as
  // a CSV; and a scenes folder holding a FIFO, for `list`.
  for (const char* ext : {".toml", ".csv"}) {
    ASSERT_EQ(::mkfifo((dir / (std::string("fifo") + ext)).c_str(), 0600), 0);
    fs::create_symlink("/dev/zero", dir / (std::string("zero") + ext));
    fs::create_directory(dir / (std::string("folder") + ext));
  }
  fs::create_directory_symlink("user_folder", dir / "link_folder");  // --out through a link: never followed
  fs::create_directory(dir / "fifo_scenes");
  ASSERT_EQ(::mkfifo((dir / "fifo_scenes" / "x.toml").c_str(), 0600), 0);
}

class BadInput : public ::testing::TestWithParam<BadInputRow> {};

TEST_P(BadInput, Row) {
  const BadInputRow& row = GetParam();
  SCOPED_TRACE("bad-inputs.md row " + std::to_string(row.number) + ": " + row.what);
  ASSERT_EQ(row.command.rfind("crosscheck ", 0), 0u) << row.command;
  const fs::path dir = pba::testing::freshDir("bad_input_" + std::to_string(row.number));
  fs::copy(PBA_BAD_INPUTS_DIR, dir,
           fs::copy_options::recursive);  // sub-folders too (user_folder/: a folder of the user's)
  makeUncommittableFixtures(dir);
  // A row may name its own scenes folder (`crosscheck --scenes fifo_scenes list`); the others use the suite's.
  const bool ownScenes = row.command.find(" --scenes ") != std::string::npos;
  const std::string scenes = ownScenes ? "" : std::string(" --scenes '") + PBA_SCENES_DIR + "'";
  // timeout: a row that hangs (a FIFO read) fails with exit 124 instead of stopping the suite.
  const pba::testing::Result r = pba::testing::shell(
      dir, "timeout 120 '" + std::string(PBA_CROSSCHECK_EXE) + "'" + scenes + row.command.substr(10));
  EXPECT_EQ(r.code, row.exit) << r.out << r.err;
  EXPECT_NE((r.err + r.out).find(row.message), std::string::npos) << "expected to see:\n"
                                                                  << row.message << "\ngot:\n"
                                                                  << r.err << r.out;
  if (row.exit == 4) {
    EXPECT_NE(r.err.find("crosscheck: bad input, nothing was run or written"), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(dir / "reports")) << "bad input must write nothing";
  }
  fs::remove_all(dir);
}

INSTANTIATE_TEST_SUITE_P(BadInputsDoc, BadInput, ::testing::ValuesIn(documentedRows()),
                         [](const ::testing::TestParamInfo<BadInputRow>& i) { return std::to_string(i.param.number); });

// Issue 12: a FIFO with no writer and a symlink to /dev/zero are refused at once (exit 4 within a second), as a
// scene of `run`, a scene of the scenes folder of `list`, and a CSV of `verify`; they used to hang or read until
// bad_alloc.
TEST(BadInputFiles, FifoAndDevZeroAreRefusedWithinASecond) {
  const fs::path dir = pba::testing::freshDir("bad_input_fifo");
  makeUncommittableFixtures(dir);
  const std::string exe = std::string("timeout 10 '") + PBA_CROSSCHECK_EXE + "'";
  const std::string suite = exe + " --scenes '" + PBA_SCENES_DIR + "'";
  for (const std::string& cmd : {suite + " run fifo.toml", suite + " run zero.toml", exe + " --scenes fifo_scenes list",
                                 suite + " verify --scene bounce_e08 --trajectory fifo.csv",
                                 suite + " verify --scene bounce_e08 --trajectory zero.csv"}) {
    const auto start = std::chrono::steady_clock::now();
    const pba::testing::Result r = pba::testing::shell(dir, cmd);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    EXPECT_EQ(r.code, 4) << cmd << "\n" << r.err;
    EXPECT_LT(seconds, 1.0) << cmd;
    EXPECT_NE(r.err.find("not a regular file"), std::string::npos) << cmd << "\n" << r.err;
  }
  fs::remove_all(dir);
}

// The floor: at least 80 kinds (issue 12), numbered 1..n without a gap (a row the parser skipped would leave one).
TEST(BadInputTable, HasAtLeastEightyRowsNumberedInOrder) {
  const std::vector<BadInputRow> rows = documentedRows();
  ASSERT_GE(rows.size(), 80u);
  for (std::size_t i = 0; i < rows.size(); ++i) EXPECT_EQ(rows[i].number, static_cast<int>(i + 1));
}
}  // namespace
