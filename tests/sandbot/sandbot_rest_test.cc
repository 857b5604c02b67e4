// SandBot standing still (issue #5, "rest"): hips held at 0 so the six c-legs hang, on poppy seeds
// at phi 0.60 (scenes/sandbot.xml, 1 ms). The quasi-static balance is computed from the plugin's
// own force: the level robot moving down at 1 cm/s (10 v_reg: the rate-independent law), the net
// vertical granular force against the depth of its lowest leg point; it equals the weight
// (2.3 kg g) at 22.1 mm (chassis centre 49.7 mm above the surface). Measured against it:
//  - released at rest with the lowest leg point on the surface, with static support: the robot
//    sinks to where the work of gravity equals the work against the resistance (W z = integral of
//    F dz: 41.5 mm, 1.9 times the balance depth; a plastic medium does not spring back, as for the
//    plates of tests/plugin/rest_test.cc) and stays there: within 5% of that depth, no creep;
//  - lowered slowly to the balance depth (a weld to a mocap body), held 0.3 s and released, with
//    static support: it settles 26.4 mm deep (lowest point; 20% past the balance), because the
//    level robot at the balance depth is not in equilibrium: the rearward-bulging c-legs feel a
//    forward force of 2.2 N and a nose-down moment of 0.08 N m (about the chassis centre, gravity
//    included), which the weld held; released, it pitches nose-down by 1.3 degrees and the front
//    legs sink. No creep. The test holds the depth between 1 and 1.3 times the balance depth.
// Without static support the robot does not come to rest: after the drop it keeps sinking to
// 53 mm while it chatters in roll (0.37 rad/s, sign flipping every step) and at the hips, and
// every leg, moving at centimetres per second, feels the full yield force; it ends sliding forward
// at 4.2 mm/s, its vertical creep under 1e-5 mm/s from 5 s on (the chassis centre moves smoothly).
// The joint-speed check below (kJitterLimit) fails there. The chatter is the damping bound at rest
// (plugin README, "Time step": dt < 2 m v_reg / F_y), far exceeded by a buried leg on its hinge.

#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>

#include "apps/sandbot/sandbot_walk.h"

