#include "plugin/core/static_support.h"

#include <algorithm>
#include <cmath>

namespace terradyn {

void StaticSupport::Reset(double* state) const {
  state[0] = state[1] = state[2] = 0;
  state[3] = v_reg_;
  state[4] = s_yield_;
}

void StaticSupport::Read(const double* state, Eigen::Vector3d* strain_velocity,
                         double* onset_speed) const {
  *onset_speed = state[3] > 0 ? state[3] : v_reg_;
  const double s_max = state[4] > 0 ? state[4] : s_yield_;
  *strain_velocity =
      Eigen::Vector3d(state[0], state[1], state[2]) * (kFullStrain * *onset_speed / s_max);
}

void StaticSupport::Advance(double* state, const Eigen::Vector3d& com_velocity, double force,
                            double mass, double dt, bool submerged) const {
  if (!submerged || !com_velocity.allFinite() || !std::isfinite(force)) {
    Reset(state);
    return;
  }
  // Peak-hold with a slow decay: the force of a body that bounces off the grains drops to zero on
  // the way up, and onset stiffness that followed it at once would chatter.
  const double hold = std::max(0.0, 1 - dt / kHoldTime);
  double v_b = std::max(v_reg_, hold * state[3]), s_max = std::max(s_yield_, hold * state[4]);
  // Both bounds take the mass seen at the farthest element, rotation included: the strain acts on
  // every element, so its stiffness reaches the body's rotation too (with the translational mass
  // alone a resting box rocked unstably).
  if (mass > 0 && force > 0) {
    v_b = std::max(v_b, force * dt / mass);
    s_max = std::max(s_max, kFullStrain * force * dt * dt / mass);
  }
  Eigen::Vector3d s(state[0], state[1], state[2]);
  s += com_velocity * dt;
  const double norm = s.norm();
  if (norm > s_max) s *= s_max / norm;  // the grains yield: plastic slip
  state[0] = s.x();
  state[1] = s.y();
  state[2] = s.z();
  state[3] = v_b;
  state[4] = s_max;
}

}  // namespace terradyn
