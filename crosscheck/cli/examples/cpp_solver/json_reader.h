// SPDX-License-Identifier: MIT
// A small JSON reader (RFC 8259) for the scene files of docs/solver-protocol.md, with the C++ standard library only.
// Numbers are read with strtod, so a number written in shortest round-trip form gives back the exact double.
#pragma once

#include <cstddef>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace json {

/// A JSON value: null, true/false, a number, a string, an array or an object (its keys in the file's order).
class Value {
 public:
  enum class Kind { Null, Bool, Number, String, Array, Object };

  Kind kind = Kind::Null;
  bool boolean = false;
  double number = 0.0;
  std::string text;                                   ///< a string's characters, in UTF-8
  std::vector<Value> items;                           ///< an array's elements
  std::vector<std::pair<std::string, Value>> fields;  ///< an object's members

  bool has(const std::string& key) const;
  /// The member `key` of an object; throws std::runtime_error when it is missing or this is not an object.
  const Value& operator[](const std::string& key) const;
  /// The element i of an array; throws when out of range or this is not an array.
  const Value& operator[](std::size_t i) const;
  std::size_t size() const;  ///< elements of an array, members of an object

  double asNumber() const;              ///< throws unless a number
  long long asInteger() const;          ///< throws unless a number with an integer value
  const std::string& asString() const;  ///< throws unless a string
};

/// Parses a whole document; throws std::runtime_error with the byte offset of the first problem.
Value parse(const std::string& document);

}  // namespace json