namespace terradyn::sandbot {
namespace {

constexpr double kGravity = 9.81;
constexpr double kCreepLimit = 1e-4;  // m/s: the bound, over the last 10 s
// Largest joint speed at rest (m/s or rad/s); without static support the robot chatters in roll at
// 0.37 rad/s, sign flipping every step.
constexpr double kJitterLimit = 0.01;

// The scene with a mocap body welded to the chassis (off unless `weld`), static support as given.
mjModel* Compile(bool static_support, bool weld, Robot* robot) {
  SceneSource scene = DefaultScene();
  if (weld) {
    scene.xml.replace(scene.xml.find("</worldbody>"), 12,
                      "<body name=\"hold\" mocap=\"true\" pos=\"0 0 0.08\"/></worldbody>"
                      "<equality><weld body1=\"hold\" body2=\"sandbot\"/></equality>");
  }
  std::string error;
  mjModel* m = CompileScene(scene, {{"static_support", static_support ? "true" : "false"}}, &error);
  EXPECT_NE(m, nullptr) << error;
  if (m) {
    EXPECT_TRUE(FindRobot(m, robot, &error)) << error;
  }
  return m;
}

struct Balance {
  double static_depth = NAN;  // lowest leg point's depth where the force equals the weight
  double drop_depth = NAN;    // where the work of the weight equals the work of the force
};

// The level robot (hips at 0) moving down at 1 cm/s, its lowest leg point at depths 0..70 mm.
Balance ComputeBalance() {
  Robot robot;
  mjModel* m = Compile(false, false, &robot);
  if (!m) return {};
  mjData* d = mj_makeData(m);
  mj_kinematics(m, d);
  const double above_lowest = d->qpos[robot.root_qpos + 2] - LowestLegPoint(m, d, robot.chassis);
  const double weight = mj_getTotalmass(m) * kGravity, step = 1e-4;
  Balance b;
  double work = 0, previous = 0;
  for (int i = 0; i <= 700; ++i) {
    const double depth = i * step;
    mj_resetData(m, d);
    d->qpos[robot.root_qpos + 2] = above_lowest - depth;  // the surface is z = 0
    d->qvel[robot.root_dof + 2] = -0.01;
    mj_forward(m, d);
    // A free joint's translational generalised force is the net world force on the robot.
    const double force = d->qfrc_passive[robot.root_dof + 2];
    if (i > 0) work += 0.5 * (force + previous) * step;
    if (std::isnan(b.static_depth) && force >= weight) {
      b.static_depth = depth - step * (force - weight) / (force - previous);
    }
    if (std::isnan(b.drop_depth) && i > 0 && work >= weight * depth) b.drop_depth = depth;
    previous = force;
  }
  mj_deleteData(d);
  mj_deleteModel(m);
  return b;
}

struct Rest {
  double depth = NAN;               // lowest leg point below the surface at the end
  double height = NAN;              // chassis centre above the surface at the end
  double creep = NAN, drift = NAN;  // m/s: vertical and horizontal, over the last 10 s
  double jitter = 0;  // largest |qvel| (m/s, rad/s: free joint and hips) over the last second
};

// Hips held at 0; the robot starts with its lowest leg point on the surface. With `lower_to` > 0
// a weld lowers it at 1 cm/s until its lowest point is that deep, holds it 0.3 s and releases it;
// otherwise it is released at once. Then 10 s are measured after 1 s of settling.
Rest Stand(bool static_support, double lower_to) {
  Robot robot;
  const bool weld = lower_to > 0;
  mjModel* m = Compile(static_support, weld, &robot);
  if (!m) return {};
  mjData* d = mj_makeData(m);
  mj_kinematics(m, d);
  const double shift = -LowestLegPoint(m, d, robot.chassis);
  d->qpos[robot.root_qpos + 2] += shift;
  if (weld) d->mocap_pos[2] += shift;
  const double z0 = d->qpos[robot.root_qpos + 2], speed = 0.01;
  const double t_lowered = weld ? lower_to / speed : 0, t_release = weld ? t_lowered + 0.3 : 0;
  const double t_measure = t_release + 1, t_end = t_measure + 10;
  const mjtNum* root = d->qpos + robot.root_qpos;
  double z_start = 0, x_start = 0;
  bool measuring = false;
  Rest r;
  while (d->time < t_end) {
    if (weld) {
      d->mocap_pos[2] = z0 - speed * std::min(d->time, t_lowered);
      d->eq_active[0] = d->time < t_release;
    }
    for (int i = 0; i < 6; ++i) d->ctrl[robot.actuator[i]] = 0;
    mj_step(m, d);
    if (d->time > t_end - 1) {
      for (int k = 0; k < m->nv; ++k) r.jitter = std::max(r.jitter, std::abs(d->qvel[k]));
    }
    if (!measuring && d->time >= t_measure) {
      measuring = true;
      z_start = root[2], x_start = root[0];
    }
  }
  r.depth = -LowestLegPoint(m, d, robot.chassis);
  r.height = root[2];
  r.creep = (root[2] - z_start) / 10;
  r.drift = (root[0] - x_start) / 10;
  std::printf(
      "static support %s, %s: chassis centre %.2f mm above the surface, lowest leg point "
      "%.2f mm deep; creep %.2e mm/s, drift %.2e mm/s, largest joint speed %.2e\n",
      static_support ? "on" : "off", weld ? "lowered slowly" : "released on the surface",
      1e3 * r.height, 1e3 * r.depth, 1e3 * r.creep, 1e3 * r.drift, r.jitter);
  mj_deleteData(d);
  mj_deleteModel(m);
  return r;
}

TEST(SandbotRest, QuasiStaticBalanceAndDropDepths) {
  const Balance b = ComputeBalance();
  std::printf("balance: lowest leg point %.2f mm deep (force = weight), drop %.2f mm (work)\n",
              1e3 * b.static_depth, 1e3 * b.drop_depth);
  // The curve is monotonic and nearly linear in depth, so the drop goes about twice as deep.
  EXPECT_NEAR(b.static_depth, 0.0221, 0.001);
  EXPECT_NEAR(b.drop_depth, 0.0415, 0.001);
}

TEST(SandbotRest, ReleasedOnTheSurfaceWithStaticSupportRestsAtTheDropDepth) {
  const Balance b = ComputeBalance();
  const Rest r = Stand(true, 0);
  // Level-pose depth of the lowest leg point (the settled robot pitches by about a degree).
  Robot robot;
  mjModel* m = Compile(true, false, &robot);
  ASSERT_NE(m, nullptr);
  mjData* d = mj_makeData(m);
  mj_kinematics(m, d);
  const double above_lowest = d->qpos[robot.root_qpos + 2] - LowestLegPoint(m, d, robot.chassis);
  mj_deleteData(d);
  mj_deleteModel(m);
  const double level_depth = above_lowest - r.height;
  EXPECT_NEAR(level_depth, b.drop_depth, 0.05 * b.drop_depth);
  EXPECT_GT(level_depth, 1.5 * b.static_depth) << "a drop does not stop at the static balance";
  EXPECT_LT(std::abs(r.creep), kCreepLimit);
  EXPECT_LT(std::abs(r.drift), kCreepLimit);
  EXPECT_LT(r.jitter, kJitterLimit) << "at rest, not chattering";
}

TEST(SandbotRest, LoweredSlowlyWithStaticSupportStaysWithoutCreep) {
  const Balance b = ComputeBalance();
  const Rest r = Stand(true, b.static_depth);
  EXPECT_LT(std::abs(r.creep), kCreepLimit);
  EXPECT_LT(std::abs(r.drift), kCreepLimit);
  EXPECT_LT(r.jitter, kJitterLimit) << "at rest, not chattering";
  // Known miss: it settles deeper than the balance (26.4 against 22.1 mm); held here to 30%.
  EXPECT_GT(r.depth, b.static_depth);
  EXPECT_LT(r.depth, 1.3 * b.static_depth);
}

}  // namespace
}  // namespace terradyn::sandbot
