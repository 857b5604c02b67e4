// Unit tests of the depth-hydrostatic yield law on one element (plugin/core/yield_law.h).

#include "plugin/core/yield_law.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

namespace terradyn {
namespace {

using Eigen::Vector3d;

constexpr double kPi = 3.14159265358979323846;
constexpr double kVReg = 1e-3;  // m/s, the plugin's default regularization speed

// Coefficients of no particular medium, chosen so that every term is distinguishable.
constexpr YieldCoefficients kCoefficients = {2e5, 4e4, 5e4, 0.3};

// n points spread evenly over the unit sphere (Fibonacci lattice), plus the six axis directions
// and a few directions just off them (the special cases of the law).
std::vector<Vector3d> SphereDirections(int n) {
  std::vector<Vector3d> d;
  const double golden = kPi * (3 - std::sqrt(5.0));
  for (int i = 0; i < n; ++i) {
    const double z = 1 - (2 * i + 1.0) / n;
    const double r = std::sqrt(1 - z * z);
    d.emplace_back(r * std::cos(golden * i), r * std::sin(golden * i), z);
  }
  for (int k = 0; k < 3; ++k) {
    for (int sign = -1; sign <= 1; sign += 2) {
      d.push_back(Vector3d::Unit(k) * sign);
      d.push_back((Vector3d::Unit(k) * sign + 1e-7 * Vector3d(1, 1, 1)).normalized());
      d.push_back((Vector3d::Unit(k) * sign + 1e-3 * Vector3d(-1, 2, 1)).normalized());
    }
  }
  return d;
}

TEST(YieldLaw, PlatePushedDownFeelsAlphaPTimesDepth) {
  const YieldLaw law({2e5, 4e4, 5e4, 0.3}, 1e-3);
  const Eigen::Vector3d t = law.Traction({0, 0, -1}, {0, 0, -0.1}, 0.02);
  EXPECT_NEAR(t.z(), 2e5 * 0.02, 1e-9);
  EXPECT_NEAR(t.x(), 0, 1e-12);
}

TEST(YieldLaw, PlatePulledUpFeelsAlphaUpTimesDepth) {
  const YieldLaw law(kCoefficients, kVReg);
  const Vector3d t = law.Traction({0, 0, 1}, {0, 0, 0.1}, 0.03);
  EXPECT_NEAR(t.z(), -kCoefficients.alpha_up * 0.03, 1e-9);
  EXPECT_EQ(t.x(), 0);
  EXPECT_EQ(t.y(), 0);
}

TEST(YieldLaw, VerticalPlateDraggedFeelsTwiceAlphaDTimesDepth) {
  // F_d = alpha_d w z^2 is the integral over depth of 2 alpha_d d.
  const YieldLaw law(kCoefficients, kVReg);
  const Vector3d n = Vector3d(1, 2, 0).normalized();
  const Vector3d t = law.Traction(n, 0.07 * n, 0.04);
  EXPECT_NEAR((t + 2 * kCoefficients.alpha_d * 0.04 * n).norm(), 0, 1e-9);
}

TEST(YieldLaw, TiltedMotionMixesAlphaDAndAlphaV) {
  // u at 30 deg below the horizontal on a plate facing it: k = 2 alpha_d cos^2 + alpha_p sin^2.
  const YieldLaw law({2e5, 4e4, 5e4, 0}, kVReg);
  const double g = 30 * kPi / 180;
  const Vector3d u(std::cos(g), 0, -std::sin(g));
  const Vector3d t = law.Traction(u, 0.1 * u, 0.02);
  const double k = 2 * 4e4 * std::cos(g) * std::cos(g) + 2e5 * std::sin(g) * std::sin(g);
  EXPECT_NEAR((t + k * 0.02 * u).norm(), 0, 1e-9 * k);
  // Same direction upwards uses alpha_up instead of alpha_p.
  const Vector3d w(std::cos(g), 0, std::sin(g));
  const Vector3d tw = law.Traction(w, 0.1 * w, 0.02);
  const double kw = 2 * 4e4 * std::cos(g) * std::cos(g) + 5e4 * std::sin(g) * std::sin(g);
  EXPECT_NEAR((tw + kw * 0.02 * w).norm(), 0, 1e-9 * kw);
}

TEST(YieldLaw, ObliqueElementCarriesProjectedAreaAndFriction) {
  // Plate facing -z moving down at 45 deg: sigma = k d (n.u), plus friction opposing v_t.
  const double mu = 0.4;
  const YieldLaw law({2e5, 4e4, 5e4, mu}, kVReg);
  const Vector3d n(0, 0, -1);
  const Vector3d v = 0.5 * Vector3d(1, 0, -1).normalized();
  const double d = 0.01;
  const Vector3d t = law.Traction(n, v, d);
  const double k = 2 * 4e4 * 0.5 + 2e5 * 0.5;
  const double sigma = k * d * std::sqrt(0.5);
  // Friction opposes the sliding direction u_t of the unit velocity, smoothed over 0.01 rad.
  const Vector3d u = v.normalized();
  const Vector3d ut = u - n.dot(u) * n;
  const Vector3d expected = -sigma * n - mu * sigma * ut / std::sqrt(ut.squaredNorm() + 1e-4);
  EXPECT_NEAR((t - expected).norm(), 0, 1e-9 * sigma);
}

TEST(YieldLaw, LinearInDepth) {
  const YieldLaw law(kCoefficients, kVReg);
  const Vector3d n = Vector3d(0.3, -0.2, -0.9).normalized();
  const Vector3d v(0.02, 0.01, -0.05);
  const Vector3d t1 = law.Traction(n, v, 0.01);
  const Vector3d t3 = law.Traction(n, v, 0.03);
  ASSERT_GT(t1.norm(), 0);
  EXPECT_LT((t3 - 3 * t1).norm(), 1e-12 * t3.norm());
}

TEST(YieldLaw, TrailingElementFeelsNothing) {
  const YieldLaw law(kCoefficients, kVReg);
  for (const Vector3d& n : SphereDirections(200)) {
    for (const Vector3d& u : SphereDirections(200)) {
      if (n.dot(u) > 0) continue;
      EXPECT_EQ(law.Traction(n, 0.05 * u, 0.02), Vector3d::Zero())
          << n.transpose() << " | " << u.transpose();
    }
  }
}

// Section 13 of the physics reference: a resistive force never pushes along the motion.
TEST(YieldLaw, NeverPushesAlongTheMotion) {
  for (const double mu : {0.0, 0.3, 1.0}) {
    const YieldLaw law({2e5, 4e4, 5e4, mu}, kVReg);
    for (const Vector3d& n : SphereDirections(300)) {
      for (const Vector3d& u : SphereDirections(300)) {
        for (const double speed : {1e-6, 1e-3, 0.05, 2.0}) {
          const Vector3d v = speed * u;
          const Vector3d t = law.Traction(n, v, 0.02);
          ASSERT_TRUE(t.allFinite()) << n.transpose() << " | " << v.transpose();
          ASSERT_LE(t.dot(v), 1e-12 * t.norm() * speed)
              << "mu " << mu << " n " << n.transpose() << " v " << v.transpose();
          // Magnitude bounded by the largest stress per depth, times (1 + mu).
          ASSERT_LE(t.norm(), (1 + mu) * 2e5 * 0.02 * (1 + 1e-12));
        }
      }
    }
  }
}

TEST(YieldLaw, ZeroVelocityGivesExactlyZero) {
  const YieldLaw law(kCoefficients, kVReg);
  for (const Vector3d& n : SphereDirections(50)) {
    const Vector3d t = law.Traction(n, Vector3d::Zero(), 0.02);
    EXPECT_EQ(t, Vector3d::Zero());
    EXPECT_TRUE(t.allFinite());
  }
  // A speed whose square underflows to zero.
  const Vector3d t = law.Traction({0, 0, -1}, {0, 0, -1e-200}, 0.02);
  EXPECT_TRUE(t.allFinite());
  EXPECT_EQ(t, Vector3d::Zero());
}

TEST(YieldLaw, NearZeroSpeedIsFiniteAndSmall) {
  const YieldLaw law(kCoefficients, kVReg);
  const double d = 0.02;
  for (const double speed : {1e-12, 1e-150, 1e-160}) {
    for (const Vector3d& n : SphereDirections(100)) {
      for (const Vector3d& u : SphereDirections(100)) {
        const Vector3d t = law.Traction(n, speed * u, d);
        ASSERT_TRUE(t.allFinite()) << speed << " " << n.transpose() << " | " << u.transpose();
        // sigma <= alpha_max d tanh(speed / v_reg) <= alpha_max d speed / v_reg.
        ASSERT_LE(t.norm(), (1 + kCoefficients.friction) * 2e5 * d * speed / kVReg * (1 + 1e-9));
      }
    }
  }
}

TEST(YieldLaw, InvariantUnderRotationAboutVertical) {
  const YieldLaw law(kCoefficients, kVReg);
  for (const double yaw_deg : {17.0, 90.0, 200.0, -63.0}) {
    const Eigen::Matrix3d q = Eigen::AngleAxisd(yaw_deg * kPi / 180, Vector3d::UnitZ()).matrix();
    for (const Vector3d& n : SphereDirections(60)) {
      for (const Vector3d& u : SphereDirections(60)) {
        const Vector3d v = 0.04 * u + Vector3d(0, 0.001, 0);
        const Vector3d t = law.Traction(n, v, 0.02);
        const Vector3d tq = law.Traction(q * n, q * v, 0.02);
        ASSERT_LT((tq - q * t).norm(), 1e-9 * (1 + t.norm()));
      }
    }
  }
}

// Quasi-static: well above the regularization speed the traction depends on the direction of
// motion only. Without friction only the tanh onset regularizes the law.
TEST(YieldLaw, RateIndependentWithoutFriction) {
  const YieldLaw law({2e5, 4e4, 5e4, 0}, kVReg);
  for (const Vector3d& n : SphereDirections(150)) {
    for (const Vector3d& u : SphereDirections(150)) {
      if (!(n.dot(u) > 0)) continue;
      const Vector3d reference = law.Traction(n, 5.0 * u, 0.02);
      for (const double speed : {20 * kVReg, 0.05, 0.5}) {
        const Vector3d t = law.Traction(n, speed * u, 0.02);
        ASSERT_LE((t - reference).norm(), 1e-6 * reference.norm())
            << "speed " << speed << " n " << n.transpose() << " u " << u.transpose();
      }
    }
  }
}

// The same with friction, over the quasi-static range of the physics reference (1-50 cm/s at the
// plugin's default v_reg = 1 mm/s, i.e. 10 to 500 v_reg).
TEST(YieldLaw, RateIndependentWithFriction) {
  const YieldLaw law(kCoefficients, kVReg);
  double worst = 0;
  Vector3d worst_n, worst_u;
  for (const Vector3d& n : SphereDirections(150)) {
    for (const Vector3d& u : SphereDirections(150)) {
      if (!(n.dot(u) > 0)) continue;
      const Vector3d reference = law.Traction(n, 0.5 * u, 0.02);
      for (const double speed : {0.01, 0.05, 0.2}) {
        const Vector3d t = law.Traction(n, speed * u, 0.02);
        const double change = (t.norm() - reference.norm()) / reference.norm();
        if (std::abs(change) > worst) {
          worst = std::abs(change);
          worst_n = n;
          worst_u = u;
        }
      }
    }
  }
  EXPECT_LE(worst, 1e-6) << "largest relative change of |t| between 1 and 50 cm/s, at n = "
                         << worst_n.transpose() << ", u = " << worst_u.transpose();
}

// Well above the regularization speed in both the speed and its tangential part, friction too is
// rate-independent (the smoothing s(v_t) = |v_t| / sqrt(|v_t|^2 + v_reg^2) differs from 1 by
// about v_reg^2 / (2 |v_t|^2)).
TEST(YieldLaw, RateIndependentWhenTangentialSpeedFarAboveRegularization) {
  const YieldLaw law(kCoefficients, kVReg);
  const Vector3d n = Vector3d(0.2, -0.3, -0.9).normalized();
  const Vector3d u = Vector3d(0.7, 0.1, -0.7).normalized();
  ASSERT_GT(n.dot(u), 0);
  const Vector3d reference = law.Traction(n, 100.0 * u, 0.02);
  for (const double speed : {3.0, 10.0, 30.0}) {
    const Vector3d t = law.Traction(n, speed * u, 0.02);
    EXPECT_LE((t - reference).norm(), 1e-6 * reference.norm()) << speed;
  }
}

// Continuity in velocity: sweep v along lines through zero (tanh onset) and through v_t = 0
// (friction direction flips) and through n.v = 0 (leading/trailing switch); no jumps.
TEST(YieldLaw, ContinuousInVelocity) {
  const YieldLaw law(kCoefficients, kVReg);
  const double d = 0.02;
  const double scale = (1 + kCoefficients.friction) * 2e5 * d;  // bound on |t|
  const int steps = 4000;
  for (const Vector3d& n : SphereDirections(20)) {
    for (const Vector3d& u : SphereDirections(20)) {
      // Through zero: v = s u, s in [-10 v_reg, 10 v_reg]. |dt/ds| <= scale * 2 / v_reg.
      const double ds = 20 * kVReg / steps;
      Vector3d previous = law.Traction(n, -10 * kVReg * u, d);
      for (int i = 1; i <= steps; ++i) {
        const Vector3d t = law.Traction(n, (-10 * kVReg + i * ds) * u, d);
        ASSERT_LE((t - previous).norm(), 4 * scale * ds / kVReg)
            << "through zero, n " << n.transpose() << " u " << u.transpose() << " step " << i;
        previous = t;
      }
    }
  }
  // Through v_t = 0 and through n.v = 0 at 5 cm/s, for a plate facing down.
  const Vector3d n(0, 0, -1);
  const double dw = 4 * kVReg / steps;
  Vector3d previous = law.Traction(n, {-2 * kVReg, 0, -0.05}, d);
  for (int i = 1; i <= steps; ++i) {
    const Vector3d t = law.Traction(n, {-2 * kVReg + i * dw, 0, -0.05}, d);
    ASSERT_LE((t - previous).norm(), 2 * scale * dw / kVReg) << "through v_t = 0, step " << i;
    previous = t;
  }
  const double dg = 0.02 / steps;  // angle of v to the plate, rad
  previous = law.Traction(n, 0.05 * Vector3d(1, 0, 0.01), d);
  for (int i = 1; i <= steps; ++i) {
    const double g = 0.01 - i * dg;
    const Vector3d t = law.Traction(n, 0.05 * Vector3d(std::cos(g), 0, std::sin(g)), d);
    ASSERT_LE((t - previous).norm(), 2 * scale * dg) << "through n.v = 0, step " << i;
    previous = t;
  }
}

}  // namespace
}  // namespace terradyn
