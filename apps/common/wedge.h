// Wedge heads (seed paper Fig. 5; Maladen et al., ICRA 2011): a triangular prism dragged parallel
// to its flat lower face, its upper leading face at angle alpha to the direction of motion.
//
// Cross-section in the x-z plane (motion along +x), origin at the lower leading edge:
//   lower face from (x1, 0) to (0, 0), normal -z (parallel to the motion: no normal stress);
//   leading face from (0, 0) to (h cot alpha, h): alpha < 90 deg overhangs (its normal points
//   forward and down: the grains below push it up), alpha = 90 is a vertical front,
//   alpha > 90 slopes back like a ramp (normal forward and up: pushed down);
//   back face from (h cot alpha, h) to (x1, 0), trailing; x1 = min(0, h cot alpha) - tail.
// The wedge of angle 180 - alpha is the wedge of alpha turned upside down (its leading face
// mirrored about the horizontal), up to which of its faces is flat: the "flipped" wedge of the
// paper. Every wedge has the same frontal area h x width. Extruded along y over `width`.
//
// The faces parallel to the motion (the lower face and the two end caps) trail: MuJoCo's rotation
// of the mesh into its principal axes leaves their normals at about +-1e-17 to the motion, within
// the plugin's leading tolerance (plugin/core/geom_force.h, kLeadingTolerance: 1e-9 rad), so they
// never count as leading faces. (An earlier version tilted them by a 1e-6 rad draft instead.)

#ifndef TERRADYN_APPS_COMMON_WEDGE_H_
#define TERRADYN_APPS_COMMON_WEDGE_H_

#include <Eigen/Core>
#include <string>

namespace terradyn::app {

struct Wedge {
  double alpha_deg = 60;  // angle of the upper leading face to the motion, (0, 180)
  double height = 0.03;   // h, m [assumed: about the swimmer's cross-section]
  double width = 0.05;    // along y, m [assumed: as above]
  double tail = 0.03;     // lower-face length behind the leading face's lowest/rearmost point, m
};

// Empty if valid, else what is wrong (alpha outside [5, 175] deg, non-positive sizes).
std::string CheckWedge(const Wedge& w);

// The triangle's centroid relative to the lower leading edge (x, 0, z), m. The mesh's vertices
// are given relative to this centroid, so a geom at pos p has its lower leading edge at
// p - WedgeCentroid(w).
Eigen::Vector3d WedgeCentroid(const Wedge& w);

// A <mesh name="name" .../> asset: the prism, faces wound outward.
std::string WedgeMesh(const std::string& name, const Wedge& w);

}  // namespace terradyn::app

#endif  // TERRADYN_APPS_COMMON_WEDGE_H_
