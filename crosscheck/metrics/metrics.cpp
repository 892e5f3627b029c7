// SPDX-License-Identifier: MIT
// Metrics on sampled trajectories (every step is a sample).
#include "crosscheck/metrics/metrics.h"

#include <cmath>
#include <limits>

#include "crosscheck/metrics/metrics_oscillator.h"

namespace pba::crosscheck {

HeightFrame HeightFrame::of(const Scene& scene, std::size_t body) {
  HeightFrame f;
  f.radius = scene.bodies.at(body).radius;
  f.outline = pba::outline(scene.bodies.at(body));
  if (!scene.planes.empty()) {
    f.point = scene.planes.front().point;
    f.up = scene.planes.front().normal;
  } else if (scene.gravity.norm() > 0.0) {
    f.up = -scene.gravity.normalized();
  }
  return f;
}

double HeightFrame::height(const BodyState& s) const {
  const double centre = (s.position - point).dot(up);
  if (outline.empty()) return centre - radius;
  const double c = std::cos(s.angle), sn = std::sin(s.angle);
  double lowest = 0.0;
  for (std::size_t i = 0; i < outline.size(); ++i) {
    const Vec2& v = outline[i];
    const double along = (c * v.x() - sn * v.y()) * up.x() + (sn * v.x() + c * v.y()) * up.y();
    lowest = i == 0 ? along : std::min(lowest, along);
  }
  return centre + lowest;
}

namespace {
// Vertex of the parabola through (−1, a), (0, b), (1, c); b when the three are not concave.
double parabolaPeak(double a, double b, double c) {
  const double curvature = a - 2.0 * b + c;
  if (!(curvature < 0.0)) return b;
  return b - (c - a) * (c - a) / (8.0 * curvature);
}

Item item(const std::string& label, double value, const char* unit, double t, std::size_t k) {
  Item it{label, value, unit, {}};
  it.vars["t"] = t;
  it.vars["k"] = static_cast<double>(k);
  return it;
}
}  // namespace

std::vector<Item> apexHeights(const Trajectory& tr, const HeightFrame& f, std::size_t body) {
  std::vector<Item> out;
  const std::size_t n = tr.sampleCount();
  double vImpact = std::fabs(n ? f.speedUp(tr.at(0, body)) : 0.0);  // launch speed until the first impact
  for (std::size_t i = 1; i < n; ++i) {
    const double uPrev = f.speedUp(tr.at(i - 1, body)), u = f.speedUp(tr.at(i, body));
    if (uPrev < 0.0 && u > 0.0) vImpact = -uPrev;  // an impact: remember its incoming speed
    if (!(uPrev > 0.0 && u <= 0.0)) continue;
    // The highest of samples i-1, i is the centre of the three-point parabola.
    const std::size_t c = f.height(tr.at(i - 1, body)) >= f.height(tr.at(i, body)) ? i - 1 : i;
    if (c == 0 || c + 1 >= n) continue;
    const double peak =
        parabolaPeak(f.height(tr.at(c - 1, body)), f.height(tr.at(c, body)), f.height(tr.at(c + 1, body)));
    Item it = item("apex_" + std::to_string(out.size() + 1), peak, "m", tr.time(c), out.size() + 1);
    it.vars["v_impact"] = vImpact;
    out.push_back(it);
  }
  return out;
}

std::vector<Item> impactTimes(const Trajectory& tr, const HeightFrame& f, std::size_t body) {
  std::vector<Item> out;
  for (std::size_t i = 1; i < tr.sampleCount(); ++i) {
    const double uPrev = f.speedUp(tr.at(i - 1, body)), u = f.speedUp(tr.at(i, body));
    if (!(uPrev < 0.0 && u > 0.0)) continue;
    Item it = item("impact_" + std::to_string(out.size() + 1), tr.time(i), "s", tr.time(i), out.size() + 1);
    it.vars["v_impact"] = -uPrev;
    out.push_back(it);
  }
  return out;
}

std::vector<Item> maxDepth(const Trajectory& tr, const HeightFrame& f, std::size_t body) {
  double deepest = 0.0, when = 0.0;
  for (std::size_t i = 0; i < tr.sampleCount(); ++i) {
    const double d = -f.height(tr.at(i, body));
    if (d > deepest) deepest = d, when = tr.time(i);
  }
  return {item("max_depth", deepest, "m", when, 1)};
}

std::vector<Item> restHeight(const Trajectory& tr, const HeightFrame& f, std::size_t body) {
  const std::size_t last = tr.sampleCount() - 1;
  return {item("rest_height", f.height(tr.at(last, body)), "m", tr.time(last), 1)};
}

double restSpeed(const Scene& scene, std::size_t body, double dt) {
  if (scene.planes.empty()) return 0.0;
  const double e = scene.material(scene.bodies.at(body).name, scene.planes.front().name).restitution;
  if (e >= 1.0) return 0.0;
  return (2.0 * e / (1.0 - e) + 2.0) * scene.gravity.norm() * dt;
}

std::vector<Item> timeToRest(const Trajectory& tr, std::size_t body, double vRest) {
  // Walk back from the end while the body stays slow; the rest time is where that run starts.
  std::size_t i = tr.sampleCount();
  while (i > 0 && tr.at(i - 1, body).velocity.norm() <= vRest) --i;
  const bool rests = i < tr.sampleCount();
  const double t = rests ? tr.time(i) : std::numeric_limits<double>::quiet_NaN();
  Item it = item("time_to_rest", t, "s", t, 1);
  it.vars["v_rest"] = vRest;
  return {it};
}

std::vector<Item> trajectoryDeviation(const Trajectory& tr, const Trajectory& ref, std::size_t body,
                                      const Vec3& gravityDir, const std::vector<double>& offset) {
  const std::size_t n = std::min(tr.sampleCount(), ref.sampleCount());
  double worst = 0.0, sumSq = 0.0, tWorst = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    Vec3 d = tr.at(i, body).position - ref.at(i, body).position;
    if (!offset.empty()) d -= offset[i] * gravityDir;
    const double e = d.norm();
    sumSq += e * e;
    if (e > worst) worst = e, tWorst = tr.time(i);
  }
  const double rms = n ? std::sqrt(sumSq / static_cast<double>(n)) : 0.0;
  return {item("max_deviation", worst, "m", tWorst, 1), item("rms_deviation", rms, "m", tWorst, 2)};
}

