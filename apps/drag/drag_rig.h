// The drag rig (seed paper Figs. 1D and 5A): an intruder on a horizontal slide joint, driven along
// +x at constant speed by a velocity servo, at a set depth in the bed; the granular force on it is
// read from the plugin every step. Intruders: a vertical plate spanning the surface to depth z
// (F_d = alpha_d w z^2) and wedge heads (apps/common/wedge.h).

#ifndef TERRADYN_APPS_DRAG_DRAG_RIG_H_
#define TERRADYN_APPS_DRAG_DRAG_RIG_H_

#include <mujoco/mujoco.h>

#include <functional>
#include <string>
#include <vector>

#include "apps/common/scene.h"
#include "apps/common/wedge.h"

namespace terradyn::drag {

struct Intruder {
  std::string shape = "plate";  // plate, wedge
  // Plate: Gravish, Umbanhowar & Goldman, PRL 105:128301 (2010) (physics reference, section 10):
  // 3.81 cm wide, 6.98 cm deep. Thickness 3 mm [assumed: thin; its edges carry no force].
  double width = 0.0381, depth = 0.0698, thickness = 0.003;
  // Wedge: its lower face this deep (m) [assumed: buried about two wedge heights].
  app::Wedge wedge;
  double wedge_depth = 0.08;
};

struct DragSettings {
  std::string model = "yield";
  std::string medium = "poppy_seeds";
  std::string phi;        // empty for media without phi
  double speed = 0.01;    // m/s [assumed: slow, quasi-static (seed: v < 0.5 m/s)]
  double distance = 0.1;  // m of travel
  double skip = 0.01;     // m of travel before the means start (servo start-up)
  double sample = 0.001;  // m of travel between trace samples
  app::Config extra;      // further plugin keys (e.g. from --config)
};

// Empty if valid, else what is wrong.
std::string CheckIntruder(const Intruder& in);

// The scene: bed plane at z = 0, plugin instance "bed", body "intruder" with slide joint "x"
// (along +x) and the velocity servo as actuator 0.
std::string DragScene(const Intruder& in, const DragSettings& s);

struct TracePoint {
  double time, displacement;  // s, m
  double fx, fz;              // N, granular force on the intruder (world x and z)
};

struct DragResult {
  std::vector<TracePoint> trace;
  double mean_drag = 0;  // N, mean of -F_x after `skip`
  double mean_lift = 0;  // N, mean of F_z after `skip`
  double drag_std = 0;   // N, standard deviation of -F_x after `skip`
  bool finite = true;
};

// Drags the intruder of a compiled DragScene. `after_step` (may be empty) runs after every step
// (rendering).
DragResult Drag(const mjModel* m, const DragSettings& s,
                const std::function<void(const mjModel*, mjData*)>& after_step = {});

}  // namespace terradyn::drag

#endif  // TERRADYN_APPS_DRAG_DRAG_RIG_H_
