// MJCF text for generated intruder scenes: a visual bed plane at z = 0 marking the surface, one
// terradyn.granular instance "bed", and whatever bodies, assets and actuators the app adds.

#ifndef TERRADYN_APPS_COMMON_SCENE_H_
#define TERRADYN_APPS_COMMON_SCENE_H_

#include <string>
#include <utility>
#include <vector>

namespace terradyn::app {

using Config = std::vector<std::pair<std::string, std::string>>;

struct SceneParts {
  Config config;  // plugin config keys; "surface" defaults to the bed plane
  std::string option = "<option timestep=\"0.001\" integrator=\"implicitfast\"/>";
  // The bed plane's colour (alpha 0: not drawn, e.g. for a cut-away view of the grains).
  std::string bed_rgba = "0.62 0.56 0.45 1";
  std::string visual;     // inside <visual> (camera angles, offscreen size for rendering)
  std::string assets;     // inside <asset>
  std::string worldbody;  // inside <worldbody>, after the bed plane
  std::string actuators;  // inside <actuator>
};

std::string GranularScene(const SceneParts& parts);

// A half-cylinder mesh asset named `name`: flat face down (z = 0 plane through the axis), curved
// face up, axis along y, `segments` strips on the curved face. MuJoCo recentres it on its centre of
// mass, which lies 4 r / (3 pi) above the flat face.
std::string HalfCylinderMesh(const std::string& name, double radius, double length, int segments);

// Distance from a half-cylinder's flat face to its centroid.
double HalfCylinderCentroidHeight(double radius);

}  // namespace terradyn::app

#endif  // TERRADYN_APPS_COMMON_SCENE_H_
