// SPDX-License-Identifier: MIT
// Checks of a scene as a whole, once every object is read: bodies that overlap at the start, and runs too large
// to hold in memory (docs/bad-inputs.md; issue 7: refused up front with what they would need).
#include <cmath>
#include <cstdio>
#include <set>
#include <string>
#include <tuple>
#include <vector>

#include "core/api/engine.h"
#include "core/broadphase/broadphase.h"
#include "core/collision/polygon_contact.h"
#include "core/rigid2d/rigid_body.h"
#include "crosscheck/metrics/metric_registry.h"
#include "crosscheck/profiles/profile_registry.h"
#include "crosscheck/scene/loader_fields.h"

namespace pba::crosscheck::detail {
namespace {
// m: a start closer than this to touching is touching (decimal positions of a stack written by hand round off).
constexpr double kOverlapSlack = 1e-9;

double boundingRadius(const Body& b) {
  if (!isRigid2D(b)) return b.radius;
  double r = 0.0;
  for (const Vec2& v : outline(b)) r = std::max(r, v.norm());
  return r;
}

std::vector<Vec2> worldOutline(const Body& b) {
  rigid2d::RigidBody rb;
  rb.position = b.position.head<2>();
  rb.angle = b.angle;
  std::vector<Vec2> out;
  rigid2d::worldVertices(rb, outline(b), out);
  return out;
}

// How deep bodies i and j overlap at the start (≤ 0: apart or touching). Mixed pairs of a sphere and a polygon
// are not a collision any engine here runs, so they never overlap.
double overlap(const Body& a, const Body& b) {
  if (isRigid2D(a) != isRigid2D(b)) return 0.0;
  if (!isRigid2D(a)) return a.radius + b.radius - (a.position - b.position).norm();
  const rigid2d::PolygonContact c = rigid2d::polygonContact(worldOutline(a), worldOutline(b));
  return c.overlap ? c.depth : 0.0;
}

double behindPlane(const Body& b, const Plane& p) {
  if (!isRigid2D(b)) return b.radius - (b.position - p.point).dot(p.normal);
  const rigid2d::PlaneContact c = rigid2d::polygonPlaneContact(worldOutline(b), p.point.head<2>(), p.normal.head<2>());
  return c.hit ? c.depth : 0.0;
}

std::string metres(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.6g m", v);
  return b;
}

std::string bytes(double v) {
  char b[32];
  if (v >= 1e9) std::snprintf(b, sizeof b, "%.3g GB", v / 1e9);
  else std::snprintf(b, sizeof b, "%.3g MB", v / 1e6);
  return b;
}

const char* kAllowHint =
    "; move it, or set allow_initial_overlap = true if the overlap is the point of the scene (a "
    "test of the position corrections F12, F15, F28)";
}  // namespace

void checkStart(const Scene& s, const StartPositions& at, bool allowOverlap, Problems& problems) {
  if (allowOverlap) return;
  const std::size_t n = s.bodies.size();
  if (at.bodies.size() != n || at.planes.size() != s.planes.size()) return;  // an object failed to read: reported
  // Candidate pairs from the broad phase (F29) on bounding circles: a scene of many bodies costs n log n, not n².
  std::vector<double> x(n), y(n), z(n), r(n);
  for (std::size_t i = 0; i < n; ++i) {
    x[i] = s.bodies[i].position.x(), y[i] = s.bodies[i].position.y(), z[i] = s.bodies[i].position.z();
    r[i] = boundingRadius(s.bodies[i]);
  }
  std::vector<BodyPair> pairs;
  makeBroadPhase(BroadPhaseKind::Grid)->findPairs(x.data(), y.data(), z.data(), r.data(), n, 0.0, pairs);
  for (const auto& [i, j] : pairs) {
    const double d = overlap(s.bodies[i], s.bodies[j]);
    if (d > kOverlapSlack)
      problems.add(at.bodies[j], "bodies[" + std::to_string(j) + "].position",
                   "'" + s.bodies[j].name + "' overlaps '" + s.bodies[i].name + "' by " + metres(d) +
                       " at the start: the first step would push them apart instead of the motion the scene means" +
                       kAllowHint);
  }
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t k = 0; k < s.planes.size(); ++k) {
      const double d = behindPlane(s.bodies[i], s.planes[k]);
      if (d > kOverlapSlack)
        problems.add(at.bodies[i], "bodies[" + std::to_string(i) + "].position",
                     "'" + s.bodies[i].name + "' starts " + metres(d) + " behind the plane '" + s.planes[k].name + "'" +
                         kAllowHint);
    }
    for (const StaticSphere& c : s.staticSpheres) {
      const double d =
          (isRigid2D(s.bodies[i]) ? 0.0 : s.bodies[i].radius + c.radius - (s.bodies[i].position - c.center).norm());
      if (d > kOverlapSlack)
        problems.add(at.bodies[i], "bodies[" + std::to_string(i) + "].position",
                     "'" + s.bodies[i].name + "' starts " + metres(d) + " inside the static sphere '" + c.name + "'" +
                         kAllowHint);
    }
  }
}

