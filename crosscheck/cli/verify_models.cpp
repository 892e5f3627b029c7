// SPDX-License-Identifier: MIT
// The hint models of `crosscheck verify` and their causes (see verify_models.h).
#include "crosscheck/cli/verify_models.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>

#include "crosscheck/metrics/metric_registry.h"
#include "crosscheck/profiles/profile_registry.h"
#include "crosscheck/scene/loader.h"
#include "crosscheck/scene/suite.h"

namespace pba::crosscheck {
namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// What a failed check of this metric usually means when no model explains the trajectory better.
// `compare`: the advice of a check with no advice of its own (how to get the claimed profile's run of this scene).
std::string metricHint(const std::string& metric, const std::string& compare) {
  const MetricDef* m = findMetric(metric);
  const MetricHint hint = m ? m->hint : MetricHint::None;
  if (hint == MetricHint::Bounce)
    return "look at the bounce: F11 reverses only the normal part of the velocity and scales it by e "
           "(v_new = v_T - e v_N), and F12 puts the point back on the free side by (1 + e) times its depth";
  if (hint == MetricHint::PositionCorrection)
    return "look at the position correction (F12, F15, F28): after the impulse the body must be back on the free "
           "side, or it sinks a little every step";
  if (hint == MetricHint::Integration)
    return "look at the integration step (F4: v += F/m dt and x += v_old dt; forces F6, F7 summed first) and at "
           "the time step";
  if (hint == MetricHint::PairImpulse)
    return "look at the pair impulse (F14, F27): equal and opposite, along the unit normal, only while approaching";
  return compare;
}

// The distance a turn of the body moves its farthest point per radian: its bounding radius (0 for spheres, which
// do not turn).
std::vector<double> turnRadii(const Scene& scene) {
  std::vector<double> r;
  for (const Body& b : scene.bodies) {
    double radius = 0.0;
    for (const Vec2& v : outline(b)) radius = std::max(radius, v.norm());
    r.push_back(radius);
  }
  return r;
}
}  // namespace

std::string otherScheme(const std::string& as) {
  for (const std::string& p : profilesFor(kVerifyAs))
    if (p != as) return p;
  return as;
}

std::string formatDistance(double d) {
  char b[32];
  std::snprintf(b, sizeof b, "%.3g", d);
  return b;
}

double rmsDistance(const Trajectory& a, const Trajectory& b) { return rmsDistance(a, b, std::vector<double>{}); }

double rmsDistance(const Trajectory& a, const Trajectory& b, const std::vector<double>& turnRadius) {
  if (!a.ok() || !b.ok() || a.bodyCount != b.bodyCount) return kNaN;
  const std::size_t n = std::min(a.sampleCount(), b.sampleCount());
  double sum = 0.0;
  for (std::size_t k = 0; k < n; ++k)
    for (std::size_t i = 0; i < a.bodyCount; ++i) {
      const BodyState &p = a.at(k, i), &q = b.at(k, i);
      const double arc = i < turnRadius.size() ? turnRadius[i] * (p.angle - q.angle) : 0.0;
      sum += (p.position - q.position).squaredNorm() + arc * arc;
    }
  return n ? std::sqrt(sum / static_cast<double>(n * a.bodyCount)) : kNaN;
}

double rmsDistance(const Trajectory& a, const Trajectory& b, const Scene& scene) {
  return rmsDistance(a, b, turnRadii(scene));
}

std::vector<HintModel> hintModels(const std::string& as) {
  const Integrator integrator = profileInfo(as).core->integrator;
  const bool explicitEuler = integrator == Integrator::ExplicitEuler;
  const CoreVariant printedForms{Integrator::ExplicitEuler, FormulaVariant::Printed};
  std::vector<HintModel> models = {
      {as, "your trajectory follows the course's scheme (" + as + ") closely; the difference is in a detail"},
      {otherScheme(as),
       explicitEuler ? "your positions move with the NEW velocity (x += v_new dt, semi-implicit Euler); the "
                       "course's F4 moves them with the old one: x += v_old dt, then v += F/m dt (or grade it "
                       "with --as core-symplectic)"
                     : "your positions move with the OLD velocity (F4, explicit Euler: x += v_old dt); "
                       "semi-implicit Euler updates v first and moves x with the new v (or grade it with --as core)"},
      {coreProfileName(printedForms),
       "you used a formula as printed where docs/formulas.md corrects it (F14 applied to separating "
       "spheres, F15 along N/(N.N), F23/F27 omega += PG x jN, F28's mass weights swapped)"},
  };
  // Every classic mistake of the registry, after the claimed scheme's integrator.
  for (const ProfileInfo& p : profileTable())
    if (p.kind == ProfileKind::HintModel && p.core->integrator == integrator)
      models.push_back({p.name, mistakeCause(p.core->mistake)});
  return models;
}

