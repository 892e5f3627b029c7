// SPDX-License-Identifier: MIT
// The engine adapters that are built, as parameters of the tests that state one fact for several engines
// (engine_facts_test.cpp, pair_forces_test.cpp). Where engines differ on a fact, the difference is data here,
// next to its reason; a fact only one engine has stays in that engine's own test file.
#pragma once
#include <cmath>
#include <memory>
#include <ostream>
#include <string>
#include <vector>

#include "adapters/profile.h"
#include "core/api/engine.h"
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

namespace pba::adapters::testing {

inline constexpr double kG = 9.81;         ///< m/s^2
inline constexpr double kH = 1.0 / 240.0;  ///< s, the notes' step

/// A bound an engine meets on one fact, and why that engine needs that bound.
struct Bound {
  double value = 0.0;
  const char* reason = "";
};

/// What the parameterized tests need to know about one engine.
struct EngineUnderTest {
  const char* name = "";     ///< the test parameter's name, as in the engine's own suite (Box2dEngine...)
  const char* profile = "";  ///< name() of the Textbook profile; the Defaults profile's is this + "-defaults"
  std::unique_ptr<Engine> (*make)(EngineProfile) = nullptr;
  bool spheres3D = false;   ///< runs 3D spheres, particles, static spheres and triangles (Bullet, ODE)
  bool planar = false;      ///< runs 2D boxes and polygons (Bullet's planar path, Box2D)
  bool floatState = false;  ///< keeps its state in float (Box2D 2.4.1): bit-level oracles are float recurrences
  /// Moves the positions before the velocities within a step (Chipmunk2D): the state after a step is then explicit
  /// Euler's, x += v h with the old v, and the free-fall oracle is that recurrence.
  bool positionsFirst = false;

  Bound freeFall;            ///< m: free fall's height against the double semi-implicit recurrence, every step
  Bound freeFallSpeed;       ///< m/s: its speed after 1 s
  Bound dampingRel;          ///< relative: F7 as a force each step against v0 (1 - k h/m)^N
  Bound defaultsDampingRel;  ///< relative: the Defaults profile against the engine's own damping law
  /// m/s after 2 s at 1/240 from 10 m/s with k = 0.5, m = 1, in the Defaults profile (the engine's own law).
  double (*defaultsDamped)() = nullptr;
  const char* defaultsDampingLaw = "";
  Bound apexSlack;  ///< m, on top of v_imp·dt: a first apex against e² h0 (F11)
  Bound forceRel;   ///< relative: one step of F/m and τ/I (F18, F20)
  Bound impactRel;  ///< relative: ω just after the tilted box's corner impact (F23)
  Bound spinAngle;  ///< rad: free spin against its oracle (floatState: the float recurrence; else θ0 + ω t)
  const char* defaultsApexReason = "";  ///< why the Defaults' first apex falls far short of e² h0 (spheres3D)
  Bound restHeight;                     ///< m: a resting sphere's centre at r, a particle's at 0 (spheres3D)
  /// Part of the reason a spheres3D engine refuses triangles with (supports() false), or nullptr: it runs them.
  const char* noTriangles = nullptr;
  /// Part of the reason a spheres3D engine refuses a pile of 200 spheres settling in a box, or nullptr: it runs it.
  const char* noPiles = nullptr;

  /// Where the tilted box comes to lie (planar): its angle within `restTilt` of a multiple of π/2, its centre
  /// between `restLow` and `restHigh`, speed and spin at most `restSpeed`, `restSpin`.
  Bound restTilt, restLow, restHigh, restSpeed, restSpin;

  std::vector<std::string> textbookSettings, defaultsSettings;  ///< what each profile's settings() line names

