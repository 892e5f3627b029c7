// SPDX-License-Identifier: MIT
// What every part of index.html uses (html_text.cpp): text escaped for the page, and the class that colours a
// verdict's cell in the matrix, the replay captions and the checks tables.
#pragma once
#include <string>

#include "crosscheck/checks/verdict.h"
#include "crosscheck/report/summary.h"

namespace pba::crosscheck {

/// `text` with & < > " ' as entities: safe as an element's text and inside a quoted attribute.
std::string escapeHtml(const std::string& text);
/// The class of a verdict's cell ("v-pass", "v-fail", "v-info", "v-error", "v-na"): colour plus the verdict's own
/// text, never colour alone.
std::string verdictClass(Verdict v);
/// A matrix cell's class: its verdict's, or "v-ref" for a profile that is only a reference.
std::string cellClass(const MatrixCell& c);

}  // namespace pba::crosscheck