std::vector<std::string> readingsFor(const Scene& scene, const std::string& as) {
  std::vector<std::string> readings = {as};
  if (!scene.hasRigid2D() || scene.planes.empty()) return readings;  // elsewhere every reading is the same run
  for (const std::string& model : readingModelsOf(as)) readings.push_back(model);
  return readings;
}

Trajectory runUnderReading(const Scene& scene, const std::string& model, const std::string& reading) {
  const CoreVariant& own = *profileInfo(model).core;
  CoreVariant variant = own;
  variant.reading = profileInfo(reading).core->reading;
  return variant == own ? runProfile(scene, model) : runEngine(scene, makeCoreEngine(model, variant), model);
}

namespace {
// nearestModel() under one reading.
NearestModel nearestUnder(const Scene& scene, const Trajectory& mine, const std::string& as,
                          const std::string& reading) {
  NearestModel n;
  n.reading = reading;
  const std::vector<double> radii = turnRadii(scene);
  for (const HintModel& m : hintModels(as)) {
    const Trajectory model = runUnderReading(scene, m.engine, reading);
    if (!model.ok()) continue;  // this model does not apply to the scene (e.g. an angular mistake on spheres)
    const double d = rmsDistance(mine, model, radii);
    n.distances.emplace_back(m.engine, d);
    if (m.engine == as) n.asDistance = d;
    if (d < n.distance) n.distance = d, n.engine = m.engine, n.cause = m.cause;
  }
  return n;
}
}  // namespace

NearestModel nearestModel(const Scene& scene, const Trajectory& mine, const std::string& as,
                          const std::string& scenesDir) {
  NearestModel best;
  double asUnderCore = kNaN;
  for (const std::string& reading : readingsFor(scene, as)) {
    NearestModel n = nearestUnder(scene, mine, as, reading);
    if (reading == as) asUnderCore = n.asDistance;
    if (best.reading.empty() || n.distance + kSameRunDistance < best.distance) best = std::move(n);
  }
  best.asDistanceUnderCoreReading = asUnderCore;
  best.scene = &scene;
  best.scenesDir = scenesDir;
  return best;
}

std::string mistakeCause(Mistake mistake) {
  switch (mistake) {
    case Mistake::NoPositionCorrection:
      return "no position correction after the impulse (F12 for a point or sphere against a plane, F15 for two "
             "spheres, F28 for two boxes, and the push of a box out of a plane along its normal): the body stays "
             "behind the plane, or inside the other body, until its velocity carries it out";
    case Mistake::WholeVelocityRestitution:
      return "restitution on the wrong component: F11 reverses and scales only the normal velocity, "
             "v_new = v_T - e v_N; reversing the whole velocity also turns the tangential motion back";
    case Mistake::DepthOnlyCorrection:
      return "the position correction moves the body out by its depth only: F12 moves it by (1 + e) times the "
             "depth, x += (1 + e)(H - x), which mirrors it across the plane scaled by e (F15 likewise for two "
             "spheres, (1 + e) D)";
    case Mistake::EInsteadOfOnePlusE:
      return "e where the course has 1 + e: the impulse j = -(1 + e) v_rel.N / (...) of F14, F23 and F27 and the "
             "correction by (1 + e) times the depth of F12 and F15; with e alone the bodies lose the part 1 of the "
             "factor and do not come back out as they should";
    case Mistake::IgnoreRadius:
      return "the radius is ignored: F10 tests the sphere's centre against the plane, but the sphere touches when "
             "its centre is r away, s = AP.n - r (static spheres and triangles likewise)";
    case Mistake::ImpulseWhileSeparating:
      return "the impulse is applied while the bodies already move apart: F11, F14, F23 and F27 act only when the "
             "contact approaches (v_rel.N < 0); an impulse on a separating contact pulls the bodies back in";
    case Mistake::ForceNotDividedByMass:
      return "the force is not divided by the mass: F4 (and F20) is v += F/m dt; v += F dt makes a body of m kg "
             "accelerate m times too much (its weight gives it m g instead of g)";
    case Mistake::GravitySign:
      return "gravity has the wrong sign: F6's weight is m g with the scene's g (pointing down); yours pulls up";
    case Mistake::AngularUpdateSign:
      return "the angular update has the wrong sign: F23 and F27 add (GP x jN)/I to omega (and subtract it for the "
             "second body of a pair); yours subtracts it, so an off-centre impact turns the body the wrong way";
    case Mistake::MissingInverseInertia:
      return "the angular update lacks 1/I: F20 is omega += M/I dt, and F23 and F27 add (GP x jN)/I to omega, not "
             "GP x jN";
    case Mistake::WrongInertia:
      return "the moment of inertia is wrong: F19 takes it about the centre of mass G, m (l^2 + h^2)/12 for a box "
             "(a polygon's about its centroid); your run is nearest to one taken about a corner, m (l^2 + h^2)/3";
    case Mistake::None: break;
  }
  return "no mistake";
}

