// Drawing for terradyn.granular (the plugin's mjpPlugin.visualize callback, called by
// mjv_updateScene): what the plugin computes, added to the scene as decor geoms.
//
//   draw_forces    per-element force arrows: length proportional to the element's stress, colour
//                  by stress (pale yellow 0 -> orange -> red -> purple at draw_stress_max); each
//                  arrow points along the force the grains exert and ends on its element
//   draw_elements  a small marker on every submerged element (centre below the surface)
//   draw_surface   the free surface: a translucent patch around the tagged geoms
//
// The arrows show the element forces of the last compute, which writes them to a per-element
// buffer that init allocates only when draw_forces is true (compute stays allocation-free and
// otherwise a pure function of the state). After mj_step or mj_forward they belong to the state
// whose geom poses are drawn (with RK4: to its last stage). The geoms are marked objtype
// mjOBJ_PLUGIN, objid = the instance, and category mjCAT_DECOR. mjv_updateScene calls plugins
// before it adds the model's geoms, so the drawing leaves room in the scene for the model's geoms,
// sites and tendons plus 100; what does not fit is counted (Granular::dropped_geoms) and
// reported once per mjData with mju_warning. The scene's maxgeom is never exceeded.

#ifndef TERRADYN_PLUGIN_GRANULAR_VISUALIZE_H_
#define TERRADYN_PLUGIN_GRANULAR_VISUALIZE_H_

#include <vector>

#include "plugin/granular/config.h"

namespace terradyn {

// Defaults of the drawing keys (plugin/granular/README.md).
inline constexpr double kDefaultDrawStressMax = 5e4;     // N/m^2: 10 cm deep in packed poppy seeds
inline constexpr double kDefaultDrawArrowLength = 0.03;  // m, at draw_stress_max
// Upper bounds (README, "Config keys"): the stress under kMaxStressPerDepth 10 m deep; an arrow
// as long as the largest element.
inline constexpr double kMaxDrawStress = 1e11;     // N/m^2
inline constexpr double kMaxDrawArrowLength = 10;  // m

struct DrawConfig {
  bool forces = true;
  bool elements = false;
  bool surface = true;
  double stress_max = kDefaultDrawStressMax;      // N/m^2, top of the colour ramp
  double arrow_length = kDefaultDrawArrowLength;  // m, arrow length at stress_max
};

// The drawing keys: draw_forces, draw_elements, draw_surface, draw_stress_max, draw_arrow_length.
const std::vector<const char*>& DrawKeys();

// Reads the drawing keys (true/false switches, positive scales); on failure records the error in
// *r and returns false.
bool ReadDrawConfig(ConfigReader* r, DrawConfig* out);

// Colour of a stress on the ramp (rgb in [0, 1]); `fraction` = stress / draw_stress_max, clamped.
void StressColor(double fraction, float rgb[3]);

}  // namespace terradyn

#endif  // TERRADYN_PLUGIN_GRANULAR_VISUALIZE_H_
