#include "plugin/core/geom_force.h"

#include <algorithm>
#include <cmath>

namespace terradyn {

double TriangleEffectiveDepth(double d0, double d1, double d2) {
  // Sort so that lo <= mid <= hi.
  double lo = std::min({d0, d1, d2}), hi = std::max({d0, d1, d2});
  const double mid = d0 + d1 + d2 - lo - hi;
  if (lo >= 0) return (d0 + d1 + d2) / 3;
  if (hi <= 0) return 0;
  if (mid <= 0) {
    // Only the corner at `hi` is submerged: a similar triangle of area share
    // hi^2 / ((hi - lo)(hi - mid)) with mean depth hi / 3.
    return hi * hi * hi / (3 * (hi - lo) * (hi - mid));
  }
  // Only the corner at `lo` is dry: the whole mean minus the (negative) dry corner's share.
  return (d0 + d1 + d2) / 3 - lo * lo * lo / (3 * (mid - lo) * (hi - lo));
}

Wrench GeomForce(const std::vector<SurfaceElement>& elements, const GeomMotion& motion,
                 double surface_height, const ForceLaw& law) {
  Wrench w;
  const Eigen::Matrix3d& R = motion.rotation;
  const Eigen::Vector3d up = R.row(2).transpose();  // world z in the geom frame
  const double surface_depth = surface_height - motion.position.z();
  for (const SurfaceElement& e : elements) {
    // Depth first: most elements of a partly buried geom are culled by two dot products.
    const double depth = surface_depth - up.dot(e.center);
    const double hu = up.dot(e.half_u), hv = up.dot(e.half_v);
    double effective;
    if (e.triangle) {
      // Vertex depths from the centroid's (see SurfaceElement).
      effective = TriangleEffectiveDepth(depth + hu + 2 * hv / 3, depth - hu + 2 * hv / 3,
                                         depth - 4 * hv / 3);
    } else {
      const double half_span = std::abs(hu) + std::abs(hv);
      if (depth <= -half_span) continue;
      effective = EffectiveDepth(depth, half_span);
    }
    if (!(effective > 0)) continue;
    const Eigen::Vector3d r = R * e.center;
    const Eigen::Vector3d n = R * e.normal;
    const Eigen::Vector3d v = motion.linear_velocity + motion.angular_velocity.cross(r);
    if (!(n.dot(v) > 0)) continue;  // trailing (or still): no stress
    const Eigen::Vector3d f = law.Traction(n, v, effective) * e.area;
    w.force += f;
    w.torque += r.cross(f);
    ++w.active_elements;
  }
  return w;
}

}  // namespace terradyn
