#include "plugin/core/yield_law.h"

#include <algorithm>
#include <cmath>

namespace terradyn {
namespace {
// Sliding directions closer than this (rad) to the normal fade the friction smoothly [assumed].
constexpr double kSlideAngle = 0.01;
}  // namespace

YieldLaw::YieldLaw(const YieldCoefficients& coefficients, double regularization_speed)
    : ForceLaw(regularization_speed), c_(coefficients) {}

Eigen::Vector3d YieldLaw::QuasiStatic(const Eigen::Vector3d& n, const Eigen::Vector3d& u,
                                      double depth, double normal_spread) const {
  const double un = n.dot(u);
  if (!(un > 0)) return Eigen::Vector3d::Zero();
  const double uz2 = u.z() * u.z();
  const double alpha_v = u.z() < 0 ? c_.alpha_p : c_.alpha_up;
  const double sigma = (2 * c_.alpha_d * (1 - uz2) + alpha_v * uz2) * depth * un;
  Eigen::Vector3d t = -sigma * n;
  if (c_.friction > 0) {
    // Sliding direction of the unit velocity, smoothed over kSlideAngle so that it stays
    // continuous when the motion turns normal to the face; scale-free, hence rate-independent. On a
    // curved patch the sliding direction turns across the patch (it flips at the stagnation line
    // of a cylinder): smooth over half the patch's normal spread too, so that the patch gets about
    // its average (half: measured best trade between that error and the smoothing's own,
    // terradyn_convergence).
    const Eigen::Vector3d ut = u - un * n;
    const double st2 = ut.squaredNorm();
    const double eps = std::max(kSlideAngle, 0.5 * normal_spread);
    if (st2 > 0) t -= (c_.friction * sigma / std::sqrt(st2 + eps * eps)) * ut;
  }
  return t;
}

// The base class's loop with QuasiStatic called directly (inlined here: no virtual call per
// element).
void YieldLaw::QuasiStaticBatch(ElementBatch* b) const {
  for (int k = 0; k < b->count; ++k) {
    const Eigen::Vector3d t = YieldLaw::QuasiStatic(Eigen::Vector3d(b->nx[k], b->ny[k], b->nz[k]),
                                                    Eigen::Vector3d(b->ux[k], b->uy[k], b->uz[k]),
                                                    b->depth[k], b->normal_spread[k]);
    b->tx[k] = t.x(), b->ty[k] = t.y(), b->tz[k] = t.z();
  }
}

}  // namespace terradyn
