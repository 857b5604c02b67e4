// Unit tests of the 3D resistive force theory of Agarwal, Goldman & Kamrin (2023)
// (plugin/core/rft3d_law.h), and tests that hold for both RFT models through GeomForce: symmetry,
// scaling, element-size convergence, and the lift and plate-angle results of Ding, Gravish &
// Goldman (2011) (seed paper, Fig. 4). Physics reference, sections 5, 6, 9 and 13.

#include "plugin/core/rft3d_law.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <string>
#include <vector>

#include "plugin/core/geom_force.h"
#include "plugin/core/medium.h"
#include "plugin/core/rft_law.h"
#include "plugin/core/surface_elements.h"
#include "tests/core/law_checks.h"

namespace terradyn {
namespace {

using Eigen::Matrix3d;
using Eigen::Vector3d;

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180;
constexpr double kVReg = 1e-3;  // m/s, the plugin's default regularization speed
// The plugin's default element size (kDefaultElementSize in plugin/granular/granular.h, which
// the core tests do not include).
constexpr double kDefaultElementSize = 0.005;

Matrix3d Yaw(double angle) {
  return Eigen::AngleAxisd(angle, Vector3d::UnitZ()).toRotationMatrix();
}

// Rotation by +90 deg about x, written out so that it is exact: geom z (a cylinder's axis) -> -y.
Matrix3d AxisAlongY() {
  Matrix3d r;
  r << 1, 0, 0, 0, 0, -1, 0, 1, 0;
  return r;
}

std::vector<SurfaceElement> Elements(const ShapeSpec& spec, double element_size) {
  std::vector<SurfaceElement> elements;
  std::string error;
  EXPECT_TRUE(Discretize(spec, element_size, &elements, &error)) << error;
  return elements;
}

// Both models for one medium, scaled to the same penetration resistance alpha_p (zeta for Li
// 2013, 0.875 xi_n for 3D-RFT): the glass beads of Ding 2011.
struct Models {
  explicit Models(const MediumPreset& p)
      : rft(RftCoefficientsAt(p, 0), kVReg, {}),
        rft3d(YieldCoefficientsAt(p, 0).alpha_p / kRft3dPlateFactor,
              YieldCoefficientsAt(p, 0).friction, kVReg, {}) {}
  RftLaw rft;
  Rft3dLaw rft3d;
};

const MediumPreset& Glass() {
  const MediumPreset* p = FindMediumPreset("glass_beads_3mm");
  EXPECT_NE(p, nullptr);
  return p ? *p : MediumPresets().front();
}

// ------------------------------------------------------------------------------------------------
// Medium scale and the plate factor.

TEST(Rft3dScale, PoppySeedsAndGlassBeads) {
  // 638 * 9.81 * (894 .45^3 - 386 .45^2 + 89 .45) = 2.7133e5 N/m^3 [derived, section 5].
  const double mu = 0.45;
  EXPECT_NEAR(Rft3dScale(638, mu), 638 * 9.81 * (894 * mu * mu * mu - 386 * mu * mu + 89 * mu),
              1e-9 * 2.7e5);
  EXPECT_NEAR(Rft3dScale(638, 0.45), 0.2713e6, 1e-3 * 0.2713e6);
  // Glass beads in DEM: mu = 0.21, rho_c = 1310 kg/m^3.
  EXPECT_NEAR(Rft3dScale(1310, 0.21),
              1310 * 9.81 * (894 * 0.21 * 0.21 * 0.21 - 386 * 0.21 * 0.21 + 89 * 0.21), 1e-9 * 1e5);
}

TEST(Rft3dGenericAlpha, HorizontalPlatePushedDownIsThePlateFactor) {
  const Vector3d a = Rft3dGenericAlpha(-Vector3d::UnitZ(), -Vector3d::UnitZ());
  EXPECT_NEAR(a.z(), kRft3dPlateFactor, 1e-3 * kRft3dPlateFactor);
  EXPECT_NEAR(a.head<2>().norm(), 0, 1e-12);
}

// Inputs within an ulp of unit length (what v / |v| and rotated normals are) must give the same
// stress as exact unit vectors. acos(x) for x one ulp from +-1 returns about 1.5e-8 instead of 0,
// so angles taken with acos of a dot product (beta from n.z, gamma from u.r) carry that error;
// atan2 of the two components does not.
TEST(Rft3dGenericAlpha, AccurateForInputsOneUlpFromUnitLength) {
  const double below_one = std::nextafter(1.0, 0.0);
  // Horizontal plate pushed down, normal a hair short of unit length: beta should be 0.
  const Vector3d a = Rft3dGenericAlpha(-Vector3d::UnitZ(), -Vector3d::UnitZ());
  const Vector3d a_ulp = Rft3dGenericAlpha(Vector3d(0, 0, -below_one), -Vector3d::UnitZ());
  EXPECT_LT((a_ulp - a).norm(), 1e-12 * a.norm())
      << "n.z one ulp from -1: " << a_ulp.transpose() << " vs " << a.transpose();
  // Level motion with |u| a hair short of 1: gamma should be 0.
  const Vector3d n = Vector3d(0.6, 0.1, -0.7).normalized();
  const Vector3d b = Rft3dGenericAlpha(n, Vector3d::UnitX());
  const Vector3d b_ulp = Rft3dGenericAlpha(n, Vector3d(below_one, 0, 0));
  EXPECT_LT((b_ulp - b).norm(), 1e-12 * b.norm())
      << "u.r one ulp from 1: " << b_ulp.transpose() << " vs " << b.transpose();
}

// The fit's surface angle beta jumps by pi where n.z changes sign (-pi/2 just above a vertical
// face's normal, +pi/2 just below), and the stress with it. A vertical face must not land on
// either side by rounding: normals within kRft3dVerticalTolerance of the horizontal count as
// exactly horizontal (n.z >= 0, the reference's branch). Measured here: the one-sided limits of a
// vertical face pushed along its normal differ by about 20%.
TEST(Rft3dGenericAlpha, VerticalFaceDoesNotDependOnTheRoundingOfItsNormal) {
  for (const Vector3d& u : {Vector3d(1, 0, 0), Vector3d(0.866, 0.1, -0.5).normalized(),
                            Vector3d(0.8, -0.3, 0.52).normalized()}) {
    const Vector3d exact =
        ResistivePart(Rft3dGenericAlpha(Vector3d::UnitX(), u), Vector3d::UnitX(), u, 0.4);
    for (const double nz : {1e-17, -1e-17, 1e-9, -1e-9, -5e-7}) {
      const Vector3d n = Vector3d(1, 0, nz).normalized();
      const Vector3d a = ResistivePart(Rft3dGenericAlpha(n, u), n, u, 0.4);
      EXPECT_LT((a - exact).norm(), 1e-6 * exact.norm())
          << "n.z " << nz << ", u " << u.transpose() << ": " << a.transpose() << " vs "
          << exact.transpose();
    }
  }
  const Vector3d u = Vector3d::UnitX(), up = Vector3d(1, 0, 1e-3).normalized(),
                 down = Vector3d(1, 0, -1e-3).normalized();
  const double above = ResistivePart(Rft3dGenericAlpha(up, u), up, u, 0.4).norm();
  const double below = ResistivePart(Rft3dGenericAlpha(down, u), down, u, 0.4).norm();
  std::printf("vertical face pushed along its normal: |alpha| %.4f tilted up 1e-3, %.4f down\n",
              above, below);
}

// F_z = 0.875 xi_n A z for a horizontal plate pushed down, at any yaw.
TEST(Rft3dLawGeomForce, HorizontalPlatePushedDownFeelsPlateFactorXiAreaDepth) {
  constexpr double kXi = 0.3e6;
  const Vector3d half(0.05, 0.03, 0.002);
  const std::vector<SurfaceElement> elements = Elements({Shape::kBox, half, nullptr}, 0.005);
  const double area = 4 * half.x() * half.y();
  for (const double mu_s : {0.0, 0.4, 10.0}) {
    const Rft3dLaw law(kXi, mu_s, 1e-3, {});
    for (const double depth : {0.01, 0.03, 0.0737, 0.15}) {
      for (const double yaw : {0.0, 0.4, 1.3, 2.9, -2.2}) {
        GeomMotion m;
        m.rotation = Yaw(yaw);
        m.position = Vector3d(0.2, -0.1, half.z() - depth);  // bottom face at `depth`
        m.linear_velocity = Vector3d(0, 0, -0.1);
        const Wrench w = GeomForce(elements, m, 0, law);
        const double expected = 0.875 * kXi * area * depth;
        EXPECT_NEAR(w.force.z(), expected, 1e-3 * expected) << "depth " << depth << " yaw " << yaw;
        // No sideways force (to 1e-6: see AccurateForInputsOneUlpFromUnitLength for the 1e-8 part).
        EXPECT_LT(w.force.head<2>().norm(), 1e-6 * expected)
            << "mu_s " << mu_s << " depth " << depth << " yaw " << yaw << " active "
            << w.active_elements << " F " << w.force.transpose();
      }
    }
  }
}

// ------------------------------------------------------------------------------------------------
// Friction cone and resistive part.

// With mu_s = 0 only the (compressive) normal stress remains; with mu_s > 0 the tangential part
// stays inside the cone, unless the safeguard had to remove a component along the motion.
TEST(Rft3dLaw, FrictionConeBoundsTheTangentialStress) {
  const std::vector<Vector3d> directions = GridDirections(16, 32);
  long long safeguarded = 0, checked = 0;
  for (const double mu_s : {0.0, 0.27, 1.0}) {
    const Rft3dLaw law(1e5, mu_s, kVReg, {});
    for (const Vector3d& n : directions) {
      for (const Vector3d& u : directions) {
        if (!(n.dot(u) > 0)) continue;
        const Vector3d t = law.Traction(n, 0.1 * u, 0.03);
        const double tn = t.dot(n);
        const double tt = (t - tn * n).norm();
        ASSERT_LE(tn, 1e-12 * t.norm())
            << "tension at n " << n.transpose() << " u " << u.transpose();
        ++checked;
        // Did the safeguard act? Then the cone need not hold exactly.
        const Vector3d raw = ResistivePart(Rft3dGenericAlpha(n, u), n, u, mu_s);
        const Vector3d alpha = Rft3dGenericAlpha(n, u);
        const double an = std::min(alpha.dot(n), 0.0);
        const Vector3d at = alpha - alpha.dot(n) * n;
        const double cap = at.norm() > mu_s * -an ? mu_s * -an / at.norm() : 1.0;
        const Vector3d coned = an * n + cap * at;
        if (coned.dot(u) > 0) {
          ++safeguarded;
          EXPECT_LE(raw.dot(u), 1e-12 * raw.norm());
          continue;
        }
        EXPECT_LE(tt, mu_s * -tn * (1 + 1e-12) + 1e-12 * t.norm())
            << "mu_s " << mu_s << " n " << n.transpose() << " u " << u.transpose();
      }
    }
  }
  std::printf("friction cone: the along-motion safeguard acted on %lld of %lld (n, u) pairs\n",
              safeguarded, checked);
}

TEST(Rft3dLaw, NeverPushesAlongTheMotionForAnyPreset) {
  const std::vector<Vector3d> fine = GridDirections(24, 48), coarse = GridDirections(12, 24);
  for (const MediumPreset& p : MediumPresets()) {
    std::vector<double> phis = {0};
    if (p.phi_dependent) phis = {p.phi_min, p.phi_max};
    for (const double phi : phis) {
      const YieldCoefficients y = YieldCoefficientsAt(p, phi);
      const double xi_n = y.alpha_p / kRft3dPlateFactor;
      struct Case {
        double mu_s;
        DynamicTerm dynamic;
        double speed;
      };
      const Case cases[] = {{y.friction, {}, 0.1},
                            {0.0, {}, 0.1},
                            {10.0, {}, 0.1},
                            {y.friction, {1.1, 638}, 0.1},
                            {y.friction, {1.1, 638}, 5.0}};
      for (const Case& k : cases) {
        const Rft3dLaw law(xi_n, k.mu_s, kVReg, k.dynamic);
        const ResistiveReport r =
            CheckResistive(law, k.speed, k.dynamic.lambda > 0 ? coarse : fine);
        EXPECT_EQ(r.violations, 0)
            << p.name << " phi " << phi << " mu_s " << k.mu_s << " lambda " << k.dynamic.lambda
            << " speed " << k.speed << ": " << r.violations << " of " << r.checked
            << ", worst t.u/|t| " << r.worst << " at n " << r.worst_n.transpose() << " u "
            << r.worst_u.transpose();
      }
    }
  }
}

TEST(Rft3dLaw, DynamicTermAddsMinusNLambdaRhoVnSquared) {
  const Rft3dLaw off(2.7e5, 0.4, kVReg, {});
  const Rft3dLaw zero(2.7e5, 0.4, kVReg, {0.0, 638});
  const Rft3dLaw on(2.7e5, 0.4, kVReg, {1.1, 638});
  CheckDynamicTerm(off, zero, on);
}

// ------------------------------------------------------------------------------------------------
// Both models through GeomForce.

struct Body {
  const char* name;
  ShapeSpec spec;
};

std::vector<Body> Bodies() {
  return {{"box", {Shape::kBox, Vector3d(0.03, 0.02, 0.015), nullptr}},
          {"cylinder", {Shape::kCylinder, Vector3d(0.02, 0.03, 0), nullptr}},
          {"capsule", {Shape::kCapsule, Vector3d(0.015, 0.025, 0), nullptr}},
          {"sphere", {Shape::kSphere, Vector3d(0.02, 0, 0), nullptr}}};
}

// Generic motions: tilted geom partly above the surface, velocities with forward, sideways and
// vertical parts (down, up, level), spinning about a generic axis.
struct Scene {
  Vector3d velocity, spin;
};
const Scene kScenes[] = {{Vector3d(0.6, -0.4, -0.3), Vector3d(0.5, -1.0, 2.0)},
                         {Vector3d(-0.2, 0.5, 0.1), Vector3d(-1.5, 0.3, 0.4)},
                         {Vector3d(0.3, 0.45, 0), Vector3d(0, 0, -3.0)}};
constexpr int kNumScenes = 3;

GeomMotion SceneMotion(const Scene& s) {
  GeomMotion m;
  m.rotation = Eigen::AngleAxisd(0.7, Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  m.position = Vector3d(0.05, -0.02, -0.01);
  m.linear_velocity = s.velocity;
  m.angular_velocity = s.spin;
  return m;
}

// Section 13: rotating the whole scene about the vertical rotates the wrench with it.
TEST(RftModels, InvariantUnderRotationAboutVertical) {
  const Models models(Glass());
  const ForceLaw* laws[] = {&models.rft, &models.rft3d};
  const char* law_names[] = {"rft", "rft3d"};
  std::mt19937 rng(20240613);
  std::uniform_real_distribution<double> angle(-kPi, kPi);
  for (const Body& body : Bodies()) {
    const std::vector<SurfaceElement> elements = Elements(body.spec, kDefaultElementSize);
    for (int l = 0; l < 2; ++l) {
      for (int si = 0; si < kNumScenes; ++si) {
        const std::string what =
            std::string(body.name) + " " + law_names[l] + " scene " + std::to_string(si);
        const GeomMotion m = SceneMotion(kScenes[si]);
        const Wrench w = GeomForce(elements, m, 0, *laws[l]);
        ASSERT_GT(w.force.norm(), 0) << what;
        for (int k = 0; k < 6; ++k) {
          const Matrix3d q = Yaw(angle(rng));
          const GeomMotion mq = RotatedScene(m, q);
          const Wrench wq = GeomForce(elements, mq, 0, *laws[l]);
          EXPECT_NEAR(wq.force.norm(), w.force.norm(), 1e-9 * w.force.norm()) << what;
          EXPECT_LT((wq.force - q * w.force).norm(), 1e-9 * w.force.norm()) << what;
          EXPECT_LT((wq.torque - q * w.torque).norm(), 1e-9 * w.torque.norm()) << what;
          EXPECT_EQ(wq.active_elements, w.active_elements) << what;
        }
      }
    }
  }
}

// Section 13: every length (geom, position, element) times s scales forces by s^3 and torques by
// s^4. Velocities scale with the lengths (fixed time unit), so every element keeps its direction
// of motion; all speeds stay far above the regularization speed.
TEST(RftModels, ForcesScaleWithLengthCubed) {
  const Models models(Glass());
  const ForceLaw* laws[] = {&models.rft, &models.rft3d};
  const char* law_names[] = {"rft", "rft3d"};
  for (const Body& body : Bodies()) {
    const std::vector<SurfaceElement> base = Elements(body.spec, kDefaultElementSize);
    for (int l = 0; l < 2; ++l) {
      for (int si = 0; si < kNumScenes; ++si) {
        const GeomMotion m = SceneMotion(kScenes[si]);
        const Wrench w = GeomForce(base, m, 0, *laws[l]);
        for (const double scale : {0.5, 2.0, 3.0, 0.37}) {
          ShapeSpec spec = body.spec;
          spec.size *= scale;
          const std::vector<SurfaceElement> scaled = Elements(spec, kDefaultElementSize * scale);
          ASSERT_EQ(scaled.size(), base.size()) << body.name << " scale " << scale;
          GeomMotion ms = m;
          ms.position *= scale;
          ms.linear_velocity *= scale;
          const Wrench ws = GeomForce(scaled, ms, 0, *laws[l]);
          const double s3 = scale * scale * scale, s4 = s3 * scale;
          EXPECT_LT((ws.force - s3 * w.force).norm(), 1e-9 * s3 * w.force.norm())
              << body.name << " " << law_names[l] << " scene " << si << " scale " << scale;
          EXPECT_LT((ws.torque - s4 * w.torque).norm(), 1e-9 * s4 * w.torque.norm())
              << body.name << " " << law_names[l] << " scene " << si << " scale " << scale;
        }
      }
    }
  }
}

// Halving the default element size changes the net force by less than 1%. The table also gives
// the force with the geom turned about y by half an element (a roll about the cylinder's axis, a
// tilt of the sphere's rings): physically the same force, so the spread between the two columns
// is the discretization noise at that size.
TEST(RftModels, NetForceConvergesAtTheDefaultElementSize) {
  const Models models(Glass());
  const ForceLaw* laws[] = {&models.rft, &models.rft3d};
  const char* law_names[] = {"rft", "rft3d"};
  struct Case {
    const char* name;
    ShapeSpec spec;
    GeomMotion motion;
  };
  Case cases[2];
  // Horizontal cylinder, r = 2 cm, 10 cm long, axis along y, centre 4 cm deep, dragged along x.
  cases[0].name = "cylinder r 2 cm, axis horizontal, 4 cm deep, dragged sideways";
  cases[0].spec = {Shape::kCylinder, Vector3d(0.02, 0.05, 0), nullptr};
  cases[0].motion.rotation = AxisAlongY();
  cases[0].motion.position = Vector3d(0, 0, -0.04);
  cases[0].motion.linear_velocity = Vector3d(0.1, 0, 0);
  // Sphere, r = 2 cm, centre 3 cm deep, pushed down.
  cases[1].name = "sphere r 2 cm, 3 cm deep, pushed down";
  cases[1].spec = {Shape::kSphere, Vector3d(0.02, 0, 0), nullptr};
  cases[1].motion.position = Vector3d(0, 0, -0.03);
  cases[1].motion.linear_velocity = Vector3d(0, 0, -0.1);
  const double sizes[] = {0.02,
                          0.01,
                          kDefaultElementSize,
                          kDefaultElementSize / 2,
                          kDefaultElementSize / 4,
                          kDefaultElementSize / 8};
  for (const Case& c : cases) {
    for (int l = 0; l < 2; ++l) {
      std::printf(
          "convergence, %s, %s:\n  element size (mm)    |F| (N)    F_x (N)    F_z (N)"
          "   change vs previous   |F| turned by half an element\n",
          law_names[l], c.name);
      double previous = 0, at_default = 0, at_half = 0, turned_default = 0, turned_half = 0;
      for (const double h : sizes) {
        const std::vector<SurfaceElement> elements = Elements(c.spec, h);
        const Wrench w = GeomForce(elements, c.motion, 0, *laws[l]);
        GeomMotion turned = c.motion;
        turned.rotation =
            Eigen::AngleAxisd(0.5 * h / c.spec.size[0], Vector3d::UnitY()).toRotationMatrix() *
            c.motion.rotation;
        const double f = w.force.norm();
        const double f_turned = GeomForce(elements, turned, 0, *laws[l]).force.norm();
        std::printf(
            "  %8.3f           %9.4f  %9.4f  %9.4f   %+8.3f%%             %9.4f (%+.2f%%)\n",
            h * 1e3, f, w.force.x(), w.force.z(),
            previous > 0 ? 100 * (f - previous) / previous : 0.0, f_turned,
            100 * (f_turned - f) / f);
        previous = f;
        if (h == kDefaultElementSize) at_default = f, turned_default = f_turned;
        if (h == kDefaultElementSize / 2) at_half = f, turned_half = f_turned;
      }
      EXPECT_LT(std::abs(at_half - at_default), 0.01 * at_default)
          << law_names[l] << " " << c.name << ": |F| " << at_default << " N at "
          << kDefaultElementSize * 1e3 << " mm, " << at_half << " N at half that";
      // The same in an orientation the discretization is not aligned with.
      EXPECT_LT(std::abs(turned_half - turned_default), 0.01 * turned_default)
          << law_names[l] << " " << c.name << ", turned by half an element: |F| " << turned_default
          << " N at " << kDefaultElementSize * 1e3 << " mm, " << turned_half << " N at half that";
    }
  }
}

// ------------------------------------------------------------------------------------------------
// Lift (seed paper Fig. 4A; Ding, Gravish & Goldman 2011): dragged horizontally, a cylinder feels
// upward lift, a half-cylinder with its curved face up a smaller downward lift.

// Half-cylinder of radius r and length `length` along y, flat face in the plane z = 0 (normal
// -z), curved face up, cut into `strips` rectangular strips of two triangles each; outward
// winding.
TriangleMesh HalfCylinderMesh(double r, double length, int strips) {
  TriangleMesh m;
  const auto vertex = [&m](double x, double y, double z) {
    m.vertices.insert(m.vertices.end(), {x, y, z});
    return static_cast<int>(m.vertices.size() / 3) - 1;
  };
  const auto face = [&m](int a, int b, int c) { m.faces.insert(m.faces.end(), {a, b, c}); };
  std::vector<int> front, back;  // arc vertices at y = -length/2 and +length/2
  for (int k = 0; k <= strips; ++k) {
    const double phi = kPi * k / strips;
    front.push_back(vertex(r * std::cos(phi), -length / 2, r * std::sin(phi)));
    back.push_back(vertex(r * std::cos(phi), length / 2, r * std::sin(phi)));
  }
  const int front_centre = vertex(0, -length / 2, 0), back_centre = vertex(0, length / 2, 0);
  for (int k = 0; k < strips; ++k) {
    face(front[k], back[k + 1], front[k + 1]);  // curved strip, normal (cos phi, 0, sin phi)
    face(front[k], back[k], back[k + 1]);
    face(front_centre, front[k], front[k + 1]);  // end cap, normal -y
    face(back_centre, back[k + 1], back[k]);     // end cap, normal +y
  }
  face(front[0], front[strips], back[strips]);  // flat bottom, normal -z
  face(front[0], back[strips], back[0]);
  return m;
}

TEST(HalfCylinderMesh, AreaAndVolumeMatchTheShape) {
  constexpr double kR = 0.015, kLength = 0.1;
  constexpr int kStrips = 64;
  const TriangleMesh mesh = HalfCylinderMesh(kR, kLength, kStrips);
  ShapeSpec spec;
  spec.shape = Shape::kMesh;
  spec.mesh = &mesh;
  const std::vector<SurfaceElement> elements = Elements(spec, 0.0025);
  double area = 0, volume = 0;
  Vector3d moment = Vector3d::Zero();  // integral of n dA: zero for a closed surface
  for (const SurfaceElement& e : elements) {
    area += e.area;
    volume += e.center.dot(e.normal) * e.area / 3;  // divergence theorem, exact on flat faces
    moment += e.normal * e.area;
  }
  // The polygon exactly; the smooth shape to the polygon's accuracy.
  const double half_angle = kPi / (2 * kStrips);
  const double section = kStrips * 0.5 * kR * kR * std::sin(2 * half_angle);
  const double polygon_area =
      2 * kR * kLength + kStrips * 2 * kR * std::sin(half_angle) * kLength + 2 * section;
  EXPECT_NEAR(area, polygon_area, 1e-12);
  EXPECT_NEAR(volume, section * kLength, 1e-15);
  EXPECT_NEAR(area, 2 * kR * kLength + kPi * kR * kLength + kPi * kR * kR, 1e-3 * area);
  EXPECT_NEAR(volume, 0.5 * kPi * kR * kR * kLength, 1e-3 * volume);
  EXPECT_LT(moment.norm(), 1e-12);
  EXPECT_GT(volume, 0);  // outward winding
}

struct Lift {
  double drag, lift;
};

Lift DragThrough(const std::vector<SurfaceElement>& elements, const GeomMotion& m,
                 const ForceLaw& law) {
  const Wrench w = GeomForce(elements, m, 0, law);
  return {w.force.x(), w.force.z()};
}

TEST(RftModels, CylinderLiftsAndCurvedUpHalfCylinderSinks) {
  constexpr double kR = 0.015, kLength = 0.1, kDepth = 0.05;
  const Models models(Glass());
  // Cylinder, axis along y, centre 5 cm deep.
  const std::vector<SurfaceElement> cylinder =
      Elements({Shape::kCylinder, Vector3d(kR, kLength / 2, 0), nullptr}, 0.001);
  GeomMotion mc;
  mc.rotation = AxisAlongY();
  mc.position = Vector3d(0, 0, -kDepth);
  mc.linear_velocity = Vector3d(0.1, 0, 0);
  // Half-cylinder, flat face (its axis) 5 cm deep.
  const TriangleMesh mesh = HalfCylinderMesh(kR, kLength, 64);
  ShapeSpec spec;
  spec.shape = Shape::kMesh;
  spec.mesh = &mesh;
  const std::vector<SurfaceElement> half = Elements(spec, 0.0025);
  GeomMotion mh;
  mh.position = Vector3d(0, 0, -kDepth);
  mh.linear_velocity = Vector3d(0.1, 0, 0);

  const Lift cyl_rft = DragThrough(cylinder, mc, models.rft);
  const Lift cyl_3d = DragThrough(cylinder, mc, models.rft3d);
  const Lift half_rft = DragThrough(half, mh, models.rft);
  const Lift half_3d = DragThrough(half, mh, models.rft3d);
  std::printf(
      "lift, glass beads, dragged along +x at 0.1 m/s, 5 cm deep:\n"
      "  model  shape                 F_x (N)    F_z (N)    L/D\n");
  const auto row = [](const char* model, const char* shape, const Lift& f) {
    std::printf("  %-6s %-20s %9.4f  %9.4f  %+7.3f\n", model, shape, f.drag, f.lift,
                f.lift / std::abs(f.drag));
  };
  row("rft", "cylinder", cyl_rft);
  row("rft", "half-cylinder (up)", half_rft);
  row("rft3d", "cylinder", cyl_3d);
  row("rft3d", "half-cylinder (up)", half_3d);

  // Drag opposes the motion for every case.
  EXPECT_LT(cyl_rft.drag, 0);
  EXPECT_LT(cyl_3d.drag, 0);
  EXPECT_LT(half_rft.drag, 0);
  EXPECT_LT(half_3d.drag, 0);
  // 3D-RFT reproduces the experiment: cylinder up, half-cylinder down, by less.
  EXPECT_GT(cyl_3d.lift, 0);
  EXPECT_LT(half_3d.lift, 0);
  EXPECT_LT(std::abs(half_3d.lift), std::abs(cyl_3d.lift));
  // Li 2013 face by face lifts the cylinder too, but also the half-cylinder: the wrong sign the
  // physics reference predicts (section 3, L/D about +0.44). Pinned as found.
  EXPECT_GT(cyl_rft.lift, 0);
  EXPECT_GT(half_rft.lift, 0);
}

// The published twist angle psi lies in (-pi/2, pi/2] (physics reference, section 5): with beta
// taking the sign of n.r, f1 (sin b cos psi, sin b sin psi, -cos b) is then along the face's own
// normal, and x3 = -(n . u) times the sign of n.z. A full-circle psi (terradyn before issue #14)
// described the mirror-image plate when n.r < 0, so the stress jumped where n.r changes sign.
TEST(Rft3dGenericAlpha, ContinuousWhereTheNormalCrossesTheVerticalPlaneOfMotion) {
  std::mt19937 rng(14);
  std::normal_distribution<double> gauss;
  double worst = 0;
  for (int i = 0; i < 2000; ++i) {
    // u with a horizontal part along x (r = x), n with n.r = +-1e-9: the two sides of n.r = 0.
    const Vector3d u = Vector3d(std::abs(gauss(rng)), 0, gauss(rng)).normalized();
    const double nt = gauss(rng), nz = gauss(rng);
    const Vector3d a = Rft3dGenericAlpha(Vector3d(1e-9, nt, nz).normalized(), u);
    const Vector3d b = Rft3dGenericAlpha(Vector3d(-1e-9, nt, nz).normalized(), u);
    worst = std::max(worst, (a - b).norm() / std::max(a.norm(), b.norm()));
  }
  std::printf("largest relative jump of alpha across n.r = 0: %.3g\n", worst);
  EXPECT_LT(worst, 1e-5);  // 1.8 with a full-circle psi
}

// Issue #14's symptom: a 2 x 2 cm plate tilted 30 deg, 6 cm deep, moving at 0.1 m/s, 1 deg to
// either side of straight down. The two motions differ by 2 deg, so the forces should differ by
// a few per mille; with the full-circle psi they differed by about 20% (the plate's face has n.r
// of the opposite sign on the two sides).
TEST(Rft3dLawGeomForce, TiltedPlateForceIsContinuousAcrossStraightDown) {
  const Rft3dLaw law(1e6, 0.27, kVReg, {});
  ShapeSpec spec;
  spec.shape = Shape::kBox;
  spec.size = Vector3d(0.01, 0.01, 0.0015);
  const std::vector<SurfaceElement> elements = Elements(spec, kDefaultElementSize);
  GeomMotion m;
  m.rotation = Eigen::AngleAxisd(30 * kDeg, Vector3d::UnitY()).toRotationMatrix();
  m.position = Vector3d(0, 0, -0.06);
  Vector3d f[2];
  for (int side = 0; side < 2; ++side) {
    const double tilt = (side == 0 ? 1 : -1) * kDeg;
    m.linear_velocity = 0.1 * Vector3d(std::sin(tilt), 0, -std::cos(tilt));
    f[side] = GeomForce(elements, m, 0, law).force;
  }
  std::printf(
      "tilted plate, 1 deg to either side of straight down: (%.3f, %.3f, %.3f) N, "
      "(%.3f, %.3f, %.3f) N\n",
      f[0].x(), f[0].y(), f[0].z(), f[1].x(), f[1].y(), f[1].z());
  EXPECT_LT((f[0] - f[1]).norm(), 0.01 * f[0].norm());
}

// Issue #14's second symptom: a sphere moving along (1, 1, -1) is symmetric under x <-> y, so
// |F_x| = |F_y| up to the discretization, which is symmetric under that swap only on average; the
// full-circle psi gave 3.5% at every element size.
TEST(Rft3dLawGeomForce, SphereMovingDiagonallyFeelsEqualFxAndFy) {
  const Rft3dLaw law(1e6, 0.27, kVReg, {});
  ShapeSpec spec;
  spec.shape = Shape::kSphere;
  spec.size = Vector3d(0.02, 0, 0);
  GeomMotion m;
  m.position = Vector3d(0, 0, -0.05);
  m.linear_velocity = Vector3d(1, 1, -1).normalized() * 0.1;
  for (const double size : {0.005, 0.0025}) {
    const Vector3d f = GeomForce(Elements(spec, size), m, 0, law).force;
    const double asym = std::abs(std::abs(f.x()) - std::abs(f.y())) / std::abs(f.x());
    std::printf(
        "sphere along (1, 1, -1), elements %.4f m: F (%.4f, %.4f, %.4f) N, |Fx|/|Fy| - 1 "
        "= %.2e\n",
        size, f.x(), f.y(), f.z(), asym);
    EXPECT_LT(asym, 0.005) << "element size " << size;
  }
}

// ------------------------------------------------------------------------------------------------
// Seed paper Fig. 4B: stress on a plate element vs its tangent angle a (0 along the motion) during
// horizontal drag, on the leading face. Tangent (cos a, 0, sin a), leading normal
// (sin a, 0, -cos a): for a < 90 deg the face looks forward and down, for a > 90 deg forward
// and up.
TEST(RftModels, PlateStressVsAngleIsAsymmetricAbout90Degrees) {
  const Models models(Glass());
  const double alpha_p = YieldCoefficientsAt(Glass(), 0).alpha_p;
  const ForceLaw* laws[] = {&models.rft, &models.rft3d};
  const char* law_names[] = {"rft", "rft3d"};
  constexpr double kDepth = 0.05;
  double normal[2][37], shear[2][37];
  std::printf(
      "plate stress per depth / alpha_p vs tangent angle, dragged along +x:\n"
      "  angle   rft sigma_n  rft tau   rft3d sigma_n  rft3d tau\n");
  for (int i = 0; i <= 36; ++i) {
    const double a = 5 * i * kDeg;
    const Vector3d tangent(std::cos(a), 0, std::sin(a));
    const Vector3d n(std::sin(a), 0, -std::cos(a));
    for (int l = 0; l < 2; ++l) {
      const Vector3d t = laws[l]->Traction(n, Vector3d(0.1, 0, 0), kDepth) / (kDepth * alpha_p);
      normal[l][i] = -t.dot(n);  // compressive positive
      shear[l][i] = t.dot(tangent);
    }
    std::printf("  %5d   %10.4f  %8.4f   %12.4f  %9.4f\n", 5 * i, normal[0][i], shear[0][i],
                normal[1][i], shear[1][i]);
  }
  // The face is leading for 0 < a < 180 deg. Dry grains carry no tension: rft3d (with its
  // no-tension guard) never pulls on the face. Li 2013's plate coefficients, applied to one face,
  // do pull at angles where the plate lies nearly in its plane of motion (they were fitted to the
  // net force on thin plates, whose lift there is real); that is a known failure of face-by-face
  // RFT (plugin README, "Choosing a model"), pinned here so that a change to it is noticed.
  for (int l = 0; l < 2; ++l) {
    int tensile = 0, zero = 0;
    for (int i = 1; i < 36; ++i) {
      if (normal[l][i] == 0) ++zero;
      if (!(normal[l][i] >= 0)) ++tensile;
    }
    std::printf("%s: of 35 leading angles, %d tensile, %d with zero stress\n", law_names[l],
                tensile, zero);
    if (l == 0) {
      EXPECT_GT(tensile, 0) << "rft: the known tension on near-grazing faces disappeared";
      EXPECT_LT(tensile, 10) << "rft: tension should stay confined to near-grazing angles";
    } else {
      EXPECT_EQ(tensile, 0) << "rft3d pulls on a leading face";
    }
  }
  // Asymmetric about 90 deg: at 60 and 120 deg the normal stresses differ by more than 5%.
  bool asymmetric = false;
  for (int l = 0; l < 2; ++l) {
    const double s60 = normal[l][12], s120 = normal[l][24];
    const double rel = std::abs(s60 - s120) / std::max(std::abs(s60), std::abs(s120));
    std::printf("%s: sigma_n(60) = %.4f, sigma_n(120) = %.4f alpha_p, relative difference %.1f%%\n",
                law_names[l], s60, s120, 100 * rel);
    if (rel > 0.05) asymmetric = true;
  }
  EXPECT_TRUE(asymmetric);
}

}  // namespace
}  // namespace terradyn
