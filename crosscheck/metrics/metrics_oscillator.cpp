// SPDX-License-Identifier: MIT
// Oscillation and orbit metrics (metrics_oscillator.h).
#include "crosscheck/metrics/metrics_oscillator.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace pba::crosscheck {
namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::size_t indexOf(const Scene& s, const std::string& name) {
  for (std::size_t i = 0; i < s.bodies.size(); ++i)
    if (s.bodies[i].name == name) return i;
  return s.bodies.size();
}

Item item(const std::string& label, double value, const char* unit, double t) {
  return Item{label, value, unit, {{"t", t}}};
}

bool fail(std::string* why, const std::string& reason) {
  if (why) *why = reason;
  return false;
}

bool springOf(const Scene& s, std::size_t body, Oscillator& o, std::string* why) {
  const Body& b = s.bodies[body];
  for (const Spring& sp : s.springs) {
    if (sp.first != b.name && sp.second != b.name) continue;
    o.anchored = sp.anchored();
    o.restLength = sp.restLength;
    o.partner = o.anchored ? body : indexOf(s, sp.first == b.name ? sp.second : sp.first);
    o.anchor = sp.anchor;
    const Vec3 other = o.anchored ? sp.anchor : s.bodies[o.partner].position;
    const Vec3 d = b.position - other;
    if (d.norm() > 0.0) o.axis = d.normalized();
    else if (b.velocity.norm() > 0.0) o.axis = b.velocity.normalized();
    else return fail(why, "body '" + b.name + "' starts at rest on the other end of its spring: no axis");
    if (o.anchored) {
      const double c = s.dampingOf(body);
      o.omega = std::sqrt(sp.k / b.mass);
      o.zeta = c / (2.0 * std::sqrt(sp.k * b.mass));
      o.equilibrium = sp.restLength + b.mass * s.gravity.dot(o.axis) / sp.k;  // -k (s - l) + m g·u = 0
    } else {
      const double m2 = s.bodies[o.partner].mass, mu = b.mass * m2 / (b.mass + m2);  // reduced mass
      o.omega = std::sqrt(sp.k / mu);
      o.equilibrium = sp.restLength;  // uniform gravity does not act on the separation
    }
    Vec3 relative = b.velocity;
    if (!o.anchored) relative -= s.bodies[o.partner].velocity;
    const double y0 = d.dot(o.axis) - o.equilibrium, v0 = relative.dot(o.axis);
    const double omegaD = o.omega * std::sqrt(std::max(0.0, 1.0 - o.zeta * o.zeta));
    o.amplitude = omegaD > 0.0 ? std::hypot(y0, (v0 + o.zeta * o.omega * y0) / omegaD) : std::fabs(y0);
    return true;
  }
  return fail(why, "body '" + b.name + "' has no spring (F8) or attraction (F9)");
}
}  // namespace

std::optional<Oscillator> Oscillator::of(const Scene& s, std::size_t body, std::string* why) {
  Oscillator o;
  o.body = body;
  const Body& b = s.bodies.at(body);
  for (const Attraction& a : s.attractions) {
    if (a.first != b.name && a.second != b.name) continue;
    o.orbit = true;
    o.partner = indexOf(s, a.first == b.name ? a.second : a.first);
    const Body& p = s.bodies[o.partner];
    const Vec3 r0 = b.position - p.position, w0 = b.velocity - p.velocity;
    const Vec3 n = r0.cross(w0);
    if (!(n.norm() > 0.0)) {
      fail(why, "body '" + b.name + "' falls straight at its partner: no orbit plane");
      return std::nullopt;
    }
    o.normal = n.normalized();
    o.amplitude = r0.norm();
    o.omega = std::sqrt(a.G * (b.mass + p.mass) / std::pow(o.amplitude, 3));  // Kepler's third law
    return o;
  }
  if (!springOf(s, body, o, why)) return std::nullopt;
  return o;
}

double Oscillator::coordinate(const Trajectory& tr, std::size_t step) const {
  const Vec3 other = anchored ? anchor : tr.at(step, partner).position;
  return (tr.at(step, body).position - other).dot(axis) - equilibrium;
}

