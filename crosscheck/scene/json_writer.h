// SPDX-License-Identifier: MIT
// A small JSON writer for what crosscheck prints for other programs (`crosscheck scene --json`,
// docs/solver-protocol.md): keys in the order they are written, two-space indentation, and chosen containers on one
// line, so that the output is byte-stable and still readable. The text is pure ASCII: every string is escaped
// (quotes, backslashes, control characters, and every non-ASCII character as \uXXXX), so a reader in any language
// and any locale gets the same characters. Numbers round-trip exactly (jsonNumber).
#pragma once
#include <ostream>
#include <string>
#include <string_view>
#include <vector>

namespace pba::crosscheck {

/// `s` as a JSON string literal, quotes included, in ASCII. UTF-8 sequences become \uXXXX (two, a surrogate pair,
/// above U+FFFF); a byte that is not part of valid UTF-8 becomes U+FFFD.
std::string jsonString(std::string_view s);
/// The shortest decimal that reads back as exactly `v` (std::to_chars), always with a '.' or an exponent so that
/// a reader sees a real number (1.0, not 1; -0.0 keeps its sign). `v` must be finite (asserted): JSON has no NaN or
/// infinity, and nothing crosscheck writes with it can hold one.
std::string jsonNumber(double v);

/// Writes one JSON value to a stream, object by object. Containers begun with `oneLine` are written on a single
/// line ("[0.0, 1.0]", "{"a": 1}"); the others put each member on a line of its own, indented by two spaces.
class JsonWriter {
 public:
  explicit JsonWriter(std::ostream& out) : out_(out) {}
  /// Ends the document with a newline; every container must have been closed (asserted).
  void finish();

  void beginObject(bool oneLine = false);
  void endObject();
  void beginArray(bool oneLine = false);
  void endArray();
  /// The key of the next member of the current object.
  JsonWriter& key(std::string_view name);

  void value(std::string_view s);
  void value(const char* s) { value(std::string_view(s)); }
  void value(double v);
  void value(int v) { integer(v); }
  void value(long v) { integer(v); }
  void value(long long v) { integer(v); }
  void value(unsigned long v) { integer(static_cast<long long>(v)); }
  void value(bool v);
  /// An array of numbers on one line.
  void numbers(const double* v, std::size_t n);

 private:
  struct Level {
    bool array = false, oneLine = false;
    std::size_t members = 0;
  };
  void integer(long long v);
  void beforeValue();  ///< the separator and indentation before a value (or, after key(), nothing)
  void begin(char open, bool array, bool oneLine);
  void end(char close, bool array);
  void newline(std::size_t depth);

  std::ostream& out_;
  std::vector<Level> levels_;
  bool afterKey_ = false;
};

}  // namespace pba::crosscheck
