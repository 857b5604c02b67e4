#include "apps/common/scene.h"

#include <cmath>
#include <sstream>

namespace terradyn::app {

std::string GranularScene(const SceneParts& parts) {
  std::ostringstream x;
  x.precision(10);
  x << "<mujoco model=\"generated\">\n" << parts.option << "\n";
  x << "<extension><plugin plugin=\"terradyn.granular\"><instance name=\"bed\">\n";
  bool has_surface = false;
  for (const auto& [key, value] : parts.config) {
    has_surface = has_surface || key == "surface";
    x << "  <config key=\"" << key << "\" value=\"" << value << "\"/>\n";
  }
  if (!has_surface) x << "  <config key=\"surface\" value=\"bed\"/>\n";
  x << "</instance></plugin></extension>\n";
  if (!parts.visual.empty()) x << "<visual>" << parts.visual << "</visual>\n";
  if (!parts.assets.empty()) x << "<asset>" << parts.assets << "</asset>\n";
  x << "<worldbody>\n  <light pos=\"0 0 1\" dir=\"0 0 -1\"/>\n"
    << "  <geom name=\"bed\" type=\"plane\" size=\"1 1 0.01\" rgba=\"" << parts.bed_rgba
    << "\" contype=\"0\" conaffinity=\"0\"/>\n"
    << parts.worldbody << "\n</worldbody>\n";
  if (!parts.actuators.empty()) x << "<actuator>" << parts.actuators << "</actuator>\n";
  x << "</mujoco>\n";
  return x.str();
}

std::string HalfCylinderMesh(const std::string& name, double radius, double length, int segments) {
  constexpr double kPi = 3.14159265358979323846;
  std::ostringstream v, f;
  v.precision(10);
  const double y0 = -length / 2, y1 = length / 2;
  // Vertices: arc points k = 0..segments at both ends (angle pi k / segments from +x over +z).
  for (int end = 0; end < 2; ++end) {
    const double y = end == 0 ? y0 : y1;
    for (int k = 0; k <= segments; ++k) {
      const double a = kPi * k / segments;
      v << radius * std::cos(a) << ' ' << y << ' ' << radius * std::sin(a) << "  ";
    }
  }
  const int n = segments + 1;  // vertices per end; index of arc point k at end e: e n + k
  // Curved face, outward.
  for (int k = 0; k < segments; ++k) {
    f << k << ' ' << n + k << ' ' << n + k + 1 << "  " << k << ' ' << n + k + 1 << ' ' << k + 1
      << "  ";
  }
  // Flat face (z = 0, normal -z): the rectangle between arc points 0 and `segments` at both ends.
  f << 0 << ' ' << segments << ' ' << n << "  " << segments << ' ' << n + segments << ' ' << n
    << "  ";
  // End caps: fans from arc point 0 (normal -y at y0, +y at y1).
  for (int k = 1; k < segments; ++k) {
    f << 0 << ' ' << k << ' ' << k + 1 << "  " << n << ' ' << n + k + 1 << ' ' << n + k << "  ";
  }
  return "<mesh name=\"" + name + "\" vertex=\"" + v.str() + "\" face=\"" + f.str() + "\"/>";
}

double HalfCylinderCentroidHeight(double radius) {
  constexpr double kPi = 3.14159265358979323846;
  return 4 * radius / (3 * kPi);
}

}  // namespace terradyn::app
