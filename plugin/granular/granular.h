// terradyn.granular: a MuJoCo passive-force plugin that applies granular (resistive) forces to
// the geoms a scene tags. See README.md beside this file for the config keys.
//
// The class is the thin MuJoCo layer: it validates the config, tags geoms, cuts them into surface
// elements once at init, and per step evaluates the physics core (plugin/core) on each tagged
// geom below the free surface and applies the summed force per body with mj_applyFT.

#ifndef TERRADYN_PLUGIN_GRANULAR_GRANULAR_H_
#define TERRADYN_PLUGIN_GRANULAR_GRANULAR_H_

#include <mujoco/mujoco.h>

#include <memory>
#include <string>
#include <vector>

#include "plugin/core/force_law.h"
#include "plugin/core/geom_force.h"
#include "plugin/core/surface_elements.h"

namespace terradyn {

inline constexpr char kGranularPluginName[] = "terradyn.granular";

// Defaults of the config keys (justified in plugin/granular/README.md and docs/).
inline constexpr double kDefaultElementSize = 0.005;         // m
inline constexpr double kDefaultRegularizationSpeed = 1e-3;  // m/s
// Refuse scenes that would cut more elements than this (memory and load time), total.
inline constexpr long long kMaxElements = 4000000;

class Granular {
 public:
  struct TaggedGeom {
    int geom;
    int body;
    std::vector<SurfaceElement> elements;
    Wrench wrench;  // output of the last Compute (force at the geom centre), for apps and drawing
  };

  // Validates the config and builds the instance. On bad input raises mju_error with one message
  // naming the instance, key, value and what is accepted (the model then fails to load).
  static std::unique_ptr<Granular> Create(const mjModel* m, mjData* d, int instance);

  // Adds the granular forces to d->qfrc_passive. Depends only on the state in d.
  void Compute(const mjModel* m, mjData* d);

  // Registers terradyn.granular with MuJoCo (called from the library constructor).
  static void RegisterPlugin();

  // The instance attached to d, or nullptr if `instance` is not a terradyn.granular instance.
  static const Granular* FromData(const mjModel* m, const mjData* d, int instance);

  const std::vector<TaggedGeom>& geoms() const { return geoms_; }
  double surface_height() const { return surface_height_; }
  const std::string& name() const { return name_; }
  const std::string& model() const { return model_; }
  // Sum of the last forces over all tagged geoms (N, world frame).
  Eigen::Vector3d NetForce() const;
  long long element_count() const;

 private:
  Granular() = default;

  std::string name_;
  std::string model_;
  std::unique_ptr<ForceLaw> law_;
  double surface_height_ = 0;
  std::vector<TaggedGeom> geoms_;  // grouped by body
  bool warned_nonfinite_ = false;
};

}  // namespace terradyn

#endif  // TERRADYN_PLUGIN_GRANULAR_GRANULAR_H_
