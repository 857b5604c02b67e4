#include "tests/reference/reference_laws.h"

#include <algorithm>
#include <cmath>

namespace reference {
namespace {

constexpr double kPi = 3.14159265358979323846;

// Thresholds the plugin uses to pick a frame when a direction has no horizontal part
// (plugin/core/rft_law.cc, rft3d_law.cc): below it, the horizontal part counts as absent.
constexpr double kNoHorizontal = 1e-12;

// 3D-RFT's basis, T = [1, x1, x2, x3, x1^2, x2^2, x3^2, x1 x2, x2 x3, x3 x1, x1^3, x2^3, x3^3,
// x1 x2^2, x2 x1^2, x2 x3^2, x3 x2^2, x3 x1^2, x1 x3^2, x1 x2 x3] (physics reference, section 5),
// as the powers of x1, x2, x3 in each term.
constexpr int kBasisPowers[20][3] = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {2, 0, 0},
                                     {0, 2, 0}, {0, 0, 2}, {1, 1, 0}, {0, 1, 1}, {1, 0, 1},
                                     {3, 0, 0}, {0, 3, 0}, {0, 0, 3}, {1, 2, 0}, {2, 1, 0},
                                     {0, 1, 2}, {0, 2, 1}, {2, 0, 1}, {1, 0, 2}, {1, 1, 1}};

Vector3d HorizontalDirection(const Vector3d& v) { return Vector3d(v.x(), v.y(), 0).normalized(); }

}  // namespace

// ------------------------------------------------------------------------------------------------
// Yield law: k(u) = 2 alpha_d (1 - u_z^2) + alpha_v u_z^2 (alpha_v = alpha_p moving down, alpha_up
// up), sigma = k d (n . u), t = -sigma n - mu sigma u_t / sqrt(|u_t|^2 + eps^2), eps = 0.01 rad
// (plugin README, "The yield model"; a flat element, normal spread 0).
Vector3d YieldTraction(const YieldParams& p, const Vector3d& n, const Vector3d& u, double depth) {
  const double un = n.dot(u);
  if (!(un > 0)) return Vector3d::Zero();
  const double alpha_v = u.z() < 0 ? p.alpha_p : p.alpha_up;
  const double k = 2 * p.alpha_d * (1 - u.z() * u.z()) + alpha_v * u.z() * u.z();
  const double sigma = k * depth * un;
  const Vector3d ut = u - un * n;
  const double eps = 0.01;
  return -sigma * n - p.friction * sigma * ut / std::sqrt(ut.squaredNorm() + eps * eps);
}

// ------------------------------------------------------------------------------------------------
// Li 2013, physics reference section 3:
//   alpha_z = A00 + A10 cos 2b + B01 sin g + B11 sin(2b + g) + B-11 sin(g - 2b)
//   alpha_x = C01 cos g + C11 cos(2b + g) + C-11 cos(g - 2b) + D10 sin 2b
LiAlpha LiFourier(const LiParams& p, double beta, double gamma, bool c_terms_sin) {
  const double cm11_term = c_terms_sin ? std::sin(gamma - 2 * beta) : std::cos(gamma - 2 * beta);
  LiAlpha a;
  a.x = p.c01 * std::cos(gamma) + p.c11 * std::cos(2 * beta + gamma) + p.cm11 * cm11_term +
        p.d10 * std::sin(2 * beta);
  a.z = p.a00 + p.a10 * std::cos(2 * beta) + p.b01 * std::sin(gamma) +
        p.b11 * std::sin(2 * beta + gamma) + p.bm11 * std::sin(gamma - 2 * beta);
  return a;
}

// Treers, Cao & Stuart 2021 (physics reference, section 4):
//   f23(v) = 1.993927 [atanh(1.611468 v - 0.973746) + atanh(0.973746)] / 5.810836
//   f1(v)  = 0.440850 [tanh(3.62264 v - 1.60911) + tanh(1.60911)] / 0.832325
double TreersInPlaneRaw(double v) {
  return 1.993927 * (std::atanh(1.611468 * v - 0.973746) + std::atanh(0.973746)) / 5.810836;
}
double TreersSidewaysRaw(double v) {
  return 0.440850 * (std::tanh(3.62264 * v - 1.60911) + std::tanh(1.60911)) / 0.832325;
}
// The plugin divides each by its value at 1 (plugin/core/rft_law.cc: the rounded constants reach
// only 0.99999751 and 0.99999951 there).
double TreersInPlane(double v) { return TreersInPlaneRaw(v) / TreersInPlaneRaw(1); }
double TreersSideways(double v) { return TreersSidewaysRaw(v) / TreersSidewaysRaw(1); }