double runBytes(const Scene& s, long long steps) {
  return (static_cast<double>(steps) + 1.0) * static_cast<double>(s.bodies.size()) *
         static_cast<double>(sizeof(BodyState));
}

std::string formatBytes(double v) { return bytes(v); }

namespace {
// One run RunCache::get would make (runner.cpp): profile, dt, core passes (0: the scene's), steps.
using RunKey = std::tuple<std::string, double, int, long long>;

bool isCore(const std::string& profile) { return isCoreProfile(profile); }

// The runs check c asks for beyond the scene's own (rowsAt, measure, referenceItems, sweepErrors in checks.cpp):
// each judged or shown profile and its reference, at the scene's dt or each dt of the sweep, at each pass count
// of core, over the check's window.
void addCheckRuns(const Scene& s, const CheckSpec& c, std::set<RunKey>& runs) {
  const bool window = c.until > 0.0;
  const double length = window ? std::min(c.until, s.duration()) : s.duration();
  auto steps = [&](double dt) { return dt == s.timeStep && !window ? s.stepCount : std::llround(length / dt); };
  std::vector<double> dts = {s.timeStep};
  const MetricDef* metric = findMetric(c.metric);
  if (metric && metric->runs == MetricRuns::DtSweep) dts.insert(dts.end(), c.dts.begin(), c.dts.end());
  const std::vector<int> passes = c.passes.empty() ? std::vector<int>{0} : c.passes;
  for (const auto* list : {&c.profiles, &c.info})
    for (const std::string& p : *list)
      for (const int n : passes)
        for (const double dt : dts) {
          runs.emplace(p, dt, isCore(p) ? n : 0, steps(dt));
          if (!c.reference.empty()) runs.emplace(c.reference, dt, isCore(c.reference) ? n : 0, steps(dt));
        }
}
}  // namespace

void checkRunSize(const Scene& s, const std::vector<CheckSpec>& checks, SourcePos durationAt, Problems& problems) {
  const double need = runBytes(s, s.stepCount);
  if (need > kMaxTrajectoryBytes) {
    problems.add(
        durationAt, "duration",
        "a run keeps the state of every body at every step for the checks: " + std::to_string(s.stepCount + 1) +
            " states x " + std::to_string(s.bodies.size()) + " bodies x " + std::to_string(sizeof(BodyState)) +
            " bytes = " + bytes(need) + " per profile, more than the limit of " + bytes(kMaxTrajectoryBytes) +
            "; use a larger dt, a shorter duration or fewer bodies");
    return;
  }
  // Every run the scene's checks ask for stays in memory with the scene's own (one per profile) until the scene
  // is done: together they may take what every profile at the limit of one run would.
  std::set<RunKey> runs;
  for (const std::string& p : profileNames()) runs.emplace(p, s.timeStep, 0, s.stepCount);
  double total = static_cast<double>(runs.size()) * need;
  for (std::size_t i = 0; i < checks.size(); ++i) {
    const std::size_t before = runs.size();
    std::set<RunKey> added;
    addCheckRuns(s, checks[i], added);
    for (const RunKey& k : added)
      if (runs.insert(k).second) total += runBytes(s, std::get<3>(k));
    if (total <= kMaxSceneRunBytes) continue;
    problems.add(checks[i].pos, "checks[" + std::to_string(i) + "]",
                 "with the runs of this check (" + std::to_string(runs.size() - before) +
                     " more: its time steps, pass counts and window for each profile and its reference) the scene "
                     "keeps " +
                     std::to_string(runs.size()) + " runs = " + bytes(total) +
                     " of states in memory, more than the limit of " + bytes(kMaxSceneRunBytes) + " (" +
                     std::to_string(std::llround(kMaxSceneRunBytes / kMaxTrajectoryBytes)) + " runs of " +
                     bytes(kMaxTrajectoryBytes) + "); use fewer dts, pass counts or profiles, or a larger dt");
    return;
  }
}

}  // namespace pba::crosscheck::detail