  /// Whether the Defaults profile adds no force in free flight (Jolt's damps every body by 0.05/s): then the free
  /// fall and the pair forces are checked in both profiles, else in the textbook only.
  bool defaultsFlyFreely = true;
  /// Whether it runs particles and spheres together on a plane (Jolt's adapter moves the planes back for particles,
  /// so it refuses the mix): then the rest test puts both in one scene, else one scene each.
  bool mixesParticlesAndSpheres = true;
  /// m: how far short of 6.4 m the Defaults' first apex of the e = 0.8 drop falls at least (spheres3D).
  Bound defaultsApexShort = {1.0, "the shipped contacts (docs/findings.md)"};
  /// m: the pair forces' 200 steps against the double recurrence (pair_forces_test.cpp).
  Bound pairForces = {1e-12, "the engines' sums of the same doubles in another order, over 200 steps"};
};

#ifdef PBA_HAVE_BULLET
inline EngineUnderTest bulletUnderTest() {
  EngineUnderTest e;
  e.name = "Bullet";
  e.profile = "bullet";
  e.make = [](EngineProfile p) {
    return makeBulletEngine(p, p == EngineProfile::Textbook ? "bullet" : "bullet-defaults");
  };
  e.spheres3D = e.planar = true;
  e.freeFall = e.freeFallSpeed = {1e-12, "Bullet's free flight is the double recurrence (docs/findings.md)"};
  e.dampingRel = {1e-9, "F = -k v matches (1 - k h/m)^N (docs/findings.md, §7.10)"};
  e.defaultsDampingRel = e.dampingRel;
  e.defaultsDamped = [] { return 10.0 * std::exp(-1.0); };
  e.defaultsDampingLaw = "v *= (1-d)^h with d = 1 - exp(-k/m): the continuous 10 e^-1 (docs/findings.md: 3.678794)";
  e.apexSlack = {0.002, "measured ≤ 0.003 at e = 0.8 (docs/findings.md)"};
  e.forceRel = {1e-12, "one step of F/m and τ/I in double"};
  e.impactRel = {0.01, "measured 0.43 %: Bullet's impulse also cancels this step's gravity, g h over 1.5 v_in"};
  e.spinAngle = {1e-10, "the exponential map over 10 s (docs/findings.md, §7.9: 2.5e-13)"};
  e.defaultsApexReason = "Bullet's shipped contacts give apex 1 = 2.09 m instead of 6.4 m (docs/findings.md)";
  e.restHeight = {1e-9, "Bullet-fixed rest height (docs/findings.md)"};
  e.restTilt = {5e-3, "the scenes' rest_tilt; measured 1.7e-4"};
  // A resting box sinks at most one step of gravity's travel, g h², before split impulse lifts it (measured
  // 1.2e-4 at e = 0.5 in the textbook); the micro-bounces at ε 0.5 start from at most g h.
  e.restLow = {0.5 - kG * kH * kH, "half the side, less g h² of sinking before split impulse lifts it"};
  e.restHigh = {0.5, "half the side: no skin"};
  e.restSpeed = {kG * kH, "micro-bounces start from at most g h"};
  e.restSpin = {kG * kH / std::sqrt(0.5),
                "micro-bounces start from at most g h at a corner, √0.5 m from G "
                "(measured 0.049 rad/s)"};
  e.textbookSettings = e.defaultsSettings = {"stepSimulation(dt,1,dt)"};
  return e;
}
#endif

#ifdef PBA_HAVE_ODE
inline EngineUnderTest odeUnderTest() {
  EngineUnderTest e;
  e.name = "Ode";
  e.profile = "ode";
  e.make = [](EngineProfile p) { return makeOdeEngine(p, p == EngineProfile::Textbook ? "ode" : "ode-defaults"); };
  e.spheres3D = true;
  e.freeFall = e.freeFallSpeed = {1e-12, "ODE's free flight is the double recurrence (docs/findings.md)"};
  e.dampingRel = {1e-9, "F = -k v matches (1 - k h/m)^N (docs/findings.md, §7.10)"};
  e.defaultsDampingRel = e.dampingRel;
  e.defaultsDamped = [] { return 10.0 * std::pow(1.0 - 0.5 * kH, 480); };
  e.defaultsDampingLaw = "v *= (1 - scale) per step with scale = k h/m: the same product as F7 (docs/findings.md)";
  e.apexSlack = {0.002, "ODE was 0.0022 low at e = 0.8 (docs/findings.md)"};
  e.defaultsApexReason =
      "demo_boxstack's soft_cfm = 0.01 makes the contact a soft spring (measured apex 1.33 m "
      "at e = 0.8, dt 1/1000), like the world CFM of 1e-3 that took 2.49 m to 0.40 m (docs/findings.md)";
  e.restHeight = {1e-9, "ODE rest height with CFM 1e-10 (docs/findings.md)"};
  e.textbookSettings = {"dWorldStep(w,dt)"};
  e.defaultsSettings = {"dWorldQuickStep(w,dt)"};
  return e;
}
#endif

#ifdef PBA_HAVE_BOX2D
inline EngineUnderTest box2dUnderTest() {
  constexpr double kSkin = 0.02;      // m: b2_polygonRadius on the box plus on the edge (docs/findings.md)
  constexpr double kSlop = 0.005;     // m: b2_linearSlop, the overlap Box2D's position pass leaves (docs/findings.md)
  constexpr double kFloatRel = 1e-6;  // one float step of a quantity of order 1 (ulp 6e-8, a few)
  EngineUnderTest e;
  e.name = "Box2d";
  e.profile = "box2d";
  e.make = [](EngineProfile p) {
    return makeBox2dEngine(p, p == EngineProfile::Textbook ? "box2d" : "box2d-defaults");
  };
  e.planar = true;
  e.floatState = true;
  e.freeFall = {1e-5, "float positions against the double recurrence over 1 s (docs/findings.md: ≤ 1.8e-6 m)"};
  e.freeFallSpeed = {1e-4, "240 float additions of g h to a speed up to 9.81 m/s, ulp 9.5e-7 (measured 1.3e-5)"};
  e.dampingRel = {1e-4, "480 float multiplications (measured 2.5e-5, docs/findings.md)"};
  e.defaultsDampingRel = e.dampingRel;
  e.defaultsDamped = [] { return 10.0 * std::pow(1.0 + 0.5 * kH, -480); };
  e.defaultsDampingLaw = "Box2D's own v *= 1/(1 + h c), c = k/m (docs/findings.md: 3.682623), 0.2 % above F7";
  e.apexSlack = {0.01, "the 0.01 m skin of a circle on the edge"};
  e.forceRel = {kFloatRel, "one float step of a quantity of order 1"};
  e.impactRel = {0.01, "the skin makes contact 2 cm early (docs/findings.md: 0.35 %)"};
  e.spinAngle = {0.0, "Box2D's own float recurrence a += h w (b2_island.cpp:304), bit for bit"};
  e.restTilt = {1e-3, "a box lying flat (docs/findings.md: within 8e-4)"};
  e.restLow = {0.5 + kSkin - kSlop, "half the side on the skin, less at most the slop (docs/findings.md)"};
  // With the textbook's restitution threshold 0 the box keeps bouncing by g h per step (box2d_test.cpp).
  e.restHigh = {0.5 + kSkin + kG * kH * kH, "on the skin, plus the g h² of a bounce that starts at g h"};
  e.restSpeed = {kG * kH * (1.0 + kFloatRel), "the bounces by g h, in float"};
  e.restSpin = {kFloatRel, "lying flat, float rounding only"};
  e.textbookSettings = e.defaultsSettings = {"Step(dt,8,3)", "float"};
  return e;
}
#endif

#ifdef PBA_HAVE_CHIPMUNK
inline EngineUnderTest chipmunkUnderTest() {
  EngineUnderTest e;
  e.name = "Chipmunk";
  e.profile = "chipmunk";
  e.make = [](EngineProfile p) {
    return makeChipmunkEngine(p, p == EngineProfile::Textbook ? "chipmunk" : "chipmunk-defaults");
  };
  e.planar = true;
  e.positionsFirst = true;
  e.freeFall = e.freeFallSpeed = {1e-12, "Chipmunk's free flight is the double explicit recurrence (docs/findings.md)"};
  e.dampingRel = {1e-9, "F = -k v as a force each step matches (1 - k h/m)^N"};
  e.defaultsDampingRel = e.dampingRel;
  e.defaultsDamped = [] { return 10.0 * std::exp(-1.0); };
  e.defaultsDampingLaw = "Chipmunk's v *= pow(d, h) with d = exp(-k/m): the continuous 10 e^-1";
  e.apexSlack = {0.0, "no skin: the late contact alone, within v_imp dt (measured 0.007 m at dt 1e-3)"};
  e.forceRel = {1e-12, "one step of F/m and τ/I in double"};
  e.impactRel = {0.01, "measured 0.43 %: as Bullet, the impulse also cancels this step's gravity, g h over 1.5 v_in"};
  e.spinAngle = {1e-10, "a += w h in double over 10 s (measured 5e-13)"};
  e.restTilt = {1e-9, "lying flat: the impulses on the two corners converge in 100 iterations"};
  e.restLow = {0.5 - kG * kH * kH, "half the side, less one step of gravity's travel g h² before the bias lifts it"};
  // No restitution threshold: at ε 0.5 the box keeps micro-bouncing, like core's explicit Euler, launched at most at
  // the fixed point u = 2 ε g h / (1 - ε) = 2 g h (docs/findings.md, bounce_rest; measured 4/3 g h).
  e.restHigh = {0.5 + 2.0 * kG * kH * kH, "half the side, plus the (2 g h)²/(2 g) = 2 g h² of a micro-bounce"};
  e.restSpeed = {2.0 * kG * kH, "micro-bounces start from at most 2 ε g h/(1 - ε) = 2 g h at ε 0.5"};
  e.restSpin = {1e-9, "lying flat, round-off only"};
  e.textbookSettings = e.defaultsSettings = {"cpSpaceStep(space,dt)", "double"};
  return e;
}
#endif
#ifdef PBA_HAVE_DART
inline EngineUnderTest dartUnderTest() {
  EngineUnderTest e;
  e.name = "Dart";
  e.profile = "dart";
  e.make = [](EngineProfile p) { return makeDartEngine(p, p == EngineProfile::Textbook ? "dart" : "dart-defaults"); };
  e.spheres3D = true;
  e.freeFall = e.freeFallSpeed = {1e-12, "DART's free flight is the double recurrence (measured: 0 difference)"};
  e.dampingRel = {1e-9, "F = -k v as addExtForce matches (1 - k h/m)^N"};
  e.defaultsDampingRel = e.dampingRel;
  e.defaultsDamped = [] { return 10.0 * std::pow(1.0 + 0.5 * kH, -480); };
  e.defaultsDampingLaw = "DART's joint damping is implicit, v /= 1 + h k/m per step (measured 3.682623, as Box2D)";
  e.apexSlack = {0.002, "measured 6.4068 at e = 0.8, dt 1/1000: within v_imp·dt alone"};
  e.defaultsApexReason =
      "the World's own FCL meshes the sphere and makes the PlaneShape a thin box mesh: the ball sinks into it "
      "(measured apex -0.009 m)";
  // A body landing at v sinks up to v h in the landing step (F12 would lift it out); DART's only way out is ERP's
  // velocity bias, at most 1 mm/s (dart_test.cpp), so 2 s later it is still nearly that deep (measured 9.8 mm for
  // the ball let go 0.5 m above its rest, 0.9 mm for the particle let go 1 m above: the depth is where the step
  // grid falls). The bound is the deeper landing, the particle's 1 m fall: sqrt(2 g 1 m) h = 18 mm.
  e.restHeight = {std::sqrt(2.0 * kG * 1.0) * kH,
                  "a landing sinks up to v_imp h and DART's ERP pushes out at most 1 mm/s (docs/findings.md, DART)"};
  e.noTriangles = "DART 6.12 has no triangle shape";
  e.noPiles = "follows heap addresses";
  e.textbookSettings = e.defaultsSettings = {"World::step() once per dt"};
  return e;
}
#endif
#ifdef PBA_HAVE_JOLT
inline EngineUnderTest joltUnderTest() {
  constexpr double kU = 5.9604645e-8;  // 2^-24, float's unit round-off (the WebAssembly build is single precision)
  EngineUnderTest e;
  e.name = "Jolt";
  e.profile = "jolt";
  e.make = [](EngineProfile p) { return makeJoltEngine(p, p == EngineProfile::Textbook ? "jolt" : "jolt-defaults"); };
  e.spheres3D = e.planar = true;
  e.freeFall = {240 * kU * (10.5 + 9.81), "float x and v over 240 steps: n 2^-24 (X + V t) (measured 1.8e-6 m)"};
  e.freeFallSpeed = {240 * kU * 9.81 * 2, "240 float additions of g h to a speed up to 9.81 m/s"};
  e.dampingRel = {480 * kU * 2, "480 float steps of v += -k v/m h, each rounding v by 2^-24"};
  e.defaultsDampingRel = e.dampingRel;
  e.defaultsDamped = [] { return 10.0 * std::pow(1.0 - 0.5 * kH, 480); };
  e.defaultsDampingLaw = "Jolt's v *= max(0, 1 - c h) per step with c = k/m (MotionProperties): the same product as F7";
  e.apexSlack = {1e-4, "float heights of about 10 m (ulp 1e-6) over the 2600 steps of fall and rise"};
  e.forceRel = {4 * kU, "one float step of F/m and tau/I"};
  e.impactRel = {0.01, "the impulse on this step's velocity, after gravity, as Bullet's"};
  e.spinAngle = {2400 * 2 * kU * (20.3 + 2.0 * 10.0), "float quaternion over 2400 steps: n 2^-24 (theta + omega t)"};
  e.defaultsApexReason = "jolt-defaults damps every body by 0.05/s and solves the impact 0.02 m early";
  e.restHeight = {2 * kU, "a contact 1e-5 m ahead holds the sphere at r, to float rounding"};
  e.restTilt = {5e-3, "the scenes' rest_tilt"};
  e.restLow = {0.5 - kG * kH * kH, "half the side, less one step of gravity's travel before the position step"};
  e.restHigh = {0.5 + 1e-5 + kG * kH * kH, "the 1e-5 m speculative distance, plus the g h^2 of a bounce from g h"};
  e.restSpeed = {kG * kH, "micro-bounces start from at most g h"};
  e.restSpin = {kG * kH / std::sqrt(0.5), "micro-bounces start from at most g h at a corner, sqrt(0.5) m from G"};
  e.textbookSettings = {"Step(dt, 1 collision step)", "float"};
  e.defaultsSettings = {"speculative contacts 0.02 m ahead"};
  e.defaultsFlyFreely = false;
  e.mixesParticlesAndSpheres = false;
  // Damping 0.05/s alone: the fall of 10 m ends at (g/c)(1 - e^-ct) = 13.66 m/s instead of 14.0, and the rise at
  // 0.8 of it loses about 2/3 c v/g = 3.7 % more: 5.86 m (measured 5.89 m, the early contact adding a little).
  e.defaultsApexShort = {0.4, "0.05/s of damping on every body: 0.54 m short by itself"};
  e.pairForces = {200 * 2 * kU * (3.0 + 8.0 * 0.84), "float x and v: n 2^-24 (X + V t), X 3 m, V 8 m/s, t 0.84 s"};
  return e;
}
#endif

/// gtest prints a parameter by its name.
inline void PrintTo(const EngineUnderTest& e, std::ostream* os) { *os << e.name; }

/// Every adapter that is built.
inline std::vector<EngineUnderTest> builtEngines() {
  std::vector<EngineUnderTest> engines;
#ifdef PBA_HAVE_BULLET
  engines.push_back(bulletUnderTest());
#endif
#ifdef PBA_HAVE_ODE
  engines.push_back(odeUnderTest());
#endif
#ifdef PBA_HAVE_BOX2D
  engines.push_back(box2dUnderTest());
#endif
#ifdef PBA_HAVE_CHIPMUNK
  engines.push_back(chipmunkUnderTest());
#endif
#ifdef PBA_HAVE_DART
  engines.push_back(dartUnderTest());
#endif
#ifdef PBA_HAVE_JOLT
  engines.push_back(joltUnderTest());
#endif
  return engines;
}

/// The built engines that run 3D spheres (spheres3D) or 2D boxes and polygons (planar).
inline std::vector<EngineUnderTest> builtEngines(bool EngineUnderTest::*runs) {
  std::vector<EngineUnderTest> engines;
  for (const EngineUnderTest& e : builtEngines())
    if (e.*runs) engines.push_back(e);
  return engines;
}

/// gtest's name of a test parameter (letters, digits and _ only).
struct EngineName {
  template <class Info>
  std::string operator()(const Info& info) const {
    return info.param.name;
  }
};

}  // namespace pba::adapters::testing
