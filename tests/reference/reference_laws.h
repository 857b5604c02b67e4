// A literal reference evaluator of terradyn's three force laws, for cross-checking the plugin
// (tests/reference/reference_test.cc) and for generating the golden tables (tests/golden/).
//
// Each law is written once more, deliberately plain, straight from the papers' equations: one
// element at a time, the angles taken with trigonometric functions (atan, atan2), Li 2013's Fourier
// sums with sin and cos of the angle sums, Treers' sigmoids evaluated directly, 3D-RFT's basis and
// polynomials term by term. Nothing here uses plugin/core. The only guards are those the plugin
// documents (plugin/granular/README.md, plugin/core/*_law.h), each behind its own switch so that a
// test can name the departure from the paper and check it:
//   - rft3d: dry grains carry no tension (normal stress clamped to compression), a tangential
//     remainder along the motion projected out, normals within 1e-6 of the horizontal taken as
//     horizontal;
//   - rft: Treers' rounded sigmoids divided by their value at 1; normals within 1e-6 of the
//     vertical taken as vertical (their plane is the plane of motion).
// Units: SI, N/m^3 for stress per depth. z is up. All vectors are in the world frame.

#ifndef TERRADYN_TESTS_REFERENCE_REFERENCE_LAWS_H_
#define TERRADYN_TESTS_REFERENCE_REFERENCE_LAWS_H_

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace reference {

using Eigen::Vector3d;

// --- The yield law (seed paper Fig. 1; plugin/core/yield_law.h) ---------------------------------
struct YieldParams {
  double alpha_p, alpha_d, alpha_up, friction;  // N/m^3, N/m^3, N/m^3, dimensionless
};
// Quasi-static traction (N/m^2) on a leading element (n . u > 0; zero otherwise) of unit normal n,
// unit direction of motion u, depth d.
Vector3d YieldTraction(const YieldParams& p, const Vector3d& n, const Vector3d& u, double depth);

// --- Li, Zhang & Goldman (2013) with Treers, Cao & Stuart (2021) (plugin/core/rft_law.h) ------
struct LiParams {
  double a00, a10, b11, b01, bm11, c11, c01, cm11, d10;  // N/m^3
};
// alpha_x, alpha_z of Li 2013 at attack angle beta and velocity angle gamma (radians), with the
// cosines of the C terms (`c_terms_sin` = true: the sin/cos slip of one public code, in its C-11
// term only, for the test that tells the two apart).
struct LiAlpha {
  double x, z;
};
LiAlpha LiFourier(const LiParams& p, double beta, double gamma, bool c_terms_sin = false);
// Treers 2021's fitted sigmoids as published (v in [0, 1]) and divided by their value at 1.
double TreersInPlaneRaw(double v);
double TreersSidewaysRaw(double v);
double TreersInPlane(double v);
double TreersSideways(double v);
Vector3d LiTreersTraction(const LiParams& p, const Vector3d& n, const Vector3d& u, double depth);

// --- 3D-RFT, Agarwal, Goldman & Kamrin (2023) (plugin/core/rft3d_law.h) -----------------------
// The three coefficient vectors of f1, f2, f3.
struct Rft3dCoefficients {
  double c1[20], c2[20], c3[20];
};
// The set two independent public codes agree on (the plugin's), and the other public transcription
// (c2[16] = 0.18519, c3[15] = -0.20770; physics reference, section 5).
const Rft3dCoefficients& Rft3dPublished();
const Rft3dCoefficients& Rft3dOtherTranscription();

// The paper's angles of a pair (n, u): the frame r, theta, and beta, gamma, psi (radians).
struct Rft3dAngles {
  Vector3d r, theta;
  double beta, gamma, psi;
};
// `full_circle_psi`: psi over the full circle (atan2(n.theta, n.r)), terradyn's rule before
// issue #14, for the test that shows its mirror-image plates; otherwise the paper's
// psi = atan(n0.theta / n0.r) in (-pi/2, pi/2].
Rft3dAngles Rft3dAnglesOf(const Vector3d& n, const Vector3d& u, bool full_circle_psi = false);
// Generic stress per depth (xi_n = 1, no friction cone) in the world frame.
Vector3d Rft3dGeneric(const Rft3dCoefficients& c, const Vector3d& n, const Vector3d& u,
                      bool full_circle_psi = false);
struct Rft3dGuards {
  bool vertical_tolerance = true;  // |n_z| <= 1e-6 taken as 0
  bool no_tension = true;          // alpha_n clamped to compression
  bool project_along_motion = true;
};
// xi_n [alpha_n + min(1, mu_s |alpha_n| / |alpha_t|) alpha_t] depth, with the guards.
Vector3d Rft3dTraction(const Rft3dCoefficients& c, double xi_n, double mu_s, const Vector3d& n,
                       const Vector3d& u, double depth, const Rft3dGuards& guards = {});

// --- What every law shares (plugin/core/force_law.h) -------------------------------------------
// The full traction at velocity `speed` u: zero unless n . u > 0; quasi-static times
// tanh(speed / v_reg), minus n lambda rho (n . v)^2 (Agarwal, Karsai, Goldman & Kamrin 2021).
Vector3d WithOnsetAndDynamic(const Vector3d& quasi_static, const Vector3d& n, const Vector3d& u,
                             double speed, double v_reg, double lambda, double density);

}  // namespace reference

#endif  // TERRADYN_TESTS_REFERENCE_REFERENCE_LAWS_H_
