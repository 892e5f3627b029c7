// SPDX-License-Identifier: MIT
// IndependentOracle.*: the harness's own rigid contact mechanics (crosscheck/oracle/rigid_contact_oracle.h), which
// the analytic oracle and the metrics use, agree with core's F19, F22–F24, F26, F27 on random cases to round-off.
//
// The round-off bound, 64 ε times the magnitude of the quantity (ε = 2⁻⁵², the magnitude M = the sum of the absolute
// values of the terms it is made of, so that cancellation cannot hide an error): a sum of k rounded products is off
// by at most γ_k M ≈ k ε M (Higham, Accuracy and Stability, §3.1). J q̇ has at most 6 products on each side (the
// pair), so the two evaluations differ by ≤ 12 ε M; J M⁻¹ Jᵀ, a sum of ≤ 8 positive terms of ≤ 3 roundings each,
// with n·n = 1 only to 2 ε for a rounded unit normal, by ≤ 2 (8 + 3 + 2) ε = 26 ε of itself; λ = −(1 + ε) J q̇ / K
// adds 3 roundings a side. Together |Δλ| ≤ (12 + 26 + 6) ε M_λ = 44 ε M_λ, and the update q̇ + M⁻¹ Jᵀ λ adds 2
// roundings a side: 48 ε < 64 ε. Positions, projections and depths are dot products of 2 terms plus a rotation or
// a normalisation (each ≤ 4 ε of the coordinates' magnitude L) on each side: ≤ 16 ε L < 64 ε L.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "core/collision/polygon_contact.h"
#include "core/response/rigid_impulse.h"
#include "core/rigid2d/polygon.h"
#include "core/rigid2d/rigid_body.h"
#include "crosscheck/metrics/metrics_scene.h"
#include "crosscheck/oracle/rigid_contact_oracle.h"

namespace pba::crosscheck {
namespace {
constexpr double kRoundOff = 64.0 * std::numeric_limits<double>::epsilon();
constexpr int kCases = 1000;
constexpr double kPi = 3.14159265358979323846;

class Draw {
 public:
  explicit Draw(unsigned seed) : gen_(seed) {}
  double uniform(double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(gen_); }
  double logUniform(double lo, double hi) { return std::exp(uniform(std::log(lo), std::log(hi))); }
  Vec2 vec(double half) { return Vec2(uniform(-half, half), uniform(-half, half)); }
  Vec2 unit() {
    const double a = uniform(-kPi, kPi);
    return Vec2(std::cos(a), std::sin(a));
  }
  int integer(int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(gen_); }

