// SPDX-License-Identifier: MIT
// Profile registry: names → engines, with the documented cause of each -defaults difference.
#include "crosscheck/run/profile_registry.h"

#include <stdexcept>
#include <vector>

#include "core/engine/core_engine.h"
#include "crosscheck/oracle/analytic_engine.h"
#ifdef PBA_HAVE_BULLET
#include "adapters/bullet/bullet_engine.h"
#endif
#ifdef PBA_HAVE_ODE
#include "adapters/ode/ode_engine.h"
#endif
#ifdef PBA_HAVE_BOX2D
#include "adapters/box2d/box2d_engine.h"
#endif

namespace pba::crosscheck {

const ProfileInfo& profileInfo(const std::string& name) {
  static const std::vector<ProfileInfo> infos = {
      {"analytic", false,
       "closed forms: F2, linear drag, event-exact bounce sequence, harmonic oscillator (F8, F7), circular orbit (F9)"},
      {"core", false, "the course as taught: explicit Euler F4, corrected formulas"},
      {"core-symplectic", false, "core with semi-implicit Euler, the integrator of Bullet, ODE and Box2D"},
      {"core-printed", false,
       "core (explicit Euler) with the formulas exactly as printed where docs/formulas.md lists a correction: F14 "
       "applied even to separating spheres, F15 along N/(N.N), which moves them by D/|N| instead of D; F8 with "
       "l_rest taken from every component of x2 - x1; F9 as -G m1 m2 (x2 - x1)/|x2 - x1| (constant magnitude)"},
      {"core-midpoint", false,
       "core with the explicit midpoint method (RK2, second order): the slope at t + dt/2, from a half Euler step, "
       "moves the whole step; particles and spheres"},
      {"core-rk4", false,
       "core with the classic Runge-Kutta 4 (fourth order): four slopes weighted 1, 2, 2, 1; particles and "
       "spheres"},
      {"bullet", false,
       "Bullet 3.24 (double) set up as the textbook scene: one dt per step, no speculative contacts, split "
       "impulse always on, restitution threshold 0, no sleeping, friction 0"},
      {"bullet-defaults", true,
       "Bullet as shipped. Speculative contacts (processing threshold BT_LARGE_FLOAT) are solved while the gap "
       "is still open, giving v_out = e v_in - gap/dt; penetrations under 4 cm are pushed out by Baumgarte "
       "(0.2 depth/dt) inside the velocity solve; bounces under 0.2 m/s get no restitution; bodies sleep after "
       "2 s below 0.8 m/s; friction 0.5 per body; damping through setDamping (exponential law)"},
      {"ode", false,
       "ODE 0.16 (double) set up as the textbook scene: dWorldStep, world CFM 1e-10, dContactBounce with "
       "bounce_vel 0, mu 0, F7 as an external force"},
      {"ode-defaults", true,
       "ODE as its demos set it up (ODE has no contact defaults): dWorldQuickStep, soft_cfm 0.01 (the contact "
       "impulse is scaled by about 1/(1 + CFM/(h m_eff)), so bounces come back low), bounce_vel 0.1, "
       "mu = infinity; damping through dBodySetLinearDamping, a per-step law that depends on dt"},
      {"box2d", false,
       "Box2D 2.4.1 (float) set up as the textbook scene: Step(dt, 8, 3), friction 0, the pair's restitution set "
       "per contact, restitution threshold 0, no sleeping, mass through density. Left as Box2D has them: the "
       "polygon skin of 0.01 m on every polygon and edge (a resting box floats 0.02 m high), restitution on the "
       "velocity after this step's gravity, float positions and angles"},
      {"box2d-defaults", true,
       "Box2D as a user gets it: friction 0.2 per fixture (sqrt of the product), restitution on the body's "
       "fixture with the 1 m/s threshold (slower impacts do not bounce), sleeping after 0.5 s below 0.01 m/s, "
       "damping through linearDamping (v /= 1 + h c)"},
  };
  for (const ProfileInfo& p : infos) {
    if (p.name == name) return p;
  }
  throw std::out_of_range("unknown profile '" + name + "'");
}

std::unique_ptr<Engine> makeEngine(const std::string& name) {
  if (name == "analytic") return std::make_unique<AnalyticEngine>();
  if (name.rfind("core", 0) == 0) return makeCoreEngine(name);
#ifdef PBA_HAVE_BULLET
  if (name == "bullet") return adapters::makeBulletEngine(adapters::EngineProfile::Textbook);
  if (name == "bullet-defaults") return adapters::makeBulletEngine(adapters::EngineProfile::Defaults);
#endif
#ifdef PBA_HAVE_ODE
  if (name == "ode") return adapters::makeOdeEngine(adapters::EngineProfile::Textbook);
  if (name == "ode-defaults") return adapters::makeOdeEngine(adapters::EngineProfile::Defaults);
#endif
#ifdef PBA_HAVE_BOX2D
  if (name == "box2d") return adapters::makeBox2dEngine(adapters::EngineProfile::Textbook);
  if (name == "box2d-defaults") return adapters::makeBox2dEngine(adapters::EngineProfile::Defaults);
#endif
  return nullptr;
}

bool profileBuilt(const std::string& name) { return makeEngine(name) != nullptr; }

}  // namespace pba::crosscheck