std::vector<Item> period(const Trajectory& tr, const Oscillator& o) {
  const std::size_t n = tr.sampleCount();
  if (n < 2) return {};
  const double tEnd = tr.time(n - 1);
  if (o.orbit) {
    // Sum of the signed turns of the separation between samples, about the initial plane's normal.
    double swept = 0.0;
    Vec3 prev = tr.at(0, o.body).position - tr.at(0, o.partner).position;
    for (std::size_t i = 1; i < n; ++i) {
      const Vec3 r = tr.at(i, o.body).position - tr.at(i, o.partner).position;
      swept += std::atan2(prev.cross(r).dot(o.normal), prev.dot(r));
      prev = r;
    }
    if (!(swept > 0.0)) return {};
    Item it = item("period", 2.0 * M_PI * tEnd / swept, "s", tEnd);
    it.vars["k"] = swept / (2.0 * M_PI);  // turns made
    return {it};
  }
  double first = kNaN, last = kNaN, yPrev = o.coordinate(tr, 0);
  int crossings = 0;
  for (std::size_t i = 1; i < n; ++i) {
    const double y = o.coordinate(tr, i);
    if (yPrev < 0.0 && y >= 0.0) {
      const double t = tr.time(i - 1) + tr.dt * (-yPrev / (y - yPrev));  // linear between the two samples
      if (crossings++ == 0) first = t;
      last = t;
    }
    yPrev = y;
  }
  if (crossings < 2) return {};
  Item it = item("period", (last - first) / (crossings - 1), "s", last);
  it.vars["k"] = crossings - 1;  // periods measured
  return {it};
}

std::vector<Item> amplitudeGrowth(const Trajectory& tr, const Oscillator& o) {
  if (o.orbit) return {};
  std::vector<double> times, logs;
  for (std::size_t i = 1; i + 1 < tr.sampleCount(); ++i) {
    const double a = o.coordinate(tr, i - 1), b = o.coordinate(tr, i), c = o.coordinate(tr, i + 1);
    const bool top = b > 0.0 && b > a && b >= c, bottom = b < 0.0 && b < a && b <= c;
    if (!top && !bottom) continue;
    // Vertex of the parabola through (-1, a), (0, b), (1, c): offset and value.
    const double curvature = a - 2.0 * b + c, shift = 0.5 * (a - c) / curvature;
    const double peak = b - (c - a) * (c - a) / (8.0 * curvature);
    times.push_back(tr.time(i) + shift * tr.dt);
    logs.push_back(std::log(std::fabs(peak)));
  }
  if (times.size() < 2) return {};
  double st = 0, sl = 0, stt = 0, stl = 0;
  const double m = static_cast<double>(times.size());
  for (std::size_t k = 0; k < times.size(); ++k)
    st += times[k], sl += logs[k], stt += times[k] * times[k], stl += times[k] * logs[k];
  const double slope = (m * stl - st * sl) / (m * stt - st * st);  // 1/s
  Item it = item("growth_per_step", std::exp(slope * tr.dt), "1", times.back());
  it.vars["k"] = m;  // extremes used
  return {it};
}

