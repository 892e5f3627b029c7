// SPDX-License-Identifier: MIT
// The profile registry: each profile's name, kind, uses, description and engine, in one table (see the header).
#include "crosscheck/profiles/profile_registry.h"

#include <stdexcept>
#include <utility>

#include "adapters/profile.h"
#include "core/engine/core_engine.h"
#include "crosscheck/oracle/analytic_engine.h"
#ifdef PBA_HAVE_BULLET
#include "adapters/bullet/bullet_engine.h"
#endif
#ifdef PBA_HAVE_ODE
#include "adapters/ode/ode_engine.h"
#endif
#ifdef PBA_HAVE_BOX2D
#include "adapters/box2d/box2d_engine.h"
#endif
#ifdef PBA_HAVE_CHIPMUNK
#include "adapters/chipmunk/chipmunk_engine.h"
#endif
#ifdef PBA_HAVE_DART
#include "adapters/dart/dart_engine.h"
#endif
#ifdef PBA_HAVE_JOLT
#include "adapters/jolt/jolt_engine.h"
#endif

namespace pba::crosscheck {
namespace {
using adapters::EngineProfile;
constexpr EngineProfile Textbook = EngineProfile::Textbook, Defaults = EngineProfile::Defaults;
constexpr ProfileKind Judged = ProfileKind::Judged, Informational = ProfileKind::Informational;

// The adapters' factories, or nullptr where the engine's package was not found at configure time.
using AdapterFactory = std::unique_ptr<Engine> (*)(EngineProfile, std::string);
#ifdef PBA_HAVE_BULLET
constexpr AdapterFactory kBullet = adapters::makeBulletEngine;
#else
constexpr AdapterFactory kBullet = nullptr;
#endif
#ifdef PBA_HAVE_ODE
constexpr AdapterFactory kOde = adapters::makeOdeEngine;
#else
constexpr AdapterFactory kOde = nullptr;
#endif
#ifdef PBA_HAVE_BOX2D
constexpr AdapterFactory kBox2d = adapters::makeBox2dEngine;
#else
constexpr AdapterFactory kBox2d = nullptr;
#endif
#ifdef PBA_HAVE_CHIPMUNK
constexpr AdapterFactory kChipmunk = adapters::makeChipmunkEngine;
#else
constexpr AdapterFactory kChipmunk = nullptr;
#endif
#ifdef PBA_HAVE_DART
constexpr AdapterFactory kDart = adapters::makeDartEngine;
#else
constexpr AdapterFactory kDart = nullptr;
#endif
#ifdef PBA_HAVE_JOLT
constexpr AdapterFactory kJolt = adapters::makeJoltEngine;
#else
constexpr AdapterFactory kJolt = nullptr;
#endif

ProfileInfo analytic(std::string name, std::string description) {
  EngineFactory make = [](const std::string& n) { return std::make_unique<AnalyticEngine>(n); };
  return {std::move(name), Judged, kClosedForm, std::nullopt, std::move(make), {}, std::move(description)};
}

ProfileInfo core(std::string name, unsigned uses, CoreVariant variant, std::string description,
                 ProfileKind kind = Judged) {
  EngineFactory make = [variant](const std::string& n) { return std::make_unique<CoreEngine>(n, variant); };
  return {std::move(name), kind, uses, variant, std::move(make), {}, std::move(description)};
}

// The factory of the same engine that builds a scene's planes as static boxes, for the engines that have one.
using WallFactory = std::unique_ptr<Engine> (*)(EngineProfile, std::string, adapters::WallShape);
WallFactory boxWallFactoryOf(AdapterFactory factory) {
#ifdef PBA_HAVE_BULLET
  if (factory == kBullet) return adapters::makeBulletEngine;
#endif
#ifdef PBA_HAVE_ODE
  if (factory == kOde) return adapters::makeOdeEngine;
#endif
#ifdef PBA_HAVE_BOX2D
  if (factory == kBox2d) return adapters::makeBox2dEngine;
#endif
  (void)factory;
  return nullptr;
}

ProfileInfo adapter(std::string name, ProfileKind kind, unsigned uses, AdapterFactory factory, EngineProfile setup,
                    std::string description) {
  EngineFactory make, makeWithBoxWalls;
  if (factory) make = [factory, setup](const std::string& n) { return factory(setup, n); };
  if (const WallFactory walls = factory ? boxWallFactoryOf(factory) : nullptr)
    makeWithBoxWalls = [walls, setup](const std::string& n) { return walls(setup, n, adapters::WallShape::Boxes); };
  const bool keepsAServer = factory != nullptr && factory == kJolt;  // node, solve.mjs --serve
  return {std::move(name),        kind,        uses, std::nullopt, std::move(make), std::move(makeWithBoxWalls),
          std::move(description), keepsAServer};
}

// A model of `crosscheck verify`: `base`'s integrator with a classic mistake.
ProfileInfo hintModel(std::string name, Integrator base, Mistake mistake, std::string description) {
  return core(std::move(name), kNoOtherUse, {base, FormulaVariant::Corrected, mistake}, std::move(description),
              ProfileKind::HintModel);
}
// The classic student mistakes of `crosscheck verify`: the suffix of the model's name and what the model does (the
// cause each names is in crosscheck/cli/verify_models.cpp).
struct MistakeRow {
  const char* suffix;
  Mistake mistake;
  const char* does;
};
const MistakeRow kMistakeRows[] = {
    {"no-correction", Mistake::NoPositionCorrection,
     "without the position corrections F12, F15, F28 and a box's push out of a plane"},
    {"whole-restitution", Mistake::WholeVelocityRestitution, "with F11 on the whole velocity (-e v)"},
    {"depth-correction", Mistake::DepthOnlyCorrection,
     "with F12 and F15 moving the body out by its depth D instead of (1 + e) D"},
    {"e-for-one-plus-e", Mistake::EInsteadOfOnePlusE, "with e written for every 1 + e of F12, F14, F15, F23 and F27"},
    {"no-radius", Mistake::IgnoreRadius,
     "with F10 testing a sphere's centre against planes, static spheres and triangles (radius ignored)"},
    {"separating-impulse", Mistake::ImpulseWhileSeparating,
     "with F11, F14, F23 and F27 applied even while the bodies move apart"},
    {"force-not-over-mass", Mistake::ForceNotDividedByMass, "with v += F dt instead of F/m dt (F4, F20)"},
    {"gravity-sign", Mistake::GravitySign, "with gravity reversed (F6 weight -m g)"},
    {"angular-sign", Mistake::AngularUpdateSign, "with omega -= (GP x jN)/I in F23 and F27"},
    {"no-inverse-inertia", Mistake::MissingInverseInertia,
     "with no 1/I in F20, F23 and F27 (omega += M dt, omega += GP x jN)"},
    {"corner-inertia", Mistake::WrongInertia,
     "with F19's moment of inertia about a corner instead of G (a box's m (l^2 + h^2)/3)"},
};

// The other readings of the course for a polygon on a plane (core/api/scene.h PlaneReading; docs/formulas.md,
// "Readings where the course is silent"): the suffix of the model's name and what the model does. core's own reading
// (the mean of the vertices behind, moved out by the depth) is not in the list.
struct ReadingRow {
  const char* suffix;
  PlaneReading reading;
  const char* does;
};
constexpr PlanePositionCorrection kByDepth = PlanePositionCorrection::Depth,
                                  kByOnePlusE = PlanePositionCorrection::OnePlusRestitutionDepth;
const ReadingRow kReadingRows[] = {
    {"deepest-vertex",
     {PlaneContactPoint::DeepestVertex, kByDepth},
     "with F22's contact at the single deepest vertex (the first of the outline on a tie)"},
    {"deepest-vertex-last",
     {PlaneContactPoint::DeepestVertexLastOnTie, kByDepth},
     "with F22's contact at the single deepest vertex (the last of the outline on a tie)"},
    {"one-plus-e-depth",
     {PlaneContactPoint::MeanBehind, kByOnePlusE},
     "with a polygon moved out of a plane by (1 + e) times its depth, F12's rule"},
    {"deepest-vertex~one-plus-e-depth",
     {PlaneContactPoint::DeepestVertex, kByOnePlusE},
     "with F22's single deepest vertex (first on a tie) and a push out by (1 + e) times the depth"},
    {"deepest-vertex-last~one-plus-e-depth",
     {PlaneContactPoint::DeepestVertexLastOnTie, kByOnePlusE},
     "with F22's single deepest vertex (last on a tie) and a push out by (1 + e) times the depth"},
};

// The report's profiles, then each mistake after the course's scheme (core+...) and after semi-implicit Euler
// (core-symplectic+...), then each other reading after both (core~..., core-symplectic~...).
std::vector<ProfileInfo> withVerifyModels(std::vector<ProfileInfo> table) {
  const std::pair<const char*, Integrator> bases[] = {{"core", Integrator::ExplicitEuler},
                                                      {"core-symplectic", Integrator::SymplecticEuler}};
  for (const auto& [base, integrator] : bases)
    for (const MistakeRow& m : kMistakeRows)
      table.push_back(hintModel(std::string(base) + "+" + m.suffix, integrator, m.mistake,
                                std::string(base) + " " + m.does + ": a hint model of `crosscheck verify`"));
  for (const auto& [base, integrator] : bases)
    for (const ReadingRow& r : kReadingRows) {
      CoreVariant variant{integrator};
      variant.reading = r.reading;
      table.push_back(core(std::string(base) + "~" + r.suffix, kNoOtherUse, variant,
                           std::string(base) + " " + r.does + ": a reading model of `crosscheck verify`",
                           ProfileKind::ReadingModel));
    }
  return table;
}
// The Jolt profiles' descriptions (docs/profiles.md, "jolt").
const char* const kJoltTextbook =
    "Jolt Physics (npm jolt-physics 1.1.2, WebAssembly, float) run by node, set up as the textbook scene: one dt and "
    "one collision step per step, the pair's restitution set per contact, restitution at any speed, speculative "
    "contacts only 1e-5 m ahead, contacts found anew each step (no pair cache), no penetration slop, Baumgarte 1, no "
    "sleeping, friction 0, F7 as a force, boxes without convex radius and held to the x-y plane (Plane2D). Left as "
    "Jolt has them: float positions and velocities, 10 velocity and 2 position iterations";
const char* const kJoltDefaults =
    "Jolt as a user gets it: contacts solved from 0.02 m ahead (speculative), 0.02 m of overlap left (slop), "
    "Baumgarte 0.2, no restitution under 1 m/s, restitution per body combined as max(e1, e2), friction 0.2 per body, "
    "sleeping on, damping 0.05/s on every body (k/m for F7, v *= 1 - c dt), a 0.05 m convex radius on boxes, "
    "velocities clamped at 500 m/s";

// The engines that came after the Runge-Kutta profiles, appended in the order they came (a profile's place sets its
// column and plot style, so the earlier reports keep theirs).
std::vector<ProfileInfo> withLaterEngines(std::vector<ProfileInfo> table) {
  std::vector<ProfileInfo> later = {
      adapter("chipmunk", Judged, kNoOtherUse, kChipmunk, Textbook,
              "Chipmunk2D 7.0.3 (double) set up as the textbook scene: one cpSpaceStep(dt) per step, friction 0, "
              "the pair's restitution set per arbiter in preSolve (instead of the product of the shapes' "
              "elasticities), collision slop 0 and bias 0 (an overlap is pushed out whole in the next step), 100 "
              "iterations (a stack of three converges), no sleeping, no skin. Left as Chipmunk has them: positions "
              "move before velocities in a step (the state after a step is explicit Euler's), restitution on the "
              "approach speed before this step's gravity"),
      adapter("chipmunk-defaults", Informational, kNoOtherUse, kChipmunk, Defaults,
              "Chipmunk2D as a user gets it: collision slop 0.1 m (overlaps up to 10 cm are left), collision bias "
              "pow(0.9, 60) (10 % of the overlap beyond the slop pushed out per 1/60 s), 10 iterations, friction 0, "
              "sleeping off; each body's "
              "shape has its e against the ground and the statics 1, multiplied by Chipmunk (two bodies get "
              "e_a e_b); damping through Chipmunk's law v *= pow(exp(-k/m), dt)"),
      adapter("dart", Judged, kNoOtherUse, kDart, Textbook,
              "DART 6.12 (double) set up as the textbook scene: one World::step per dt, FCL with analytic primitives, "
              "the pair's restitution as a product of per-shape values, friction 0, CFM 1e-9, no sleeping (DART has "
              "none), F7 as an external force. Left as DART has them: no bounce when e v_in <= 0.1 m/s (a constant), "
              "and penetration pushed out at most 1 mm/s (ERP 0.01). Piles are n/a: their outcome follows the order of "
              "DART's contacts, hence heap addresses"),
      adapter(
          "dart-defaults", Informational, kNoOtherUse, kDart, Defaults,
          "DART as a user gets it: the World's FCL with spheres and planes as meshes (a plane is a thin 1000 m "
          "box), CFM 1e-5, friction 1 per shape (min rule), restitution set per shape (DART's default 0 never "
          "bounces); damping through the joint's damping coefficient (implicit); n/a above 20 bodies (0.14 s a step "
          "on box_settle as shipped)"),
      adapter("jolt", Judged, kNoOtherUse, kJolt, Textbook, kJoltTextbook),
      adapter("jolt-defaults", Informational, kNoOtherUse, kJolt, Defaults, kJoltDefaults),
  };
  for (ProfileInfo& p : later) table.push_back(std::move(p));
  return table;
}
}  // namespace

const std::vector<ProfileInfo>& profileTable() {
  // The Runge-Kutta profiles come after the engines: a profile's place sets its column and its plot style in every
  // report, so appending them left the earlier reports as they were. The verify models come last (no column).
  static const std::vector<ProfileInfo> table = withVerifyModels(withLaterEngines({
      analytic("analytic",
               "closed forms: F2, linear drag, event-exact bounce sequence, harmonic oscillator (F8, F7), circular "
               "orbit (F9)"),
      core("core", kVerifyAs, {}, "the course as taught: explicit Euler F4, corrected formulas"),
      core("core-symplectic", kVerifyAs, {Integrator::SymplecticEuler},
           "core with semi-implicit Euler, the integrator of Bullet, ODE and Box2D"),
      core("core-printed", kNoOtherUse, {Integrator::ExplicitEuler, FormulaVariant::Printed},
           "core (explicit Euler) with the formulas exactly as printed where docs/formulas.md lists a correction: F14 "
           "applied even to separating spheres, F15 along N/(N.N), which moves them by D/|N| instead of D; F8 with "
           "l_rest taken from every component of x2 - x1; F9 as -G m1 m2 (x2 - x1)/|x2 - x1| (constant magnitude)"),
      adapter("bullet", Judged, kBenchCompared | kBenchDefault | kBenchSpheresBase, kBullet, Textbook,
              "Bullet 3.24 (double) set up as the textbook scene: one dt per step, no speculative contacts, split "
              "impulse always on, restitution threshold 0, no sleeping, friction 0"),
      adapter("bullet-defaults", Informational, kNoOtherUse, kBullet, Defaults,
              "Bullet as shipped. Speculative contacts (processing threshold BT_LARGE_FLOAT) are solved while the gap "
              "is still open, giving v_out = e v_in - gap/dt; penetrations under 4 cm are pushed out by Baumgarte "
              "(0.2 depth/dt) inside the velocity solve; bounces under 0.2 m/s get no restitution; bodies sleep after "
              "2 s below 0.8 m/s; friction 0.5 per body; damping through setDamping (exponential law)"),
      adapter("ode", Judged, kBenchCompared | kBenchDefault, kOde, Textbook,
              "ODE 0.16 (double) set up as the textbook scene: dWorldStep, world CFM 1e-10, dContactBounce with "
              "bounce_vel 0, mu 0, F7 as an external force"),
      adapter("ode-defaults", Informational, kNoOtherUse, kOde, Defaults,
              "ODE as its demos set it up (ODE has no contact defaults): dWorldQuickStep, soft_cfm 0.01 (the contact "
              "impulse is scaled by about 1/(1 + CFM/(h m_eff)), so bounces come back low), bounce_vel 0.1, "
              "mu = infinity; damping through dBodySetLinearDamping, a per-step law that depends on dt"),
      adapter(
          "box2d", Judged, kBenchCompared | kBenchBoxesBase, kBox2d, Textbook,
          "Box2D 2.4.1 (float) set up as the textbook scene: Step(dt, 8, 3), friction 0, the pair's restitution set "
          "per contact, restitution threshold 0, no sleeping, mass through density. Left as Box2D has them: the "
          "polygon skin of 0.01 m on every polygon and edge (a resting box floats 0.02 m high), restitution on the "
          "velocity after this step's gravity, float positions and angles"),
      adapter("box2d-defaults", Informational, kNoOtherUse, kBox2d, Defaults,
              "Box2D as a user gets it: friction 0.2 per fixture (sqrt of the product), restitution on the body's "
              "fixture with the 1 m/s threshold (slower impacts do not bounce), sleeping after 0.5 s below 0.01 m/s, "
              "damping through linearDamping (v /= 1 + h c)"),
      core("core-midpoint", kNoOtherUse, {Integrator::Midpoint},
           "core with the explicit midpoint method (RK2, second order): the slope at t + dt/2, from a half Euler step, "
           "moves the whole step; particles and spheres"),
      core("core-rk4", kNoOtherUse, {Integrator::RungeKutta4},
           "core with the classic Runge-Kutta 4 (fourth order): four slopes weighted 1, 2, 2, 1; particles and "
           "spheres"),
  }));
  return table;
}

const std::vector<std::string>& profileNames() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> out;
    for (const ProfileInfo& p : profileTable())
      if (p.reportColumn()) out.push_back(p.name);
    return out;
  }();
  return names;
}

