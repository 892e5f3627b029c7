// SPDX-License-Identifier: MIT
// The one registry of profiles: every name the harness runs (report columns in report order, then the hint models
// and the reading models of `crosscheck verify`), what each is for, its description (docs/profiles.md) and how its
// engine is made. No other file spells a profile name; callers ask this registry by role or by core variant.
#pragma once
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/api/engine.h"
#include "core/api/scene.h"

namespace pba::crosscheck {

/// What a profile is for.
enum class ProfileKind {
  Judged,         ///< a report column whose checks pass or fail
  Informational,  ///< a report column shown with its documented cause, never failed (the -defaults profiles)
  HintModel,      ///< no report column: a model `crosscheck verify` compares a solver's trajectory with
  ReadingModel,   ///< no report column: a core profile under another reading of the course (scene.h PlaneReading),
                  ///< which `crosscheck verify` judges a solver that reads the text so against
};

/// What else may name a profile, besides the report (bit flags of ProfileInfo::uses).
enum ProfileUse : unsigned {
  kNoOtherUse = 0,
  kVerifyAs = 1u << 0,          ///< a solver's CSV may claim it: `crosscheck verify --as <name>`
  kBenchCompared = 1u << 1,     ///< `crosscheck bench --engines` may time it next to core
  kBenchDefault = 1u << 2,      ///< bench times it when --engines is not given
  kBenchSpheresBase = 1u << 3,  ///< the engine bench's sphere ratios are against
  kBenchBoxesBase = 1u << 4,    ///< the engine bench's box ratios are against
  kClosedForm = 1u << 5,        ///< the oracle: closed forms at any t, no step map (stability_limit has none)
};

/// A fresh engine whose name() is `name`.
using EngineFactory = std::function<std::unique_ptr<Engine>(const std::string& name)>;

struct ProfileInfo {
  std::string name;
  ProfileKind kind = ProfileKind::Judged;
  unsigned uses = kNoOtherUse;      ///< ProfileUse flags
  std::optional<CoreVariant> core;  ///< a core profile's integrator, formulas and mistake; empty for other engines
  EngineFactory make;               ///< empty when its engine was not built (its package missing at configure)
  EngineFactory makeWithBoxWalls;   ///< the same engine with the scene's planes built as static boxes (the bench's
                                    ///< wall variant, adapters::WallShape); empty where the engine has none
  std::string description;          ///< what the profile is, and for -defaults why it departs from the textbook
  bool keepsAServer = false;        ///< its engine runs in a process kept between runs (engine_servers.h)

  bool informational() const { return kind == ProfileKind::Informational; }
  bool reportColumn() const { return kind != ProfileKind::HintModel && kind != ProfileKind::ReadingModel; }
};

/// Every profile, report columns first in report order, then the hint models, then the reading models.
const std::vector<ProfileInfo>& profileTable();
/// The report's profiles (built or not), in report order: the names a scene file may use.
const std::vector<std::string>& profileNames();
/// The profile called `name`, or nullptr.
const ProfileInfo* findProfile(const std::string& name);
/// Info on a profile of profileTable(); throws std::out_of_range for an unknown name.
const ProfileInfo& profileInfo(const std::string& name);
/// Whether `name` is a core profile or hint model (it has a CoreVariant).
bool isCoreProfile(const std::string& name);
/// The profile (column or hint model) that runs core with `variant`; throws std::out_of_range if none does.
const std::string& coreProfileName(const CoreVariant& variant);
/// The names with `use` among their ProfileUse flags, in table order.
std::vector<std::string> profilesFor(ProfileUse use);
/// The reading models (ProfileKind::ReadingModel) of the scheme of `profile` (a core profile), in the table's order.
std::vector<std::string> readingModelsOf(const std::string& profile);
/// Whether the profile's engine was built (its Debian package was found at configure time).
bool profileBuilt(const std::string& name);
/// A fresh engine for the profile (any of profileTable()), or nullptr if unknown or not built.
std::unique_ptr<Engine> makeEngine(const std::string& name);
/// A program given on the command line as a report column (`crosscheck run --solver NAME=CMD --as P`,
/// docs/solver-protocol.md): run once per scene, its trajectory judged by the checks of profile `as`.
struct SolverColumn {
  std::string name;     ///< the column's name: letters, digits, '-', '_' and '.', no profile's
  std::string command;  ///< a shell command line, given the scene's JSON file as its argument
  std::string as;       ///< the profile whose checks judge it (one marked kVerifyAs)
};
/// Sets the solver columns of this process's runs (before any scene runs; a forked worker inherits them).
void setSolverColumns(std::vector<SolverColumn> solvers);
const std::vector<SolverColumn>& solverColumns();
const SolverColumn* findSolverColumn(const std::string& name);
/// The report's columns: profileNames() in report order, then the solver columns.
std::vector<std::string> reportColumns();
/// What a column is: a profile's description, or a solver's command and the profile that judges it.
std::string columnDescription(const std::string& name);

/// A fresh core engine called `name` with any variant, one of the registry or not (a hint model under another
/// reading, for `crosscheck verify`).
std::unique_ptr<Engine> makeCoreEngine(const std::string& name, const CoreVariant& variant);

}  // namespace pba::crosscheck
