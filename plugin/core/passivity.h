// Passivity by construction: the granular force may stop a body's motion within a step, never
// reverse it.
//
// The rate-independent part of every law acts like dry friction: its magnitude does not fall as
// the motion slows, so in an explicit step it can take more momentum out of a light body than the
// body has, and the body comes out moving against the force: energy from nothing (a box released
// at rest 20 cm deep in poppy seeds left at 1.2 m/s). MuJoCo integrates plugin forces explicitly
// under every integrator (physics reference: mujoco.md), so the plugin limits the impulse itself.
//
// The rule, in generalized coordinates: let Q be a granular generalized force (J' W for a body's
// wrench W at its centre of mass, J its Jacobian there), q*' the velocity the step would reach
// without it (q' + dt M^-1 f, f every other force known before the constraint solver: springs,
// dampers, gravity and bias forces, actuators) and M the joint-space inertia. Applying s Q, the
// step ends at q'_1 = q*' + s dt M^-1 Q, and the power of the applied force there,
//   P(s) = s (q*' . Q + s dt Q' M^-1 Q),
// is <= 0 exactly for 0 <= s <= -q*' . Q / (dt Q' M^-1 Q): the force stops the motion along
// its own direction (in the metric M^-1) at most. With semi-implicit Euler the step's change of
// mechanical energy is dt q'_1 . (s Q) minus a positive term (the integrator's own loss), so it
// cannot rise. A force that would act along the predicted motion (q*' . Q >= 0) is not applied
// (s = 0): dry grains push back only against motion; this also removes the elastic spring-back of
// static support's strain.
//
// The mass M^-1 sees is the whole mechanism's, so massless links welded to a body, hinges through
// a centre of mass and the coupling of a chain all enter. Where the explicit step resolves the
// motion (a step's impulse below the momentum it opposes) s = 1 and the law is untouched.

#ifndef TERRADYN_PLUGIN_CORE_PASSIVITY_H_
#define TERRADYN_PLUGIN_CORE_PASSIVITY_H_

#include <Eigen/Core>
#include <algorithm>
#include <cmath>

namespace terradyn {

// The largest share s in [0, 1] of a generalized force Q that the step may apply: power =
// q*' . Q (W), rate = Q' M^-1 Q (W/s: N^2/kg for a point mass), dt > 0 (s).
// A force with no effect on the motion (rate <= 0: it moves no degree of freedom) is applied whole.
inline double StopScale(double power, double rate, double dt) {
  if (!(rate > 0)) return 1;
  if (!(power < 0)) return 0;
  const double s = -power / (dt * rate);
  return s < 1 ? s : 1;
}

// A step that turns a body by more than this (rad) cannot resolve the law's dependence on the
// direction of each element's motion, and MuJoCo's explicit integration of fast rotation gains
// energy [assumed; chosen on the property sweep of 5000 cases (docs/reliability.md): without the
// limit several blew up; the worst step rise was 1e-3 of the energy scale at 0.5 rad per step
// (2000 cases, no meshes), 2.2e-4 at 0.1 rad, 1e-4 at 0.05 and 2e-5 at 0.03. 0.05 rad stopped
// SandBot walking at a 2 ms step (-0.7 cm/s against +31 at 0.1 rad), so 0.1].
inline constexpr double kMaxTurnPerStep = 0.1;

// The largest share s in [0, 1] for which |spin + s turn| <= max(limit, |spin|): an angular
// velocity spin (rad/s) changed by s turn may not exceed `limit` unless it already does.
inline double TurnScale(const Eigen::Vector3d& spin, const Eigen::Vector3d& turn, double limit) {
  const double bound = std::max(limit, spin.norm());
  const double a = turn.squaredNorm(), b = spin.dot(turn), c = spin.squaredNorm() - bound * bound;
  if (!(a > 0) || (spin + turn).norm() <= bound) return 1;
  // a s^2 + 2 b s + c = 0 at the largest s (c <= 0, so the root is real and >= 0).
  const double s = (-b + std::sqrt(std::max(0.0, b * b - a * c))) / a;
  return std::clamp(s, 0.0, 1.0);
}

}  // namespace terradyn

#endif  // TERRADYN_PLUGIN_CORE_PASSIVITY_H_
