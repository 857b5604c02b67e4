// Static support: granular media hold a load at rest.
//
// Every force law here is rate-independent in magnitude but takes its direction from the motion,
// so at zero velocity it vanishes, and a body resting on the bed would creep down at the speed
// where the smoothed onset tanh(|v| / v_reg) balances its weight; with a small v_reg that onset
// is also too steep for the explicit integration of plugin forces, and the body chatters.
//
// Static support gives each tagged body an elastic-plastic strain s (m), the grains' deformation
// under it, kept in plugin_state and advanced once per step:
//   s <- s + v dt, then |s| <= s_max (beyond s_max the grains yield and flow: plastic slip).
// The force laws see the body's motion as v + w with the strain velocity w = s (K v_b / s_max):
// at rest, a strain s holds F_yield tanh(K |s| / s_max) against it (K = 6: 0.99998 of the yield
// force at full strain); in steady motion s is saturated along the motion and the force is the
// rate-independent law at any speed (within 2e-5).
//
// Both stiffnesses follow the time step, so that the explicit integration stays stable:
//   v_b   = max(v_reg, F dt / m)         the onset's damping F / v_b then satisfies c dt / m <= 1,
//   s_max = max(s_yield, K F dt^2 / m)   the strain's stiffness K F / s_max: omega dt <= 1,
// with F the body's current granular force magnitude and m its effective mass at its farthest
// element, rotation included (J M^-1 J' with the joints' constraints); both follow a rise of
// F at once and a fall over kHoldTime, so that a body bouncing off the grains (F = 0 on the way
// up) does not make them chatter. As dt -> 0 both return to the configured v_reg and s_yield.

#ifndef TERRADYN_PLUGIN_CORE_STATIC_SUPPORT_H_
#define TERRADYN_PLUGIN_CORE_STATIC_SUPPORT_H_

#include <Eigen/Core>

namespace terradyn {

class StaticSupport {
 public:
  // Per body: strain (3), onset speed v_b, yield strain s_max.
  static constexpr int kStatePerBody = 5;
  // Strain velocity at full strain, in units of v_b (tanh(6) = 0.99998).
  static constexpr double kFullStrain = 6;
  // The adapted v_b and s_max follow a rise at once and a fall over this time (s) [assumed].
  static constexpr double kHoldTime = 0.1;

  StaticSupport(double regularization_speed, double yield_displacement)
      : v_reg_(regularization_speed), s_yield_(yield_displacement) {}

  // Writes the state of one body at rest and unstrained.
  void Reset(double* state) const;

  // The strain velocity w (added to the body's element velocities) and the onset speed v_b.
  void Read(const double* state, Eigen::Vector3d* strain_velocity, double* onset_speed) const;

  // One step: com_velocity is the body's new centre-of-mass velocity, force the magnitude of its
  // last granular force (N), mass the effective mass at its farthest element, rotation included
  // (kg; <= 0: no adaptation), dt the time step, submerged whether any of its elements touched
  // the grains (if not, the strain is released).
  void Advance(double* state, const Eigen::Vector3d& com_velocity, double force, double mass,
               double dt, bool submerged) const;

  double regularization_speed() const { return v_reg_; }
  double yield_displacement() const { return s_yield_; }

 private:
  double v_reg_, s_yield_;
};

}  // namespace terradyn

#endif  // TERRADYN_PLUGIN_CORE_STATIC_SUPPORT_H_
