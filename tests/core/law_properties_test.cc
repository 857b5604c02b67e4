// Property tests of every force law (yield; rft and rft3d, each with and without the dynamic
// term), on single elements and on whole geoms of every shape: continuity in the normal and the
// direction of motion except across the documented switches, mirror symmetry in a vertical plane,
// invariance under rotation about the vertical, invariance under the turns that map a body onto
// itself, and independence from rounding. Seeded random directions, 2e4 per property and law.

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "plugin/core/geom_force.h"
#include "plugin/core/medium.h"
#include "plugin/core/rft3d_law.h"
#include "plugin/core/rft_law.h"
#include "plugin/core/surface_elements.h"
#include "plugin/core/yield_law.h"
#include "tests/core/law_checks.h"

namespace terradyn {
namespace {

using Eigen::Matrix3d;
using Eigen::Vector3d;

constexpr double kPi = 3.14159265358979323846;
constexpr double kVReg = 1e-3;  // m/s, the plugin's default regularization speed
constexpr double kDepth = 0.05;
constexpr int kSamples = 20000;

enum class Kind { kYield, kRft, kRft3d };

struct Law {
  std::string name;
  Kind kind;
  std::unique_ptr<ForceLaw> law;
  double alpha_p, density, lambda;
  // The stress scale of an element moving at `speed`: alpha_p d plus the dynamic term's.
  double Scale(double speed) const { return alpha_p * kDepth + lambda * density * speed * speed; }
};

// The five laws on one medium (glass beads: the yield law's friction and rft3d's cone both act).
const std::vector<Law>& Laws() {
  static const std::vector<Law> laws = [] {
    const MediumPreset& p = *FindMediumPreset("glass_beads_3mm");
    const YieldCoefficients y = YieldCoefficientsAt(p, 0);
    const RftCoefficients c = RftCoefficientsAt(p, 0);
    const DynamicTerm dynamic = {1.1, p.bulk_density};
    std::vector<Law> out;
    out.push_back({"yield", Kind::kYield, std::make_unique<YieldLaw>(y, kVReg), y.alpha_p, 0, 0});
    for (const double lambda : {0.0, 1.1}) {
      const DynamicTerm d = lambda > 0 ? dynamic : DynamicTerm{};
      const std::string suffix = lambda > 0 ? " + dynamic" : "";
      out.push_back({"rft" + suffix, Kind::kRft, std::make_unique<RftLaw>(c, kVReg, d), y.alpha_p,
                     p.bulk_density, lambda});
      out.push_back(
          {"rft3d" + suffix, Kind::kRft3d,
           std::make_unique<Rft3dLaw>(y.alpha_p / kRft3dPlateFactor, y.friction, kVReg, d),
           y.alpha_p, p.bulk_density, lambda});
    }
    return out;
  }();
  return laws;
}

Vector3d RandomUnit(std::mt19937& rng) {
  std::normal_distribution<double> gauss;
  return Vector3d(gauss(rng), gauss(rng), gauss(rng)).normalized();
}

// Log-uniform speeds from below the onset (0.2 mm/s) to the dynamic term's range (3 m/s).
double RandomSpeed(std::mt19937& rng) {
  std::uniform_real_distribution<double> uniform(std::log(2e-4), std::log(3.0));
  return std::exp(uniform(rng));
}

// The documented switches of the element laws: the leading-edge rule at n . u = 0 (all laws but
// yield switch their whole stress there), rft3d's surface angle beta jumping by pi where n_z
// changes sign (plugin README, "Vertical faces"), and rft's plane of Treers' split, undefined for
// a horizontal face (README, "Horizontal faces"). Pairs within `margin` of one are left out where
// a property needs continuity.
bool NearSwitch(const Law& law, const Vector3d& n, const Vector3d& u, double margin) {
  if (n.dot(u) < margin) return true;
  if (law.kind == Kind::kRft3d && std::abs(n.z()) < margin) return true;
  if (law.kind == Kind::kRft && std::hypot(n.x(), n.y()) < margin) return true;
  return false;
}

Vector3d TractionOf(const Law& law, const Vector3d& n, const Vector3d& u, double speed) {
  return law.law->Traction(n, speed * u, kDepth);
}

std::string ToString(const Vector3d& v) {
  char text[96];
  std::snprintf(text, sizeof(text), "(%.3g, %.3g, %.3g)", v.x(), v.y(), v.z());
  return text;
}

Matrix3d Yaw(double angle) {
  return Eigen::AngleAxisd(angle, Vector3d::UnitZ()).toRotationMatrix();
}

// Reflection in the vertical plane with horizontal unit normal (cos a, sin a, 0).
Matrix3d VerticalMirror(double a) {
  const Vector3d m(std::cos(a), std::sin(a), 0);
  return Matrix3d::Identity() - 2 * m * m.transpose();
}

// ------------------------------------------------------------------------------------------------
// Single elements.

// The largest of measure(n, u, speed) over kSamples seeded random leading pairs that are at
// least `margin` away from the documented switches.
template <typename Measure>
double Worst(const Law& law, unsigned seed, double margin, Measure measure) {
  std::mt19937 rng(seed);
  double worst = 0;
  for (int checked = 0; checked < kSamples;) {
    const Vector3d n = RandomUnit(rng), u = RandomUnit(rng);
    if (NearSwitch(law, n, u, margin)) continue;
    ++checked;
    worst = std::max(worst, measure(n, u, RandomSpeed(rng), rng));
  }
  return worst;
}

// Continuity: turning the normal and the direction of motion by 1e-8 rad moves the traction by at
// most 1e-4 of its scale (a Lipschitz constant of 1e4, against O(1) jumps at the switches), away
// from the documented switches. The switches themselves are pinned below.
TEST(ElementProperties, ContinuousAwayFromTheDocumentedSwitches) {
  for (const Law& law : Laws()) {
    const double worst = Worst(
        law, 1, 1e-4, [&](const Vector3d& n, const Vector3d& u, double speed, std::mt19937& rng) {
          const Vector3d n2 = (n + 1e-8 * RandomUnit(rng)).normalized();
          const Vector3d u2 = (u + 1e-8 * RandomUnit(rng)).normalized();
          const Vector3d dt = TractionOf(law, n2, u2, speed) - TractionOf(law, n, u, speed);
          return dt.norm() / (law.Scale(speed) * 1e-8);
        });
    std::printf("%-16s largest |dt| / (scale x turn): %.3g\n", law.name.c_str(), worst);
    EXPECT_LT(worst, 1e4) << law.name;
  }
}

// The switches are real: the leading-edge rule switches rft's and rft3d's stress on whole (the
// yield law fades it with n . u); rft3d's vertical face differs by about 19% between n_z = +-1e-5;
// rft's horizontal face moving obliquely differs with the azimuth of a 1e-5 tilt.
TEST(ElementProperties, TheDocumentedSwitchesAreJumps) {
  const Vector3d n = Vector3d(1, 0, -1).normalized(), along = Vector3d(1, 0, 1).normalized();
  const Vector3d grazing = (along + 1e-9 * n).normalized();  // n . u = 1e-9
  for (const Law& law : Laws()) {
    const double on = TractionOf(law, n, grazing, 0.1).norm() / law.Scale(0.1);
    if (law.kind == Kind::kYield) {
      EXPECT_LT(on, 1e-6) << law.name;
    } else {
      EXPECT_GT(on, 1e-2) << law.name;
    }
    if (law.kind == Kind::kRft3d) {
      const Vector3d up = Vector3d(1, 0, 1e-5).normalized(),
                     down = Vector3d(1, 0, -1e-5).normalized();
      const Vector3d a = TractionOf(law, up, Vector3d::UnitX(), 0.1);
      const Vector3d b = TractionOf(law, down, Vector3d::UnitX(), 0.1);
      EXPECT_GT((a - b).norm(), 0.1 * a.norm()) << law.name;
    }
    if (law.kind == Kind::kRft) {
      const Vector3d u = Vector3d(1, 0, -1).normalized();
      const Vector3d a = TractionOf(law, Vector3d(1e-5, 0, -1).normalized(), u, 0.1);
      const Vector3d b = TractionOf(law, Vector3d(0, 1e-5, -1).normalized(), u, 0.1);
      EXPECT_GT((a - b).norm(), 0.01 * a.norm()) << law.name;
    }
  }
}

// Mirror symmetry and invariance under rotation about the vertical: the pair reflected in any
// vertical plane, or turned about the vertical by any angle, gets the reflected or turned
// traction, t(Mn, Mu) = M t(n, u).
TEST(ElementProperties, MirrorSymmetricAndInvariantUnderRotationAboutTheVertical) {
  std::uniform_real_distribution<double> angle(-kPi, kPi);
  const struct {
    const char* name;
    Matrix3d (*make)(double);
  } transforms[] = {{"mirror", VerticalMirror}, {"yaw", Yaw}};
  for (const auto& transform : transforms) {
    for (const Law& law : Laws()) {
      const double worst = Worst(
          law, 2, 1e-9, [&](const Vector3d& n, const Vector3d& u, double speed, std::mt19937& rng) {
            const Matrix3d m = transform.make(angle(rng));
            const Vector3d dt =
                TractionOf(law, m * n, m * u, speed) - m * TractionOf(law, n, u, speed);
            return dt.norm() / law.Scale(speed);
          });
      std::printf("%-16s %s: largest |t(Mn, Mu) - M t(n, u)| / scale %.3g\n", law.name.c_str(),
                  transform.name, worst);
      EXPECT_LT(worst, 1e-9) << law.name << " " << transform.name;
    }
  }
}

// Independence from rounding: normals and directions perturbed by 1e-12 move the traction by at
// most 1e-9 of the element's stress scale (alpha_p d plus the dynamic term's; relative to |t|
// itself the bound would fail where the traction vanishes, e.g. the yield law's n . u -> 0), for
// random pairs and for the special ones rounding hits in practice: faces
// that are exactly vertical or horizontal, motions exactly vertical or horizontal, and both along
// the axes (what boxes turned by rounded rotations and single-precision meshes give). Pairs within
// 1e-6 of n . u = 0 are left out: the element law switches there by contract, and GeomForce's
// leading tolerance keeps rounding from choosing (tested on whole geoms below).
std::vector<Vector3d> SpecialDirections() {
  std::vector<Vector3d> d;
  for (int i = -1; i <= 1; ++i) {
    for (int j = -1; j <= 1; ++j) {
      for (int k = -1; k <= 1; ++k) {
        if (i || j || k) d.push_back(Vector3d(i, j, k).normalized());
      }
    }
  }
  for (int a = 0; a < 12; ++a) {  // horizontal ones every 30 deg, and 30 deg off the vertical
    const double c = std::cos(a * kPi / 6), s = std::sin(a * kPi / 6);
    d.push_back(Vector3d(c, s, 0));
    d.push_back(Vector3d(0.5 * c, 0.5 * s, std::sqrt(0.75)));
    d.push_back(Vector3d(0.5 * c, 0.5 * s, -std::sqrt(0.75)));
  }
  return d;
}

TEST(ElementProperties, IndependentOfRounding) {
  const std::vector<Vector3d> special = SpecialDirections();
  for (const Law& law : Laws()) {
    std::mt19937 rng(4);
    double worst = 0;
    Vector3d worst_n = Vector3d::Zero(), worst_u = Vector3d::Zero();
    int checked = 0;
    for (int i = 0; checked < kSamples; ++i) {
      Vector3d n, u;
      if (i < static_cast<int>(special.size() * special.size())) {
        n = special[i % special.size()];
        u = special[i / special.size()];
      } else {
        n = RandomUnit(rng);
        u = RandomUnit(rng);
      }
      if (n.dot(u) < 1e-6) continue;
      ++checked;
      const double speed = RandomSpeed(rng);
      const Vector3d t = TractionOf(law, n, u, speed);
      for (int k = 0; k < 2; ++k) {
        const Vector3d n2 = (n + 1e-12 * RandomUnit(rng)).normalized();
        const Vector3d u2 = (u + 1e-12 * RandomUnit(rng)).normalized();
        const double rel = (TractionOf(law, n2, u2, speed) - t).norm() / law.Scale(speed);
        if (rel > worst) worst = rel, worst_n = n, worst_u = u;
      }
    }
    std::printf("%-16s rounding: largest change / scale %.3g (n %s, u %s)\n", law.name.c_str(),
                worst, ToString(worst_n).c_str(), ToString(worst_u).c_str());
    EXPECT_LT(worst, 1e-9) << law.name << " n " << worst_n.transpose() << " u "
                           << worst_u.transpose();
  }
}

// ------------------------------------------------------------------------------------------------
// Whole geoms of every shape.

// A wedge (triangular prism along y): faces vertical (its ends), horizontal (its base) and
// sloped, as single-precision mesh vertices would not have them exactly; here they are exact.
TriangleMesh Wedge() {
  TriangleMesh mesh;
  const double a = 0.015, h = 0.01, w = 0.012;
  const double xz[3][2] = {{-a, -h}, {a, -h}, {0, h}};
  for (const double y : {-w, w}) {
    for (const auto& p : xz) mesh.vertices.insert(mesh.vertices.end(), {p[0], y, p[1]});
  }
  // Vertex k of the cross-section at y = -w is k, at y = +w is k + 3.
  std::vector<std::array<int, 3>> faces = {{0, 1, 2}, {3, 4, 5}};
  for (int k = 0; k < 3; ++k) {
    const int j = (k + 1) % 3;
    faces.push_back({k, j, j + 3});
    faces.push_back({k, j + 3, k + 3});
  }
  const auto vertex = [&](int i) {
    return Vector3d(mesh.vertices[3 * i], mesh.vertices[3 * i + 1], mesh.vertices[3 * i + 2]);
  };
  const Vector3d centroid(0, 0, -h / 3);
  for (auto& f : faces) {  // wind each face outward
    const Vector3d n = (vertex(f[1]) - vertex(f[0])).cross(vertex(f[2]) - vertex(f[0]));
    if (n.dot(vertex(f[0]) - centroid) < 0) std::swap(f[1], f[2]);
    mesh.faces.insert(mesh.faces.end(), f.begin(), f.end());
  }
  return mesh;
}

// A body, with the turns (geom frame, exact) that map it onto itself.
struct Body {
  const char* name;
  ShapeSpec spec;
  std::vector<Matrix3d> self_maps;
};

Matrix3d Turn(const Vector3d& axis, int quarter_turns) {
  // Exact: the integer matrix of quarter_turns x 90 deg about a coordinate axis.
  Matrix3d r = Matrix3d::Identity();
  for (int q = 0; q < (quarter_turns % 4 + 4) % 4; ++q) {
    Matrix3d k;  // 90 deg about the axis
    k << axis.x() * axis.x(), axis.x() * axis.y() - axis.z(), axis.x() * axis.z() + axis.y(),
        axis.y() * axis.x() + axis.z(), axis.y() * axis.y(), axis.y() * axis.z() - axis.x(),
        axis.z() * axis.x() - axis.y(), axis.z() * axis.y() + axis.x(), axis.z() * axis.z();
    r = k * r;
  }
  return r;
}

const std::vector<Body>& Bodies() {
  static const TriangleMesh wedge = Wedge();
  static const std::vector<Body> bodies = [] {
    const Vector3d x = Vector3d::UnitX(), y = Vector3d::UnitY(), z = Vector3d::UnitZ();
    const auto spec = [](Shape shape, const Vector3d& size, const TriangleMesh* mesh = nullptr) {
      ShapeSpec s;
      s.shape = shape;
      s.size = size;
      s.mesh = mesh;
      return s;
    };
    const std::vector<Matrix3d> halves = {Turn(x, 2), Turn(y, 2), Turn(z, 2)};
    return std::vector<Body>{
        {"box", spec(Shape::kBox, Vector3d(0.02, 0.015, 0.01)), halves},
        {"square box",
         spec(Shape::kBox, Vector3d(0.015, 0.015, 0.01)),
         {Turn(z, 1), Turn(z, -1), Turn(z, 2), Turn(x, 2)}},
        {"sphere",
         spec(Shape::kSphere, Vector3d(0.02, 0, 0)),
         {Turn(z, 1), Turn(z, -1), Turn(z, 2), Turn(x, 2), Turn(y, 2)}},
        {"capsule",
         spec(Shape::kCapsule, Vector3d(0.01, 0.02, 0)),
         {Turn(z, 1), Turn(z, -1), Turn(z, 2), Turn(x, 2), Turn(y, 2)}},
        {"cylinder",
         spec(Shape::kCylinder, Vector3d(0.01, 0.03, 0)),
         {Turn(z, 1), Turn(z, -1), Turn(z, 2), Turn(x, 2), Turn(y, 2)}},
        {"ellipsoid", spec(Shape::kEllipsoid, Vector3d(0.02, 0.015, 0.01)), halves},
        {"mesh wedge", spec(Shape::kMesh, Vector3d::Zero(), &wedge), {Turn(z, 2)}},
    };
  }();
  return bodies;
}

// Geoms are cut coarser than the plugin's default (5 mm) so that 1e4 scenes per property and law
// run in seconds; the properties hold at any element size.
constexpr double kGeomElementSize = 0.01;

std::vector<SurfaceElement> Elements(const ShapeSpec& spec) {
  std::vector<SurfaceElement> elements;
  std::string error;
  EXPECT_TRUE(Discretize(spec, kGeomElementSize, &elements, &error)) << error;
  return elements;
}

// A random scene: any orientation, the centre 1 to 6 cm deep (partly buried bodies included),
// moving and turning in any direction at speeds from 1 mm/s to 1 m/s.
GeomMotion RandomScene(std::mt19937& rng) {
  std::uniform_real_distribution<double> uniform(0, 1);
  GeomMotion m;
  m.rotation = Eigen::AngleAxisd(kPi * uniform(rng), RandomUnit(rng)).toRotationMatrix();
  m.position = Vector3d(0.1 * uniform(rng), 0.1 * uniform(rng), -0.01 - 0.05 * uniform(rng));
  m.linear_velocity = std::exp(std::log(1e-3) * uniform(rng)) * RandomUnit(rng);
  m.angular_velocity = (uniform(rng) < 0.5 ? 0.0 : 5 * uniform(rng)) * RandomUnit(rng);
  return m;
}

// 1e4 scenes per law in all, spread over the bodies.
constexpr int kScenesPerBody = 10000 / 7 + 1;

// Runs check(body, elements, law, motion, rng) over every law, body and scene; returns nothing
// (the check asserts). Prints the largest error the check reports per law.
template <typename Check>
void ForEveryScene(const char* what, unsigned seed, Check check) {
  for (const Law& law : Laws()) {
    std::mt19937 rng(seed);
    double worst = 0;
    int scenes = 0;
    for (const Body& body : Bodies()) {
      const std::vector<SurfaceElement> elements = Elements(body.spec);
      for (int k = 0; k < kScenesPerBody; ++k, ++scenes) {
        worst = std::max(worst, check(body, elements, law, RandomScene(rng), rng));
      }
    }
    std::printf("%-16s %s: largest relative error %.3g over %d scenes\n", law.name.c_str(), what,
                worst, scenes);
    EXPECT_LT(worst, 1e-9) << law.name << " " << what;
  }
}

// |a - b| relative to |b| (0 when both vanish; a floor of 1e-300 keeps it finite).
double RelativeError(const Vector3d& a, const Vector3d& b) {
  return (a - b).norm() / std::max(b.norm(), 1e-300);
}

// A body and its motion reflected in a vertical plane M get the reflected force M F and torque
// -M tau (a pseudovector). The reflected body is the element set reflected in the geom frame (S,
// x -> -x) and turned by M R S, a rotation.
TEST(GeomProperties, MirrorSymmetricInVerticalPlanes) {
  const Matrix3d s = Eigen::Vector3d(-1, 1, 1).asDiagonal();
  ForEveryScene("mirror", 5,
                [&](const Body&, const std::vector<SurfaceElement>& elements, const Law& law,
                    const GeomMotion& m, std::mt19937& rng) {
                  std::vector<SurfaceElement> mirrored = elements;
                  for (SurfaceElement& e : mirrored) {
                    e.center = s * e.center, e.normal = s * e.normal, e.half_u = s * e.half_u;
                    e.half_v = s * e.half_v, e.normal_u = s * e.normal_u,
                    e.normal_v = s * e.normal_v;
                  }
                  std::uniform_real_distribution<double> angle(-kPi, kPi);
                  const Matrix3d mirror = VerticalMirror(angle(rng));
                  GeomMotion mm = m;
                  mm.rotation = mirror * m.rotation * s;
                  mm.position = mirror * m.position;
                  mm.linear_velocity = mirror * m.linear_velocity;
                  mm.angular_velocity = -(mirror * m.angular_velocity);
                  const Wrench w = GeomForce(elements, m, 0, *law.law);
                  const Wrench wm = GeomForce(mirrored, mm, 0, *law.law);
                  return std::max(RelativeError(wm.force, mirror * w.force),
                                  RelativeError(wm.torque, -(mirror * w.torque)));
                });
}

// Rotating the scene about the vertical by any angle rotates the wrench with it.
TEST(GeomProperties, InvariantUnderRotationAboutTheVertical) {
  ForEveryScene("yaw", 6,
                [&](const Body&, const std::vector<SurfaceElement>& elements, const Law& law,
                    const GeomMotion& m, std::mt19937& rng) {
                  std::uniform_real_distribution<double> angle(-kPi, kPi);
                  const Matrix3d q = Yaw(angle(rng));
                  const GeomMotion mq = RotatedScene(m, q);
                  const Wrench w = GeomForce(elements, m, 0, *law.law);
                  const Wrench wq = GeomForce(elements, mq, 0, *law.law);
                  return std::max(RelativeError(wq.force, q * w.force),
                                  RelativeError(wq.torque, q * w.torque));
                });
}

// A turn that maps the body onto itself (+-90 deg, 180 deg about its symmetry axes) leaves its
// wrench unchanged: the element sets are symmetric under those turns.
TEST(GeomProperties, UnchangedByTurnsThatMapTheBodyOntoItself) {
  ForEveryScene("self-map", 7,
                [&](const Body& body, const std::vector<SurfaceElement>& elements, const Law& law,
                    const GeomMotion& m, std::mt19937& rng) {
                  const Matrix3d& turn = body.self_maps[rng() % body.self_maps.size()];
                  GeomMotion mt = m;
                  mt.rotation = m.rotation * turn;
                  const Wrench w = GeomForce(elements, m, 0, *law.law);
                  const Wrench wt = GeomForce(elements, mt, 0, *law.law);
                  return std::max(RelativeError(wt.force, w.force),
                                  RelativeError(wt.torque, w.torque));
                });
}

// Independence from rounding: the rotation turned by 1e-12 rad and the velocities perturbed by
// 1e-12 of themselves move the wrench by at most 1e-9 of it. Half the scenes are the special ones
// rounding hits: the body turned by multiples of 90 deg about the axes (rounded rotations) and
// moving along the axes or the diagonals, so that faces lie exactly along or across the motion.
TEST(GeomProperties, IndependentOfRounding) {
  ForEveryScene(
      "rounding", 8,
      [&](const Body&, const std::vector<SurfaceElement>& elements, const Law& law, GeomMotion m,
          std::mt19937& rng) {
        if (rng() % 2) {
          const Vector3d axes[3] = {Vector3d::UnitX(), Vector3d::UnitY(), Vector3d::UnitZ()};
          m.rotation = Eigen::AngleAxisd(kPi / 2 * static_cast<double>(rng() % 4), axes[rng() % 3])
                           .toRotationMatrix();
          const Vector3d v(static_cast<double>(rng() % 3) - 1, static_cast<double>(rng() % 3) - 1,
                           static_cast<double>(rng() % 3) - 1);
          if (v.norm() > 0) m.linear_velocity = 0.1 * v.normalized();
          m.angular_velocity.setZero();
          m.position.z() = -0.05;
        }
        GeomMotion mp = m;
        mp.rotation = Eigen::AngleAxisd(1e-12, RandomUnit(rng)).toRotationMatrix() * m.rotation;
        mp.linear_velocity += 1e-12 * m.linear_velocity.norm() * RandomUnit(rng);
        mp.angular_velocity += 1e-12 * m.angular_velocity.norm() * RandomUnit(rng);
        const Wrench w = GeomForce(elements, m, 0, *law.law);
        const Wrench wp = GeomForce(elements, mp, 0, *law.law);
        // The torque relative to |F| times the body's size (a torque about the centre can vanish by
        // symmetry while the force does not).
        return std::max(RelativeError(wp.force, w.force),
                        (wp.torque - w.torque).norm() / std::max(0.03 * w.force.norm(), 1e-300));
      });
}

}  // namespace
}  // namespace terradyn
