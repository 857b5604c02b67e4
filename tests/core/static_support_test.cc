#include "plugin/core/static_support.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>

namespace terradyn {
namespace {

using Eigen::Vector3d;

TEST(StaticSupport, ResetIsUnstrainedAtTheConfiguredSpeeds) {
  const StaticSupport s(1e-3, 1e-4);
  double state[StaticSupport::kStatePerBody] = {1, 2, 3, 4, 5};
  s.Reset(state);
  Vector3d w;
  double v_b;
  s.Read(state, &w, &v_b);
  EXPECT_EQ(w, Vector3d::Zero());
  EXPECT_EQ(v_b, 1e-3);
  EXPECT_EQ(state[4], 1e-4);
}

TEST(StaticSupport, StrainFollowsTheMotionAndYieldsAtItsLimit) {
  const StaticSupport s(1e-3, 1e-4);
  double state[StaticSupport::kStatePerBody];
  s.Reset(state);
  // No adaptation (mass <= 0): 20 um down per step.
  s.Advance(state, Vector3d(0, 0, -0.02), 0, 0, 1e-3, true);
  EXPECT_NEAR(state[2], -2e-5, 1e-18);
  Vector3d w;
  double v_b;
  s.Read(state, &w, &v_b);
  EXPECT_NEAR(w.z(), -2e-5 * StaticSupport::kFullStrain * 1e-3 / 1e-4, 1e-15);
  for (int i = 0; i < 20; ++i) s.Advance(state, Vector3d(0, 0, -0.02), 0, 0, 1e-3, true);
  EXPECT_NEAR(Vector3d(state[0], state[1], state[2]).norm(), 1e-4, 1e-15) << "plastic cap";
  s.Read(state, &w, &v_b);
  EXPECT_NEAR(std::tanh(w.norm() / v_b), 1, 3e-5) << "full strain mobilises the yield force";
  // Turning the motion re-strains towards the new direction.
  for (int i = 0; i < 50; ++i) s.Advance(state, Vector3d(0.02, 0, 0), 0, 0, 1e-3, true);
  EXPECT_GT(state[0], 0.99e-4);
  EXPECT_NEAR(state[2], 0, 2e-6);
}

TEST(StaticSupport, ReleasedWhenOutOfTheGrainsOrNonFinite) {
  const StaticSupport s(1e-3, 1e-4);
  double state[StaticSupport::kStatePerBody];
  s.Reset(state);
  s.Advance(state, Vector3d(0, 0, -0.02), 1, 1, 1e-3, true);
  ASSERT_NE(state[2], 0);
  s.Advance(state, Vector3d(0, 0, -0.02), 1, 1, 1e-3, false);
  EXPECT_EQ(state[2], 0);
  s.Advance(state, Vector3d(0, 0, -0.02), 1, 1, 1e-3, true);
  s.Advance(state, Vector3d(0, 0, NAN), 1, 1, 1e-3, true);
  EXPECT_EQ(state[2], 0);
  EXPECT_EQ(state[3], 1e-3);
}

TEST(StaticSupport, StiffnessAdaptsToTheStepAndHoldsItsPeak) {
  const StaticSupport s(1e-3, 1e-4);
  double state[StaticSupport::kStatePerBody];
  s.Reset(state);
  const double force = 50, mass = 0.1, dt = 1e-3;
  s.Advance(state, Vector3d::Zero(), force, mass, dt, true);
  // Onset damping force / v_b times dt / m at most 1; strain stiffness K F / s_max: omega dt <= 1.
  EXPECT_NEAR(state[3], force * dt / mass, 1e-15);
  EXPECT_NEAR(state[4], StaticSupport::kFullStrain * force * dt * dt / mass, 1e-15);
  EXPECT_LE((force / state[3]) * dt / mass, 1 + 1e-12);
  EXPECT_LE(std::sqrt(StaticSupport::kFullStrain * force / state[4] / mass) * dt, 1 + 1e-12);
  // The force vanishes (bouncing up): the adapted values decay over kHoldTime, not at once.
  const double peak = state[3];
  s.Advance(state, Vector3d::Zero(), 0, mass, dt, true);
  EXPECT_NEAR(state[3], peak * (1 - dt / StaticSupport::kHoldTime), 1e-15);
  for (int i = 0; i < 5000; ++i) s.Advance(state, Vector3d::Zero(), 0, mass, dt, true);
  EXPECT_EQ(state[3], 1e-3) << "back to the configured speed";
  EXPECT_EQ(state[4], 1e-4);
  // A small time step needs no adaptation.
  s.Reset(state);
  s.Advance(state, Vector3d::Zero(), 1, 1, 1e-5, true);
  EXPECT_EQ(state[3], 1e-3);
  EXPECT_EQ(state[4], 1e-4);
}

// A body turning steadily about a point off its centre of mass (a leg on its hip): once the
// strain saturates, every point's strain velocity is parallel to that point's own velocity, so
// the force laws see each element's true direction of motion.
TEST(StaticSupport, SaturatedStrainFollowsEveryPointOfATurningBody) {
  const StaticSupport s(1e-3, 1e-4);
  double state[StaticSupport::kStatePerBody];
  s.Reset(state);
  const Vector3d omega(0, 5, 0);           // rad/s, about y
  const Vector3d hip_to_com(0, 0, -0.03);  // the centre of mass 3 cm below the hip
  const Vector3d v_com = omega.cross(hip_to_com);
  const double reach = 0.05;
  for (int i = 0; i < 200; ++i) s.Advance(state, v_com, 0, 0, 1e-3, true, omega, reach);
  Vector3d w, w_angular;
  double v_b;
  s.Read(state, &w, &v_b, &w_angular);
  for (const Vector3d& r : {Vector3d(0, 0, -0.02), Vector3d(0.04, 0, 0.01), Vector3d(0.01, 0, 0.02),
                            Vector3d(-0.03, 0.01, -0.035)}) {
    const Vector3d v = v_com + omega.cross(r), strain = w + w_angular.cross(r);
    EXPECT_LT(v.cross(strain).norm(), 1e-9 * v.norm() * strain.norm()) << r.transpose();
    EXPECT_GT(v.dot(strain), 0) << r.transpose();
  }
  // The strain is capped over the body: |s| + R |q| = s_max.
  EXPECT_NEAR(Vector3d(state[0], state[1], state[2]).norm() +
                  reach * Vector3d(state[5], state[6], state[7]).norm(),
              1e-4, 1e-15);
}

}  // namespace
}  // namespace terradyn