 private:
  std::mt19937_64 gen_;
};

/// A random convex counter-clockwise outline about the origin: a box, or 3 to 8 points at increasing angles on an
/// ellipse (strictly convex).
std::vector<Vec2> randomOutline(Draw& d) {
  if (d.integer(0, 2) == 0) {
    const double hx = 0.5 * d.logUniform(0.05, 3.0), hy = 0.5 * d.logUniform(0.05, 3.0);
    return {Vec2(-hx, -hy), Vec2(hx, -hy), Vec2(hx, hy), Vec2(-hx, hy)};
  }
  const int n = d.integer(3, 8);
  std::vector<double> angles;
  for (int i = 0; i < n; ++i) angles.push_back(d.uniform(0.0, 2.0 * kPi));
  std::sort(angles.begin(), angles.end());
  const double ax = d.logUniform(0.1, 2.0), ay = d.logUniform(0.1, 2.0);
  std::vector<Vec2> v;
  for (double a : angles) v.emplace_back(ax * std::cos(a), ay * std::sin(a));
  return v;
}

double radiusOf(const std::vector<Vec2>& local) {
  double r = 0.0;
  for (const Vec2& p : local) r = std::max(r, p.norm());
  return r;
}

/// Largest |coordinate| of the outlines: the magnitude L of their positions, projections and depths.
double magnitude(const std::vector<Vec2>& a, const std::vector<Vec2>& b) {
  double m = 0.0;
  for (const std::vector<Vec2>* v : {&a, &b})
    for (const Vec2& p : *v) m = std::max(m, p.cwiseAbs().maxCoeff());
  return m;
}

struct BodyPair {
  PlanarBody mine[2];
  rigid2d::RigidBody core[2];
};

/// A random body's state and mass matrix, the same in both representations.
void randomBody(Draw& d, PlanarBody& mine, rigid2d::RigidBody& core) {
  mine.position = d.vec(5.0);
  mine.velocity = d.vec(10.0);
  mine.angle = d.uniform(-kPi, kPi);
  mine.angularVelocity = d.uniform(-10.0, 10.0);
  mine.mass = d.logUniform(0.1, 10.0);
  mine.inertia = mine.mass * d.logUniform(0.01, 4.0);
  core = {mine.position, mine.velocity, mine.angle, mine.angularVelocity, 1.0 / mine.mass, 1.0 / mine.inertia};
}

/// |(P − G) × n| bounded by its terms, the magnitude of an angular entry of J.
double armMagnitude(const Vec2& r, const Vec2& n) { return std::fabs(r.x() * n.y()) + std::fabs(r.y() * n.x()); }
/// (P − G) × n itself, for J M⁻¹ Jᵀ (the divisor: its magnitude is itself, a sum of positive terms).
double arm(const Vec2& r, const Vec2& n) { return r.x() * n.y() - r.y() * n.x(); }

void expectVelocitiesAgree(const PlanarBody& mine, const rigid2d::RigidBody& core, double scaleV, double scaleW) {
  EXPECT_LE((mine.velocity - core.velocity).cwiseAbs().maxCoeff(), kRoundOff * scaleV);
  EXPECT_LE(std::fabs(mine.angularVelocity - core.angularVelocity), kRoundOff * scaleW);
}

/// F23: one random body, contact point and plane normal; half the cases approach, half separate.
void planeImpulseCase(Draw& d, int k) {
  PlanarBody mine;
  rigid2d::RigidBody core;
  randomBody(d, mine, core);
  const Vec2 r = d.vec(2.0), p = mine.position + r, n = d.unit();
  const double e = d.uniform(0.0, 1.0);
  const double before = normalSpeed(mine, p, n);
  if ((before < 0.0) != (k % 2 == 0)) {  // choose the sense of approach: even cases approach
    mine.velocity = -mine.velocity, mine.angularVelocity = -mine.angularVelocity;
    core.velocity = mine.velocity, core.angularVelocity = mine.angularVelocity;
  }
  const double arms = armMagnitude(p - mine.position, n);
  const double speed = std::fabs(n.x() * mine.velocity.x()) + std::fabs(n.y() * mine.velocity.y()) +
                       arms * std::fabs(mine.angularVelocity);
  const double lever = arm(p - mine.position, n);
  const double scaleJ = (1.0 + e) * speed / (1.0 / mine.mass + lever * lever / mine.inertia);  // M_λ
  const double scaleV = mine.velocity.norm() + scaleJ / mine.mass;
  const double scaleW = std::fabs(mine.angularVelocity) + scaleJ * arms / mine.inertia;
  const double jCore = rigid2d::applyPlaneImpulse(core, p, n, e, FormulaVariant::Corrected);
  const double jMine = planeImpulse(mine, p, n, e);
  EXPECT_EQ(jCore == 0.0, jMine == 0.0) << "case " << k;
  EXPECT_LE(std::fabs(jCore - jMine), kRoundOff * scaleJ) << "case " << k;
  expectVelocitiesAgree(mine, core, scaleV, scaleW);
}

TEST(IndependentOracle, PlaneImpulseAgreesWithCore) {
  Draw d(20261217);
  for (int k = 0; k < kCases; ++k) planeImpulseCase(d, k);
}

/// F27: two random bodies, a contact point near both and a normal; half approach, half separate.
void pairImpulseCase(Draw& d, int k) {
  BodyPair b;
  for (int i = 0; i < 2; ++i) randomBody(d, b.mine[i], b.core[i]);
  const Vec2 p = 0.5 * (b.mine[0].position + b.mine[1].position) + d.vec(1.0), n = d.unit();
  const double e = d.uniform(0.0, 1.0);
  const double before = normalSpeed(b.mine[0], p, n) - normalSpeed(b.mine[1], p, n);
  if ((before < 0.0) != (k % 2 == 0)) {
    for (int i = 0; i < 2; ++i) {
      b.mine[i].velocity = -b.mine[i].velocity, b.mine[i].angularVelocity = -b.mine[i].angularVelocity;
      b.core[i].velocity = b.mine[i].velocity, b.core[i].angularVelocity = b.mine[i].angularVelocity;
    }
  }
  double speed = 0.0, effective = 0.0, arms[2];
  for (int i = 0; i < 2; ++i) {
    arms[i] = armMagnitude(p - b.mine[i].position, n);
    speed += std::fabs(n.x() * b.mine[i].velocity.x()) + std::fabs(n.y() * b.mine[i].velocity.y()) +
             arms[i] * std::fabs(b.mine[i].angularVelocity);
    const double lever = arm(p - b.mine[i].position, n);
    effective += 1.0 / b.mine[i].mass + lever * lever / b.mine[i].inertia;
  }
  const double scaleJ = (1.0 + e) * speed / effective;  // M_λ
  double scaleV[2], scaleW[2];
  for (int i = 0; i < 2; ++i) {
    scaleV[i] = b.mine[i].velocity.norm() + scaleJ / b.mine[i].mass;
    scaleW[i] = std::fabs(b.mine[i].angularVelocity) + scaleJ * arms[i] / b.mine[i].inertia;
  }
  const double jCore = rigid2d::applyPairImpulse(b.core[0], b.core[1], p, n, e, FormulaVariant::Corrected);
  const double jMine = pairImpulse(b.mine[0], b.mine[1], p, n, e);
  EXPECT_EQ(jCore == 0.0, jMine == 0.0) << "case " << k;
  EXPECT_LE(std::fabs(jCore - jMine), kRoundOff * scaleJ) << "case " << k;
  for (int i = 0; i < 2; ++i) expectVelocitiesAgree(b.mine[i], b.core[i], scaleV[i], scaleW[i]);
}

TEST(IndependentOracle, PairImpulseAgreesWithCore) {
  Draw d(1414);
  for (int k = 0; k < kCases; ++k) pairImpulseCase(d, k);
}

TEST(IndependentOracle, InertiaAndPlacementAgreeWithCore) {
  Draw d(19);
  for (int k = 0; k < kCases; ++k) {
    Body b;
    b.shape = Shape::Polygon;
    b.mass = d.logUniform(0.1, 10.0);
    b.vertices = randomOutline(d);  // its centroid is near the origin, not on it: the parallel-axis step counts
    const double iCore = rigid2d::polygonInertia(b.vertices, b.mass);
    const double scaleI = iCore + b.mass * rigid2d::polygonCentroid(b.vertices).squaredNorm();  // I about the origin
    EXPECT_LE(std::fabs(rigidInertia(b) - iCore), kRoundOff * scaleI) << "case " << k;
    b.shape = Shape::Box;
    b.size = Vec2(d.logUniform(0.05, 3.0), d.logUniform(0.05, 3.0));
    EXPECT_LE(std::fabs(rigidInertia(b) - rigid2d::boxInertia(b.mass, b.size.x(), b.size.y())),
              kRoundOff * rigid2d::boxInertia(b.mass, b.size.x(), b.size.y()));
    const rigid2d::RigidBody pose{d.vec(5.0), Vec2::Zero(), d.uniform(-kPi, kPi), 0.0, 1.0, 1.0};
    std::vector<Vec2> core;
    rigid2d::worldVertices(pose, b.vertices, core);
    const std::vector<Vec2> mine = placeOutline(pose.position, pose.angle, b.vertices);
    for (std::size_t i = 0; i < core.size(); ++i)
      EXPECT_LE((core[i] - mine[i]).cwiseAbs().maxCoeff(), kRoundOff * magnitude(core, mine));
  }
}

TEST(IndependentOracle, PlaneContactAgreesWithCore) {
  Draw d(22);
  int hits = 0;
  for (int k = 0; k < kCases; ++k) {
    const std::vector<Vec2> local = randomOutline(d);
    const std::vector<Vec2> world = placeOutline(d.vec(5.0), d.uniform(-kPi, kPi), local);
    const Vec2 n = d.unit(), on = world[0] + d.vec(radiusOf(local));  // a plane through the outline, mostly
    const rigid2d::PlaneContact core = rigid2d::polygonPlaneContact(world, on, n);
    const PlaneTouch mine = planeTouch(world, on, n);
    ASSERT_EQ(core.hit, mine.hit) << "case " << k;
    ASSERT_EQ(core.count, mine.count) << "case " << k;
    hits += mine.hit;
    EXPECT_LE(std::fabs(core.depth - mine.depth), kRoundOff * magnitude(world, {on}));
    EXPECT_LE((core.point - mine.point).cwiseAbs().maxCoeff(), kRoundOff * magnitude(world, {on}));
  }
  EXPECT_GT(hits, kCases / 4);  // the cases do test contacts
}

/// Core's F24/F26 and the harness's on outlines a and b: overlap, depth, normal, contact point and signed gap.
/// Returns whether they overlap.
bool expectPairContactAgrees(const std::vector<Vec2>& a, const std::vector<Vec2>& b, const std::string& what) {
  const double L = magnitude(a, b);
  const rigid2d::PolygonContact core = rigid2d::polygonContact(a, b);
  const PairTouch mine = pairTouch(a, b);
  const double coreGap = rigid2d::polygonSeparation(a, b), myGap = pairGap(a, b);
  if (std::fabs(coreGap) <= kRoundOff * L) return false;  // touching to round-off: either answer is right
  EXPECT_EQ(core.overlap, mine.overlap) << what;
  if (!core.overlap || !mine.overlap) {
    // Separated: both see a gap. The harness tries only the edges of the Minkowski difference, core both senses
    // of every edge normal, so core's gap may be the larger (both are 0 at contact, the only root that matters).
    EXPECT_GT(myGap, 0.0) << what;
    EXPECT_LE(myGap, coreGap + kRoundOff * L) << what;
    return false;
  }
  EXPECT_LE(std::fabs(core.depth - mine.depth), kRoundOff * L) << what;
  EXPECT_LE(std::fabs(coreGap - myGap), kRoundOff * L) << what;
  EXPECT_LE((core.normal - mine.normal).cwiseAbs().maxCoeff(), kRoundOff) << what;
  EXPECT_LE((core.point - mine.point).cwiseAbs().maxCoeff(), kRoundOff * L) << what;
  return true;
}

TEST(IndependentOracle, PairContactAgreesWithCore) {
  Draw d(2605);
  int overlaps = 0;
  for (int k = 0; k < kCases; ++k) {
    const std::vector<Vec2> la = randomOutline(d), lb = randomOutline(d);
    const Vec2 ga = d.vec(5.0), offset = d.unit() * d.uniform(0.0, 1.1) * (radiusOf(la) + radiusOf(lb));
    const std::vector<Vec2> a = placeOutline(ga, d.uniform(-kPi, kPi), la);
    const std::vector<Vec2> b = placeOutline(ga + offset, d.uniform(-kPi, kPi), lb);
    overlaps += expectPairContactAgrees(a, b, "case " + std::to_string(k));
  }
  EXPECT_GT(overlaps, kCases / 3);  // most cases overlap: depth, normal and point are compared
}

/// Two boxes face on face, as at the oracle's contact instants: B on A's top edge, sunk by 1e-12 to 1e-10 m (above
/// the round-off of the coordinates, below the 1e-12 × size that puts a vertex on an edge), shifted sideways (its
/// side flush with A's in a quarter of the cases), both turned together. The vertices on the other's sides count.
TEST(IndependentOracle, FaceOnFaceContactAgreesWithCore) {
  Draw d(5);
  for (int k = 0; k < kCases; ++k) {
    const double wa = d.logUniform(0.2, 3.0), wb = d.integer(0, 3) == 0 ? wa : d.logUniform(0.2, 3.0);
    const double ha = d.logUniform(0.2, 2.0), hb = d.logUniform(0.2, 2.0), sink = d.logUniform(1e-12, 1e-10);
    const double shift = d.integer(0, 3) == 0 ? 0.5 * (wb - wa) : d.uniform(-0.4, 0.4) * std::min(wa, wb);
    const std::vector<Vec2> la = {Vec2(-wa / 2, -ha / 2), Vec2(wa / 2, -ha / 2), Vec2(wa / 2, ha / 2),
                                  Vec2(-wa / 2, ha / 2)};
    const std::vector<Vec2> lb = {Vec2(shift - wb / 2, ha / 2 - sink), Vec2(shift + wb / 2, ha / 2 - sink),
                                  Vec2(shift + wb / 2, ha / 2 + hb), Vec2(shift - wb / 2, ha / 2 + hb)};
    const Vec2 g = d.vec(5.0);
    const double angle = d.integer(0, 1) == 0 ? 0.0 : d.uniform(-kPi, kPi);
    ASSERT_TRUE(
        expectPairContactAgrees(placeOutline(g, angle, la), placeOutline(g, angle, lb), "case " + std::to_string(k)));
  }
}

/// Two thin bars crossing at their middles: no vertex inside the other, so F26 falls back on the crossings.
TEST(IndependentOracle, CrossingBarsContactAgreesWithCore) {
  Draw d(77);
  for (int k = 0; k < kCases; ++k) {
    auto bar = [&](double length) {
      const double w = d.uniform(0.02, 0.1);
      return std::vector<Vec2>{Vec2(-length / 2, -w / 2), Vec2(length / 2, -w / 2), Vec2(length / 2, w / 2),
                               Vec2(-length / 2, w / 2)};
    };
    const Vec2 g = d.vec(5.0);
    const double turn = d.uniform(-kPi, kPi), between = d.uniform(kPi / 6, 5 * kPi / 6);
    const std::vector<Vec2> a = placeOutline(g, turn, bar(d.uniform(1.0, 3.0)));
    const std::vector<Vec2> b = placeOutline(g + d.vec(0.1), turn + between, bar(d.uniform(1.0, 3.0)));
    ASSERT_TRUE(expectPairContactAgrees(a, b, "case " + std::to_string(k)));
  }
}

/// F24–F27 together, as the oracle uses them: the contact of two random overlapping bodies, then the impulse there.
TEST(IndependentOracle, PairResponseAtTheContactAgreesWithCore) {
  Draw d(31);
  int responses = 0;
  for (int k = 0; k < kCases; ++k) {
    BodyPair b;
    std::vector<Vec2> world[2];
    const std::vector<Vec2> local[2] = {randomOutline(d), randomOutline(d)};
    for (int i = 0; i < 2; ++i) randomBody(d, b.mine[i], b.core[i]);
    b.mine[1].position = b.core[1].position =
        b.mine[0].position + d.unit() * d.uniform(0.0, 0.9) * (radiusOf(local[0]) + radiusOf(local[1]));
    for (int i = 0; i < 2; ++i) world[i] = placeOutline(b.mine[i].position, b.mine[i].angle, local[i]);
    const rigid2d::PolygonContact core = rigid2d::polygonContact(world[0], world[1]);
    const PairTouch mine = pairTouch(world[0], world[1]);
    if (!core.overlap || !mine.overlap) continue;
    const double e = d.uniform(0.0, 1.0), L = magnitude(world[0], world[1]);
    double speed = 0.0;  // the magnitude of J q̇ with the arms at their largest, 2 L (the point moves by ≤ 64 ε L)
    for (const PlanarBody& m : b.mine) speed += m.velocity.cwiseAbs().sum() + 4.0 * L * std::fabs(m.angularVelocity);
    rigid2d::applyPairImpulse(b.core[0], b.core[1], core.point, core.normal, e, FormulaVariant::Corrected);
    const double j = pairImpulse(b.mine[0], b.mine[1], mine.point, mine.normal, e);
    responses += j > 0.0;
    for (int i = 0; i < 2; ++i) {
      const double scaleJ = (1.0 + e) * speed * b.mine[i].mass;  // K ≥ 1/m_i
      expectVelocitiesAgree(b.mine[i], b.core[i], speed + scaleJ / b.mine[i].mass,
                            speed + 4.0 * L * scaleJ / b.mine[i].inertia);
    }
  }
  EXPECT_GT(responses, kCases / 5);
}

}  // namespace
}  // namespace pba::crosscheck

