// Unit tests of the surface discretisation (plugin/core/surface_elements.h): totals against the
// analytic area, closure and volume of each shape, element shape, element counts, bad input.

#include "plugin/core/surface_elements.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

namespace terradyn {
namespace {

using Eigen::Vector3d;

constexpr double kPi = 3.14159265358979323846;

// Sums over the elements of one discretised shape.
struct Totals {
  double area = 0;                // sum of areas
  Vector3d normal_area{0, 0, 0};  // sum of normal * area: zero for a closed surface
  double volume = 0;              // sum of (center . normal) area / 3 (divergence theorem)
  double worst_normal = 0;        // max | |n| - 1 |
  double longest_edge = 0;        // max of 2 |half_u|, 2 |half_v|
  double smallest_area = std::numeric_limits<double>::infinity();
};

Totals Sum(const std::vector<SurfaceElement>& elements) {
  Totals t;
  for (const SurfaceElement& e : elements) {
    t.area += e.area;
    t.normal_area += e.normal * e.area;
    t.volume += e.center.dot(e.normal) * e.area / 3;
    t.worst_normal = std::max(t.worst_normal, std::abs(e.normal.norm() - 1));
    t.longest_edge = std::max({t.longest_edge, 2 * e.half_u.norm(), 2 * e.half_v.norm()});
    t.smallest_area = std::min(t.smallest_area, e.area);
  }
  return t;
}

std::vector<SurfaceElement> Cut(const ShapeSpec& spec, double element_size) {
  std::vector<SurfaceElement> elements;
  std::string error;
  EXPECT_TRUE(Discretize(spec, element_size, &elements, &error)) << error;
  EXPECT_TRUE(error.empty()) << error;
  return elements;
}

ShapeSpec Spec(Shape shape, double x, double y = 0, double z = 0) {
  ShapeSpec spec;
  spec.shape = shape;
  spec.size = Vector3d(x, y, z);
  return spec;
}

// A box with half sizes (a, b, c) as 8 shared vertices and 12 triangles wound outward
// (counter-clockwise seen from outside). Face k = 0, 1, 2 is normal to x, y, z.
TriangleMesh BoxMesh(double a, double b, double c) {
  TriangleMesh mesh;
  for (int i = 0; i < 8; ++i) {
    mesh.vertices.push_back(i & 1 ? a : -a);
    mesh.vertices.push_back(i & 2 ? b : -b);
    mesh.vertices.push_back(i & 4 ? c : -c);
  }
  const auto vertex = [&](int i) {
    return Vector3d(mesh.vertices[3 * i], mesh.vertices[3 * i + 1], mesh.vertices[3 * i + 2]);
  };
  for (int k = 0; k < 3; ++k) {
    const int i = (k + 1) % 3, j = (k + 2) % 3;
    for (int side = 0; side < 2; ++side) {
      // Corners in the order (i, j) = (0, 0), (1, 0), (1, 1), (0, 1): counter-clockwise about
      // +k, since e_i x e_j = e_k.
      const int base = side << k;
      const int c00 = base, c10 = base | (1 << i), c11 = base | (1 << i) | (1 << j),
                c01 = base | (1 << j);
      int tri[2][3] = {{c00, c10, c11}, {c00, c11, c01}};
      for (auto& t : tri) {
        if (side == 0) std::swap(t[1], t[2]);  // the -k face winds the other way
        const Vector3d n = (vertex(t[1]) - vertex(t[0])).cross(vertex(t[2]) - vertex(t[0]));
        EXPECT_GT(n.dot(vertex(t[0])), 0) << "test fixture: triangle wound inward";
        mesh.faces.insert(mesh.faces.end(), {t[0], t[1], t[2]});
      }
    }
  }
  return mesh;
}

ShapeSpec MeshSpec(const TriangleMesh* mesh) {
  ShapeSpec spec;
  spec.shape = Shape::kMesh;
  spec.mesh = mesh;
  return spec;
}

// Surface area of the ellipsoid with semi-axes (a, b, c), by the midpoint rule over the octant
// in (theta, phi): |x_theta x x_phi| = sin(theta) sqrt(b^2 c^2 s^2 cos^2 phi + a^2 c^2 s^2
// sin^2 phi + a^2 b^2 cos^2 theta), s = sin(theta). Relative error about 1e-7.
double EllipsoidArea(double a, double b, double c) {
  const int n = 1500;
  const double h = 0.5 * kPi / n;
  double sum = 0;
  for (int i = 0; i < n; ++i) {
    const double t = (i + 0.5) * h, st = std::sin(t), ct = std::cos(t);
    for (int j = 0; j < n; ++j) {
      const double p = (j + 0.5) * h, cp = std::cos(p), sp = std::sin(p);
      sum += st * std::sqrt(b * b * c * c * st * st * cp * cp + a * a * c * c * st * st * sp * sp +
                            a * a * b * b * ct * ct);
    }
  }
  return 8 * sum * h * h;
}

// Knud Thomsen's approximation (relative error at most 1.061%).
double ThomsenArea(double a, double b, double c) {
  const double p = 1.6075;
  const double ap = std::pow(a, p), bp = std::pow(b, p), cp = std::pow(c, p);
  return 4 * kPi * std::pow((ap * bp + ap * cp + bp * cp) / 3, 1 / p);
}

double Rel(double value, double expected) { return std::abs(value - expected) / expected; }

TEST(SurfaceElements, ShapeNames) {
  EXPECT_STREQ(ShapeName(Shape::kBox), "box");
  EXPECT_STREQ(ShapeName(Shape::kSphere), "sphere");
  EXPECT_STREQ(ShapeName(Shape::kCapsule), "capsule");
  EXPECT_STREQ(ShapeName(Shape::kCylinder), "cylinder");
  EXPECT_STREQ(ShapeName(Shape::kEllipsoid), "ellipsoid");
  EXPECT_STREQ(ShapeName(Shape::kMesh), "mesh");
}

TEST(SurfaceElements, BoxTotalsAreExact) {
  for (const Vector3d& s :
       {Vector3d(0.05, 0.03, 0.002), Vector3d(0.01, 0.01, 0.01), Vector3d(0.123, 0.0071, 0.04)}) {
    for (const double h : {0.005, 0.0033, 0.02}) {
      const Totals t = Sum(Cut(Spec(Shape::kBox, s.x(), s.y(), s.z()), h));
      const double area = 8 * (s.x() * s.y() + s.y() * s.z() + s.z() * s.x());
      EXPECT_NEAR(t.area, area, 1e-12 * area) << s.transpose() << " h " << h;
      EXPECT_NEAR(t.normal_area.norm(), 0, 1e-12 * area);
      EXPECT_NEAR(t.volume, 8 * s.prod(), 1e-12 * s.prod());
      EXPECT_LE(t.worst_normal, 1e-12);
      EXPECT_LE(t.longest_edge, h * (1 + 1e-9));
    }
  }
}

TEST(SurfaceElements, SphereTotalsAreExact) {
  for (const double r : {0.02, 0.0071, 0.15}) {
    for (const double h : {0.005, 0.0021, 0.03}) {
      const Totals t = Sum(Cut(Spec(Shape::kSphere, r), h));
      const double area = 4 * kPi * r * r;
      EXPECT_NEAR(t.area, area, 1e-9 * area) << "r " << r << " h " << h;
      EXPECT_NEAR(t.normal_area.norm(), 0, 1e-9 * area);
      EXPECT_NEAR(t.volume, area * r / 3, 1e-9 * area * r);
      EXPECT_LE(t.worst_normal, 1e-12);
      EXPECT_LE(t.longest_edge, h * 1.01);
    }
  }
}

TEST(SurfaceElements, CylinderTotalsAreExact) {
  for (const Vector3d& s :
       {Vector3d(0.01, 0.03, 0), Vector3d(0.05, 0.004, 0), Vector3d(0.0033, 0.1, 0)}) {
    for (const double h : {0.005, 0.0017, 0.02}) {
      const double r = s.x(), l = s.y();
      const Totals t = Sum(Cut(Spec(Shape::kCylinder, r, l), h));
      const double area = 4 * kPi * r * l + 2 * kPi * r * r;
      const double volume = 2 * kPi * r * r * l;
      EXPECT_NEAR(t.area, area, 1e-9 * area) << s.transpose() << " h " << h;
      EXPECT_NEAR(t.normal_area.norm(), 0, 1e-9 * area);
      EXPECT_NEAR(t.volume, volume, 1e-9 * volume);
      EXPECT_LE(t.worst_normal, 1e-12);
      EXPECT_LE(t.longest_edge, h * 1.01);
    }
  }
}

TEST(SurfaceElements, CapsuleTotals) {
  for (const Vector3d& s :
       {Vector3d(0.01, 0.03, 0), Vector3d(0.05, 0.004, 0), Vector3d(0.0033, 0.1, 0)}) {
    // Moderate sizes: elements no larger than the radius.
    for (const double h : {0.005, 0.0017}) {
      if (h > s.x()) continue;
      const double r = s.x(), l = s.y();
      const Totals t = Sum(Cut(Spec(Shape::kCapsule, r, l), h));
      const double area = 4 * kPi * r * l + 4 * kPi * r * r;
      const double volume = 2 * kPi * r * r * l + 4.0 / 3 * kPi * r * r * r;
      EXPECT_NEAR(t.area, area, 1e-9 * area) << s.transpose() << " h " << h;
      EXPECT_NEAR(t.normal_area.norm(), 0, 1e-9 * area);
      // The caps' centres sit at mid-angle, so (center . normal) is only second-order exact.
      EXPECT_LT(Rel(t.volume, volume), 0.01) << s.transpose() << " h " << h;
      EXPECT_LE(t.worst_normal, 1e-12);
      EXPECT_LE(t.longest_edge, h * 1.01);
    }
  }
}

TEST(SurfaceElements, CapsuleVolumeConvergesSecondOrder) {
  // The caps' patch centres sit at mid-angle, off their area centroid by O(h^2); the caps' offset
  // l along the axis multiplies it. Halving h must cut the error by about 4 (at least 3).
  const double r = 0.0033, l = 0.1;
  const double volume = 2 * kPi * r * r * l + 4.0 / 3 * kPi * r * r * r;
  double previous = 0;
  for (const double h : {0.002, 0.001, 0.0005, 0.00025}) {
    const double error = Rel(Sum(Cut(Spec(Shape::kCapsule, r, l), h)).volume, volume);
    if (previous > 0) {
      EXPECT_LT(error, previous / 3) << "h " << h;
    }
    previous = error;
  }
  EXPECT_LT(previous, 3e-4);
}

TEST(SurfaceElements, EllipsoidTotals) {
  for (const Vector3d& s :
       {Vector3d(0.03, 0.02, 0.01), Vector3d(0.01, 0.01, 0.04), Vector3d(0.05, 0.05, 0.01)}) {
    const double reference = EllipsoidArea(s.x(), s.y(), s.z());
    ASSERT_LT(Rel(ThomsenArea(s.x(), s.y(), s.z()), reference), 0.011) << "test's own quadrature";
    const double volume = 4.0 / 3 * kPi * s.prod();
    for (const double h : {0.005, 0.001}) {
      const Totals t = Sum(Cut(Spec(Shape::kEllipsoid, s.x(), s.y(), s.z()), h));
      // Moderate size (5 mm) within 1%, fine size (1 mm) within 0.1%.
      EXPECT_LT(Rel(t.area, reference), h > 0.002 ? 0.01 : 0.001) << s.transpose() << " h " << h;
      EXPECT_NEAR(t.normal_area.norm(), 0, 1e-9 * reference);
      EXPECT_LT(Rel(t.volume, volume), 0.01) << s.transpose() << " h " << h;
      EXPECT_LE(t.worst_normal, 1e-12);
      EXPECT_LE(t.longest_edge, h * 1.01);
    }
  }
}

TEST(SurfaceElements, ProlateSpheroidAreaMatchesClosedForm) {
  // S = 2 pi a^2 (1 + c / (a e) asin(e)), e^2 = 1 - a^2 / c^2, for semi-axes (a, a, c), c > a.
  const double a = 0.01, c = 0.03;
  const double e = std::sqrt(1 - a * a / (c * c));
  const double area = 2 * kPi * a * a * (1 + c / (a * e) * std::asin(e));
  EXPECT_LT(Rel(EllipsoidArea(a, a, c), area), 1e-6) << "test's own quadrature";
  const Totals t = Sum(Cut(Spec(Shape::kEllipsoid, a, a, c), 0.001));
  EXPECT_LT(Rel(t.area, area), 0.001);
}

TEST(SurfaceElements, MeshBoxTotalsAreExact) {
  for (const Vector3d& s : {Vector3d(0.05, 0.03, 0.002), Vector3d(0.01, 0.01, 0.01)}) {
    const TriangleMesh mesh = BoxMesh(s.x(), s.y(), s.z());
    ASSERT_EQ(mesh.faces.size(), 36u);
    for (const double h : {0.005, 0.0013, 1.0}) {
      const Totals t = Sum(Cut(MeshSpec(&mesh), h));
      const double area = 8 * (s.x() * s.y() + s.y() * s.z() + s.z() * s.x());
      EXPECT_NEAR(t.area, area, 1e-12 * area) << s.transpose() << " h " << h;
      EXPECT_NEAR(t.normal_area.norm(), 0, 1e-12 * area);
      EXPECT_NEAR(t.volume, 8 * s.prod(), 1e-9 * s.prod());
      EXPECT_LE(t.worst_normal, 1e-12);
      EXPECT_LE(t.longest_edge, h * (1 + 1e-9));
    }
  }
}

TEST(SurfaceElements, MeshIgnoresSize) {
  const TriangleMesh mesh = BoxMesh(0.02, 0.01, 0.03);
  ShapeSpec spec = MeshSpec(&mesh);
  const Totals reference = Sum(Cut(spec, 0.004));
  spec.size = Vector3d(-1, std::nan(""), 0);
  const Totals t = Sum(Cut(spec, 0.004));
  EXPECT_EQ(t.area, reference.area);
}

TEST(SurfaceElements, MeshNormalsFollowWinding) {
  const TriangleMesh mesh = BoxMesh(0.02, 0.01, 0.03);
  for (const SurfaceElement& e : Cut(MeshSpec(&mesh), 0.004)) {
    // Every point of the box's surface has its outward normal along the dominant axis.
    int k;
    e.normal.cwiseAbs().maxCoeff(&k);
    EXPECT_NEAR(e.normal[k], e.center[k] > 0 ? 1 : -1, 1e-12);
  }
}

// Every primitive's normals point outward: center . normal > 0 for these convex shapes centred
// at the origin, and every element's area is positive.
TEST(SurfaceElements, NormalsOutwardAndAreasPositive) {
  const TriangleMesh mesh = BoxMesh(0.02, 0.01, 0.03);
  for (const ShapeSpec& spec :
       {Spec(Shape::kBox, 0.02, 0.01, 0.03), Spec(Shape::kSphere, 0.02),
        Spec(Shape::kCapsule, 0.01, 0.02), Spec(Shape::kCylinder, 0.01, 0.02),
        Spec(Shape::kEllipsoid, 0.03, 0.02, 0.01), MeshSpec(&mesh)}) {
    const std::vector<SurfaceElement> elements = Cut(spec, 0.004);
    ASSERT_FALSE(elements.empty());
    for (const SurfaceElement& e : elements) {
      ASSERT_GT(e.center.dot(e.normal), 0) << ShapeName(spec.shape);
      ASSERT_GT(e.area, 0) << ShapeName(spec.shape);
      ASSERT_TRUE(e.center.allFinite() && e.half_u.allFinite() && e.half_v.allFinite());
      // The half-edges lie in the element's plane.
      ASSERT_NEAR(e.half_u.dot(e.normal), 0, 1e-12) << ShapeName(spec.shape);
      ASSERT_NEAR(e.half_v.dot(e.normal), 0, 1e-12) << ShapeName(spec.shape);
    }
  }
}

// Element edges never exceed the element size (curved patches: measured along the arc at the
// patch centre), over many sizes and element sizes.
TEST(SurfaceElements, NoEdgeLongerThanElementSize) {
  const TriangleMesh mesh = BoxMesh(0.031, 0.012, 0.0043);
  for (const double h : {0.0005, 0.001, 0.0027, 0.005, 0.0093, 0.05}) {
    for (const ShapeSpec& spec :
         {Spec(Shape::kBox, 0.031, 0.012, 0.0043), Spec(Shape::kSphere, 0.017),
          Spec(Shape::kCapsule, 0.008, 0.023), Spec(Shape::kCylinder, 0.013, 0.0041),
          Spec(Shape::kEllipsoid, 0.031, 0.012, 0.0043), MeshSpec(&mesh)}) {
      const Totals t = Sum(Cut(spec, h));
      EXPECT_LE(t.longest_edge, h * 1.01) << ShapeName(spec.shape) << " h " << h;
      EXPECT_LE(t.worst_normal, 1e-12) << ShapeName(spec.shape) << " h " << h;
    }
  }
}

// CountElements promises the number Discretize would produce.
TEST(SurfaceElements, CountElementsMatchesDiscretize) {
  const TriangleMesh mesh = BoxMesh(0.031, 0.012, 0.0043);
  std::string mismatches;
  int cases = 0, wrong = 0;
  for (const ShapeSpec& spec :
       {Spec(Shape::kBox, 0.031, 0.012, 0.0043), Spec(Shape::kSphere, 0.017),
        Spec(Shape::kCapsule, 0.008, 0.023), Spec(Shape::kCylinder, 0.013, 0.0041),
        Spec(Shape::kEllipsoid, 0.031, 0.012, 0.0043), MeshSpec(&mesh)}) {
    for (const double h : {0.0005, 0.001, 0.0027, 0.005, 0.0093, 0.05}) {
      const long long produced = static_cast<long long>(Cut(spec, h).size());
      const long long counted = CountElements(spec, h);
      ++cases;
      if (counted == produced) continue;
      ++wrong;
      mismatches += std::string("\n  ") + ShapeName(spec.shape) + " h " + std::to_string(h) +
                    ": CountElements " + std::to_string(counted) + ", Discretize " +
                    std::to_string(produced);
    }
  }
  EXPECT_EQ(wrong, 0) << wrong << " of " << cases << " cases differ:" << mismatches;
}

// The plugin refuses absurd requests with CountElements: it must not under-count them, even
// where the number of divisions along an edge exceeds the range of an int. Counts saturate at a
// huge value, far above anything Discretize accepts.
TEST(SurfaceElements, CountElementsHugeForTinyElements) {
  const ShapeSpec box = Spec(Shape::kBox, 1, 1, 1);
  EXPECT_EQ(CountElements(box, 1e-5), 6LL * 200000 * 200000);
  EXPECT_GT(CountElements(box, 1e-6), kMaxDiscretizeElements);
  EXPECT_GE(CountElements(box, 1e-10), 4000000LL) << "divisions per edge 2e10 > INT_MAX";
  EXPECT_GE(CountElements(Spec(Shape::kSphere, 1), 1e-10), 4000000LL);
  std::vector<SurfaceElement> out;
  std::string error;
  EXPECT_FALSE(Discretize(box, 1e-6, &out, &error));
  EXPECT_NE(error.find("elements"), std::string::npos) << error;
  EXPECT_TRUE(out.empty());
}

TEST(SurfaceElements, CoarseElementSizeStillCoversShape) {
  // Element size larger than the shape: one division per edge (or the minimum for a curve).
  const Totals box = Sum(Cut(Spec(Shape::kBox, 0.01, 0.02, 0.03), 1.0));
  EXPECT_NEAR(box.area, 8 * (0.01 * 0.02 + 0.02 * 0.03 + 0.03 * 0.01), 1e-15);
  const Totals sphere = Sum(Cut(Spec(Shape::kSphere, 0.01), 1.0));
  EXPECT_NEAR(sphere.area, 4 * kPi * 1e-4, 1e-12);
  EXPECT_EQ(Cut(Spec(Shape::kBox, 0.01, 0.02, 0.03), 1.0).size(), 6u);
}

// --- Bad input ---------------------------------------------------------------------------------

void ExpectFails(const ShapeSpec& spec, double element_size, const std::string& what) {
  std::vector<SurfaceElement> elements(3);
  std::string error;
  EXPECT_FALSE(Discretize(spec, element_size, &elements, &error)) << what;
  EXPECT_FALSE(error.empty()) << what;
}

TEST(SurfaceElements, RejectsBadElementSize) {
  const ShapeSpec box = Spec(Shape::kBox, 0.01, 0.01, 0.01);
  ExpectFails(box, 0, "zero element size");
  ExpectFails(box, -0.005, "negative element size");
  ExpectFails(box, std::nan(""), "NaN element size");
  ExpectFails(box, std::numeric_limits<double>::infinity(), "infinite element size");
}

TEST(SurfaceElements, RejectsBadShapeSize) {
  const double nan = std::nan(""), inf = std::numeric_limits<double>::infinity();
  ExpectFails(Spec(Shape::kBox, 0.01, -0.01, 0.01), 0.005, "box negative size");
  ExpectFails(Spec(Shape::kBox, 0.01, 0.01, 0), 0.005, "box zero size");
  ExpectFails(Spec(Shape::kBox, nan, 0.01, 0.01), 0.005, "box NaN size");
  ExpectFails(Spec(Shape::kSphere, -0.01), 0.005, "sphere negative radius");
  ExpectFails(Spec(Shape::kSphere, nan), 0.005, "sphere NaN radius");
  ExpectFails(Spec(Shape::kSphere, inf), 0.005, "sphere infinite radius");
  ExpectFails(Spec(Shape::kCapsule, 0.01, -0.02), 0.005, "capsule negative half-length");
  ExpectFails(Spec(Shape::kCylinder, nan, 0.02), 0.005, "cylinder NaN radius");
  ExpectFails(Spec(Shape::kEllipsoid, 0.01, 0.02, -0.03), 0.005, "ellipsoid negative axis");
  // The error names the shape.
  std::vector<SurfaceElement> elements;
  std::string error;
  ASSERT_FALSE(Discretize(Spec(Shape::kCylinder, -0.01, 0.02), 0.005, &elements, &error));
  EXPECT_NE(error.find("cylinder"), std::string::npos) << error;
}

TEST(SurfaceElements, RejectsMeshWithoutArea) {
  TriangleMesh degenerate;
  degenerate.vertices = {0, 0, 0, 1, 0, 0, 2, 0, 0, 0, 1, 0};
  degenerate.faces = {0, 1, 2, 0, 0, 3, 1, 1, 1};  // collinear, repeated vertices
  ExpectFails(MeshSpec(&degenerate), 0.005, "mesh with only degenerate triangles");
  TriangleMesh empty;
  ExpectFails(MeshSpec(&empty), 0.005, "mesh without faces");
  ExpectFails(MeshSpec(nullptr), 0.005, "mesh shape without mesh");
  TriangleMesh bad_index = BoxMesh(0.01, 0.01, 0.01);
  bad_index.faces.insert(bad_index.faces.end(), {0, 1, 8});
  ExpectFails(MeshSpec(&bad_index), 0.005, "mesh face indexing a missing vertex");
  bad_index.faces.back() = -1;
  ExpectFails(MeshSpec(&bad_index), 0.005, "mesh face with a negative index");
}

TEST(SurfaceElements, MeshSkipsDegenerateTriangle) {
  const TriangleMesh good = BoxMesh(0.02, 0.01, 0.03);
  TriangleMesh with_degenerate = good;
  // Vertex 8 is the midpoint of the edge 0-1: triangle (0, 1, 8) is collinear, (2, 2, 5) a
  // repeated vertex.
  with_degenerate.vertices.insert(with_degenerate.vertices.end(), {0, -0.01, -0.03});
  with_degenerate.faces.insert(with_degenerate.faces.begin() + 9, {0, 1, 8});
  with_degenerate.faces.insert(with_degenerate.faces.end(), {2, 2, 5});
  const std::vector<SurfaceElement> reference = Cut(MeshSpec(&good), 0.004);
  const std::vector<SurfaceElement> elements = Cut(MeshSpec(&with_degenerate), 0.004);
  ASSERT_EQ(elements.size(), reference.size());
  const Totals t = Sum(elements);
  EXPECT_NEAR(t.area, Sum(reference).area, 1e-15);
  EXPECT_NEAR(t.volume, 8 * 0.02 * 0.01 * 0.03, 1e-15);
  for (const SurfaceElement& e : elements) ASSERT_TRUE(e.normal.allFinite());
}

TEST(SurfaceElements, CountElementsSkipsDegenerateTriangles) {
  TriangleMesh mesh = BoxMesh(0.02, 0.01, 0.03);
  mesh.vertices.insert(mesh.vertices.end(), {0, -0.01, -0.03});
  mesh.faces.insert(mesh.faces.end(), {0, 1, 8, 2, 2, 5});
  const std::vector<SurfaceElement> elements = Cut(MeshSpec(&mesh), 0.004);
  EXPECT_EQ(CountElements(MeshSpec(&mesh), 0.004), static_cast<long long>(elements.size()));
}

}  // namespace
}  // namespace terradyn
