// SPDX-License-Identifier: MIT
// The scene: plain data read by core, the adapters, the analytic oracle and the tests (docs/scenes.md).
#pragma once
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "core/api/math.h"
#include "core/api/scene_forces.h"

namespace pba {

/// Shape of a dynamic body. A particle is a sphere of radius 0 (F10–F12 apply to its centre). Boxes and convex
/// polygons are 2D rigid bodies (F17–F28): they move in the xy plane and turn about z.
enum class Shape { Particle, Sphere, Box, Polygon };

/// A dynamic body. SI units; angle in radians.
struct Body {
  std::string name;
  Shape shape = Shape::Sphere;
  double radius = 0.0;       ///< m; 0 for a particle; unused by boxes and polygons
  Vec2 size = Vec2::Zero();  ///< m, box only: l (along the body's x axis) × h
  /// Polygon only: the outline in the body frame, counter-clockwise, convex, with its area centroid at the
  /// origin (the loader shifts the given vertices so), so that `position` is the centre of mass G.
  std::vector<Vec2> vertices;
  double mass = 1.0;             ///< kg, > 0
  Vec3 position = Vec3::Zero();  ///< m, centre of mass
  Vec3 velocity = Vec3::Zero();  ///< m/s
  double angle = 0.0;            ///< rad, about z (boxes and polygons; spheres do not turn)
  double angularVelocity = 0.0;  ///< rad/s
};

/// A static infinite plane through `point` with unit `normal` pointing to the free side (F10).
struct Plane {
  std::string name;
  Vec3 point = Vec3::Zero();    ///< m
  Vec3 normal = Vec3::UnitY();  ///< unit
};

/// A static sphere (point/sphere collisions; a dynamic sphere meets it at the sum of the radii).
struct StaticSphere {
  std::string name;
  Vec3 center = Vec3::Zero();  ///< m
  double radius = 1.0;         ///< m, > 0
};

/// A static triangle, one-sided: its free side is the one its normal (b - a) × (c - a) points to.
struct Triangle {
  std::string name;
  Vec3 a = Vec3::Zero(), b = Vec3::UnitX(), c = Vec3::UnitZ();  ///< m, counter-clockwise seen from the free side
  Vec3 normal() const { return (b - a).cross(c - a).normalized(); }
};

/// Contact material of one pair of objects (body–body or body–plane), given once per pair.
struct Material {
  std::string first, second;  ///< object names (order does not matter)
  double restitution = 1.0;   ///< ε in [0, 1] (F11)
  double friction = 0.0;      ///< μ ≥ 0 (core is frictionless in this issue)
};

/// Whether a body is a 2D rigid body (box or polygon).
inline bool isRigid2D(const Body& b) { return b.shape == Shape::Box || b.shape == Shape::Polygon; }
/// Outline of a box or polygon in its body frame, counter-clockwise, centroid at the origin (empty otherwise).
/// A box l × h gives (-l/2,-h/2), (l/2,-h/2), (l/2,h/2), (-l/2,h/2).
std::vector<Vec2> outline(const Body& b);

/// Integrators that core offers (F4 is the course's; the course names Runge-Kutta without a formula).
/// Midpoint (RK2) and RK4 evaluate the forces F6–F9 at intermediate states (particles and spheres only).
enum class Integrator { ExplicitEuler, SymplecticEuler, Midpoint, RungeKutta4 };

/// Which form of a formula docs/formulas.md lists twice: the corrected one (default) or as printed.
enum class FormulaVariant { Corrected, Printed };

/// A classic student mistake core can reproduce so that `crosscheck verify` can name it (set by code, never by a
/// scene). Each is a deliberate error at the place where its formula becomes code; docs/verify.md lists them.
enum class Mistake {
  None,
  NoPositionCorrection,      ///< skip F12, F15, F28 and a box's push out of a plane (velocities still reflected)
  WholeVelocityRestitution,  ///< F11 on the whole velocity, v_new = -ε v, instead of v_T - ε v_N
  DepthOnlyCorrection,       ///< F12 and F15 move the body out by its depth D instead of (1 + ε) D
  EInsteadOfOnePlusE,        ///< every (1 + ε) of F12, F14, F15, F23 and F27 written ε
  IgnoreRadius,              ///< F10 tests a sphere's centre against a static collider, not the centre minus r
  ImpulseWhileSeparating,    ///< F11, F14, F23, F27 applied even when the bodies already move apart
  ForceNotDividedByMass,     ///< F4/F20: v += F dt instead of v += F/m dt
  GravitySign,               ///< F6 with the sign of g reversed: the weight pulls up
  AngularUpdateSign,         ///< F23, F27: ω -= (GP × j n)/I instead of +=
  MissingInverseInertia,     ///< F20, F23, F27 without 1/I: ω += M dt, ω += GP × j n
  WrongInertia,              ///< F19 about a corner (vertex 0) instead of G: a box's m (l² + h²)/3
};

/// Whether the mistake changes anything for 2D rigid bodies (boxes and polygons) / for particles and spheres.
bool mistakeAppliesToRigid(Mistake m);
bool mistakeAppliesToPoints(Mistake m);

/// Where the course leaves a box or polygon on a plane open, the readings it allows (docs/formulas.md, "Readings
/// where the course is silent"). core takes the first of each; the others are the reading models of `crosscheck
/// verify`, which judges a student who reads the text otherwise against core under that reading (no report column
/// uses them).
enum class PlaneContactPoint {
  MeanBehind,              ///< the mean of the vertices behind the plane (F26's rule; one vertex: F22's deepest vertex)
  DeepestVertex,           ///< F22 to the letter: the single deepest vertex, the first of the outline on a tie
  DeepestVertexLastOnTie,  ///< the same, the last of the outline on a tie (a student's outline may start elsewhere)
};
enum class PlanePositionCorrection {
  Depth,                    ///< G += D n, the corrected F28 for a plane of infinite mass
  OnePlusRestitutionDepth,  ///< G += (1 + ε) D n, F12 of a point applied to the deepest vertex
};
struct PlaneReading {
  PlaneContactPoint contactPoint = PlaneContactPoint::MeanBehind;
  PlanePositionCorrection correction = PlanePositionCorrection::Depth;
};
inline bool operator==(const PlaneReading& a, const PlaneReading& b) {
  return a.contactPoint == b.contactPoint && a.correction == b.correction;
}

/// Broad phases of F29, behind one interface (core/broadphase).
enum class BroadPhaseKind { BruteForce, SweepAndPrune, Grid };

/// Numerical knobs of core that a scene chooses (defaults in the struct, a unit on each field).
struct SolverSettings {
  int collisionPasses = 1;                           ///< F16: sweeps over the contact pairs per step, ≥ 1
  BroadPhaseKind broadPhase = BroadPhaseKind::Grid;  ///< F29; every kind returns the brute-force pair set
};

/// What a core profile chooses and a scene never does: the integrator, the form of the formulas and a mistake
/// to reproduce. The harness's profile registry builds one per core profile (crosscheck/profiles/).
struct CoreVariant {
  Integrator integrator = Integrator::ExplicitEuler;    ///< F4 by default
  FormulaVariant formulas = FormulaVariant::Corrected;  ///< F8, F9, F14, F15, F23, F27, F28 corrected or as printed
  /// Reproduces a classic mistake so `crosscheck verify` can name it (hint models only).
  Mistake mistake = Mistake::None;
  /// Where the course is silent about a polygon on a plane: core's reading, or another (reading models only).
  PlaneReading reading = {};
};
inline bool operator==(const CoreVariant& a, const CoreVariant& b) {
  return a.integrator == b.integrator && a.formulas == b.formulas && a.mistake == b.mistake && a.reading == b.reading;
}

/// A whole scene: physics only; the checks live in the harness (crosscheck/scene_file.h).
struct Scene {
  std::string name;
  std::string title;
  std::string note;                      ///< what the scene teaches, printed in the report
  int dimension = 3;                     ///< 2 or 3
  Vec3 gravity = Vec3(0.0, -9.81, 0.0);  ///< m/s^2 (F6)
  double timeStep = 1e-3;                ///< s, dt > 0
  int stepCount = 1000;                  ///< steps to run (duration / dt)
  int sampleEvery = 10;                  ///< steps between samples written to trajectory CSVs
  std::vector<Body> bodies;
  std::vector<Plane> planes;
  std::vector<StaticSphere> staticSpheres;
  std::vector<Triangle> triangles;
  std::vector<Material> materials;
  std::vector<LinearDamping> dampings;
  std::vector<PointForce> pointForces;
  std::vector<Spring> springs;          ///< F8
  std::vector<Attraction> attractions;  ///< F9
  Material defaultMaterial;             ///< used for pairs without a [[materials]] entry: ε = 1, μ = 0
  SolverSettings core;                  ///< the scene's choices for core (passes, broad phase); CoreVariant the rest

  /// Material of the pair (a, b), or defaultMaterial.
  const Material& material(const std::string& a, const std::string& b) const;
  /// Total F7 coefficient on body i (sum of its damping entries), N·s/m.
  double dampingOf(std::size_t i) const;
  /// Whether any body is a box or polygon (the scene is then a 2D rigid-body scene).
  bool hasRigid2D() const;
  /// Whether the scene has forces between bodies or to anchors (F8, F9).
  bool hasPairForces() const { return !springs.empty() || !attractions.empty(); }
  /// Duration in s.
  double duration() const { return timeStep * stepCount; }
};

}  // namespace pba
