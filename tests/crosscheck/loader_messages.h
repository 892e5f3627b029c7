// SPDX-License-Identifier: MIT
// What the loader tests look for: the messages of the InputError a scene text throws.
#pragma once
#include <algorithm>
#include <string>
#include <vector>

#include "crosscheck/scene/loader.h"

namespace pba::testing {

/// The messages of the InputError that parsing `text` (as "t.toml") throws; empty if it loads.
inline std::vector<std::string> errorsOf(const std::string& text) {
  try {
    crosscheck::parseSceneText(text, "t.toml");
  } catch (const crosscheck::InputError& e) {
    return e.messages();
  }
  return {};
}

inline bool hasMessage(const std::vector<std::string>& messages, const std::string& exact) {
  return std::find(messages.begin(), messages.end(), exact) != messages.end();
}

inline bool hasMessageContaining(const std::vector<std::string>& messages, const std::string& part) {
  return std::any_of(messages.begin(), messages.end(),
                     [&](const std::string& m) { return m.find(part) != std::string::npos; });
}

}  // namespace pba::testing