std::vector<Item> restTilt(const Trajectory& tr, const Scene& scene, std::size_t body) {
  const std::vector<Vec2> v = outline(scene.bodies.at(body));
  const std::size_t last = tr.sampleCount() - 1;
  const double angle = tr.at(last, body).angle;
  const Vec3 up = scene.planes.empty() ? Vec3(-scene.gravity.normalized()) : scene.planes.front().normal;
  const double planeAngle = std::atan2(-up.x(), up.y());  // direction of the plane's tangent (x for up = y)
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < v.size(); ++i) {
    const Vec2 e = v[(i + 1) % v.size()] - v[i];
    // Edge direction in the world, relative to the tangent, folded into [0, π/2].
    double a = std::remainder(std::atan2(e.y(), e.x()) + angle - planeAngle, M_PI);
    best = std::min(best, std::fabs(a));
  }
  return {item("rest_tilt", best, "rad", tr.time(last), 1)};
}

std::vector<Item> angleDeviation(const Trajectory& tr, const Trajectory& ref, std::size_t body,
                                 const std::vector<double>& offset) {
  const std::size_t n = std::min(tr.sampleCount(), ref.sampleCount());
  double worst = 0.0, tWorst = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const double d = std::fabs(tr.at(i, body).angle - ref.at(i, body).angle - (offset.empty() ? 0.0 : offset[i]));
    if (d > worst) worst = d, tWorst = tr.time(i);
  }
  return {item("max_angle_deviation", worst, "rad", tWorst, 1)};
}

std::vector<Item> energyDrift(const Trajectory& tr, const Scene& scene, std::size_t body) {
  const double m = scene.bodies.at(body).mass;
  // ½ m v² - m g·x, plus ½ k (‖d‖ - l)² of the springs from an anchor to this body (F8, metrics_oscillator.h).
  auto energy = [&](std::size_t k) {
    const BodyState& s = tr.at(k, body);
    double e = 0.5 * m * s.velocity.squaredNorm() - m * scene.gravity.dot(s.position);
    if (!scene.springs.empty()) e += forcePotential(scene, tr, k, body);
    return e;
  };
  const std::size_t last = tr.sampleCount() - 1;
  double vMax = 0.0;
  for (std::size_t i = 0; i < tr.sampleCount(); ++i) vMax = std::max(vMax, tr.at(i, body).velocity.norm());
  Item it = item("energy_change", energy(last) - energy(0), "J", tr.time(last), 1);
  it.vars["m"] = m;
  it.vars["v_impact"] = vMax;
  return {it};
}

double fitOrder(const std::vector<double>& dts, const std::vector<double>& errors) {
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  const double n = static_cast<double>(dts.size());
  for (std::size_t i = 0; i < dts.size(); ++i) {
    const double x = std::log(dts[i]), y = std::log(errors[i]);
    sx += x, sy += y, sxx += x * x, sxy += x * y;
  }
  return (n * sxy - sx * sy) / (n * sxx - sx * sx);
}

}  // namespace pba::crosscheck
