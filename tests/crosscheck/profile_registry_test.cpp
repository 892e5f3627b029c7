// SPDX-License-Identifier: MIT
// The profile registry (crosscheck/profiles/): the one place that spells a profile name, what it answers, and the
// ctest cases and `crosscheck list --profiles` that are made from it.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "core/api/scene.h"
#include "crosscheck/profiles/profile_registry.h"
#include "shell.h"

namespace pba::crosscheck {
namespace {
namespace fs = std::filesystem;
using pba::testing::freshDir;
using pba::testing::Result;
using pba::testing::shell;

struct Literal {
  int line;
  std::string text;
};

/// The string literals of C++ source `text` with their line, outside comments (escapes kept as written).
std::vector<Literal> stringLiterals(const std::string& text) {
  std::vector<Literal> out;
  int line = 1;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (c == '\n') ++line;
    else if (text.compare(i, 2, "//") == 0) i = text.find('\n', i) - 1;
    else if (text.compare(i, 2, "/*") == 0) {
      const std::size_t end = text.find("*/", i + 2);
      for (std::size_t k = i; k < end; ++k) line += text[k] == '\n';
      i = end + 1;
    } else if (c == '\'') {  // a char literal ('"' must not open a string)
      i = text.find('\'', i + (text[i + 1] == '\\' ? 3 : 2));
    } else if (c == '"') {
      std::string s;
      for (++i; i < text.size() && text[i] != '"'; ++i) {
        if (text[i] == '\\') s += text[i++];
        s += text[i];
      }
      out.push_back({line, s});
    }
  }
  return out;
}

/// "path:line: "name"" for every literal of a source under core/, adapters/ or crosscheck/ that is exactly a
/// profile name, outside the registry itself and the suite's scene files. A line that says "not a profile" in a
/// comment is a word that happens to be spelled like one (the scene file's [core] table).
std::vector<std::string> profileLiteralsOutsideTheRegistry(const fs::path& root) {
  std::set<std::string> names;
  for (const ProfileInfo& p : profileTable()) names.insert(p.name);
  std::vector<std::string> found;
  for (const char* top : {"core", "adapters", "crosscheck"}) {
    for (const auto& e : fs::recursive_directory_iterator(root / top)) {
      const fs::path relative = fs::relative(e.path(), root);
      const bool registry = relative == "crosscheck/profiles/profile_registry.cpp";
      if (registry || relative.string().rfind("crosscheck/scenes/", 0) == 0) continue;
      if (e.path().extension() != ".cpp" && e.path().extension() != ".h") continue;
      std::ifstream in(e.path());
      const std::string text((std::istreambuf_iterator<char>(in)), {});
      std::vector<std::string> lines(1);
      for (char c : text) {
        if (c == '\n') lines.emplace_back();
        else lines.back().push_back(c);
      }
      for (const Literal& l : stringLiterals(text))
        if (names.count(l.text) && lines[l.line - 1].find("// not a profile:") == std::string::npos)
          found.push_back(relative.string() + ":" + std::to_string(l.line) + ": \"" + l.text + "\"");
    }
  }
  return found;
}

// Oracle: the acceptance of issue 13: profile names are string literals of the registry only. The names come from
// the registry itself, so a profile added there is covered here.
TEST(ProfileRegistry, NamesAreLiteralsOfTheRegistryOnly) {
  std::string problems;
  for (const std::string& p : profileLiteralsOutsideTheRegistry(PBA_SOURCE_DIR)) problems += p + "\n";
  EXPECT_EQ(problems, "") << "ask crosscheck/profiles/profile_registry.h (by use, by core variant) instead";
}

// Oracle: by hand, on made-up source: a literal in code is found at its line; comments, longer strings and char
// literals are not.
TEST(ProfileRegistry, TheLiteralScanFindsCodeNotComments) {
  const std::vector<Literal> l = stringLiterals(
      "// \"core\"\nauto a = \"core\"; /* \"ode\"\n */ char q = '\"';\n"
      "f(\"core-symplectic with\", \"a\\\"b\");\n");
  ASSERT_EQ(l.size(), 3u);
  EXPECT_EQ(l[0].line, 2);
  EXPECT_EQ(l[0].text, "core");
  EXPECT_EQ(l[1].line, 4);
  EXPECT_EQ(l[1].text, "core-symplectic with");
  EXPECT_EQ(l[2].text, "a\\\"b");
}

// Oracle: the report's columns before this registry (crosscheck/scene/names.cpp's list): their order sets every
// report's columns and plot styles, so it must not change.
TEST(ProfileRegistry, ReportColumnsInTheirOrder) {
  const std::vector<std::string> columns = {"analytic",
                                            "core",
                                            "core-symplectic",
                                            "core-printed",
                                            "bullet",
                                            "bullet-defaults",
                                            "ode",
                                            "ode-defaults",
                                            "box2d",
                                            "box2d-defaults",
                                            "core-midpoint",
                                            "core-rk4",
                                            "chipmunk",
                                            "chipmunk-defaults",
                                            "dart",
                                            "dart-defaults",
                                            "jolt",
                                            "jolt-defaults"};
  EXPECT_EQ(profileNames(), columns);
  for (const std::string& p : columns)
    EXPECT_EQ(profileInfo(p).informational(), p.find("-defaults") != std::string::npos) << p;
}

// Oracle: every entry makes an engine named as the entry (the report's names come from name()), or none when its
// package was not built; hint models are no column; an unknown name makes nothing.
TEST(ProfileRegistry, EveryEntryMakesItsEngine) {
  for (const ProfileInfo& p : profileTable()) {
    const std::unique_ptr<Engine> e = makeEngine(p.name);
    EXPECT_EQ(e != nullptr, profileBuilt(p.name)) << p.name;
    if (e) {
      EXPECT_EQ(e->name(), p.name);
    }
    EXPECT_FALSE(p.description.empty()) << p.name;
  }
  for (const char* hint : {"core+no-correction", "core+whole-restitution", "core-symplectic+no-correction",
                           "core-symplectic+whole-restitution"}) {
    EXPECT_EQ(profileInfo(hint).kind, ProfileKind::HintModel) << hint;
    EXPECT_NE(makeEngine(hint)->settings().find("MISTAKE"), std::string::npos) << hint;
  }
  for (const char* unknown : {"core-rk4+no-correction", "core+typo", "core-rk5", ""}) {
    EXPECT_FALSE(makeEngine(unknown)) << unknown;
    EXPECT_FALSE(findProfile(unknown)) << unknown;
  }
}

// Oracle: the uses the brief names: verify --as claims core (F4) and core-symplectic; each core variant has one
// profile; bench's baselines are Bullet (spheres) and Box2D (boxes).
TEST(ProfileRegistry, UsesAndCoreVariants) {
  EXPECT_EQ(profilesFor(kVerifyAs), (std::vector<std::string>{"core", "core-symplectic"}));
  EXPECT_EQ(coreProfileName({}), "core");
  EXPECT_EQ(coreProfileName({Integrator::RungeKutta4}), "core-rk4");
  EXPECT_EQ(coreProfileName({Integrator::ExplicitEuler, FormulaVariant::Printed}), "core-printed");
  EXPECT_EQ(coreProfileName({Integrator::SymplecticEuler, FormulaVariant::Corrected, Mistake::NoPositionCorrection}),
            "core-symplectic+no-correction");
  for (const ProfileInfo& p : profileTable())
    if (p.core) {
      EXPECT_EQ(coreProfileName(*p.core), p.name);  // no two entries share a variant
    }
  EXPECT_EQ(profilesFor(kBenchSpheresBase), (std::vector<std::string>{"bullet"}));
  EXPECT_EQ(profilesFor(kBenchBoxesBase), (std::vector<std::string>{"box2d"}));
  EXPECT_EQ(profilesFor(kClosedForm), (std::vector<std::string>{"analytic"}));
  EXPECT_TRUE(isCoreProfile("core-midpoint"));
  EXPECT_FALSE(isCoreProfile("bullet"));
  EXPECT_FALSE(isCoreProfile("cored"));  // not a prefix test
}

// Oracle: `crosscheck list --profiles` prints the registry's columns one a line (tests/suite_tests.cmake makes the
// ctest cases suite.<scene>.<profile> from it).
TEST(ProfileRegistry, ListProfilesPrintsTheColumns) {
  const fs::path dir = freshDir("list_profiles");
  const Result r = shell(dir, std::string(PBA_CROSSCHECK_EXE) + " list --profiles");
  std::string want;
  for (const std::string& p : profileNames()) want += p + "\n";
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(r.out, want);
}

// Oracle: the issue: SolverSettings holds what a scene sets (passes, broad phase) and nothing else; the profile's
// choices are CoreVariant's (a structured binding of two names compiles only for a struct of two fields).
TEST(ProfileRegistry, SolverSettingsHoldsOnlyTheScenesChoices) {
  const auto [passes, broadPhase] = SolverSettings{};
  EXPECT_EQ(passes, 1);
  EXPECT_EQ(broadPhase, BroadPhaseKind::Grid);
  const auto [integrator, formulas, mistake, reading] = CoreVariant{};
  EXPECT_EQ(integrator, Integrator::ExplicitEuler);
  EXPECT_EQ(formulas, FormulaVariant::Corrected);
  EXPECT_EQ(mistake, Mistake::None);
  EXPECT_EQ(reading.contactPoint, PlaneContactPoint::MeanBehind);
  EXPECT_EQ(reading.correction, PlanePositionCorrection::Depth);
}

}  // namespace
}  // namespace pba::crosscheck