const ProfileInfo* findProfile(const std::string& name) {
  for (const ProfileInfo& p : profileTable())
    if (p.name == name) return &p;
  return nullptr;
}

const ProfileInfo& profileInfo(const std::string& name) {
  if (const ProfileInfo* p = findProfile(name)) return *p;
  throw std::out_of_range("unknown profile '" + name + "'");
}

bool isCoreProfile(const std::string& name) {
  const ProfileInfo* p = findProfile(name);
  return p && p->core;
}

const std::string& coreProfileName(const CoreVariant& variant) {
  for (const ProfileInfo& p : profileTable())
    if (p.core && *p.core == variant) return p.name;
  throw std::out_of_range("no core profile has this variant");
}

std::vector<std::string> profilesFor(ProfileUse use) {
  std::vector<std::string> out;
  for (const ProfileInfo& p : profileTable())
    if (p.uses & use) out.push_back(p.name);
  return out;
}

std::vector<std::string> readingModelsOf(const std::string& profile) {
  const Integrator scheme = profileInfo(profile).core->integrator;
  std::vector<std::string> out;
  for (const ProfileInfo& p : profileTable())
    if (p.kind == ProfileKind::ReadingModel && p.core->integrator == scheme) out.push_back(p.name);
  return out;
}

namespace {
std::vector<SolverColumn>& solverTable() {
  static std::vector<SolverColumn> solvers;
  return solvers;
}
}  // namespace

