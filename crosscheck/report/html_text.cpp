// SPDX-License-Identifier: MIT
// Escaping and verdict classes for index.html (html.cpp, html_matrix.cpp).
#include "crosscheck/report/html_text.h"

#include <string>

namespace pba::crosscheck {

std::string escapeHtml(const std::string& text) {
  std::string o;
  o.reserve(text.size());
  for (char c : text) {
    switch (c) {
      case '&': o += "&amp;"; break;
      case '<': o += "&lt;"; break;
      case '>': o += "&gt;"; break;
      case '"': o += "&quot;"; break;
      case '\'': o += "&#39;"; break;
      default: o += c;
    }
  }
  return o;
}

std::string verdictClass(Verdict v) {
  if (v == Verdict::Pass) return "v-pass";
  if (v == Verdict::Fail) return "v-fail";
  if (v == Verdict::Info) return "v-info";
  if (v == Verdict::Diverged || v == Verdict::Error) return "v-error";
  return "v-na";
}

std::string cellClass(const MatrixCell& c) { return c.isReference() ? "v-ref" : verdictClass(c.verdict); }

}  // namespace pba::crosscheck
