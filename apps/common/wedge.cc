#include "apps/common/wedge.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <sstream>
#include <vector>

namespace terradyn::app {
namespace {

constexpr double kPi = 3.14159265358979323846;

// The triangle's corners (x, z) relative to the lower leading edge: lower leading, lower
// trailing, top.
void Corners(const Wedge& w, double x[3], double z[3]) {
  const double top_x = w.height / std::tan(w.alpha_deg * kPi / 180);
  x[0] = 0, z[0] = 0;
  x[1] = std::min(0.0, top_x) - w.tail, z[1] = 0;
  x[2] = top_x, z[2] = w.height;
}

}  // namespace

std::string CheckWedge(const Wedge& w) {
  if (!(w.alpha_deg >= 5 && w.alpha_deg <= 175)) return "alpha must lie in [5, 175] deg";
  if (!(w.height > 0) || !(w.width > 0) || !(w.tail > 0)) return "sizes must be > 0";
  return "";
}

Eigen::Vector3d WedgeCentroid(const Wedge& w) {
  double x[3], z[3];
  Corners(w, x, z);
  return {(x[0] + x[1] + x[2]) / 3, 0, (z[0] + z[1] + z[2]) / 3};
}

std::string WedgeMesh(const std::string& name, const Wedge& w) {
  double x[3], z[3];
  Corners(w, x, z);
  const Eigen::Vector3d c = WedgeCentroid(w);
  std::vector<Eigen::Vector3d> v;
  for (double side : {-1.0, 1.0}) {
    for (int k = 0; k < 3; ++k) v.push_back(Eigen::Vector3d(x[k], side * w.width / 2, z[k]) - c);
  }
  // Two end caps and three rectangles (two triangles each); each wound so that its normal points
  // away from the centroid (the prism is convex).
  const int faces[8][3] = {{0, 1, 2}, {3, 5, 4}, {0, 3, 4}, {0, 4, 1},
                           {1, 4, 5}, {1, 5, 2}, {2, 5, 3}, {2, 3, 0}};
  std::ostringstream out;
  out.precision(12);
  out << "<mesh name=\"" << name << "\" vertex=\"";
  for (const Eigen::Vector3d& p : v) out << p.x() << ' ' << p.y() << ' ' << p.z() << "  ";
  out << "\" face=\"";
  for (const auto& f : faces) {
    const Eigen::Vector3d n = (v[f[1]] - v[f[0]]).cross(v[f[2]] - v[f[0]]);
    const Eigen::Vector3d mid = (v[f[0]] + v[f[1]] + v[f[2]]) / 3;  // centroid is the origin
    if (n.dot(mid) >= 0) {
      out << f[0] << ' ' << f[1] << ' ' << f[2] << "  ";
    } else {
      out << f[0] << ' ' << f[2] << ' ' << f[1] << "  ";
    }
  }
  out << "\"/>";
  return out.str();
}

}  // namespace terradyn::app
