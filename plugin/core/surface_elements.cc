#include "plugin/core/surface_elements.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace terradyn {
namespace {

using Eigen::Vector3d;
constexpr double kPi = 3.14159265358979323846;

// Number of equal divisions of `length` so that none exceeds h.
int Divisions(double length, double h) {
  return std::max(1, static_cast<int>(std::ceil(length / h - 1e-9)));
}

void AddBox(const Vector3d& s, double h, std::vector<SurfaceElement>* out) {
  for (int k = 0; k < 3; ++k) {
    const int i = (k + 1) % 3, j = (k + 2) % 3;
    const int ni = Divisions(2 * s[i], h), nj = Divisions(2 * s[j], h);
    const double du = 2 * s[i] / ni, dv = 2 * s[j] / nj;
    for (int sign = -1; sign <= 1; sign += 2) {
      for (int a = 0; a < ni; ++a) {
        for (int b = 0; b < nj; ++b) {
          SurfaceElement e;
          e.center = Vector3d::Zero();
          e.center[k] = sign * s[k];
          e.center[i] = -s[i] + (a + 0.5) * du;
          e.center[j] = -s[j] + (b + 0.5) * dv;
          e.normal = Vector3d::Unit(k) * sign;
          e.half_u = Vector3d::Unit(i) * (0.5 * du);
          e.half_v = Vector3d::Unit(j) * (0.5 * dv);
          e.area = du * dv;
          out->push_back(e);
        }
      }
    }
  }
}

// Patches of the ellipsoid x = offset + diag(radii) q, q on the unit sphere, for polar angles
// theta in [theta0, theta1] (theta from +z). A sphere is radii (r, r, r): its patch areas are
// exact, r^2 (cos t0 - cos t1) dphi; for an ellipsoid the linear map's area factor
// det(M) |M^-1 q| is taken at the patch centre.
void AddEllipsoidPatches(const Vector3d& offset, const Vector3d& radii, double theta0,
                         double theta1, double h, std::vector<SurfaceElement>* out) {
  const double rmax = radii.maxCoeff();
  const int nt = Divisions(rmax * (theta1 - theta0), h);
  const double dt = (theta1 - theta0) / nt;
  const double det = radii.prod();
  for (int it = 0; it < nt; ++it) {
    const double t1 = theta0 + it * dt, t2 = t1 + dt, tm = 0.5 * (t1 + t2);
    // Widest circle of the ring sets the number of azimuthal divisions.
    const double widest = (t1 <= kPi / 2 && t2 >= kPi / 2) ? 1.0
                                                           : std::max(std::sin(t1), std::sin(t2));
    const int np = Divisions(2 * kPi * rmax * widest, h);
    const double dp = 2 * kPi / np;
    const double unit_area = (std::cos(t1) - std::cos(t2)) * dp;
    for (int ip = 0; ip < np; ++ip) {
      const double pm = (ip + 0.5) * dp;
      const Vector3d q(std::sin(tm) * std::cos(pm), std::sin(tm) * std::sin(pm), std::cos(tm));
      const Vector3d dq_dt(std::cos(tm) * std::cos(pm), std::cos(tm) * std::sin(pm),
                           -std::sin(tm));
      const Vector3d dq_dp(-std::sin(tm) * std::sin(pm), std::sin(tm) * std::cos(pm), 0);
      const Vector3d m_inv_q = q.cwiseQuotient(radii);
      SurfaceElement e;
      e.center = offset + radii.cwiseProduct(q);
      e.normal = m_inv_q.normalized();
      e.half_u = radii.cwiseProduct(dq_dt) * (0.5 * dt);
      e.half_v = radii.cwiseProduct(dq_dp) * (0.5 * dp);
      e.area = unit_area * det * m_inv_q.norm();
      out->push_back(e);
    }
  }
}

void AddCylinderSide(double r, double half_length, double h, std::vector<SurfaceElement>* out) {
  const int np = Divisions(2 * kPi * r, h), nz = Divisions(2 * half_length, h);
  const double dp = 2 * kPi / np, dz = 2 * half_length / nz;
  for (int ip = 0; ip < np; ++ip) {
    const double pm = (ip + 0.5) * dp;
    const Vector3d radial(std::cos(pm), std::sin(pm), 0);
    const Vector3d tangent(-std::sin(pm), std::cos(pm), 0);
    for (int iz = 0; iz < nz; ++iz) {
      SurfaceElement e;
      e.center = r * radial + Vector3d(0, 0, -half_length + (iz + 0.5) * dz);
      e.normal = radial;
      e.half_u = tangent * (0.5 * r * dp);
      e.half_v = Vector3d(0, 0, 0.5 * dz);
      e.area = r * dp * dz;
      out->push_back(e);
    }
  }
}

// Flat disk of radius r at height z, normal +z or -z, cut into annular sectors. Each centre is
// the sector's area centroid, so a field linear in position integrates exactly.
void AddDisk(double r, double z, double nz_sign, double h, std::vector<SurfaceElement>* out) {
  const int nr = Divisions(r, h);
  const double dr = r / nr;
  for (int ir = 0; ir < nr; ++ir) {
    const double r1 = ir * dr, r2 = r1 + dr;
    const int np = Divisions(2 * kPi * r2, h);
    const double dp = 2 * kPi / np;
    const double half = 0.5 * dp;
    const double rc = (2.0 / 3.0) * (r2 * r2 * r2 - r1 * r1 * r1) / (r2 * r2 - r1 * r1) *
                      std::sin(half) / half;
    for (int ip = 0; ip < np; ++ip) {
      const double pm = (ip + 0.5) * dp;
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
}

// Each triangle is split into n^2 similar triangles (n from its longest edge).
bool AddMesh(const TriangleMesh& mesh, double h, std::vector<SurfaceElement>* out,
             std::string* error) {
  const int nv = static_cast<int>(mesh.vertices.size() / 3);
  const auto vertex = [&](int i) {
    return Vector3d(mesh.vertices[3 * i], mesh.vertices[3 * i + 1], mesh.vertices[3 * i + 2]);
  };
  double total = 0;
  for (size_t f = 0; f + 2 < mesh.faces.size(); f += 3) {
    const int i0 = mesh.faces[f], i1 = mesh.faces[f + 1], i2 = mesh.faces[f + 2];
    if (i0 < 0 || i1 < 0 || i2 < 0 || i0 >= nv || i1 >= nv || i2 >= nv) {
      *error = "mesh face " + std::to_string(f / 3) + " indexes a missing vertex";
      return false;
    }
    const Vector3d p0 = vertex(i0), p1 = vertex(i1), p2 = vertex(i2);
    const Vector3d cross = (p1 - p0).cross(p2 - p0);
    const double twice_area = cross.norm();
    const double longest = std::max({(p1 - p0).norm(), (p2 - p1).norm(), (p0 - p2).norm()});
    // Degenerate (zero-area) triangles carry no surface: skipped.
    if (!(twice_area > 1e-12 * longest * longest) || !std::isfinite(twice_area)) continue;
    const Vector3d normal = cross / twice_area;
    const int n = Divisions(longest, h);
    const Vector3d du = (p1 - p0) / n, dv = (p2 - p0) / n;
    const double area = 0.5 * twice_area / (n * n);
    const auto add = [&](const Vector3d& a, const Vector3d& b, const Vector3d& c) {
      SurfaceElement e;
      e.center = (a + b + c) / 3.0;
      e.normal = normal;
      e.half_u = 0.5 * (b - a);
      e.half_v = 0.5 * (c - 0.5 * (a + b));
      e.area = area;
      out->push_back(e);
    };
    for (int i = 0; i < n; ++i) {
      for (int j = 0; i + j < n; ++j) {
        const Vector3d a = p0 + i * du + j * dv;
        add(a, a + du, a + dv);
        if (i + j + 1 < n) add(a + du, a + du + dv, a + dv);
      }
    }
    total += 0.5 * twice_area;
  }
  if (!(total > 0)) {
    *error = "mesh has no triangle with non-zero area";
    return false;
  }
  return true;
}

}  // namespace

const char* ShapeName(Shape shape) {
  switch (shape) {
    case Shape::kBox: return "box";
    case Shape::kSphere: return "sphere";
    case Shape::kCapsule: return "capsule";
    case Shape::kCylinder: return "cylinder";
    case Shape::kEllipsoid: return "ellipsoid";
    case Shape::kMesh: return "mesh";
  }
  return "unknown";
}

long long CountElements(const ShapeSpec& spec, double element_size) {
  const double h = element_size;
  const Eigen::Vector3d& s = spec.size;
  const auto div = [h](double length) { return static_cast<long long>(Divisions(length, h)); };
  switch (spec.shape) {
    case Shape::kBox:
      return 2 * (div(2 * s[0]) * div(2 * s[1]) + div(2 * s[1]) * div(2 * s[2]) +
                  div(2 * s[2]) * div(2 * s[0]));
    case Shape::kSphere:
    case Shape::kEllipsoid: {
      const double r = spec.shape == Shape::kSphere ? s[0] : s.maxCoeff();
      return div(kPi * r) * div(2 * kPi * r);
    }
    case Shape::kCapsule:
      return div(2 * kPi * s[0]) * div(2 * s[1]) + div(kPi * s[0]) * div(2 * kPi * s[0]);
    case Shape::kCylinder:
      return div(2 * kPi * s[0]) * div(2 * s[1]) + 2 * div(s[0]) * div(2 * kPi * s[0]);
    case Shape::kMesh: {
      if (!spec.mesh) return 0;
      long long count = 0;
      const auto& v = spec.mesh->vertices;
      const auto& f = spec.mesh->faces;
      const long long nv = static_cast<long long>(v.size() / 3);
      for (size_t i = 0; i + 2 < f.size(); i += 3) {
        double longest = 0;
        for (int k = 0; k < 3; ++k) {
          const int a = f[i + k], b = f[i + (k + 1) % 3];
          if (a < 0 || b < 0 || a >= nv || b >= nv) continue;
          const Vector3d pa(v[3 * a], v[3 * a + 1], v[3 * a + 2]);
          const Vector3d pb(v[3 * b], v[3 * b + 1], v[3 * b + 2]);
          longest = std::max(longest, (pa - pb).norm());
        }
        const long long n = div(longest);
        count += n * n;
      }
      return count;
    }
  }
  return 0;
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
                    : spec.shape == Shape::kSphere                             ? 1
                    : spec.shape == Shape::kMesh                               ? 0
                                                                               : 2;
  for (int i = 0; i < nsize; ++i) {
    if (!(s[i] > 0) || !std::isfinite(s[i])) {
      std::ostringstream msg;
      msg << ShapeName(spec.shape) << " size[" << i << "] = " << s[i] << " must be positive";
      *error = msg.str();
      return false;
    }
  }
  const double h = element_size;
  out->reserve(static_cast<size_t>(CountElements(spec, h)));
  switch (spec.shape) {
    case Shape::kBox:
      AddBox(s, h, out);
      break;
    case Shape::kSphere:
      AddEllipsoidPatches(Vector3d::Zero(), Vector3d::Constant(s[0]), 0, kPi, h, out);
      break;
    case Shape::kEllipsoid:
      AddEllipsoidPatches(Vector3d::Zero(), s, 0, kPi, h, out);
      break;
    case Shape::kCylinder:
      AddCylinderSide(s[0], s[1], h, out);
      AddDisk(s[0], s[1], 1, h, out);
      AddDisk(s[0], -s[1], -1, h, out);
      break;
    case Shape::kCapsule:
      AddCylinderSide(s[0], s[1], h, out);
      AddEllipsoidPatches(Vector3d(0, 0, s[1]), Vector3d::Constant(s[0]), 0, kPi / 2, h, out);
      AddEllipsoidPatches(Vector3d(0, 0, -s[1]), Vector3d::Constant(s[0]), kPi / 2, kPi, h, out);
      break;
    case Shape::kMesh:
      if (!spec.mesh) {
        *error = "mesh shape without mesh data";
        return false;
      }
      return AddMesh(*spec.mesh, h, out, error);
  }
  return true;
}

}  // namespace terradyn
