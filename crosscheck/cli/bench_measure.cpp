// SPDX-License-Identifier: MIT
// The benchmark's measurements: timings in one run, memory from each child's peak resident set (getrusage).
#include "crosscheck/cli/bench_measure.h"

#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>

#include "adapters/profile.h"
#include "crosscheck/profiles/profile_registry.h"

namespace pba::crosscheck {
namespace {

// What a child sends back: one phase's cost, its four quality figures and the child's peak memory (kB) before the
// state was read (so the quality's own memory is not counted).
constexpr int kChildValues = 6;

bool endsWith(const std::string& s, const std::string& tail) {
  return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

long peakKbSoFar() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return u.ru_maxrss;  // Linux: kB
}

// One phase: load, one warm-up step, `steps` timed steps; then the peak memory, the state and the quality.
PhaseFigures runPhase(const std::string& name, Scene scene, int steps, int passes, long* peakKb) {
  PhaseFigures out;
  std::unique_ptr<Engine> engine = benchEngine(name, scene, passes);
  std::string why;
  if (!engine || !engine->supports(scene, &why)) return out;
  engine->load(scene);
  engine->step();  // warm-up: first contacts, buffers
  const auto t0 = std::chrono::steady_clock::now();
  for (int i = 0; i < steps; ++i) engine->step();
  const double ns = std::chrono::duration<double, std::nano>(std::chrono::steady_clock::now() - t0).count();
  out.nsPerBodyStep = ns / (static_cast<double>(steps) * static_cast<double>(scene.bodies.size()));
  *peakKb = peakKbSoFar();
  const std::vector<BodyState> state = engine->state();
  engine.reset();
  out.quality = pileQuality(scene, state);
  return out;
}

void pack(const PhaseFigures& f, long peakKb, double* out) {
  out[0] = f.nsPerBodyStep, out[1] = f.quality.deepestOverlap, out[2] = f.quality.kineticEnergyPerBody;
  out[3] = f.quality.meanHeight, out[4] = f.quality.topHeight, out[5] = static_cast<double>(peakKb);
}
PhaseFigures unpack(const double* in) {
  PhaseFigures f;
  f.nsPerBodyStep = in[0], f.quality.deepestOverlap = in[1], f.quality.kineticEnergyPerBody = in[2];
  f.quality.meanHeight = in[3], f.quality.topHeight = in[4];
  return f;
}

// Runs `work` in a child; returns its kChildValues numbers and its peak resident set in kB at its exit.
bool inChild(const std::function<void(double*)>& work, double out[kChildValues], long* kb) {
  int fd[2];
  if (pipe(fd) != 0) return false;
  const pid_t pid = fork();
  if (pid == 0) {
    close(fd[0]);
    double r[kChildValues];
    for (double& v : r) v = NAN;
    work(r);
    const ssize_t w = write(fd[1], r, sizeof r);
    _exit(w == static_cast<ssize_t>(sizeof r) ? 0 : 1);
  }
  close(fd[1]);
  const ssize_t got = read(fd[0], out, kChildValues * sizeof(double));
  close(fd[0]);
  int status = 0;
  rusage u{};
  wait4(pid, &status, 0, &u);
  *kb = u.ru_maxrss;
  return got == static_cast<ssize_t>(kChildValues * sizeof(double)) && WIFEXITED(status) && WEXITSTATUS(status) == 0;
}

}  // namespace

std::vector<std::string> boxWallEngines() {
  std::vector<std::string> out;
  for (const std::string& p : profilesFor(kBenchCompared))
    if (profileInfo(p).makeWithBoxWalls) out.push_back(p);
  return out;
}

std::unique_ptr<Engine> benchEngine(const std::string& name, Scene& scene, int passes) {
  if (name.rfind("core:", 0) == 0) {
    const std::string kind = name.substr(5);
    scene.core.broadPhase = kind == "grid"  ? BroadPhaseKind::Grid
                            : kind == "sap" ? BroadPhaseKind::SweepAndPrune
                                            : BroadPhaseKind::BruteForce;
    scene.core.collisionPasses = passes;  // F16
    return makeEngine(coreProfileName({Integrator::SymplecticEuler}));
  }
  if (endsWith(name, kBoxWallsSuffix)) {
    const std::string profile = name.substr(0, name.size() - kBoxWallsSuffix.size());
    const ProfileInfo* info = findProfile(profile);  // a profile bench compares, here with its walls as boxes
    return info && info->makeWithBoxWalls ? info->makeWithBoxWalls(name) : nullptr;
  }
  return makeEngine(name);
}

long sceneOnlyPeakKb(const PhaseScene& scene) {
  double none[kChildValues];
  long kb = 0;
  inChild(
      [&](double*) {
        const Scene a = scene(false), b = scene(true);
        (void)a, (void)b;
      },
      none, &kb);
  return kb;
}

RunFigures measureInChild(const std::string& engine, const PhaseScene& scene, int bodies, int steps, int passes,
                          long baseKb) {
  RunFigures f;
  f.passes = passes;
  long peakKb = 0;
  for (const bool settled : {false, true}) {
    double r[kChildValues];
    long exitKb = 0;
    const bool ok = inChild(
        [&](double* out) {
          long kb = 0;
          const PhaseFigures phase = runPhase(engine, scene(settled), steps, passes, &kb);
          pack(phase, kb, out);
        },
        r, &exitKb);
    if (!ok) return f;
    (settled ? f.settled : f.active) = unpack(r);
    peakKb = std::max(peakKb, static_cast<long>(r[5]));
  }
  f.bytesPerBody = static_cast<double>(peakKb - baseKb) * 1024.0 / bodies;
  f.measured = !std::isnan(f.active.nsPerBodyStep) || !std::isnan(f.settled.nsPerBodyStep);
  return f;
}

}  // namespace pba::crosscheck
