#include "plugin/core/rft_law.h"

#include <algorithm>
#include <cmath>

namespace terradyn {

Alpha2d LiAlphaTrig(const RftCoefficients& c, double cos2b, double sin2b, double cosg,
                    double sing) {
  // cos(2b + g), sin(2b + g), cos(g - 2b), sin(g - 2b) by the angle-sum identities.
  const double cos_sum = cos2b * cosg - sin2b * sing, sin_sum = sin2b * cosg + cos2b * sing;
  const double cos_diff = cosg * cos2b + sing * sin2b, sin_diff = sing * cos2b - cosg * sin2b;
  return {c.c01 * cosg + c.c11 * cos_sum + c.cm11 * cos_diff + c.d10 * sin2b,
          c.a00 + c.a10 * cos2b + c.b01 * sing + c.b11 * sin_sum + c.bm11 * sin_diff};
}

Alpha2d LiAlpha(const RftCoefficients& c, double beta, double gamma) {
  return LiAlphaTrig(c, std::cos(2 * beta), std::sin(2 * beta), std::cos(gamma), std::sin(gamma));
}

// Treers, Cao & Stuart (2021), fitted weights [code: the authors' repository]. The published
// constants are rounded, so the raw fits reach 0.99999751 (in-plane) and 0.99999951 (sideways) at
// v = 1; each is divided by its own value at 1 so that motion wholly in one part is exactly that
// part's force (in-plane motion exactly Li 2013).
namespace {
double InPlaneFit(double v) {
  return 1.993927 * (std::atanh(1.611468 * v - 0.973746) + std::atanh(0.973746)) / 5.810836;
}
double SidewaysFit(double v) {
  return 0.440850 * (std::tanh(3.62264 * v - 1.60911) + std::tanh(1.60911)) / 0.832325;
}
}  // namespace

double TreersInPlaneWeight(double v) {
  static const double at_one = InPlaneFit(1.0);
  return InPlaneFit(std::clamp(v, 0.0, 1.0)) / at_one;
}

double TreersSidewaysWeight(double v) {
  static const double at_one = SidewaysFit(1.0);
  return SidewaysFit(std::clamp(v, 0.0, 1.0)) / at_one;
}

namespace {
// The two weights tabulated on [0, 1] for the hot path (linear interpolation; the tables' error
// is below 5e-7, tested against the closed forms).
constexpr int kTableSize = 16384;
struct WeightTables {
  double in_plane[kTableSize + 1], sideways[kTableSize + 1];
  WeightTables() {
    for (int i = 0; i <= kTableSize; ++i) {
      const double v = static_cast<double>(i) / kTableSize;
      in_plane[i] = TreersInPlaneWeight(v);
      sideways[i] = TreersSidewaysWeight(v);
    }
  }
};
const WeightTables& Tables() {
  static const WeightTables tables;
  return tables;
}
double Lookup(const double* table, double v) {
  const double x = std::clamp(v, 0.0, 1.0) * kTableSize;
  const int i = std::min(static_cast<int>(x), kTableSize - 1);
  const double f = x - i;
  return table[i] + f * (table[i + 1] - table[i]);
}
}  // namespace

double TreersInPlaneWeightFast(double v) { return Lookup(Tables().in_plane, v); }
double TreersSidewaysWeightFast(double v) { return Lookup(Tables().sideways, v); }

RftLaw::RftLaw(const RftCoefficients& coefficients, double regularization_speed,
               DynamicTerm dynamic)
    : ForceLaw(regularization_speed, dynamic),
      c_(coefficients),
      alpha_s_(coefficients.c01 + coefficients.c11 + coefficients.cm11) {}

Eigen::Vector3d RftLaw::QuasiStatic(const Eigen::Vector3d& n, const Eigen::Vector3d& u,
                                    double depth, double) const {
  const double un = n.dot(u);
  if (!(un > 0)) return Eigen::Vector3d::Zero();

  // The element's vertical plane: spanned by z and e, the horizontal direction of the normal
  // (of the velocity when the normal is vertical; any when both are). One reciprocal of |n_h|
  // instead of two divisions: this is the hot path.
  double ex = 1, ey = 0;
  const double nh2 = n.x() * n.x() + n.y() * n.y();
  if (nh2 > 1e-24) {  // |n_h| > 1e-12
    const double inv = 1 / std::sqrt(nh2);
    ex = n.x() * inv, ey = n.y() * inv;
  } else {
    const double uh2 = u.x() * u.x() + u.y() * u.y();
    if (uh2 > 1e-24) {
      const double inv = 1 / std::sqrt(uh2);
      ex = u.x() * inv, ey = u.y() * inv;
    }
  }
  // side = z x e. u = ur e + us side + uz z, so the in-plane part u_p = ur e + uz z.
  const double us = ey * -u.x() + ex * u.y();
  const double ur = ex * u.x() + ey * u.y(), uz = u.z();
  const double wp = std::sqrt(ur * ur + uz * uz), ws = std::abs(us);

  double tx = 0, ty = 0, tz = 0;
  if (wp > 1e-12) {
    // In-plane 2D RFT. r: horizontal direction of the in-plane motion (of e when it is vertical).
    const double rs = ur < 0 ? -1.0 : 1.0;  // r = rs e
    // gamma > 0 moving down: cos g = |u_r| / |u_p|, sin g = -u_z / |u_p|.
    const double inv_wp = 1 / wp;
    const double cosg = std::abs(ur) * inv_wp, sing = -uz * inv_wp;
    // Attack angle from the normal's in-plane components (n lies in the plane): the tangent
    // (n_z, -n_r), taken with a non-negative r component, is (cos b, sin b).
    const double nr = rs * (n.x() * ex + n.y() * ey), nz = n.z();
    double cb = nz, sb = -nr;
    if (cb < 0 || (cb == 0 && sb < 0)) cb = -cb, sb = -sb;
    const Alpha2d a = LiAlphaTrig(c_, cb * cb - sb * sb, 2 * sb * cb, cosg, sing);
    const double w = TreersInPlaneWeightFast(wp);
    const double radial = -w * a.x * rs;  // along e
    tx = radial * ex, ty = radial * ey, tz = w * a.z;
  }
  if (ws > 1e-12) {
    // Sideways drag along the element's horizontal tangent, alpha_x(0, 0) of the 2D set.
    const double drag = TreersSidewaysWeightFast(ws) * alpha_s_ * (us > 0 ? -1.0 : 1.0);
    tx += drag * -ey, ty += drag * ex;  // along side = z x e
  }
  return Eigen::Vector3d(tx, ty, tz) * depth;
}

}  // namespace terradyn