void setSolverColumns(std::vector<SolverColumn> solvers) { solverTable() = std::move(solvers); }
const std::vector<SolverColumn>& solverColumns() { return solverTable(); }

const SolverColumn* findSolverColumn(const std::string& name) {
  for (const SolverColumn& s : solverTable())
    if (s.name == name) return &s;
  return nullptr;
}

std::vector<std::string> reportColumns() {
  std::vector<std::string> columns = profileNames();
  for (const SolverColumn& s : solverTable()) columns.push_back(s.name);
  return columns;
}

std::string columnDescription(const std::string& name) {
  if (const SolverColumn* s = findSolverColumn(name))
    return "a solver run as `" + s->command +
           "` on each scene's JSON (docs/solver-protocol.md), judged by the checks "
           "of " +
           s->as;
  return profileInfo(name).description;
}

std::unique_ptr<Engine> makeCoreEngine(const std::string& name, const CoreVariant& variant) {
  return std::make_unique<CoreEngine>(name, variant);
}

std::unique_ptr<Engine> makeEngine(const std::string& name) {
  const ProfileInfo* p = findProfile(name);
  return p && p->make ? p->make(p->name) : nullptr;
}

bool profileBuilt(const std::string& name) {
  const ProfileInfo* p = findProfile(name);
  return p && p->make;
}

}  // namespace pba::crosscheck
