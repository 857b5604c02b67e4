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
  return TractionAlong(n, motion / speed, speed, velocity, depth, normal_spread,
                       regularization_speed, submerged);
}

Eigen::Vector3d ForceLaw::TractionAlong(const Eigen::Vector3d& n, const Eigen::Vector3d& u,
                                        double speed, const Eigen::Vector3d& velocity, double depth,
                                        double normal_spread, double regularization_speed,
                                        double submerged) const {
  if (!(n.dot(u) > 0)) return Eigen::Vector3d::Zero();
  // tanh(x) = 1 to double precision for x > 20: skip the call (and the division).
  Eigen::Vector3d t = QuasiStatic(n, u, depth, normal_spread);
  if (speed < 20 * regularization_speed) t *= std::tanh(speed / regularization_speed);
  if (dynamic_.lambda > 0) {
    const double vn = n.dot(velocity);
    if (vn > 0) t -= submerged * dynamic_.lambda * dynamic_.density * vn * vn * n;
  }
  return t;
}

void ForceLaw::QuasiStaticBatch(ElementBatch* b) const {
  for (int k = 0; k < b->count; ++k) {
    const Eigen::Vector3d t = QuasiStatic(Eigen::Vector3d(b->nx[k], b->ny[k], b->nz[k]),
                                          Eigen::Vector3d(b->ux[k], b->uy[k], b->uz[k]),
                                          b->depth[k], b->normal_spread[k]);
    b->tx[k] = t.x(), b->ty[k] = t.y(), b->tz[k] = t.z();
  }
}

}  // namespace terradyn
