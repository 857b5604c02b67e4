// URDF to MJCF: reads a URDF with urdfdom and writes a MuJoCo scene with the robot, its actuators,
// a granular bed and a terradyn.granular instance tagging the links the user selects.
//
// The converter writes MJCF itself (no MuJoCo URDF reader, which merges fixed links, drops names
// and knows no actuators or plugins): every URDF link becomes a body of the same name, every
// movable joint a MuJoCo joint of the same name, and nothing is merged. Problems it can go on
// with are warnings; the others throw urdf_scene::Error with one message naming the element.

#ifndef TERRADYN_APPS_URDF_URDF_SCENE_H_
#define TERRADYN_APPS_URDF_URDF_SCENE_H_

#include <array>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace terradyn::urdf_scene {

struct Error : std::runtime_error {
  using std::runtime_error::runtime_error;
};

using Vec3 = std::array<double, 3>;
using Quat = std::array<double, 4>;  // w x y z

struct Geometry {
  std::string type;          // box, cylinder, sphere, capsule, mesh (as in the URDF)
  Vec3 size = {0, 0, 0};     // MuJoCo geom size: half-sizes, (radius, half-length), radius
  std::string mesh;          // mesh: the filename as written in the URDF
  Vec3 scale = {1, 1, 1};    // mesh scale
  Vec3 pos = {0, 0, 0};      // in the link frame
  Quat quat = {1, 0, 0, 0};  // in the link frame
  std::array<double, 4> rgba = {0, 0, 0,
                                -1};  // visuals: material colour if any (rgba[3] < 0: none)
};

struct Link {
  std::string name;
  bool has_inertial = false;
  double mass = 0;
  Vec3 com = {0, 0, 0};
  std::array<double, 6> inertia = {0, 0, 0, 0, 0, 0};  // ixx iyy izz ixy ixz iyz, link frame
  std::vector<Geometry> collisions, visuals;
  int parent_joint = -1;      // index into Robot::joints, -1 for the root
  std::vector<int> children;  // joint indices
};

struct Joint {
  std::string name, type;  // type: revolute, continuous, prismatic, fixed, floating, planar
  std::string parent, child;
  Vec3 pos = {0, 0, 0};  // child link frame in the parent link frame
  Quat quat = {1, 0, 0, 0};
  Vec3 axis = {1, 0, 0};
  bool has_limit = false;  // a <limit> element
  double lower = 0, upper = 0, effort = 0, velocity = 0;
  double damping = 0, friction = 0;
  std::string mimic;  // the joint it mimics, if any
  double mimic_multiplier = 1, mimic_offset = 0;
  bool Movable() const { return type == "revolute" || type == "continuous" || type == "prismatic"; }
  bool HasRange() const { return has_limit && type != "continuous" && lower < upper; }
};

struct Robot {
  std::string name, file, folder;  // folder: where relative mesh paths start
  std::vector<Link> links;
  std::vector<Joint> joints;
  int root = -1;  // index into links
  int Find(const std::string& link) const;
};

// Parses a URDF file. Throws Error for unreadable, malformed or invalid URDF; appends warnings for
// what it drops or converts from extensions (capsules).
Robot LoadRobot(const std::string& path, std::vector<std::string>* warnings);

// Human-readable listing: links (inertial, collision and visual geometry), joints (type, axis,
// limits, effort, velocity, dynamics).
std::string ListRobot(const Robot& robot);

struct Options {
  std::vector<std::string> tags;          // link names or fnmatch patterns
  std::vector<std::string> package_path;  // folders searched for package://<pkg>/<path>
  bool fixed_base = false;
  std::string actuators = "position";  // position, velocity, none
  double kp = 0;                       // 0: automatic (see the README)
  double kv = 0;                       // 0: automatic
  double armature = 0;                 // added to every movable joint, kg m^2 (or kg); 0: none
  double height = 0.01;                // lowest collision geometry above the surface, m
  std::string model = "yield", medium = "poppy_seeds_loose", phi;
  std::vector<std::pair<std::string, std::string>> config;  // more plugin keys
  double floor_depth = 0.3;  // rigid floor this far below the surface; <= 0: no floor
  double timestep = 0.001;
  bool self_collision = false;
  bool visuals = true;
};

// Resolves a mesh filename (relative to the URDF's folder, absolute, file://, or package:// through
// options.package_path). Throws Error naming `owner` when no file exists.
std::string ResolveMesh(const Robot& robot, const Options& options, const std::string& filename,
                        const std::string& owner);

struct Summary {
  int bodies = 0, joints = 0, actuators = 0;
  std::vector<std::string> tagged_links, tagged_geoms;
  double total_mass = 0;  // kg
  double lift = 0;        // root height that puts the lowest geometry at options.height
};

// The MJCF scene. Compiles the robot alone with MuJoCo (no plugin needed) to find its lowest
// point and each joint's inertia. Throws Error for what cannot be converted.
std::string WriteScene(const Robot& robot, const Options& options,
                       std::vector<std::string>* warnings, Summary* summary);

}  // namespace terradyn::urdf_scene

#endif  // TERRADYN_APPS_URDF_URDF_SCENE_H_
