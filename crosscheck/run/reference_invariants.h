// SPDX-License-Identifier: MIT
// The invariants a reference (closed-form) run keeps whatever the scene: a run that breaks one is a wrong reference,
// and the runner makes it an error rather than let checks compare against it.
#pragma once
#include <string>

#include "core/api/scene.h"
#include "crosscheck/metrics/trajectory.h"

namespace pba::crosscheck {

/// Multiple of the machine epsilon that the invariants allow, relative to the largest magnitude of the doubles they
/// add up: a position of the closed forms is a sum of a few terms (x0, v t, g t²/2, an event instant's flight), each
/// rounded to ε/2 of that magnitude, and the gap or the energy adds a few more roundings: about ten in all, so 64 ε
/// is sound with a margin of about 6 and still far below any physical error (1e-13 of a 10 m scene).
constexpr double kInvariantEpsilons = 64.0;

/// The first invariant `tr` breaks, as "what broke, where": a body below a plane or inside a static sphere beyond
/// round-off (past its depth at t = 0, which the loader allows up to its overlap limit); energy gained where nothing
/// does work on the bodies (restitution ≤ 1; no point forces, springs or attractions); total momentum other than
/// P0 + M g t where nothing outside acts on the bodies (no colliders, point forces, anchored springs or drag).
/// Empty when every invariant holds, or for a run that is not ok.
std::string brokenInvariant(const Scene& scene, const Trajectory& tr);

/// A run of a closed-form profile (the oracle: ProfileUse kClosedForm) is a reference: one that breaks an invariant
/// becomes RunStatus::Error with "the reference broke an invariant: …", so that no check compares against it (the
/// checks that use it are errors). Runs of other profiles are left as they are.
void markBrokenReference(const Scene& scene, Trajectory& tr);

}  // namespace pba::crosscheck