// Treers 2021: e the horizontal direction of the normal (of the motion when the normal is vertical,
// x when both are), side = z x e. The motion's part in the vertical plane (e, z) gets Li's force in
// that plane, weighted by f23 of its length; the part along side a drag alpha_x(0, 0) against it,
// weighted by f1 of its length.
Vector3d LiTreersTraction(const LiParams& p, const Vector3d& n, const Vector3d& u, double depth) {
  if (!(n.dot(u) > 0)) return Vector3d::Zero();
  const Vector3d z = Vector3d::UnitZ();
  Vector3d e = Vector3d::UnitX();
  // The plugin's horizontal tolerance (plugin/core/rft_law.h): a normal whose horizontal part is
  // at most 1e-6 counts as vertical, and its plane is the plane of motion.
  if (std::hypot(n.x(), n.y()) > 1e-6) {
    e = HorizontalDirection(n);
  } else if (std::hypot(u.x(), u.y()) > kNoHorizontal) {
    e = HorizontalDirection(u);
  }
  const Vector3d side = z.cross(e);
  const double ue = u.dot(e), us = u.dot(side);
  const double in_plane = std::hypot(ue, u.z()), sideways = std::abs(us);
  Vector3d t = Vector3d::Zero();
  if (in_plane > kNoHorizontal) {
    // r: the horizontal direction of the in-plane motion (e when it is vertical).
    const Vector3d r = ue < 0 ? Vector3d(-e) : e;
    const double gamma = std::atan2(-u.z(), std::abs(ue));  // below the horizontal, +90 deg down
    // The attack angle: the plate's tangent (n_z, -n_r) in the (r, z) plane, taken with a
    // non-negative r part, at angle beta from r towards z.
    const double nr = n.dot(r);
    const double beta = n.z() != 0 ? std::atan(-nr / n.z()) : kPi / 2;
    const LiAlpha a = LiFourier(p, beta, gamma);
    t += TreersInPlane(in_plane) * (-a.x * r + a.z * z);
  }
  if (sideways > kNoHorizontal) {
    const double alpha_s = LiFourier(p, 0, 0).x;
    t += TreersSideways(sideways) * alpha_s * (us > 0 ? -1.0 : 1.0) * side;
  }
  return t * depth;
}

// ------------------------------------------------------------------------------------------------
// 3D-RFT (physics reference, section 5), transcribed from the reference's table.
const Rft3dCoefficients& Rft3dPublished() {
  static const Rft3dCoefficients c = {
      {0.00212,  -0.02320, -0.20890, -0.43083, -0.00259, 0.48872, -0.00415,
       0.07204,  -0.02750, -0.08772, 0.01992,  -0.45961, 0.40799, -0.10107,
       -0.06576, 0.05664,  -0.09269, 0.01892,  0.01033,  0.15120},
      {-0.06796, -0.10941, 0.04725, -0.06914, -0.05835, -0.65880, -0.11985,
       -0.25739, -0.26834, 0.02692, -0.00736, 0.63758,  0.08997,  0.21069,
       0.04748,  0.20406,  0.18589, 0.04934,  0.13527,  -0.33207},
      {-0.02634, -0.03436, 0.45256, 0.00835,  0.02553, -1.31290, -0.05532,
       0.06790,  -0.16404, 0.02287, 0.02927,  0.95406, -0.00131, -0.11028,
       0.01487,  -0.02730, 0.10911, -0.04097, 0.07881, -0.27519}};
  return c;
}

const Rft3dCoefficients& Rft3dOtherTranscription() {
  static const Rft3dCoefficients c = [] {
    Rft3dCoefficients other = Rft3dPublished();
    other.c2[16] = 0.18519;
    other.c3[15] = -0.20770;
    return other;
  }();
  return c;
}