namespace {
// The models that run within round-off of the nearest one on the graded scene. By the triangle inequality a model
// that close has a distance to the solver's run within kSameRunDistance of the nearest's, so only those are run.
std::vector<std::string> tiedModels(const NearestModel& n) {
  std::vector<std::string> tied;
  if (n.engine.empty()) return tied;
  const std::vector<double> radii = turnRadii(*n.scene);
  const Trajectory nearest = runUnderReading(*n.scene, n.engine, n.reading);
  for (const auto& [engine, d] : n.distances) {
    if (engine == n.engine || !(std::abs(d - n.distance) <= kSameRunDistance)) continue;
    if (rmsDistance(nearest, runUnderReading(*n.scene, engine, n.reading), radii) <= kSameRunDistance)
      tied.push_back(engine);
  }
  return tied;
}

// Whether a check of the file judges profile `as` (verify would grade a run on it).
bool judges(const SceneFile& f, const std::string& as) {
  for (const CheckSpec& c : f.checks)
    if (std::find(c.profiles.begin(), c.profiles.end(), as) != c.profiles.end()) return true;
  return false;
}

struct Separation {
  std::string scene;  // the suite scene where the two models differ most ("" if none)
  double distance = 0.0;
};

// For each tied model, the suite scene (one verify grades `as` on, other than the graded one) where it differs
// most from the nearest model. One scene at a time: the nearest's run is shared by the tied models.
std::map<std::string, Separation> separations(const NearestModel& n, const std::vector<std::string>& tied,
                                              const std::string& as) {
  std::map<std::string, Separation> best;
  for (const SceneFile& f : loadSuite({}, n.scenesDir)) {
    if (f.scene.name == n.scene->name || !judges(f, as)) continue;
    const Trajectory nearest = runUnderReading(f.scene, n.engine, n.reading);
    if (!nearest.ok()) continue;
    const std::vector<double> radii = turnRadii(f.scene);
    for (const std::string& t : tied) {
      const double d = rmsDistance(nearest, runUnderReading(f.scene, t, n.reading), radii);
      if (d > best[t].distance) best[t] = {f.scene.name, d};  // NaN (a model that cannot run) never wins
    }
  }
  return best;
}
}  // namespace

const std::vector<std::string>& ambiguityLines(const NearestModel& n, const std::string& as) {
  if (n.ambiguity) return *n.ambiguity;
  n.ambiguity.emplace();
  const std::vector<std::string> tied = tiedModels(n);
  if (tied.empty()) return *n.ambiguity;
  std::map<std::string, Separation> apart;
  try {
    apart = separations(n, tied, as);
  } catch (const InputError&) {
    // The suite folder does not load (a scene given by path with a broken --scenes): say so below, run nothing.
  }
  for (const std::string& t : tied) {
    const Separation& s = apart[t];
    n.ambiguity->push_back(
        "cannot tell: on scene " + n.scene->name + " " + n.engine + " and " + t +
        " run within round-off of each other (under " + formatDistance(kSameRunDistance) + " m RMS); " +
        (s.scene.empty() ? "no scene of the suite tells them apart"
                         : "scene " + s.scene + " tells them apart (" + formatDistance(s.distance) + " m RMS)"));
  }
  return *n.ambiguity;
}

void printHint(std::ostream& out, const NearestModel& n, const CheckSpec& c, const std::string& as,
               const std::string& compare) {
  const bool otherReading = n.reading != as;  // the models ran under another reading (verify_readings.h)
  if (n.engine != as && n.distance < 0.5 * n.asDistance)
    out << "  hint: " << n.cause << " (your run is " << formatDistance(n.distance) << " m RMS from " << n.engine
        << (otherReading ? " under the reading of " + n.reading : "") << ", " << formatDistance(n.asDistance)
        << " m from " << (otherReading ? n.reading : as) << ")\n";
  else out << "  hint: " << metricHint(c.metric, compare) << "\n";
  if (n.ambiguityPrinted) return;
  n.ambiguityPrinted = true;
  for (const std::string& line : ambiguityLines(n, as)) out << "  " << line << "\n";
}

}  // namespace pba::crosscheck
