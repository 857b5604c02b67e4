#include "plugin/core/static_support.h"

#include <algorithm>
#include <cmath>

namespace terradyn {

void StaticSupport::Reset(double* state) const {
  state[0] = state[1] = state[2] = 0;
  state[3] = v_reg_;
  state[4] = s_yield_;
  state[5] = state[6] = state[7] = 0;
}

void StaticSupport::Read(const double* state, Eigen::Vector3d* strain_velocity, double* onset_speed,
                         Eigen::Vector3d* strain_angular) const {
  *onset_speed = state[3] > 0 ? state[3] : v_reg_;
  const double s_max = state[4] > 0 ? state[4] : s_yield_;
  const double rate = kFullStrain * *onset_speed / s_max;
  *strain_velocity = Eigen::Vector3d(state[0], state[1], state[2]) * rate;
  if (strain_angular) *strain_angular = Eigen::Vector3d(state[5], state[6], state[7]) * rate;
}

void StaticSupport::Advance(double* state, const Eigen::Vector3d& com_velocity, double force,
                            double mass, double dt, bool submerged,
                            const Eigen::Vector3d& angular_velocity, double reach) const {
  if (!submerged || !com_velocity.allFinite() || !std::isfinite(force) ||
      !angular_velocity.allFinite() || !std::isfinite(reach)) {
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
  Eigen::Vector3d s(state[0], state[1], state[2]), q(state[5], state[6], state[7]);
  s += com_velocity * dt;
  if (reach > 0) q += angular_velocity * dt;
  // The largest strain over the body (at its reach) is at most s_max: the grains yield beyond it
  // (plastic slip), both parts scaled back together so that the strain field keeps its shape.
  const double norm = s.norm() + (reach > 0 ? reach * q.norm() : 0);
  if (norm > s_max) {
    s *= s_max / norm;
    q *= s_max / norm;
  }
  state[0] = s.x();
  state[1] = s.y();
  state[2] = s.z();
  state[5] = q.x();
  state[6] = q.y();
  state[7] = q.z();
  state[3] = v_b;
  state[4] = s_max;
}

}  // namespace terradyn
