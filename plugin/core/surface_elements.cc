#include "plugin/core/surface_elements.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace terradyn {
namespace {

using Eigen::Vector3d;
constexpr double kPi = 3.14159265358979323846;
// Division counts saturate here (a count this large is refused by every caller), which keeps
// the arithmetic defined for absurd element sizes.
constexpr long long kHuge = 1000000000000LL;
// Counting loops over rings stop early past this many rings: the count is huge anyway.
constexpr long long kMaxRings = 10000000LL;

// Number of equal divisions of `length` so that none exceeds h (at least 1, at most kHuge).
long long Divisions(double length, double h) {
  const double n = std::ceil(length / h - 1e-9);
  if (!(n < static_cast<double>(kHuge))) return kHuge;
  return std::max(1LL, static_cast<long long>(n));
}

// Azimuthal divisions of a full circle: a multiple of 4, so that the elements are mirror-symmetric
// about both axes of the circle and a symmetric motion gets no spurious sideways force.
long long CircleDivisions(double circumference, double h) {
  const long long n = Divisions(circumference, h);
  return n >= kHuge ? kHuge : (n + 3) / 4 * 4;
}

// Each Add* appends its elements to *out, or only counts them when out is null, and returns the
// count.

long long AddBox(const Vector3d& s, double h, std::vector<SurfaceElement>* out) {
  long long count = 0;
  for (int k = 0; k < 3; ++k) {
    const int i = (k + 1) % 3, j = (k + 2) % 3;
    const long long ni = Divisions(2 * s[i], h), nj = Divisions(2 * s[j], h);
    if (!out) {
      count += 2 * std::min(kHuge, ni * std::min(nj, kHuge / ni));
      continue;
    }
    const double du = 2 * s[i] / static_cast<double>(ni), dv = 2 * s[j] / static_cast<double>(nj);
    for (int sign = -1; sign <= 1; sign += 2) {
      for (long long a = 0; a < ni; ++a) {
        for (long long b = 0; b < nj; ++b) {
          SurfaceElement e;
          e.center = Vector3d::Zero();
          e.center[k] = sign * s[k];
          e.center[i] = -s[i] + (static_cast<double>(a) + 0.5) * du;
          e.center[j] = -s[j] + (static_cast<double>(b) + 0.5) * dv;
          e.normal = Vector3d::Unit(k) * sign;
          e.half_u = Vector3d::Unit(i) * (0.5 * du);
          e.half_v = Vector3d::Unit(j) * (0.5 * dv);
          e.area = du * dv;
          out->push_back(e);
          ++count;
        }
      }
    }
  }
  return count;
}

// Patches of the ellipsoid x = offset + diag(radii) q, q on the unit sphere, for polar angles
// theta in [theta0, theta1] (theta from +z). A sphere is radii (r, r, r): its patch areas are
// exact, r^2 (cos t0 - cos t1) dphi; for an ellipsoid the linear map's area factor
// det(M) |M^-1 q| is taken at the patch centre. A full sphere gets an even number of rings, so
// that a ring boundary lies on the equator.
long long AddEllipsoidPatches(const Vector3d& offset, const Vector3d& radii, double theta0,
                              double theta1, double h, std::vector<SurfaceElement>* out) {
  const double rmax = radii.maxCoeff();
  long long nt = Divisions(rmax * (theta1 - theta0), h);
  if (theta0 == 0 && theta1 == kPi && nt % 2) ++nt;
  if (nt > kMaxRings) return kHuge;
  const double dt = (theta1 - theta0) / static_cast<double>(nt);
  const double det = radii.prod();
  long long count = 0;
  for (long long it = 0; it < nt; ++it) {
    const double t1 = theta0 + static_cast<double>(it) * dt, t2 = t1 + dt, tm = 0.5 * (t1 + t2);
    // Widest circle of the ring sets the number of azimuthal divisions.
    const double widest =
        (t1 <= kPi / 2 && t2 >= kPi / 2) ? 1.0 : std::max(std::sin(t1), std::sin(t2));
    const long long np = CircleDivisions(2 * kPi * rmax * widest, h);
    count = std::min(kHuge, count + np);
    if (!out) continue;
    const double dp = 2 * kPi / static_cast<double>(np);
    const double unit_area = (std::cos(t1) - std::cos(t2)) * dp;
    for (long long ip = 0; ip < np; ++ip) {
      const double pm = (static_cast<double>(ip) + 0.5) * dp;
      const Vector3d q(std::sin(tm) * std::cos(pm), std::sin(tm) * std::sin(pm), std::cos(tm));
      const Vector3d dq_dt(std::cos(tm) * std::cos(pm), std::cos(tm) * std::sin(pm), -std::sin(tm));
      const Vector3d dq_dp(-std::sin(tm) * std::sin(pm), std::sin(tm) * std::cos(pm), 0);
      const Vector3d m_inv_q = q.cwiseQuotient(radii);
      const auto normal_at = [&radii](double t, double p) {
        return Vector3d(std::sin(t) * std::cos(p), std::sin(t) * std::sin(p), std::cos(t))
            .cwiseQuotient(radii)
            .normalized();
      };
      SurfaceElement e;
      e.center = offset + radii.cwiseProduct(q);
      e.normal = m_inv_q.normalized();
      e.normal_u = 0.5 * (normal_at(t2, pm) - normal_at(t1, pm));
      e.normal_v = 0.5 * (normal_at(tm, pm + 0.5 * dp) - normal_at(tm, pm - 0.5 * dp));
      e.normal_spread = e.normal_u.norm() + e.normal_v.norm();
      e.half_u = radii.cwiseProduct(dq_dt) * (0.5 * dt);
      e.half_v = radii.cwiseProduct(dq_dp) * (0.5 * dp);
      e.area = unit_area * det * m_inv_q.norm();
      out->push_back(e);
    }
  }
  return count;
}

long long AddCylinderSide(double r, double half_length, double h,
                          std::vector<SurfaceElement>* out) {
  const long long np = CircleDivisions(2 * kPi * r, h), nz = Divisions(2 * half_length, h);
  if (!out) return std::min(kHuge, np * std::min(nz, kHuge / np));
  const double dp = 2 * kPi / static_cast<double>(np),
               dz = 2 * half_length / static_cast<double>(nz);
  for (long long ip = 0; ip < np; ++ip) {
    const double pm = (static_cast<double>(ip) + 0.5) * dp;
    const Vector3d radial(std::cos(pm), std::sin(pm), 0);
    const Vector3d tangent(-std::sin(pm), std::cos(pm), 0);
    for (long long iz = 0; iz < nz; ++iz) {
      SurfaceElement e;
      e.center = r * radial + Vector3d(0, 0, -half_length + (static_cast<double>(iz) + 0.5) * dz);
      e.normal = radial;
      e.normal_u = tangent * std::sin(0.5 * dp);
      e.normal_spread = std::sin(0.5 * dp);
      e.half_u = tangent * (0.5 * r * dp);
      e.half_v = Vector3d(0, 0, 0.5 * dz);
      e.area = r * dp * dz;
      out->push_back(e);
    }
  }
  return np * nz;
}

// Flat disk of radius r at height z, normal +z or -z, cut into annular sectors. Each centre is
// the sector's area centroid, so a field linear in position integrates exactly.
long long AddDisk(double r, double z, double nz_sign, double h, std::vector<SurfaceElement>* out) {
  const long long nr = Divisions(r, h);
  if (nr > kMaxRings) return kHuge;
  const double dr = r / static_cast<double>(nr);
  long long count = 0;
  for (long long ir = 0; ir < nr; ++ir) {
    const double r1 = static_cast<double>(ir) * dr, r2 = r1 + dr;
    const long long np = CircleDivisions(2 * kPi * r2, h);
    count = std::min(kHuge, count + np);
    if (!out) continue;
    const double dp = 2 * kPi / static_cast<double>(np);
    const double half = 0.5 * dp;
    const double rc =
        (2.0 / 3.0) * (r2 * r2 * r2 - r1 * r1 * r1) / (r2 * r2 - r1 * r1) * std::sin(half) / half;
    for (long long ip = 0; ip < np; ++ip) {
      const double pm = (static_cast<double>(ip) + 0.5) * dp;
      const Vector3d radial(std::cos(pm), std::sin(pm), 0);
      const Vector3d tangent(-std::sin(pm), std::cos(pm), 0);
      SurfaceElement e;
      e.center = rc * radial + Vector3d(0, 0, z);
      e.normal = Vector3d(0, 0, nz_sign);
      e.half_u = radial * (0.5 * dr);
      e.half_v = tangent * (0.5 * 0.5 * (r1 + r2) * dp);
      e.area = 0.5 * (r2 * r2 - r1 * r1) * dp;
      out->push_back(e);
    }
  }
  return count;
}

// Each triangle is split into n^2 similar triangles (n from its longest edge). Triangle elements
// keep half_u = (b - a) / 2 and half_v = (c - (a + b) / 2) / 2 of their vertices a, b, c, from
// which GeomForce recovers the vertices for exact clipping. Degenerate (zero-area) triangles
// carry no surface and are skipped. Returns -1 (with *error) on a bad face.
long long AddMesh(const TriangleMesh& mesh, double h, std::vector<SurfaceElement>* out,
                  std::string* error) {
  const long long nv = static_cast<long long>(mesh.vertices.size() / 3);
  const auto vertex = [&](int i) {
    return Vector3d(mesh.vertices[3 * i], mesh.vertices[3 * i + 1], mesh.vertices[3 * i + 2]);
  };
  double total = 0;
  long long count = 0;
  for (size_t f = 0; f + 2 < mesh.faces.size(); f += 3) {
    const int i0 = mesh.faces[f], i1 = mesh.faces[f + 1], i2 = mesh.faces[f + 2];
    if (i0 < 0 || i1 < 0 || i2 < 0 || i0 >= nv || i1 >= nv || i2 >= nv) {
      if (error) *error = "mesh face " + std::to_string(f / 3) + " indexes a missing vertex";
      return -1;
    }
    const Vector3d p0 = vertex(i0), p1 = vertex(i1), p2 = vertex(i2);
    const Vector3d cross = (p1 - p0).cross(p2 - p0);
    const double twice_area = cross.norm();
    const double longest = std::max({(p1 - p0).norm(), (p2 - p1).norm(), (p0 - p2).norm()});
    if (!(twice_area > 1e-12 * longest * longest) || !std::isfinite(twice_area)) continue;
    const long long n = Divisions(longest, h);
    count = std::min(kHuge, count + std::min(kHuge, n * std::min(n, kHuge / n)));
    total += 0.5 * twice_area;
    if (!out) continue;
    const Vector3d normal = cross / twice_area;
    const double dn = static_cast<double>(n);
    const Vector3d du = (p1 - p0) / dn, dv = (p2 - p0) / dn;
    const double area = 0.5 * twice_area / (dn * dn);
    const auto add = [&](const Vector3d& a, const Vector3d& b, const Vector3d& c) {
      SurfaceElement e;
      e.center = (a + b + c) / 3.0;
      e.normal = normal;
      e.half_u = 0.5 * (b - a);
      e.half_v = 0.5 * (c - 0.5 * (a + b));
      e.area = area;
      e.triangle = true;
      out->push_back(e);
    };
    for (long long i = 0; i < n; ++i) {
      for (long long j = 0; i + j < n; ++j) {
        const Vector3d a = p0 + static_cast<double>(i) * du + static_cast<double>(j) * dv;
        add(a, a + du, a + dv);
        if (i + j + 1 < n) add(a + du, a + du + dv, a + dv);
      }
    }
  }
  if (!(total > 0)) {
    if (error) *error = "mesh has no triangle with non-zero area";
    return -1;
  }
  return count;
}

// Appends (or counts, when out is null) the elements of any shape; -1 on a bad mesh.
long long AddShape(const ShapeSpec& spec, double h, std::vector<SurfaceElement>* out,
                   std::string* error) {
  const Eigen::Vector3d& s = spec.size;
  const auto sum = [](long long a, long long b) { return std::min(kHuge, a + b); };
  switch (spec.shape) {
    case Shape::kBox:
      return AddBox(s, h, out);
    case Shape::kSphere:
      return AddEllipsoidPatches(Vector3d::Zero(), Vector3d::Constant(s[0]), 0, kPi, h, out);
    case Shape::kEllipsoid:
      return AddEllipsoidPatches(Vector3d::Zero(), s, 0, kPi, h, out);
    case Shape::kCylinder:
      return sum(sum(AddCylinderSide(s[0], s[1], h, out), AddDisk(s[0], s[1], 1, h, out)),
                 AddDisk(s[0], -s[1], -1, h, out));
    case Shape::kCapsule:
      return sum(sum(AddCylinderSide(s[0], s[1], h, out),
                     AddEllipsoidPatches(Vector3d(0, 0, s[1]), Vector3d::Constant(s[0]), 0, kPi / 2,
                                         h, out)),
                 AddEllipsoidPatches(Vector3d(0, 0, -s[1]), Vector3d::Constant(s[0]), kPi / 2, kPi,
                                     h, out));
    case Shape::kMesh:
      if (!spec.mesh) {
        if (error) *error = "mesh shape without mesh data";
        return -1;
      }
      return AddMesh(*spec.mesh, h, out, error);
  }
  return -1;
}

}  // namespace

