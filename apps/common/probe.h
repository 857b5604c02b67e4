// One geom on a free body at a given pose and velocity, in a generated scene with the surface at
// z = 0, evaluated by the plugin through MuJoCo (mj_forward): the building block of
// terradyn_force and terradyn_convergence.

#ifndef TERRADYN_APPS_COMMON_PROBE_H_
#define TERRADYN_APPS_COMMON_PROBE_H_

#include <Eigen/Core>
#include <string>

#include "apps/common/scene.h"

namespace terradyn::app {

struct Probe {
  std::string shape = "box";  // MJCF geom type (box, sphere, capsule, cylinder, ellipsoid)
  std::string size;           // MJCF size attribute, m
  Eigen::Vector3d pos = Eigen::Vector3d::Zero();     // geom centre, world, m
  Eigen::Vector3d euler = Eigen::Vector3d::Zero();   // xyz Euler angles, degrees
  Eigen::Vector3d vel = Eigen::Vector3d::Zero();     // linear velocity, world, m/s
  Eigen::Vector3d angvel = Eigen::Vector3d::Zero();  // angular velocity, world, rad/s
  Config config;                                     // plugin keys (surface: the bed plane)
};

struct ProbeResult {
  Eigen::Vector3d force = Eigen::Vector3d::Zero();   // N, world
  Eigen::Vector3d torque = Eigen::Vector3d::Zero();  // N m, about the geom centre
  long long elements = 0;
  int active_elements = 0;
  std::string model;
};

// Die()s with the plugin's message on bad input.
ProbeResult EvaluateProbe(const Probe& probe);

}  // namespace terradyn::app

#endif  // TERRADYN_APPS_COMMON_PROBE_H_
