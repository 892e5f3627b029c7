// SPDX-License-Identifier: MIT
#include "crosscheck/checks/verdict.h"

#include <array>
#include <utility>

namespace pba::crosscheck {
namespace {
// Each verdict and its text, the one place a verdict's text is written.
const std::array<std::pair<Verdict, std::string>, 8>& verdictTexts() {
  static const std::array<std::pair<Verdict, std::string>, 8> texts = {{
      {Verdict::Pass, "pass"},
      {Verdict::Info, "info"},
      {Verdict::NotApplicable, "n/a"},
      {Verdict::Fail, "fail"},
      {Verdict::Diverged, "diverged"},
      {Verdict::Error, "error"},
      {Verdict::NotBuilt, "not built"},
      {Verdict::Ran, "ran"},
  }};
  return texts;
}
}  // namespace

const std::string& verdictText(Verdict v) {
  for (const auto& [verdict, text] : verdictTexts())
    if (verdict == v) return text;
  static const std::string unknown = "?";  // not reached: every enumerator is in the table (verdict_test)
  return unknown;
}

std::optional<Verdict> verdictFromText(const std::string& text) {
  for (const auto& [verdict, t] : verdictTexts())
    if (t == text) return verdict;
  return std::nullopt;
}

bool isFailure(Verdict v) { return v == Verdict::Fail || v == Verdict::Diverged || v == Verdict::Error; }
}  // namespace pba::crosscheck