Rft3dAngles Rft3dAnglesOf(const Vector3d& n_in, const Vector3d& u, bool full_circle_psi) {
  Rft3dAngles a;
  // r: the horizontal direction of v (of n if v is vertical; x if both are); theta = z x r.
  a.r = Vector3d::UnitX();
  if (std::hypot(u.x(), u.y()) > kNoHorizontal) {
    a.r = HorizontalDirection(u);
  } else if (std::hypot(n_in.x(), n_in.y()) > kNoHorizontal) {
    a.r = HorizontalDirection(n_in);
  }
  a.theta = Vector3d::UnitZ().cross(a.r);
  const Vector3d& n = n_in;
  const double nr = n.dot(a.r), nt = n.dot(a.theta), nz = n.z();
  // acos(n . z), written as atan2 of the normal's horizontal and vertical parts (the same angle
  // for a unit n, without acos's loss of precision next to +-1).
  const double acos_nz = std::atan2(std::hypot(n.x(), n.y()), nz);
  if (nr >= 0 && nz >= 0) {
    a.beta = -acos_nz;
  } else if (nr >= 0) {
    a.beta = kPi - acos_nz;
  } else if (nz >= 0) {
    a.beta = acos_nz;
  } else {
    a.beta = -kPi + acos_nz;
  }
  // gamma = acos(v . r), negative moving up; the same as atan2(-v_z, |v_h|).
  a.gamma = std::atan2(-u.z(), std::hypot(u.x(), u.y()));
  // psi: the angle of n's horizontal direction n0 from r towards theta, atan(n0.theta / n0.r) in
  // (-pi/2, pi/2]; the limit (from n0.r > 0) where n0.r = 0; 0 for a vertical normal.
  if (full_circle_psi) {
    a.psi = (nr == 0 && nt == 0) ? 0.0 : std::atan2(nt, nr);
  } else if (nr != 0) {
    a.psi = std::atan(nt / nr);
  } else if (nt != 0) {
    a.psi = nt > 0 ? kPi / 2 : -kPi / 2;
  } else {
    a.psi = 0;
  }
  return a;
}

Vector3d Rft3dGeneric(const Rft3dCoefficients& c, const Vector3d& n, const Vector3d& u,
                      bool full_circle_psi) {
  const Rft3dAngles a = Rft3dAnglesOf(n, u, full_circle_psi);
  const double b = a.beta, g = a.gamma, psi = a.psi;
  const double x1 = std::sin(g), x2 = std::cos(b),
               x3 = std::cos(psi) * std::cos(g) * std::sin(b) + std::sin(g) * std::cos(b);
  // The basis T of the paper: T_i = x1^p x2^q x3^r with (p, q, r) = kBasisPowers[i].
  double T[20];
  for (int i = 0; i < 20; ++i) {
    T[i] = std::pow(x1, kBasisPowers[i][0]) * std::pow(x2, kBasisPowers[i][1]) *
           std::pow(x3, kBasisPowers[i][2]);
  }
  double f1 = 0, f2 = 0, f3 = 0;
  for (int i = 0; i < 20; ++i) {
    f1 += c.c1[i] * T[i];
    f2 += c.c2[i] * T[i];
    f3 += c.c3[i] * T[i];
  }
  const double alpha_r = f1 * std::sin(b) * std::cos(psi) + f2 * std::cos(g);
  const double alpha_theta = f1 * std::sin(b) * std::sin(psi);
  const double alpha_z = -f1 * std::cos(b) - f2 * std::sin(g) - f3;
  return alpha_r * a.r + alpha_theta * a.theta + alpha_z * Vector3d::UnitZ();
}

Vector3d Rft3dTraction(const Rft3dCoefficients& c, double xi_n, double mu_s, const Vector3d& n_in,
                       const Vector3d& u, double depth, const Rft3dGuards& guards) {
  if (!(n_in.dot(u) > 0)) return Vector3d::Zero();
  Vector3d n_frame = n_in;
  // The plugin's vertical tolerance (README, "3D resistive force theory"): the normal's vertical
  // part within 1e-6 counts as 0 for the angles (its horizontal part is kept as it is).
  if (guards.vertical_tolerance && std::abs(n_in.z()) <= 1e-6) n_frame.z() = 0;
  const Vector3d alpha = Rft3dGeneric(c, n_frame, u);
  const Vector3d& n = n_in;
  double alpha_n = alpha.dot(n);
  const Vector3d alpha_t = alpha - alpha_n * n;
  if (guards.no_tension) alpha_n = std::min(alpha_n, 0.0);
  const double cap =
      alpha_t.norm() > 0 ? std::min(1.0, mu_s * std::abs(alpha_n) / alpha_t.norm()) : 1.0;
  Vector3d t = alpha_n * n + cap * alpha_t;
  if (guards.project_along_motion && t.dot(u) > 0) t -= t.dot(u) * u;
  return xi_n * depth * t;
}

// ------------------------------------------------------------------------------------------------
Vector3d WithOnsetAndDynamic(const Vector3d& quasi_static, const Vector3d& n, const Vector3d& u,
                             double speed, double v_reg, double lambda, double density) {
  if (!(n.dot(u) > 0)) return Vector3d::Zero();
  Vector3d t = quasi_static * std::tanh(speed / v_reg);
  const double vn = n.dot(u) * speed;
  if (lambda > 0 && vn > 0) t -= lambda * density * vn * vn * n;
  return t;
}

}  // namespace reference
