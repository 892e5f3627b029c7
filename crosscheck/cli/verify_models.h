// SPDX-License-Identifier: MIT
// The models of `crosscheck verify`'s hints: which classic mistake explains a solver's trajectory best, and which
// scene of the suite tells two mistakes apart when this one cannot (verify.h has the public part).
#pragma once
#include <limits>
#include <optional>
#include <ostream>
#include <string>
#include <utility>
#include <vector>

#include "crosscheck/cli/verify.h"
#include "crosscheck/scene/scene_file.h"

namespace pba::crosscheck {

/// Two runs closer than this (m RMS, angles as the travel of the body's farthest point) are the same run to
/// round-off: the 1e-9 m the suite's exact trajectory checks allow for it.
constexpr double kSameRunDistance = 1e-9;

/// The models of hintModels() nearest to a run, for the hints of failed checks.
struct NearestModel {
  std::string engine, cause;                                     // the nearest, and what it says about a solver
  double distance = std::numeric_limits<double>::infinity();     // its distance, m
  double asDistance = std::numeric_limits<double>::quiet_NaN();  // the distance to the scheme the solver claims
  std::vector<std::pair<std::string, double>> distances;         // every model that ran, in the order of hintModels()
  // Where the course is silent (a polygon on a plane), the models run under each reading it allows, and these are
  // the runs under the reading of the nearest: `as` (core's reading) or a reading model of `as`'s scheme.
  std::string reading;
  double asDistanceUnderCoreReading = std::numeric_limits<double>::quiet_NaN();  // to `as` itself, m
  const Scene* scene = nullptr;  // the scene graded, and where its suite is
  std::string scenesDir;
  mutable std::optional<std::vector<std::string>> ambiguity;  // the lines of ambiguityLines(), once computed
  mutable bool ambiguityPrinted = false;                      // printHint() prints them under the first hint only
};

/// Runs every model of hintModels(as) on `scene` and measures its distance to `mine` (models that cannot run
/// this scene are left out); where a polygon meets a plane, under each reading of readingsFor(), keeping the reading
/// of the nearest model (core's unless another's is nearer by more than kSameRunDistance).
NearestModel nearestModel(const Scene& scene, const Trajectory& mine, const std::string& as,
                          const std::string& scenesDir);

/// The readings of the course a run of `scene` may follow, as `as` runs under each: `as` itself (core's reading),
/// then, where a polygon meets a plane, the reading models of `as`'s scheme (core/api/scene.h PlaneReading).
std::vector<std::string> readingsFor(const Scene& scene, const std::string& as);
/// `model`'s run of `scene` under the reading of `reading` (a reading model, or a profile under core's reading).
Trajectory runUnderReading(const Scene& scene, const std::string& model, const std::string& reading);

/// When the nearest model runs within round-off of another model (or of the claimed scheme) on this scene, one line
/// per such pair naming the suite scene where the two differ most; empty otherwise. Runs the models on the suite
/// on the first call only.
const std::vector<std::string>& ambiguityLines(const NearestModel& n, const std::string& as);

/// The hint for a failed check: the nearest model, when it explains the run better than the scheme the check
/// expects; else what the check's metric usually means (`compare` for a metric with no advice of its own); then, once
/// per run, ambiguityLines().
void printHint(std::ostream& out, const NearestModel& n, const CheckSpec& c, const std::string& as,
               const std::string& compare);

/// The other profile a solver's CSV may claim (the registry's kVerifyAs profiles: an explicit and a semi-implicit
/// Euler core).
std::string otherScheme(const std::string& as);

/// A distance in m as verify prints it (3 significant digits).
std::string formatDistance(double d);

/// rmsDistance() with each body's turn counted too: its angle difference times `turnRadius` (the travel of its
/// farthest point, m); bodies past the end of `turnRadius` count their positions only.
double rmsDistance(const Trajectory& a, const Trajectory& b, const std::vector<double>& turnRadius);
/// rmsDistance() with the turn of the scene's boxes and polygons (their bounding radius times the angle difference).
double rmsDistance(const Trajectory& a, const Trajectory& b, const Scene& scene);

/// The cause verify names for a run nearest to the model of `mistake` (plain words, with the formula).
std::string mistakeCause(Mistake mistake);

}  // namespace pba::crosscheck
