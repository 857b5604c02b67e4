// Surface elements: a geom's surface cut into small flat patches, once, in the geom's frame.
//
// Each element carries its centre, outward unit normal, area and two tangent half-edge vectors.
// The half-edge vectors give the element's vertical half-span once it is rotated into the world,
// so that an element cut by the free surface can be clipped (see GeomForce) instead of being
// counted whole or not at all.

#ifndef TERRADYN_PLUGIN_CORE_SURFACE_ELEMENTS_H_
#define TERRADYN_PLUGIN_CORE_SURFACE_ELEMENTS_H_

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <limits>
#include <string>
#include <vector>

namespace terradyn {

struct SurfaceElement {
  Eigen::Vector3d center;  // geom frame, m
  Eigen::Vector3d normal;  // geom frame, unit, outward
  Eigen::Vector3d half_u;  // geom frame, half of the first edge, m
  Eigen::Vector3d half_v;  // geom frame, half of the second edge, m
  double area;             // m^2
  // Curved patches only (zero on flat faces): half the change of the unit normal across the patch
  // along each edge, and |normal_u| + |normal_v|. GeomForce uses them to weight a patch that the
  // leading/trailing boundary (n . v = 0) crosses by its leading share.
  Eigen::Vector3d normal_u = Eigen::Vector3d::Zero();
  Eigen::Vector3d normal_v = Eigen::Vector3d::Zero();
  double normal_spread = 0;
  // A triangle (mesh) element: its vertices are center - half_u - 2/3 half_v,
  // center + half_u - 2/3 half_v and center + 4/3 half_v. Otherwise a parallelogram (or a patch
  // of a curved surface) spanned by center +- half_u +- half_v.
  bool triangle = false;
  // An upper bound on how far the element reaches from its centre along any unit vector (the
  // vertical in GeomForce): at least |up . half_u| + |up . half_v| for a parallelogram, the largest
  // vertex offset for a triangle. GeomForce decides wholly submerged and wholly dry elements by it
  // without the two dot products of the clipping. Discretize sets it; the default, infinity, makes
  // GeomForce always take the exact path. A float, so that it fits beside `triangle` (the element
  // stays 168 bytes); rounded up.
  float reach = std::numeric_limits<float>::infinity();
};

// Discretize refuses to make more elements than this for one shape.
inline constexpr long long kMaxDiscretizeElements = 50000000;

enum class Shape { kBox, kSphere, kCapsule, kCylinder, kEllipsoid, kMesh };

// Name of a shape as MJCF spells it ("box", "sphere", ...).
const char* ShapeName(Shape shape);

// A triangle mesh in the geom frame (vertices xyz, faces as vertex-index triples).
struct TriangleMesh {
  std::vector<double> vertices;
  std::vector<int> faces;
};

// Size parameters follow MuJoCo's geom_size: box half-sizes (x, y, z); sphere radius; capsule and
// cylinder (radius, half-length along z); ellipsoid semi-axes (x, y, z). Mesh ignores size.
struct ShapeSpec {
  Shape shape = Shape::kBox;
  Eigen::Vector3d size = Eigen::Vector3d::Zero();
  const TriangleMesh* mesh = nullptr;
};

// Number of elements Discretize would produce, exactly (cheap: no element is built; saturates at a
// huge value for absurd sizes), so that callers can refuse before allocating.
long long CountElements(const ShapeSpec& spec, double element_size);

// Cuts the shape into elements no longer than element_size along either edge (curved patches:
// along the arc). Returns false with a message in *error on bad sizes or a mesh without area.
bool Discretize(const ShapeSpec& spec, double element_size, std::vector<SurfaceElement>* out,
                std::string* error);

}  // namespace terradyn

#endif  // TERRADYN_PLUGIN_CORE_SURFACE_ELEMENTS_H_
