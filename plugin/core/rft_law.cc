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
    : ForceLaw(regularization_speed, dynamic) {
  // Li 2013's sums regrouped by the angle-sum identities (see LiAlphaTrig): with c = cos 2b,
  // s = sin 2b,
  //   alpha_x = cos g (C01 + (C11 + C-11) c) + s (D10 + (C-11 - C11) sin g)
  //   alpha_z = A00 + A10 c + sin g (B01 + (B11 + B-11) c) + cos g s (B11 - B-11)
  // (the same values up to rounding, in half the operations).
  const RftCoefficients& k = coefficients;
  f_ = {k.c01, k.c11 + k.cm11, k.d10,          k.cm11 - k.c11, k.a00,
        k.a10, k.b01,          k.b11 + k.bm11, k.b11 - k.bm11};
  // The sideways drag, alpha_x(0, 0) of the 2D set (Treers 2021).
  alpha_s_ = k.c01 + k.c11 + k.cm11;
}

// The element's vertical plane, spanned by z and e, the horizontal direction of the normal (of
// the velocity when the normal is vertical within kRftHorizontalTolerance; any when both are);
// side = z x e. With u = ur e + us side + uz z, the in-plane part of u is u_p = ur e + uz z, of
// length wp, and ws = |us|. cos g = |u_r| / |u_p| and sin g = -u_z / |u_p| (gamma > 0 moving
// down); ner = n . e.
struct RftLaw::Plane {
  double ex, ey, ur, us, wp, ws, cosg, sing, ner;
};

// QuasiStatic in three steps on scalars, each inlined in QuasiStatic and in QuasiStaticBatch (so
// the two agree bit for bit); the batch runs each step over all its elements, so that the table
// look-ups of many elements are under way at once.
inline RftLaw::Plane RftLaw::PlaneOf(double nx, double ny, double ux, double uy, double uz) {
  Plane p;
  const double nh2 = nx * nx + ny * ny;
  if (nh2 > kRftHorizontalTolerance * kRftHorizontalTolerance) {
    // The hot path: with U = u . n_h = |n_h| ur and Q = U^2 + uz^2 |n_h|^2 = (|n_h| wp)^2, the
    // two square roots (and then the two reciprocals) are independent of each other.
    const double h = std::sqrt(nh2);
    const double uu = nx * ux + ny * uy, q = uu * uu + uz * uz * nh2;
    const double sq = std::sqrt(q);
    // Both reciprocals from one division (the divider is the busiest unit of the element loop).
    double inv_h, inv_sq;
    if (sq > 0) {
      const double inv = 1 / (h * sq);
      inv_h = sq * inv, inv_sq = h * inv;
    } else {
      inv_h = 1 / h, inv_sq = 0;
    }
    p.ex = nx * inv_h, p.ey = ny * inv_h;
    p.ur = uu * inv_h, p.us = (nx * uy - ny * ux) * inv_h;
    p.wp = sq * inv_h;
    p.cosg = std::abs(uu) * inv_sq, p.sing = -uz * h * inv_sq;
    p.ner = h;
  } else {
    p.ex = 1, p.ey = 0;
    const double uh2 = ux * ux + uy * uy;
    if (uh2 > 1e-24) {
      const double inv = 1 / std::sqrt(uh2);
      p.ex = ux * inv, p.ey = uy * inv;
    }
    p.ur = p.ex * ux + p.ey * uy, p.us = p.ex * uy - p.ey * ux;
    p.wp = std::sqrt(p.ur * p.ur + uz * uz);
    const double inv_wp = p.wp > 0 ? 1 / p.wp : 0.0;
    p.cosg = std::abs(p.ur) * inv_wp, p.sing = -uz * inv_wp;
    p.ner = nx * p.ex + ny * p.ey;
  }
  p.ws = std::abs(p.us);
  return p;
}

// Treers' weights of the plane's two parts (0 for a part that is absent).
inline double RftLaw::InPlaneWeightOf(const Plane& p) {
  return p.wp > 1e-12 ? Lookup(Tables().in_plane, p.wp) : 0.0;
}
inline double RftLaw::SidewaysWeightOf(const Plane& p) {
  return p.ws > 1e-12 ? Lookup(Tables().sideways, p.ws) : 0.0;
}

inline void RftLaw::Combine(const Plane& p, double nz, double in_plane_weight,
                            double sideways_weight, double depth, double* tx, double* ty,
                            double* tz) const {
  *tx = *ty = *tz = 0;
  if (p.wp > 1e-12) {
    // In-plane 2D RFT. r: horizontal direction of the in-plane motion (of e when it is vertical).
    const double rs = p.ur < 0 ? -1.0 : 1.0;  // r = rs e
    // Attack angle from the normal's in-plane components (n lies in the plane): the tangent
    // (n_z, -n_r), taken with a non-negative r component, is (cos b, sin b).
    double cb = nz, sb = -rs * p.ner;
    if (cb < 0 || (cb == 0 && sb < 0)) cb = -cb, sb = -sb;
    const double c2 = cb * cb - sb * sb, s2 = 2 * sb * cb;
    const double ax = p.cosg * (f_.c01 + f_.c_sum * c2) + s2 * (f_.d10 + f_.c_diff * p.sing);
    const double az =
        f_.a00 + f_.a10 * c2 + p.sing * (f_.b01 + f_.b_sum * c2) + p.cosg * s2 * f_.b_diff;
    const double radial = -in_plane_weight * ax * rs;  // along e
    *tx = radial * p.ex, *ty = radial * p.ey, *tz = in_plane_weight * az;
  }
  if (p.ws > 1e-12) {
    // Sideways drag along the element's horizontal tangent side = (-ey, ex, 0).
    const double drag = sideways_weight * alpha_s_ * (p.us > 0 ? -1.0 : 1.0);
    *tx -= drag * p.ey, *ty += drag * p.ex;
  }
  *tx *= depth, *ty *= depth, *tz *= depth;
}

Eigen::Vector3d RftLaw::QuasiStatic(const Eigen::Vector3d& n, const Eigen::Vector3d& u,
                                    double depth, double) const {
  if (!(n.dot(u) > 0)) return Eigen::Vector3d::Zero();
  const Plane p = PlaneOf(n.x(), n.y(), u.x(), u.y(), u.z());
  Eigen::Vector3d t;
  Combine(p, n.z(), InPlaneWeightOf(p), SidewaysWeightOf(p), depth, &t.x(), &t.y(), &t.z());
  return t;
}

void RftLaw::QuasiStaticBatch(ElementBatch* b) const {
  Plane planes[ElementBatch::kCapacity];
  double in_plane[ElementBatch::kCapacity], sideways[ElementBatch::kCapacity];
  const int count = b->count;
  for (int k = 0; k < count; ++k) {
    planes[k] = PlaneOf(b->nx[k], b->ny[k], b->ux[k], b->uy[k], b->uz[k]);
  }
  for (int k = 0; k < count; ++k) {
    in_plane[k] = InPlaneWeightOf(planes[k]);
    sideways[k] = SidewaysWeightOf(planes[k]);
  }
  for (int k = 0; k < count; ++k) {
    if (!(b->nx[k] * b->ux[k] + b->ny[k] * b->uy[k] + b->nz[k] * b->uz[k] > 0)) {
      b->tx[k] = b->ty[k] = b->tz[k] = 0;
      continue;
    }
    Combine(planes[k], b->nz[k], in_plane[k], sideways[k], b->depth[k], &b->tx[k], &b->ty[k],
            &b->tz[k]);
  }
}

}  // namespace terradyn
