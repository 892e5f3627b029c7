// SPDX-License-Identifier: MIT
// Metrics of velocities after contacts and of whole scenes (many bodies): momentum, energy, penetration.
#pragma once
#include <vector>

#include "crosscheck/metrics/metrics.h"

namespace pba::crosscheck {

/// Velocity at the last sample: vx, vy, vz, m/s, and ω (rad/s) for a box or polygon (`rigid`).
std::vector<Item> finalVelocity(const Trajectory& tr, std::size_t body, bool rigid);
/// Displacement from the first to the last sample: dx, dy, dz (m), and the turn d_angle (rad) for a box or polygon.
std::vector<Item> displacement(const Trajectory& tr, std::size_t body, bool rigid);
/// Drift of the centre of mass from free motion: |X(end) − X(0) − V(0) T − ½ g T²|, X and V the mass-weighted
/// mean position and velocity, m. Zero whenever the internal forces and corrections come in equal and opposite
/// pairs (F14, F27; F15 and F28 in their corrected forms), whatever the collisions did.
std::vector<Item> massCenterDrift(const Trajectory& tr, const Scene& scene);
/// Direction of the last velocity in the x–y plane, atan2(vy, vx), rad.
std::vector<Item> finalDirection(const Trajectory& tr, std::size_t body);
/// Velocity once the first contact is over: from the first sample whose change departs from free flight
/// (Δv ≠ g dt, or Δω ≠ 0, by more than 1e-6 of the speed), to the last consecutive such sample: vx, vy, vz,
/// speed, and ω for a box or polygon (`rigid`).
std::vector<Item> reboundVelocity(const Trajectory& tr, const Vec3& gravity, std::size_t body, bool rigid);
/// |Σ m v(end) − Σ m v(0)|, kg·m/s.
std::vector<Item> totalMomentumChange(const Trajectory& tr, const Scene& scene);
/// (E(end) − E(0)) / |E(0)| over all bodies, E = Σ ½ m v² − m g·x plus the F8 and F9 potentials (corrected forms).
std::vector<Item> totalEnergyChange(const Trajectory& tr, const Scene& scene);
/// Deepest overlap at the last sample against planes, static spheres and other bodies, m (0 if none).
std::vector<Item> maxPenetration(const Trajectory& tr, const Scene& scene);
/// Mean height of the centres above the first plane (or along −g) at the last sample, m.
std::vector<Item> meanHeight(const Trajectory& tr, const Scene& scene);
/// Largest speed at the last sample, m/s.
std::vector<Item> maxSpeed(const Trajectory& tr);
/// Total kinetic energy at 20 %, 40 %, … 100 % of the run, J.
std::vector<Item> kineticEnergy(const Trajectory& tr, const Scene& scene);

}  // namespace pba::crosscheck