const char* ShapeName(Shape shape) {
  switch (shape) {
    case Shape::kBox:
      return "box";
    case Shape::kSphere:
      return "sphere";
    case Shape::kCapsule:
      return "capsule";
    case Shape::kCylinder:
      return "cylinder";
    case Shape::kEllipsoid:
      return "ellipsoid";
    case Shape::kMesh:
      return "mesh";
  }
  return "unknown";
}

long long CountElements(const ShapeSpec& spec, double element_size) {
  if (!(element_size > 0)) return kHuge;
  return std::max(0LL, AddShape(spec, element_size, nullptr, nullptr));
}

bool Discretize(const ShapeSpec& spec, double element_size, std::vector<SurfaceElement>* out,
                std::string* error) {
  out->clear();
  if (!(element_size > 0) || !std::isfinite(element_size)) {
    *error = "element size must be a positive finite length";
    return false;
  }
  const Eigen::Vector3d& s = spec.size;
  const int nsize = spec.shape == Shape::kBox || spec.shape == Shape::kEllipsoid ? 3
                    : spec.shape == Shape::kSphere                               ? 1
                    : spec.shape == Shape::kMesh                                 ? 0
                                                                                 : 2;
  for (int i = 0; i < nsize; ++i) {
    if (!(s[i] > 0) || !std::isfinite(s[i])) {
      std::ostringstream msg;
      msg << ShapeName(spec.shape) << " size[" << i << "] = " << s[i] << " must be positive";
      *error = msg.str();
      return false;
    }
  }
  const long long count = AddShape(spec, element_size, nullptr, error);
  if (count < 0) return false;
  if (count > kMaxDiscretizeElements) {
    *error = "element size " + std::to_string(element_size) + " gives " +
             (count >= kHuge ? std::string("too many") : std::to_string(count)) +
             " elements (at most " + std::to_string(kMaxDiscretizeElements) + ")";
    return false;
  }
  out->reserve(static_cast<size_t>(count));
  if (AddShape(spec, element_size, out, error) < 0) {
    out->clear();
    return false;
  }
  for (SurfaceElement& e : *out) {
    // |up . h| <= |h| for a unit up; a triangle's vertices lie at -+half_u - 2/3 half_v and
    // 4/3 half_v from its centroid. The margin covers the rounding of the dot products and of the
    // float.
    const double u = e.half_u.norm(), v = e.half_v.norm();
    const double reach = (e.triangle ? u + 4 * v / 3 : u + v) * (1 + 1e-6);
    e.reach = std::nextafter(static_cast<float>(reach), std::numeric_limits<float>::infinity());
  }
  static_assert(sizeof(SurfaceElement) == 168, "reach is meant to fit beside `triangle`");
  return true;
}

}  // namespace terradyn
