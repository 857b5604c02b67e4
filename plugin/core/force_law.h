// The interface every granular force law implements: the traction on one leading, submerged
// surface element. Force laws are pure functions of their arguments and hold only constants, so
// one instance serves any number of threads.

#ifndef TERRADYN_PLUGIN_CORE_FORCE_LAW_H_
#define TERRADYN_PLUGIN_CORE_FORCE_LAW_H_

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace terradyn {

class ForceLaw {
 public:
  virtual ~ForceLaw() = default;

  // Traction (N/m^2) on an element with world-frame outward unit normal `normal` moving with
  // world-frame velocity `velocity` (m/s) at effective depth `depth` > 0 (m). Called only for
  // leading elements (normal . velocity > 0). z is up. `normal_spread` (0 for flat faces) is how
  // far the true surface's normal turns across a curved element (SurfaceElement::normal_spread):
  // a law whose traction turns sharply with the normal may smooth over it.
  virtual Eigen::Vector3d Traction(const Eigen::Vector3d& normal, const Eigen::Vector3d& velocity,
                                   double depth, double normal_spread = 0) const = 0;
};

}  // namespace terradyn

#endif  // TERRADYN_PLUGIN_CORE_FORCE_LAW_H_