namespace {
// Spectral radius of the 2×2 map [[a, b], [c, d]].
double spectralRadius(double a, double b, double c, double d) {
  const double half = 0.5 * (a + d), det = a * d - b * c, disc = half * half - det;
  if (disc < 0.0) return std::sqrt(det);  // complex pair: |λ|² = det
  const double root = std::sqrt(disc);
  return std::max(std::fabs(half + root), std::fabs(half - root));
}

// ρ of the step map at dt, in the coordinates (y, v/ω) along the axis; NaN if a step failed.
double stepRadius(const Scene& scene, const Oscillator& o, const OneStep& step, double dt) {
  Scene s = scene;
  s.timeStep = dt;
  s.stepCount = 1;
  // About the equilibrium, perturbed by eps: F8 with l > 0 is affine only on the anchor's side, so eps stays a
  // tenth of the way to it; with l = 0 it is linear everywhere and any eps will do.
  const double eps = o.restLength > 0.0 ? 0.1 * o.equilibrium : 1.0;
  const Vec3 base = o.anchor + o.equilibrium * o.axis;
  auto run = [&](double dy, double dv, double* y, double* v) {
    s.bodies[0].position = base + dy * o.axis;
    s.bodies[0].velocity = dv * o.axis;
    const std::optional<BodyState> after = step(s);
    if (!after) return false;
    *y = (after->position - base).dot(o.axis);
    *v = after->velocity.dot(o.axis) / o.omega;
    return true;
  };
  double y0, v0, yx, vx, yv, vv;
  if (!run(0.0, 0.0, &y0, &v0) || !run(eps, 0.0, &yx, &vx) || !run(0.0, eps * o.omega, &yv, &vv)) return kNaN;
  return spectralRadius((yx - y0) / eps, (yv - y0) / eps, (vx - v0) / eps, (vv - v0) / eps);
}
}  // namespace

std::vector<Item> stabilityLimit(const Scene& scene, const Oscillator& o, const OneStep& step, std::string* failure) {
  std::string why;
  if (o.orbit || !o.anchored || scene.bodies.size() != 1 || scene.springs.size() != 1 || !scene.attractions.empty())
    why = "stability_limit needs the scene's linear oscillator: one body on one spring to an anchor";
  else if (!scene.planes.empty() || !scene.staticSpheres.empty() || !scene.triangles.empty())
    why = "stability_limit: a collider would make the step map nonlinear";
  else if (o.restLength > 0.0 && !(o.equilibrium > 0.0))
    why = "stability_limit: the equilibrium is not on the body's side of the anchor";
  if (!why.empty()) return fail(failure, why), std::vector<Item>{};
  bool broken = false;
  auto stable = [&](double dt) {
    const double rho = stepRadius(scene, o, step, dt);
    broken = broken || std::isnan(rho);
    return rho <= 1.0 + kStabilitySlack;
  };
  // Bracket the limit from the scene's dt by doubling (stable there) or halving (unstable there), then bisect.
  double lo = scene.timeStep, hi = scene.timeStep;
  constexpr int kMaxScan = 80, kMaxBisect = 200;
  if (stable(hi)) {
    for (int i = 0; i < kMaxScan && stable(hi); ++i) lo = hi, hi *= 2.0;
  } else {
    lo = 0.5 * hi;
    for (int i = 0; i < kMaxScan && !stable(lo); ++i) hi = lo, lo *= 0.5;
  }
  if (broken) return fail(failure, "stability_limit: the engine could not take a step"), std::vector<Item>{};
  for (int i = 0; i < kMaxBisect && hi - lo > 1e-13 * hi; ++i) {
    const double mid = 0.5 * (lo + hi);
    (stable(mid) ? lo : hi) = mid;
  }
  Item it = item("dt_max", lo, "s", 0.0);
  it.vars["omega"] = o.omega;
  return {it};
}

double forcePotential(const Scene& s, const Trajectory& tr, std::size_t step, std::optional<std::size_t> onlyBody) {
  double e = 0.0;
  for (const Spring& sp : s.springs) {
    const std::size_t b = indexOf(s, sp.anchored() ? sp.first : sp.second);
    if (onlyBody && !(sp.anchored() && b == *onlyBody)) continue;
    const Vec3 x1 = sp.anchored() ? sp.anchor : tr.at(step, indexOf(s, sp.first)).position;
    const double stretch = (tr.at(step, b).position - x1).norm() - sp.restLength;
    e += 0.5 * sp.k * stretch * stretch;  // F8 (corrected) derives from ½ k (‖d‖ - l)²
  }
  if (onlyBody) return e;
  for (const Attraction& a : s.attractions) {
    const std::size_t i = indexOf(s, a.first), j = indexOf(s, a.second);
    const double r = (tr.at(step, j).position - tr.at(step, i).position).norm();
    e -= a.G * s.bodies[i].mass * s.bodies[j].mass / r;  // F9 (corrected) derives from -G m1 m2 / r
  }
  return e;
}

}  // namespace pba::crosscheck
