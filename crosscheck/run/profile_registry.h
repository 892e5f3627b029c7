// SPDX-License-Identifier: MIT
// The engine profiles the harness can run, and what each -defaults profile changes (docs/profiles.md).
#pragma once
#include <memory>
#include <string>

#include "core/api/engine.h"

namespace pba::crosscheck {

struct ProfileInfo {
  std::string name;
  bool informational = false;   ///< -defaults profiles: reported with their cause, never failed
  std::string description;      ///< what the profile is, and for -defaults why it departs from the textbook
};

/// Info on a profile from profileNames(); throws std::out_of_range for an unknown name.
const ProfileInfo& profileInfo(const std::string& name);
/// Whether the profile's engine was built (its Debian package was found at configure time).
bool profileBuilt(const std::string& name);
/// A fresh engine for the profile, or nullptr if not built.
std::unique_ptr<Engine> makeEngine(const std::string& name);

}  // namespace pba::crosscheck
