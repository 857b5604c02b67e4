// Static support: granular media hold a load at rest.
//
// Every force law here is rate-independent in magnitude but takes its direction from the motion,
// so at zero velocity it vanishes, and a body resting on the bed would creep down at the speed
// where the smoothed onset tanh(|v| / v_reg) balances its weight; with a small v_reg that onset
// is also too steep for the explicit integration of plugin forces, and the body chatters.
//
// Static support gives each tagged body an elastic-plastic strain of the grains under it, kept in
// plugin_state and advanced once per step: a rigid-body displacement field, s (m) at the centre
// of mass and a rotation q (rad), so that a point at r from the centre of mass is strained by
// s + q x r:
//   s <- s + v dt, q <- q + omega dt, then |s| + R |q| <= s_max (R the body's reach; beyond
//   s_max the grains yield and flow: plastic slip, both parts scaled back together).
// The force laws see each element's motion as v_e + w_e with the strain velocity
// w_e = (s + q x r) (K v_b / s_max): at rest, a strain holds F_yield tanh(K |s_e| / s_max) against
// it (K = 6: 0.99998 of the yield force at full strain); in steady motion the strain is saturated
// in proportion to the body's own velocity field (linear and angular alike), so that every
// element's strain velocity is parallel to its own velocity, and the force is the rate-independent
// law at any speed (within 2e-5). (A translational strain alone, of the centre of mass, would turn
// the direction of motion of the elements of a body that rotates, such as a leg on its hip: with
// it SandBot walked 25-35% slower.)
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
  // Per body: strain s (3), onset speed v_b, yield strain s_max, rotation strain q (3).
  static constexpr int kStatePerBody = 8;
  // Strain velocity at full strain, in units of v_b (tanh(6) = 0.99998).
  static constexpr double kFullStrain = 6;
  // The adapted v_b and s_max follow a rise at once and a fall over this time (s) [assumed].
  static constexpr double kHoldTime = 0.1;

  StaticSupport(double regularization_speed, double yield_displacement)
      : v_reg_(regularization_speed), s_yield_(yield_displacement) {}

  // Writes the state of one body at rest and unstrained.
  void Reset(double* state) const;

  // The strain velocity field (linear at the centre of mass, angular; added to the body's element
  // velocities) and the onset speed v_b. angular may be null.
  void Read(const double* state, Eigen::Vector3d* strain_velocity, double* onset_speed,
            Eigen::Vector3d* strain_angular = nullptr) const;

  // One step: com_velocity is the body's new centre-of-mass velocity, force the magnitude of its
  // last granular force (N), mass the effective mass at its farthest element, rotation included
  // (kg; <= 0: no adaptation), dt the time step, submerged whether any of its elements touched
  // the grains (if not, the strain is released); angular_velocity the body's (rad/s) and reach
  // the farthest distance of its elements from the centre of mass (m; 0: no rotation strain).
  void Advance(double* state, const Eigen::Vector3d& com_velocity, double force, double mass,
               double dt, bool submerged,
               const Eigen::Vector3d& angular_velocity = Eigen::Vector3d::Zero(),
               double reach = 0) const;

  double regularization_speed() const { return v_reg_; }
  double yield_displacement() const { return s_yield_; }

 private:
  double v_reg_, s_yield_;
};

}  // namespace terradyn

#endif  // TERRADYN_PLUGIN_CORE_STATIC_SUPPORT_H_
