#include "plugin/core/yield_law.h"

#include <algorithm>
#include <cmath>

namespace terradyn {
namespace {
// Sliding directions closer than this (rad) to the normal fade the friction smoothly [assumed].
constexpr double kSlideAngle = 0.01;
}  // namespace

YieldLaw::YieldLaw(const YieldCoefficients& coefficients, double regularization_speed)
    : c_(coefficients), v_reg_(regularization_speed) {}

Eigen::Vector3d YieldLaw::Traction(const Eigen::Vector3d& n, const Eigen::Vector3d& v, double depth,
                                   double normal_spread) const {
  const double speed2 = v.squaredNorm();
  if (!(speed2 > 0)) return Eigen::Vector3d::Zero();
  const double speed = std::sqrt(speed2);
  const Eigen::Vector3d u = v / speed;
  const double un = n.dot(u);
  if (!(un > 0)) return Eigen::Vector3d::Zero();
  // tanh(x) = 1 to double precision for x > 20: skip the call.
  const double ratio = speed / v_reg_;
  const double g = ratio < 20 ? std::tanh(ratio) : 1.0;
  const double uz2 = u.z() * u.z();
  const double alpha_v = u.z() < 0 ? c_.alpha_p : c_.alpha_up;
  const double sigma = (2 * c_.alpha_d * (1 - uz2) + alpha_v * uz2) * depth * un * g;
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

}  // namespace terradyn