namespace pba::crosscheck {
namespace {

Body boxBody(const std::string& name, double l, double h) {
  Body b;
  b.name = name, b.shape = Shape::Box, b.size = Vec2(l, h);
  return b;
}

Trajectory lastState(const std::vector<BodyState>& states) {
  Trajectory tr;
  tr.dt = 0.01, tr.bodyCount = states.size(), tr.states = states;
  return tr;
}

double penetration(const Trajectory& tr, const Scene& scene) { return maxPenetration(tr, scene).at(0).value; }

// max_penetration measures with the harness's own code: the lowest vertex against a plane, and the least vertex
// depth behind an edge between two boxes, on cases whose answer is known.
TEST(IndependentOracle, MaxPenetrationOfBoxesIsTheKnownDepth) {
  Scene scene;
  scene.planes.push_back(Plane{"floor", Vec3::Zero(), Vec3::UnitY()});
  scene.bodies = {boxBody("A", 1.0, 1.0), boxBody("B", 1.0, 1.0)};
  BodyState a, b;
  a.position = Vec3(0.0, 0.49, 0.0), b.position = Vec3(0.9, 0.6, 0.0);  // A 0.01 under the floor, B 0.1 into A
  EXPECT_NEAR(penetration(lastState({a, b}), scene), 0.1, 1e-12);
  b.position.x() = 1.5;
  EXPECT_NEAR(penetration(lastState({a, b}), scene), 0.01, 1e-12);
  a.angle = kPi / 4;  // a corner down, √2/2 − 0.6 under the floor; B now clear of A
  a.position.y() = 0.6;
  EXPECT_NEAR(penetration(lastState({a, b}), scene), std::sqrt(0.5) - 0.6, 1e-12);
}

// The pair culling is the harness's own sweep: among spheres spread along y (the sweep axis), the one overlapping
// pair, far from the others and listed in reverse order, is found.
TEST(IndependentOracle, MaxPenetrationFindsTheOverlappingPairAmongMany) {
  Scene scene;
  std::vector<BodyState> states;
  for (int i = 0; i < 200; ++i) {
    Body s;
    s.name = "s" + std::to_string(i), s.shape = Shape::Sphere, s.radius = 0.1;
    scene.bodies.push_back(s);
    BodyState st;
    st.position = Vec3(0.01 * (i % 3), -1.0 * i, 0.0);
    states.push_back(st);
  }
  states[0].position = states[199].position + Vec3(0.15, 0.0, 0.0);  // 0.05 into the last one
  EXPECT_NEAR(penetration(lastState(states), scene), 0.05, 1e-12);
}

}  // namespace
}  // namespace pba::crosscheck
