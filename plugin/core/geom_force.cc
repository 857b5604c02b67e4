#include "plugin/core/geom_force.h"

#include <cmath>

namespace terradyn {

Wrench GeomForce(const std::vector<SurfaceElement>& elements, const GeomMotion& motion,
                 double surface_height, const ForceLaw& law) {
  Wrench w;
  const Eigen::Matrix3d& R = motion.rotation;
  const Eigen::Vector3d up = R.row(2).transpose();  // world z in the geom frame
  const double surface_depth = surface_height - motion.position.z();
  for (const SurfaceElement& e : elements) {
    // Depth first: most elements of a partly buried geom are culled by two dot products.
    const double depth = surface_depth - up.dot(e.center);
    const double half_span = std::abs(up.dot(e.half_u)) + std::abs(up.dot(e.half_v));
    if (depth <= -half_span) continue;
    const Eigen::Vector3d r = R * e.center;
    const Eigen::Vector3d n = R * e.normal;
    const Eigen::Vector3d v = motion.linear_velocity + motion.angular_velocity.cross(r);
    if (!(n.dot(v) > 0)) continue;  // trailing (or still): no stress
    const Eigen::Vector3d f = law.Traction(n, v, EffectiveDepth(depth, half_span)) * e.area;
    w.force += f;
    w.torque += r.cross(f);
    ++w.active_elements;
  }
  return w;
}

}  // namespace terradyn
