// SPDX-License-Identifier: MIT
// The JSON writer (see json_writer.h).
#include "crosscheck/scene/json_writer.h"

#include <charconv>
#include <cmath>
#include <cstdio>

#include "core/api/math.h"

namespace pba::crosscheck {
namespace {

void appendEscape(std::string& out, unsigned code) {
  char buf[8];
  std::snprintf(buf, sizeof buf, "\\u%04x", code);
  out += buf;
}

/// The code point of the UTF-8 sequence at s[i] (advancing i past it), or U+FFFD (advancing one byte) for a byte that
/// does not start a valid, shortest-form sequence of a code point outside the surrogates.
unsigned decodeUtf8(std::string_view s, std::size_t& i) {
  const auto byte = [&](std::size_t k) { return static_cast<unsigned char>(s[k]); };
  const unsigned lead = byte(i);
  const std::size_t length = lead >= 0xF0 && lead <= 0xF4 ? 4 : lead >= 0xE0 ? 3 : lead >= 0xC2 && lead < 0xE0 ? 2 : 0;
  if (length == 0 || lead > 0xF4 || i + length > s.size()) return ++i, 0xFFFD;
  unsigned code = lead & (0x7F >> length);
  for (std::size_t k = 1; k < length; ++k) {
    if ((byte(i + k) & 0xC0) != 0x80) return ++i, 0xFFFD;
    code = code << 6 | (byte(i + k) & 0x3F);
  }
  const unsigned smallest = length == 2 ? 0x80 : length == 3 ? 0x800 : 0x10000;
  if (code < smallest || code > 0x10FFFF || (code >= 0xD800 && code <= 0xDFFF)) return ++i, 0xFFFD;
  i += length;
  return code;
}

}  // namespace

std::string jsonString(std::string_view s) {
  std::string out = "\"";
  for (std::size_t i = 0; i < s.size();) {
    const auto c = static_cast<unsigned char>(s[i]);
    if (c >= 0x80) {
      const unsigned code = decodeUtf8(s, i);
      if (code < 0x10000) {
        appendEscape(out, code);
      } else {  // a surrogate pair (RFC 8259, section 7)
        appendEscape(out, 0xD800 + ((code - 0x10000) >> 10));
        appendEscape(out, 0xDC00 + ((code - 0x10000) & 0x3FF));
      }
      continue;
    }
    ++i;
    if (c == '"') out += "\\\"";
    else if (c == '\\') out += "\\\\";
    else if (c == '\n') out += "\\n";
    else if (c == '\t') out += "\\t";
    else if (c == '\r') out += "\\r";
    else if (c < 0x20 || c == 0x7F) appendEscape(out, c);
    else out += static_cast<char>(c);
  }
  return out + "\"";
}

std::string jsonNumber(double v) {
  PBA_ASSERT(std::isfinite(v));
  char buf[32];
  const std::to_chars_result r = std::to_chars(buf, buf + sizeof buf, v);  // the shortest form that reads back as v
  PBA_ASSERT(r.ec == std::errc());
  std::string s(buf, r.ptr);
  if (s.find_first_of(".e") == std::string::npos) s += ".0";
  return s;
}

void JsonWriter::newline(std::size_t depth) {
  out_ << '\n';
  for (std::size_t i = 0; i < depth; ++i) out_ << "  ";
}

void JsonWriter::beforeValue() {
  if (afterKey_) {
    afterKey_ = false;
    return;
  }
  if (levels_.empty()) return;
  Level& level = levels_.back();
  PBA_ASSERT(level.array);  // a member of an object needs its key first
  if (level.members++ > 0) out_ << (level.oneLine ? ", " : ",");
  if (!level.oneLine) newline(levels_.size());
}

JsonWriter& JsonWriter::key(std::string_view name) {
  PBA_ASSERT(!levels_.empty() && !levels_.back().array && !afterKey_);
  Level& level = levels_.back();
  if (level.members++ > 0) out_ << (level.oneLine ? ", " : ",");
  if (!level.oneLine) newline(levels_.size());
  out_ << jsonString(name) << ": ";
  afterKey_ = true;
  return *this;
}

void JsonWriter::begin(char open, bool array, bool oneLine) {
  beforeValue();
  // Inside a one-line container everything stays on that line.
  const bool inherited = !levels_.empty() && levels_.back().oneLine;
  levels_.push_back({array, oneLine || inherited, 0});
  out_ << open;
}

void JsonWriter::end(char close, bool array) {
  PBA_ASSERT(!levels_.empty() && levels_.back().array == array && !afterKey_);
  const Level level = levels_.back();
  levels_.pop_back();
  if (level.members > 0 && !level.oneLine) newline(levels_.size());
  out_ << close;
}

void JsonWriter::beginObject(bool oneLine) { begin('{', false, oneLine); }
void JsonWriter::endObject() { end('}', false); }
void JsonWriter::beginArray(bool oneLine) { begin('[', true, oneLine); }
void JsonWriter::endArray() { end(']', true); }

void JsonWriter::value(std::string_view s) {
  beforeValue();
  out_ << jsonString(s);
}

void JsonWriter::value(double v) {
  beforeValue();
  out_ << jsonNumber(v);
}

void JsonWriter::value(bool v) {
  beforeValue();
  out_ << (v ? "true" : "false");
}

void JsonWriter::integer(long long v) {
  beforeValue();
  out_ << v;
}

void JsonWriter::numbers(const double* v, std::size_t n) {
  beginArray(true);
  for (std::size_t i = 0; i < n; ++i) value(v[i]);
  endArray();
}

void JsonWriter::finish() {
  PBA_ASSERT(levels_.empty() && !afterKey_);
  out_ << '\n';
}

}  // namespace pba::crosscheck
