#include "tests/core/law_checks.h"

#include <cmath>

namespace terradyn {

using Eigen::Vector3d;

constexpr double kPi = 3.14159265358979323846;

std::vector<Vector3d> GridDirections(int n_theta, int n_phi) {
  std::vector<Vector3d> d = {Vector3d::UnitZ(), -Vector3d::UnitZ()};
  for (int i = 1; i < n_theta; ++i) {
    const double theta = kPi * i / n_theta;
    for (int j = 0; j < n_phi; ++j) {
      const double phi = 2 * kPi * j / n_phi;
      d.emplace_back(std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi),
                     std::cos(theta));
    }
  }
  return d;
}

ResistiveReport CheckResistive(const ForceLaw& law, double speed,
                               const std::vector<Vector3d>& directions) {
  ResistiveReport r;
  for (const Vector3d& n : directions) {
    for (const Vector3d& u : directions) {
      if (!(n.dot(u) > 0)) continue;
      const Vector3d t = law.Traction(n, speed * u, 0.05);
      ++r.checked;
      const double power = t.dot(u);
      const double norm = t.norm();
      if (!t.allFinite() || power > 1e-12 * norm) ++r.violations;
      const double ratio = norm > 0 ? power / norm : 0;
      if (!t.allFinite() || ratio > r.worst) {
        r.worst = t.allFinite() ? ratio : 1e300;
        r.worst_n = n;
        r.worst_u = u;
      }
    }
  }
  return r;
}

}  // namespace terradyn
