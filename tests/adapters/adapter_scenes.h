// SPDX-License-Identifier: MIT
// Scenes shared by the adapter tests: the notes' bouncing ball (§2) and zero-g head-on hit (§3), static spheres,
// triangles, and a box of planes filled with spheres.
#pragma once
#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "core/api/engine.h"

namespace pba::adapters::testing {

inline Body ball(const std::string& name, double radius, const Vec3& position) {
  Body b;
  b.name = name;
  b.shape = radius > 0.0 ? Shape::Sphere : Shape::Particle;
  b.radius = radius;
  b.position = position;
  return b;
}

/// The notes' bouncing ball (§2): r = 0.5, m = 1, bottom at 10 m, ground y = 0 with restitution e.
inline Scene dropScene(double e, double dt) {
  Scene s;
  s.name = "drop";
  s.timeStep = dt;
  s.bodies.push_back(ball("ball", 0.5, Vec3(0.0, 10.5, 0.0)));
  s.planes.push_back({"ground", Vec3::Zero(), Vec3::UnitY()});
  s.materials.push_back({"ball", "ground", e, 0.0});
  return s;
}

/// Zero-g head-on hit of docs/findings.md: A (m 1, +2 m/s) from x = -2.0013 onto B (m mB) at rest, ε = e, 1 s at 1/240.
inline Scene headOnScene(double massB, double e) {
  Scene s;
  s.gravity = Vec3::Zero();
  s.timeStep = 1.0 / 240.0;
  s.stepCount = 240;
  s.bodies.push_back(ball("a", 0.5, Vec3(-2.0013, 0.0, 0.0)));
  s.bodies.push_back(ball("b", 0.5, Vec3::Zero()));
  s.bodies[0].velocity = Vec3(2.0, 0.0, 0.0);
  s.bodies[1].mass = massB;
  s.materials.push_back({"a", "b", e, 0.0});
  return s;
}

/// A particle moving at +2 m/s along x from x = -2 straight at a static sphere (r 0.5) at the origin; g = 0,
/// every pair the default ε = 1; 1 s at 1/240 (the hit comes at 0.75 s).
inline Scene particleOnStaticSphereScene() {
  Scene s;
  s.gravity = Vec3::Zero();
  s.timeStep = 1.0 / 240.0;
  s.stepCount = 240;
  s.bodies.push_back(ball("dot", 0.0, Vec3(-2.0, 0.0, 0.0)));
  s.bodies[0].velocity = Vec3(2.0, 0.0, 0.0);
  s.staticSpheres.push_back({"post", Vec3::Zero(), 0.5});
  return s;
}

/// A triangle in the plane y = 0 (normal +y, (b - a) x (c - a) up) around the origin, turned by `tilt` about z,
/// so its normal is (-sin tilt, cos tilt, 0). The origin is 0.45 `size` from every edge.
inline Triangle groundTriangle(double tilt, double size) {
  const Eigen::Matrix3d turn = Eigen::AngleAxisd(tilt, Vec3::UnitZ()).toRotationMatrix();
  return Triangle{"ramp", turn * Vec3(-size, 0.0, -size), turn * Vec3(0.0, 0.0, size), turn * Vec3(size, 0.0, -size)};
}

/// The notes' ball (r 0.5, bottom 10 m above the surface along the vertical) dropped onto groundTriangle(tilt).
inline Scene triangleDropScene(double tilt, double e, double dt) {
  Scene s;
  s.name = "triangle_drop";
  s.timeStep = dt;
  s.stepCount = static_cast<int>(3.0 / dt);  // the impact comes at 1.43 s
  s.triangles.push_back(groundTriangle(tilt, 8.0));
  // The centre touches the tilted plane at height r / cos(tilt) above the origin.
  s.bodies.push_back(ball("ball", 0.5, Vec3(0.0, 10.0 + 0.5 / std::cos(tilt), 0.0)));
  s.materials.push_back({"ball", "ramp", e, 0.0});
  return s;
}

/// Half width of boxScene's box, m.
inline constexpr double kBoxHalfWidth = 1.0;

/// `n` spheres (r 0.1, m 1) in layers of 8 x 8 with a fixed-seed jitter of 2 cm, dropped into a box of 5 planes
/// (floor y = 0, walls x, z = ±kBoxHalfWidth); every pair takes the default ε = e, μ = 0; dt 1/240.
inline Scene boxScene(int n, double e) {
  Scene s;
  s.name = "box_settle";
  s.timeStep = 1.0 / 240.0;
  s.defaultMaterial.restitution = e;
  const double w = kBoxHalfWidth;
  s.planes = {{"floor", Vec3::Zero(), Vec3::UnitY()},
              {"left", Vec3(-w, 0, 0), Vec3::UnitX()},
              {"right", Vec3(w, 0, 0), -Vec3::UnitX()},
              {"back", Vec3(0, 0, -w), Vec3::UnitZ()},
              {"front", Vec3(0, 0, w), -Vec3::UnitZ()}};
  std::mt19937 rng(12345);
  std::uniform_real_distribution<double> jitter(-0.02, 0.02);
  for (int i = 0; i < n; ++i) {
    const int layer = i / 64, row = (i / 8) % 8, column = i % 8;
    const Vec3 p(-0.875 + 0.25 * column + jitter(rng), 0.3 + 0.3 * layer, -0.875 + 0.25 * row + jitter(rng));
    s.bodies.push_back(ball("s" + std::to_string(i), 0.1, p));
  }
  return s;
}

/// Highest bottom height of body `i` between its first bounce and its next descent, in m (bottom = centre - r
/// along y), within 10 s.
inline double firstApex(Engine& engine, const Scene& s, std::size_t i = 0) {
  engine.load(s);
  const double r = s.bodies[i].radius;
  bool bounced = false;
  double apex = -std::numeric_limits<double>::infinity();
  for (double t = 0.0; t < 10.0; t += s.timeStep) {
    engine.step();
    const BodyState b = engine.state()[i];
    bounced = bounced || b.velocity.y() > 0.0;
    if (!bounced) continue;
    apex = std::max(apex, b.position.y() - r);
    if (b.velocity.y() <= 0.0) break;
  }
  return apex;
}

/// Velocities of body 0 in the step before and the step after it first moves away along `normal`, in m/s.
struct Rebound {
  Vec3 before = Vec3::Zero(), after = Vec3::Zero();
};
inline Rebound firstRebound(Engine& engine, const Scene& s, const Vec3& normal) {
  engine.load(s);
  Rebound out;
  for (int n = 0; n < s.stepCount; ++n) {
    engine.step();
    out.after = engine.state()[0].velocity;
    if (out.after.dot(normal) > 0.0) return out;
    out.before = out.after;
  }
  return out;
}

/// Angle between `r.after` and `r.before` mirrored about the unit `normal` (the F11 rebound at ε = 1, μ = 0), rad.
inline double reflectionAngleError(const Rebound& r, const Vec3& normal) {
  const Vec3 mirrored = r.before - 2.0 * r.before.dot(normal) * normal;
  return std::acos(std::clamp(r.after.normalized().dot(mirrored.normalized()), -1.0, 1.0));
}

/// Bodies whose centre is not on the free side of every plane of `s` (so not inside a box of planes).
inline int countOutside(const Scene& s, const std::vector<BodyState>& states) {
  int outside = 0;
  for (const BodyState& b : states) {
    bool inside = b.position.allFinite();
    for (const Plane& p : s.planes) inside = inside && p.normal.dot(b.position - p.point) > 0.0;
    outside += inside ? 0 : 1;
  }
  return outside;
}

// 2D scenes (dimension 2: boxes and polygons move in the xy plane and turn about z).

/// An empty 2D scene: g = (0, -9.81, 0), step dt, `seconds` long.
inline Scene scene2D(double dt, double seconds) {
  Scene s;
  s.name = "scene2d";
  s.dimension = 2;
  s.timeStep = dt;
  s.stepCount = static_cast<int>(std::lround(seconds / dt));
  return s;
}

/// A box l × h of mass m with its centre at `position`, turned by `angle` (rad).
inline Body box2D(const std::string& name, const Vec2& size, double mass, const Vec3& position, double angle = 0.0) {
  Body b;
  b.name = name;
  b.shape = Shape::Box;
  b.size = size;
  b.mass = mass;
  b.position = position;
  b.angle = angle;
  return b;
}

/// A regular polygon of `n` vertices on a circle of radius r around the origin, counter-clockwise.
inline std::vector<Vec2> regularPolygon(int n, double r) {
  std::vector<Vec2> v;
  for (int i = 0; i < n; ++i) {
    const double a = 2.0 * 3.14159265358979323846 * i / n;
    v.emplace_back(r * std::cos(a), r * std::sin(a));
  }
  return v;
}

/// The ground line y = 0 of a 2D scene, normal +y.
inline Plane groundLine() { return {"ground", Vec3::Zero(), Vec3::UnitY()}; }

/// The notes' tilted drop (§4): a 1 × 1 box, m 1, centre at y = 3, turned 30°, onto the ground y = 0 with
/// ε 0.5, μ 0; 10 s.
inline Scene tiltedBoxDropScene(double dt) {
  Scene s = scene2D(dt, 10.0);
  s.name = "tilted_box_drop";
  s.bodies.push_back(box2D("box", Vec2(1.0, 1.0), 1.0, Vec3(0.0, 3.0, 0.0), 30.0 * 3.14159265358979323846 / 180.0));
  s.planes.push_back(groundLine());
  s.materials.push_back({"box", "ground", 0.5, 0.0});
  return s;
}

/// A 1 × 1 box of mass 1 at the origin, g = 0 (I = m (l² + h²)/12 = 1/6).
inline Scene freeBoxScene(double dt, double seconds) {
  Scene s = scene2D(dt, seconds);
  s.gravity = Vec3::Zero();
  s.bodies.push_back(box2D("box", Vec2(1.0, 1.0), 1.0, Vec3::Zero()));
  return s;
}

/// Runs `engine` on `s` for `steps` steps and returns the state of body 0.
inline BodyState runSteps(Engine& engine, const Scene& s, int steps) {
  engine.load(s);
  for (int n = 0; n < steps; ++n) engine.step();
  return engine.state()[0];
}

/// Expects `engine` to refuse `s` with a reason that contains `reason`, and load to throw.
inline void expectRefused(Engine& engine, const Scene& s, const std::string& reason) {
  std::string because;
  EXPECT_FALSE(engine.supports(s, &because)) << reason;
  EXPECT_NE(because.find(reason), std::string::npos) << because;
  EXPECT_THROW(engine.load(s), std::invalid_argument) << reason;
}

}  // namespace pba::adapters::testing
