#include "plugin/core/force_law.h"

#include <cmath>

namespace terradyn {

Eigen::Vector3d ForceLaw::Traction(const Eigen::Vector3d& n, const Eigen::Vector3d& motion,
                                   const Eigen::Vector3d& velocity, double depth,
                                   double normal_spread, double regularization_speed,
                                   double submerged) const {
  const double speed2 = motion.squaredNorm();
  if (!(speed2 > 0)) return Eigen::Vector3d::Zero();
  const double speed = std::sqrt(speed2);
  const Eigen::Vector3d u = motion / speed;
  if (!(n.dot(u) > 0)) return Eigen::Vector3d::Zero();
  // tanh(x) = 1 to double precision for x > 20: skip the call.
  const double ratio = speed / regularization_speed;
  Eigen::Vector3d t =
      QuasiStatic(n, u, depth, normal_spread) * (ratio < 20 ? std::tanh(ratio) : 1.0);
  if (dynamic_.lambda > 0) {
    const double vn = n.dot(velocity);
    if (vn > 0) t -= submerged * dynamic_.lambda * dynamic_.density * vn * vn * n;
  }
  return t;
}

}  // namespace terradyn
