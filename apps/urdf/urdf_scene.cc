#include "apps/urdf/urdf_scene.h"

#include <console_bridge/console.h>
#include <fnmatch.h>
#include <mujoco/mujoco.h>
#include <tinyxml.h>
#include <urdf_parser/urdf_parser.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <set>
#include <sstream>

namespace terradyn::urdf_scene {
namespace fs = std::filesystem;

int Robot::Find(const std::string& link) const {
  for (size_t i = 0; i < links.size(); ++i) {
    if (links[i].name == link) return static_cast<int>(i);
  }
  return -1;
}

namespace {

// ---------------------------------------------------------------------------------------------
// Text helpers

std::string Num(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof(buffer), "%.10g", v == 0 ? 0.0 : v);  // no "-0"
  return buffer;
}

template <size_t N>
std::string Nums(const std::array<double, N>& v) {
  std::string s;
  for (size_t i = 0; i < N; ++i) s += (i ? " " : "") + Num(v[i]);
  return s;
}

// Escapes text for an XML attribute value.
std::string Esc(const std::string& text) {
  std::string out;
  for (char c : text) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

// Text for an XML comment (which may not contain "--").
std::string CommentText(std::string text) {
  size_t at;
  while ((at = text.find("--")) != std::string::npos) text.replace(at, 2, "-");
  return text;
}

std::string Join(const std::vector<std::string>& items, const std::string& sep) {
  std::string s;
  for (size_t i = 0; i < items.size(); ++i) s += (i ? sep : "") + items[i];
  return s;
}

// ---------------------------------------------------------------------------------------------
// Rotations (quaternions w x y z)

using Mat3 = std::array<std::array<double, 3>, 3>;

Mat3 QuatToMat(const Quat& q) {
  const double n = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
  const double w = q[0] / n, x = q[1] / n, y = q[2] / n, z = q[3] / n;
  return {{{1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)},
           {2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)},
           {2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)}}};
}

Vec3 Pos(const urdf::Vector3& v) { return {v.x, v.y, v.z}; }
Quat Rot(const urdf::Rotation& r) { return {r.w, r.x, r.y, r.z}; }

// ---------------------------------------------------------------------------------------------
// Parsing

// Collects urdfdom's console messages instead of letting them go to the terminal.
class Capture : public console_bridge::OutputHandler {
 public:
  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    if (level == console_bridge::CONSOLE_BRIDGE_LOG_ERROR) errors.push_back(text);
    if (level == console_bridge::CONSOLE_BRIDGE_LOG_WARN) warnings.push_back(text);
  }
  std::vector<std::string> errors, warnings;
};

bool Supported(const std::string& type) {
  return type == "box" || type == "cylinder" || type == "sphere" || type == "mesh";
}

double Attribute(TiXmlElement* e, const char* name, const std::string& where) {
  const char* text = e->Attribute(name);
  char* end = nullptr;
  const double v = text ? std::strtod(text, &end) : 0;
  if (!text || *end != '\0' || !std::isfinite(v) || !(v > 0)) {
    throw Error(where + ": attribute '" + name + "' = '" + (text ? text : "") +
                "'; accepted: a number > 0");
  }
  return v;
}

struct Extension {
  std::string link;
  bool collision;
  Geometry geometry;
};

// Removes the <collision>/<visual> elements urdfdom cannot read (it would refuse the whole file):
// capsules (a common extension) are kept aside and converted, anything else is dropped.
std::vector<Extension> StripUnsupported(TiXmlElement* robot, std::vector<std::string>* warnings) {
  std::vector<Extension> kept;
  for (TiXmlElement* link = robot->FirstChildElement("link"); link;
       link = link->NextSiblingElement("link")) {
    const char* name_attr = link->Attribute("name");
    const std::string name = name_attr ? name_attr : "";
    for (const char* kind : {"collision", "visual"}) {
      TiXmlElement* next = nullptr;
      for (TiXmlElement* e = link->FirstChildElement(kind); e; e = next) {
        next = e->NextSiblingElement(kind);
        TiXmlElement* geometry = e->FirstChildElement("geometry");
        TiXmlElement* shape = geometry ? geometry->FirstChildElement() : nullptr;
        if (!shape || Supported(shape->ValueStr())) continue;
        const std::string where = "link '" + name + "': <" + kind + "> <" + shape->ValueStr() + ">";
        if (shape->ValueStr() == "capsule") {
          Extension x{name, std::string(kind) == "collision", {}};
          x.geometry.type = "capsule";
          const double radius = Attribute(shape, "radius", where);
          const double length = Attribute(shape, "length", where);
          x.geometry.size = {radius, length / 2, 0};
          urdf::Pose pose;
          if (TiXmlElement* origin = e->FirstChildElement("origin")) {
            if (!urdf::parsePose(pose, origin)) throw Error(where + ": unreadable <origin>");
          }
          x.geometry.pos = Pos(pose.position);
          x.geometry.quat = Rot(pose.rotation);
          kept.push_back(x);
          warnings->push_back(where +
                              " is a URDF extension urdfdom does not read: converted to a MuJoCo "
                              "capsule (radius " +
                              Num(radius) + " m, " + Num(length) +
                              " m between the cap centres, as in SDFormat)");
        } else {
          warnings->push_back(where +
                              " is not URDF geometry (box, cylinder, sphere, mesh): not converted");
        }
        link->RemoveChild(e);
      }
    }
  }
  return kept;
}

Geometry FromUrdf(const urdf::Geometry& g, const urdf::Pose& origin) {
  Geometry out;
  out.pos = Pos(origin.position);
  out.quat = Rot(origin.rotation);
  switch (g.type) {
    case urdf::Geometry::SPHERE:
      out.type = "sphere";
      out.size = {static_cast<const urdf::Sphere&>(g).radius, 0, 0};
      break;
    case urdf::Geometry::BOX: {
      const urdf::Vector3& d = static_cast<const urdf::Box&>(g).dim;
      out.type = "box";
      out.size = {d.x / 2, d.y / 2, d.z / 2};
      break;
    }
    case urdf::Geometry::CYLINDER: {
      const auto& c = static_cast<const urdf::Cylinder&>(g);
      out.type = "cylinder";
      out.size = {c.radius, c.length / 2, 0};
      break;
    }
    case urdf::Geometry::MESH: {
      const auto& m = static_cast<const urdf::Mesh&>(g);
      out.type = "mesh";
      out.mesh = m.filename;
      out.scale = Pos(m.scale);
      break;
    }
  }
  return out;
}

const char* JointType(int type) {
  switch (type) {
    case urdf::Joint::REVOLUTE:
      return "revolute";
    case urdf::Joint::CONTINUOUS:
      return "continuous";
    case urdf::Joint::PRISMATIC:
      return "prismatic";
    case urdf::Joint::FLOATING:
      return "floating";
    case urdf::Joint::PLANAR:
      return "planar";
    case urdf::Joint::FIXED:
      return "fixed";
    default:
      return "unknown";
  }
}

}  // namespace

Robot LoadRobot(const std::string& path, std::vector<std::string>* warnings) {
  std::ifstream in(path);
  if (!in) throw Error("cannot read URDF '" + path + "'");
  std::stringstream text;
  text << in.rdbuf();

  TiXmlDocument doc;
  doc.Parse(text.str().c_str());
  if (doc.Error()) {
    throw Error("'" + path + "' is not well-formed XML: " + doc.ErrorDesc() + " (line " +
                std::to_string(doc.ErrorRow()) + ", column " + std::to_string(doc.ErrorCol()) +
                ")");
  }
  TiXmlElement* root = doc.RootElement();
  if (!root || root->ValueStr() != "robot") {
    throw Error("'" + path + "' is not a URDF: its root element is <" +
                (root ? root->ValueStr() : std::string()) + ">, not <robot>");
  }
  const std::vector<Extension> extensions = StripUnsupported(root, warnings);
  std::map<std::string, int> joint_order;  // document order of the joints
  for (TiXmlElement* j = root->FirstChildElement("joint"); j; j = j->NextSiblingElement("joint")) {
    if (const char* name = j->Attribute("name")) joint_order.emplace(name, joint_order.size());
  }
  TiXmlPrinter printer;
  doc.Accept(&printer);

  Capture capture;
  console_bridge::useOutputHandler(&capture);
  const urdf::ModelInterfaceSharedPtr model = urdf::parseURDF(printer.Str());
  console_bridge::restorePreviousOutputHandler();
  if (!model) {
    throw Error(
        "'" + path + "' is not a valid URDF: " +
        (capture.errors.empty() ? std::string("urdfdom refused it") : Join(capture.errors, "; ")));
  }
  for (const std::string& w : capture.warnings) warnings->push_back("urdfdom: " + w);

  Robot robot;
  robot.name = model->getName();
  robot.file = fs::absolute(path).lexically_normal().string();
  robot.folder = fs::path(robot.file).parent_path().string();

  // Depth-first from the root, children in the order their joints appear in the file.
  std::vector<urdf::LinkConstSharedPtr> stack = {model->getRoot()};
  std::map<std::string, int> link_index;
  while (!stack.empty()) {
    const urdf::LinkConstSharedPtr l = stack.back();
    stack.pop_back();
    Link link;
    link.name = l->name;
    if (l->inertial) {
      const urdf::Inertial& i = *l->inertial;
      link.has_inertial = true;
      link.mass = i.mass;
      link.com = Pos(i.origin.position);
      // The URDF inertia is about the centre of mass in the inertial frame; MuJoCo's fullinertia
      // is in the body frame: I_body = R I R^T.
      const Mat3 r = QuatToMat(Rot(i.origin.rotation));
      const Mat3 a = {{{i.ixx, i.ixy, i.ixz}, {i.ixy, i.iyy, i.iyz}, {i.ixz, i.iyz, i.izz}}};
      Mat3 b{};
      for (int p = 0; p < 3; ++p) {
        for (int q = 0; q < 3; ++q) {
          double s = 0;
          for (int u = 0; u < 3; ++u) {
            for (int v = 0; v < 3; ++v) s += r[p][u] * a[u][v] * r[q][v];
          }
          b[p][q] = s;
        }
      }
      link.inertia = {b[0][0], b[1][1], b[2][2], b[0][1], b[0][2], b[1][2]};
    }
    for (const auto& c : l->collision_array) {
      if (c && c->geometry) link.collisions.push_back(FromUrdf(*c->geometry, c->origin));
    }
    for (const auto& v : l->visual_array) {
      if (!v || !v->geometry) continue;
      Geometry g = FromUrdf(*v->geometry, v->origin);
      if (v->material) {
        const urdf::Color& c = v->material->color;
        g.rgba = {c.r, c.g, c.b, c.a};
      }
      link.visuals.push_back(g);
    }
    for (const Extension& x : extensions) {
      if (x.link == link.name) (x.collision ? link.collisions : link.visuals).push_back(x.geometry);
    }
    if (l->parent_joint) {
      const urdf::Joint& j = *l->parent_joint;
      Joint joint;
      joint.name = j.name;
      joint.type = JointType(j.type);
      joint.parent = j.parent_link_name;
      joint.child = j.child_link_name;
      joint.pos = Pos(j.parent_to_joint_origin_transform.position);
      joint.quat = Rot(j.parent_to_joint_origin_transform.rotation);
      joint.axis = Pos(j.axis);
      if (j.limits) {
        joint.has_limit = true;
        joint.lower = j.limits->lower;
        joint.upper = j.limits->upper;
        joint.effort = j.limits->effort;
        joint.velocity = j.limits->velocity;
      }
      if (j.dynamics) {
        joint.damping = j.dynamics->damping;
        joint.friction = j.dynamics->friction;
      }
      if (j.mimic) {
        joint.mimic = j.mimic->joint_name;
        joint.mimic_multiplier = j.mimic->multiplier;
        joint.mimic_offset = j.mimic->offset;
      }
      robot.joints.push_back(joint);
      link.parent_joint = static_cast<int>(robot.joints.size()) - 1;
      robot.links[link_index.at(joint.parent)].children.push_back(link.parent_joint);
    }
    link_index[link.name] = static_cast<int>(robot.links.size());
    robot.links.push_back(link);
    std::vector<urdf::JointSharedPtr> children = l->child_joints;
    std::sort(children.begin(), children.end(), [&](const auto& a, const auto& b) {
      return joint_order[a->name] > joint_order[b->name];  // reversed: the stack pops the first
    });
    for (const auto& j : children) stack.push_back(model->getLink(j->child_link_name));
  }
  robot.root = 0;
  if (robot.links.size() != model->links_.size()) {
    warnings->push_back("some links are not connected to the root '" + robot.links[0].name +
                        "': not converted");
  }
  return robot;
}

// ---------------------------------------------------------------------------------------------
// Listing

namespace {

std::string Describe(const Geometry& g) {
  std::string s = g.type;
  if (g.type == "box") {
    s += " " + Num(2 * g.size[0]) + " x " + Num(2 * g.size[1]) + " x " + Num(2 * g.size[2]) + " m";
  } else if (g.type == "sphere") {
    s += " radius " + Num(g.size[0]) + " m";
  } else if (g.type == "cylinder" || g.type == "capsule") {
    s += " radius " + Num(g.size[0]) + " m, length " + Num(2 * g.size[1]) + " m";
  } else if (g.type == "mesh") {
    s += " '" + g.mesh + "'";
    if (g.scale != Vec3{1, 1, 1}) s += ", scale " + Nums(g.scale);
  }
  if (g.pos != Vec3{0, 0, 0}) s += ", at " + Nums(g.pos);
  return s;
}

}  // namespace

std::string ListRobot(const Robot& robot) {
  std::ostringstream s;
  s << "robot '" << robot.name << "' (" << robot.file << "): " << robot.links.size() << " links, "
    << robot.joints.size() << " joints\n\nlinks (root first):\n";
  for (const Link& l : robot.links) {
    s << "  " << l.name;
    if (l.parent_joint >= 0) {
      const Joint& j = robot.joints[l.parent_joint];
      s << "  <- " << j.parent << " (" << j.type << " joint '" << j.name << "')";
    } else {
      s << "  (root)";
    }
    s << "\n    inertial: ";
    if (l.has_inertial) {
      s << "mass " << Num(l.mass) << " kg at " << Nums(l.com) << "\n";
    } else {
      s << "none\n";
    }
    if (l.collisions.empty())
      s << "    collision: none" << (l.visuals.empty() ? "" : " (visual only)") << "\n";
    for (const Geometry& g : l.collisions) s << "    collision: " << Describe(g) << "\n";
    for (const Geometry& g : l.visuals) s << "    visual: " << Describe(g) << "\n";
  }
  s << "\njoints:\n";
  for (const Joint& j : robot.joints) {
    s << "  " << j.name << "  " << j.type << ", " << j.parent << " -> " << j.child;
    if (j.Movable() || j.type == "planar") s << ", axis " << Nums(j.axis);
    if (j.has_limit) {
      if (j.type != "continuous") s << ", limits [" << Num(j.lower) << ", " << Num(j.upper) << "]";
      s << ", effort " << Num(j.effort) << ", velocity " << Num(j.velocity);
    } else if (j.Movable()) {
      s << ", no limits";
    }
    if (j.damping != 0 || j.friction != 0) {
      s << ", damping " << Num(j.damping) << ", friction " << Num(j.friction);
    }
    if (!j.mimic.empty()) s << ", mimics " << j.mimic;
    s << "\n";
  }
  return s.str();
}

// ---------------------------------------------------------------------------------------------
// Meshes

std::string ResolveMesh(const Robot& robot, const Options& options, const std::string& filename,
                        const std::string& owner) {
  std::vector<fs::path> tried;
  const std::string package = "package://", file = "file://";
  if (filename.rfind(package, 0) == 0) {
    const std::string rest = filename.substr(package.size());
    const size_t slash = rest.find('/');
    const std::string name = rest.substr(0, slash);
    const std::string inside = slash == std::string::npos ? "" : rest.substr(slash + 1);
    if (options.package_path.empty()) {
      throw Error(owner + ": mesh '" + filename +
                  "' is in a ROS package; give the folder that holds package '" + name +
                  "' (or the package folder itself) with --package-path");
    }
    for (const std::string& folder : options.package_path) {
      tried.push_back(fs::path(folder) / name / inside);
      if (fs::path(folder).lexically_normal().filename() == name ||
          fs::path(folder).lexically_normal().parent_path().filename() == name) {
        tried.push_back(fs::path(folder) / inside);
      }
    }
  } else if (filename.rfind(file, 0) == 0) {
    tried.push_back(filename.substr(file.size()));
  } else {
    const fs::path p(filename);
    tried.push_back(p.is_absolute() ? p : fs::path(robot.folder) / p);
  }
  std::vector<std::string> names;
  for (const fs::path& p : tried) {
    if (fs::is_regular_file(p)) return fs::absolute(p).lexically_normal().string();
    names.push_back("'" + fs::absolute(p).lexically_normal().string() + "'");
  }
  throw Error(owner + ": mesh file '" + filename + "' not found (looked for " + Join(names, ", ") +
              ")");
}

// ---------------------------------------------------------------------------------------------
// The scene

namespace {

struct GeomOut {
  Geometry g;
  std::string name, file;  // file: resolved mesh path
  bool collision = true;
  bool massless = false;
};

class SceneWriter {
 public:
  SceneWriter(const Robot& robot, const Options& options, std::vector<std::string>* warnings)
      : robot_(robot), options_(options), warnings_(warnings) {}

  std::string Write(Summary* summary);

 private:
  void Prepare();
  void MatchTags();
  std::string RobotXml(double lift) const;
  void Body(std::ostringstream& x, int link, bool top, double lift, int depth) const;
  void JointXml(std::ostringstream& x, const Joint& j, const std::string& pad) const;
  std::string Assets() const;
  std::string Defaults() const;
  std::string Equality() const;
  void Compile(double* lift, std::map<std::string, double>* inertia, double* mass);
  std::string Actuators(const std::map<std::string, double>& inertia) const;
  std::string Scene(double lift, const std::string& actuators, const std::string& note) const;

  const urdf_scene::Robot& robot_;
  const Options& options_;
  std::vector<std::string>* warnings_;
  bool world_root_ = false;  // the root link is "world": its children are top-level bodies
  bool any_visual_ = false;
  std::vector<std::vector<GeomOut>> geoms_;  // per link
  std::vector<int> default_inertial_;        // per link: 1 = write the default inertial
  std::map<std::pair<std::string, Vec3>, std::string> meshes_;  // (file, scale) -> asset name
  std::vector<std::string> tagged_links_, tagged_geoms_;
  std::vector<std::string> gain_notes_;
};

bool MeshFormatOk(const std::string& file) {
  std::string ext = fs::path(file).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext == ".stl" || ext == ".obj" || ext == ".msh";
}

void SceneWriter::Prepare() {
  const Link& root = robot_.links[robot_.root];
  world_root_ = root.name == "world" && !root.children.empty();
  if (world_root_ && (!root.collisions.empty() || !root.visuals.empty() || root.has_inertial)) {
    warnings_->push_back(
        "link 'world' is MuJoCo's world: its inertial and geometry are not converted");
  }
  std::set<std::string> names = {"bed", "floor"};
  auto unique = [&](std::string name) {
    for (int k = 1; names.count(name); ++k) name += "_" + std::to_string(k);
    names.insert(name);
    return name;
  };
  geoms_.resize(robot_.links.size());
  default_inertial_.assign(robot_.links.size(), 0);
  for (size_t li = 0; li < robot_.links.size(); ++li) {
    const Link& link = robot_.links[li];
    if (world_root_ && static_cast<int>(li) == robot_.root) continue;
    const Joint* parent = link.parent_joint >= 0 ? &robot_.joints[link.parent_joint] : nullptr;
    const bool welded = parent ? parent->type == "fixed" : options_.fixed_base;
    // Massless in URDF terms: a welded link without <inertial> adds nothing.
    const bool massless = !link.has_inertial && welded;
    for (int kind = 0; kind < 2; ++kind) {
      const std::vector<Geometry>& list = kind == 0 ? link.collisions : link.visuals;
      if (kind == 1 && !options_.visuals) continue;
      for (size_t i = 0; i < list.size(); ++i) {
        GeomOut out;
        out.g = list[i];
        out.collision = kind == 0;
        out.massless = massless;
        const std::string what = std::string(kind == 0 ? "collision" : "visual") +
                                 (list.size() > 1 ? " " + std::to_string(i) : "");
        const std::string owner = "link '" + link.name + "' " + what;
        if (out.g.type == "mesh") {
          if (!MeshFormatOk(out.g.mesh)) {
            warnings_->push_back(owner + ": mesh '" + out.g.mesh +
                                 "' is not STL, OBJ or MSH (what MuJoCo reads): not converted");
            continue;
          }
          if (kind == 0) {
            out.file = ResolveMesh(robot_, options_, out.g.mesh, owner);
          } else {
            try {
              out.file = ResolveMesh(robot_, options_, out.g.mesh, owner);
            } catch (const Error& e) {
              warnings_->push_back(std::string(e.what()) + ": not converted");
              continue;
            }
          }
          const auto key = std::make_pair(out.file, out.g.scale);
          if (!meshes_.count(key)) {
            std::string stem = fs::path(out.file).stem().string();
            for (char& c : stem) {
              if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_') c = '_';
            }
            meshes_[key] = "mesh" + std::to_string(meshes_.size()) + "_" + stem;
          }
        }
        std::string base = link.name;
        if (kind == 1) base += "_visual";
        if (list.size() > 1) base += "_" + std::to_string(i);
        out.name = unique(base);
        if (kind == 1) any_visual_ = true;
        geoms_[li].push_back(out);
      }
    }
    bool has_collision = false;
    for (const GeomOut& g : geoms_[li]) has_collision = has_collision || g.collision;
    if (link.collisions.empty() && !link.visuals.empty()) {
      warnings_->push_back("link '" + link.name +
                           "' has visual geometry only: it gets no collision geom, touches "
                           "nothing and cannot feel the grains");
    }
    if (!link.has_inertial) {
      if (welded) {
        warnings_->push_back("link '" + link.name +
                             "' has no <inertial>: massless, as URDF says (it has no joint of "
                             "its own)");
      } else if (has_collision) {
        warnings_->push_back("link '" + link.name +
                             "' has no <inertial>: mass and inertia computed from its collision "
                             "geometry at 1000 kg/m^3 (MuJoCo's default density)");
      } else {
        default_inertial_[li] = 1;
        warnings_->push_back("link '" + link.name +
                             "' has no <inertial> and no collision geometry: given a default "
                             "1 g point mass (inertia 1e-6 kg m^2)");
      }
    } else if (!(link.mass > 0) && !welded) {
      throw Error("link '" + link.name + "': <inertial> mass " + Num(link.mass) +
                  " kg on a link that moves; accepted: mass > 0");
    }
  }
}

void SceneWriter::MatchTags() {
  if (options_.tags.empty()) {
    throw Error(
        "no link tagged for the grains; give --tag with link names or patterns (--list "
        "shows the links)");
  }
  std::vector<std::string> all;
  for (const Link& l : robot_.links) all.push_back(l.name);
  std::set<int> tagged;
  for (const std::string& pattern : options_.tags) {
    std::vector<int> hits;
    for (size_t i = 0; i < robot_.links.size(); ++i) {
      if (world_root_ && static_cast<int>(i) == robot_.root) continue;
      if (fnmatch(pattern.c_str(), robot_.links[i].name.c_str(), 0) == 0) {
        hits.push_back(static_cast<int>(i));
      }
    }
    if (hits.empty()) {
      throw Error("--tag pattern '" + pattern + "' matches no link; links: " + Join(all, ", "));
    }
    int with_geometry = 0;
    for (int i : hits) {
      bool any = false;
      for (const GeomOut& g : geoms_[i]) any = any || g.collision;
      if (any) {
        ++with_geometry;
        tagged.insert(i);
      } else {
        warnings_->push_back("link '" + robot_.links[i].name + "' matches --tag '" + pattern +
                             "' but has no collision geometry: nothing to tag");
      }
    }
    if (with_geometry == 0) {
      throw Error("--tag pattern '" + pattern +
                  "' matches only links without collision geometry; nothing would feel the "
                  "grains");
    }
  }
  for (int i : tagged) {
    tagged_links_.push_back(robot_.links[i].name);
    for (const GeomOut& g : geoms_[i]) {
      if (g.collision) tagged_geoms_.push_back(g.name);
    }
  }
}

std::string SceneWriter::Defaults() const {
  const int robot_affinity = options_.self_collision ? 3 : 1;
  std::ostringstream x;
  x << "  <default>\n"
    << "    <!-- Robot collision geoms touch the rigid floor (contype 1, conaffinity 2)"
    << (options_.self_collision ? " and each other" : ", not each other") << ". -->\n"
    << "    <default class=\"collision\">\n"
    << "      <geom contype=\"2\" conaffinity=\"" << robot_affinity << "\" group=\""
    << (any_visual_ ? 3 : 0) << "\" rgba=\"0.45 0.45 0.5 1\"/>\n"
    << "    </default>\n"
    << "    <default class=\"visual\">\n"
    << "      <geom contype=\"0\" conaffinity=\"0\" group=\"1\" density=\"0\" "
       "rgba=\"0.7 0.7 0.7 1\"/>\n"
    << "    </default>\n"
    << "  </default>\n";
  return x.str();
}

std::string SceneWriter::Assets() const {
  std::ostringstream x;
  if (meshes_.empty()) return "";
  x << "  <asset>\n";
  for (const auto& [key, name] : meshes_) {
    x << "    <mesh name=\"" << Esc(name) << "\" file=\"" << Esc(key.first) << "\"";
    if (key.second != Vec3{1, 1, 1}) x << " scale=\"" << Nums(key.second) << "\"";
    x << "/>\n";
  }
  x << "  </asset>\n";
  return x.str();
}

void SceneWriter::JointXml(std::ostringstream& x, const Joint& j, const std::string& pad) const {
  const double n = std::sqrt(j.axis[0] * j.axis[0] + j.axis[1] * j.axis[1] + j.axis[2] * j.axis[2]);
  if (j.type == "fixed") return;
  if (j.type == "floating") {
    x << pad << "<freejoint name=\"" << Esc(j.name) << "\"/>\n";
    return;
  }
  if (!(n > 0)) throw Error("joint '" + j.name + "': axis " + Nums(j.axis) + " has zero length");
  const Vec3 a = {j.axis[0] / n, j.axis[1] / n, j.axis[2] / n};
  std::string dynamics;
  if (j.damping != 0) dynamics += " damping=\"" + Num(j.damping) + "\"";
  if (j.friction != 0) dynamics += " frictionloss=\"" + Num(j.friction) + "\"";
  // Motor and gearbox inertia seen at the joint: not in URDF, given by --armature.
  if (j.Movable() && options_.armature > 0)
    dynamics += " armature=\"" + Num(options_.armature) + "\"";
  if (j.type == "planar") {
    // Motion in the plane normal to the axis: two slides and a hinge about the axis.
    const Vec3 t = std::fabs(a[0]) < 0.9 ? Vec3{1, 0, 0} : Vec3{0, 1, 0};
    Vec3 u = {t[1] * a[2] - t[2] * a[1], t[2] * a[0] - t[0] * a[2], t[0] * a[1] - t[1] * a[0]};
    const double un = std::sqrt(u[0] * u[0] + u[1] * u[1] + u[2] * u[2]);
    u = {u[0] / un, u[1] / un, u[2] / un};
    const Vec3 v = {a[1] * u[2] - a[2] * u[1], a[2] * u[0] - a[0] * u[2],
                    a[0] * u[1] - a[1] * u[0]};
    x << pad << "<joint name=\"" << Esc(j.name) << "_u\" type=\"slide\" axis=\"" << Nums(u) << "\""
      << dynamics << "/>\n";
    x << pad << "<joint name=\"" << Esc(j.name) << "_v\" type=\"slide\" axis=\"" << Nums(v) << "\""
      << dynamics << "/>\n";
    x << pad << "<joint name=\"" << Esc(j.name) << "_rot\" type=\"hinge\" axis=\"" << Nums(a)
      << "\"" << dynamics << "/>\n";
    return;
  }
  x << pad << "<joint name=\"" << Esc(j.name) << "\" type=\""
    << (j.type == "prismatic" ? "slide" : "hinge") << "\" axis=\"" << Nums(a) << "\"";
  if (j.HasRange()) {
    x << " limited=\"true\" range=\"" << Num(j.lower) << " " << Num(j.upper) << "\"";
  } else {
    x << " limited=\"false\"";
  }
  x << dynamics << "/>\n";
}

void SceneWriter::Body(std::ostringstream& x, int li, bool top, double lift, int depth) const {
  const Link& link = robot_.links[li];
  const std::string pad(2 * depth, ' ');
  const Joint* parent = link.parent_joint >= 0 ? &robot_.joints[link.parent_joint] : nullptr;
  Vec3 pos = parent ? parent->pos : Vec3{0, 0, 0};
  const Quat quat = parent ? parent->quat : Quat{1, 0, 0, 0};
  if (top) pos[2] += lift;
  x << pad << "<body name=\"" << Esc(link.name) << "\" pos=\"" << Nums(pos) << "\"";
  if (quat != Quat{1, 0, 0, 0}) x << " quat=\"" << Nums(quat) << "\"";
  x << ">\n";
  const std::string in = pad + "  ";
  if (!parent && !options_.fixed_base) {
    x << in << "<freejoint name=\"" << Esc(link.name) << "_freejoint\"/>\n";
  }
  if (parent) JointXml(x, *parent, in);
  if (link.has_inertial && link.mass > 0) {
    x << in << "<inertial pos=\"" << Nums(link.com) << "\" mass=\"" << Num(link.mass)
      << "\" fullinertia=\"" << Nums(link.inertia) << "\"/>\n";
  } else if (default_inertial_[li]) {
    x << in << "<inertial pos=\"0 0 0\" mass=\"0.001\" diaginertia=\"1e-06 1e-06 1e-06\"/>\n";
  }
  for (const GeomOut& g : geoms_[li]) {
    x << in << "<geom name=\"" << Esc(g.name) << "\" class=\""
      << (g.collision ? "collision" : "visual") << "\" type=\"" << g.g.type << "\"";
    if (g.g.type == "mesh") {
      x << " mesh=\"" << Esc(meshes_.at({g.file, g.g.scale})) << "\"";
    } else {
      const int n = g.g.type == "box" ? 3 : g.g.type == "sphere" ? 1 : 2;
      x << " size=\"";
      for (int k = 0; k < n; ++k) x << (k ? " " : "") << Num(g.g.size[k]);
      x << "\"";
    }
    if (g.g.pos != Vec3{0, 0, 0}) x << " pos=\"" << Nums(g.g.pos) << "\"";
    if (g.g.quat != Quat{1, 0, 0, 0}) x << " quat=\"" << Nums(g.g.quat) << "\"";
    if (!g.collision && g.g.rgba[3] >= 0) {  // urdfdom keeps colours as float
      x << " rgba=\"";
      for (int k = 0; k < 4; ++k) x << (k ? " " : "") << static_cast<float>(g.g.rgba[k]);
      x << "\"";
    }
    if (g.collision && g.massless) x << " density=\"0\"";
    x << "/>\n";
  }
  for (int j : link.children) Body(x, robot_.Find(robot_.joints[j].child), false, lift, depth + 1);
  x << pad << "</body>\n";
}

std::string SceneWriter::RobotXml(double lift) const {
  std::ostringstream x;
  if (world_root_) {
    for (int j : robot_.links[robot_.root].children) {
      Body(x, robot_.Find(robot_.joints[j].child), true, lift, 2);
    }
  } else {
    Body(x, robot_.root, true, lift, 2);
  }
  return x.str();
}

std::string SceneWriter::Equality() const {
  std::ostringstream x;
  for (const Joint& j : robot_.joints) {
    if (j.mimic.empty() || !j.Movable()) continue;
    bool found = false;
    for (const Joint& k : robot_.joints) found = found || (k.name == j.mimic && k.Movable());
    if (!found) {
      warnings_->push_back("joint '" + j.name + "' mimics '" + j.mimic +
                           "', which is not a movable joint: the mimic is not converted");
      continue;
    }
    x << "    <joint joint1=\"" << Esc(j.name) << "\" joint2=\"" << Esc(j.mimic) << "\" polycoef=\""
      << Num(j.mimic_offset) << " " << Num(j.mimic_multiplier) << " 0 0 0\"/>\n";
  }
  if (x.str().empty()) return "";
  return "  <equality>\n" + x.str() + "  </equality>\n";
}

std::string MujocoHeader(const std::string& name, const Options& options) {
  return "<mujoco model=\"" + Esc(name) +
         "\">\n  <compiler angle=\"radian\" autolimits=\"true\"/>\n"
         "  <option timestep=\"" +
         Num(options.timestep) + "\" integrator=\"implicitfast\"/>\n";
}

// Lowest world z of a compiled geom.
double Lowest(const mjModel* m, const mjData* d, int g) {
  const mjtNum* p = d->geom_xpos + 3 * g;
  const mjtNum* r = d->geom_xmat + 9 * g;  // row-major; row 2 is the world z of the geom axes
  const mjtNum* s = m->geom_size + 3 * g;
  switch (m->geom_type[g]) {
    case mjGEOM_SPHERE:
      return p[2] - s[0];
    case mjGEOM_CAPSULE:
      return p[2] - s[0] - s[1] * std::fabs(r[8]);
    case mjGEOM_CYLINDER:
      return p[2] - s[0] * std::sqrt(std::max(0.0, 1 - r[8] * r[8])) - s[1] * std::fabs(r[8]);
    case mjGEOM_BOX:
      return p[2] - s[0] * std::fabs(r[6]) - s[1] * std::fabs(r[7]) - s[2] * std::fabs(r[8]);
    case mjGEOM_MESH: {
      const int mesh = m->geom_dataid[g];
      double low = 1e300;
      for (int v = m->mesh_vertadr[mesh]; v < m->mesh_vertadr[mesh] + m->mesh_vertnum[mesh]; ++v) {
        const float* q = m->mesh_vert + 3 * v;
        low = std::min(low, p[2] + r[6] * q[0] + r[7] * q[1] + r[8] * q[2]);
      }
      return low;
    }
    default:
      return p[2] - m->geom_rbound[g];
  }
}

void SceneWriter::Compile(double* lift, std::map<std::string, double>* inertia, double* mass) {
  const std::string xml = MujocoHeader(robot_.name, options_) + Defaults() + Assets() +
                          "  <worldbody>\n" + RobotXml(0) + "  </worldbody>\n" + Equality() +
                          "</mujoco>\n";
  mjVFS vfs;
  mj_defaultVFS(&vfs);
  mj_addBufferVFS(&vfs, "robot.xml", xml.data(), static_cast<int>(xml.size()));
  char error[2048] = "";
  mjModel* m = mj_loadXML("robot.xml", &vfs, error, sizeof(error));
  mj_deleteVFS(&vfs);
  if (!m) throw Error(std::string("MuJoCo cannot compile the converted robot: ") + error);
  mjData* d = mj_makeData(m);
  mj_forward(m, d);
  double low = 1e300;
  for (int g = 0; g < m->ngeom; ++g) {
    if (m->geom_contype[g] != 0) low = std::min(low, Lowest(m, d, g));
  }
  *lift = options_.height - low;
  *mass = mj_getTotalmass(m);
  for (int j = 0; j < m->njnt; ++j) {
    if (m->jnt_type[j] == mjJNT_HINGE || m->jnt_type[j] == mjJNT_SLIDE) {
      (*inertia)[mj_id2name(m, mjOBJ_JOINT, j)] = m->dof_M0[m->jnt_dofadr[j]];
    }
  }
  mj_deleteData(d);
  mj_deleteModel(m);
  if (!(low < 1e300)) throw Error("the robot has no collision geometry to rest on the grains");
}

// Servo gains (documented in the README): a position servo reaches the joint's effort at an error
// of kPositionError (rad, or m for prismatic joints), capped where the explicitly integrated
// stiffness would exceed omega dt = 0.5 on the joint's inertia at qpos0; critically damped
// (dampratio 1). A velocity servo reaches the effort at kVelocityError (rad/s or m/s).
constexpr double kPositionError[2] = {0.05, 0.005};  // revolute, prismatic
constexpr double kVelocityError[2] = {0.5, 0.05};

std::string SceneWriter::Actuators(const std::map<std::string, double>& inertia) const {
  if (options_.actuators == "none") return "";
  std::ostringstream x;
  const double dt = options_.timestep;
  for (const Joint& j : robot_.joints) {
    if (j.type == "floating" || j.type == "planar") {
      warnings_->push_back("joint '" + j.name + "' (" + j.type + ") gets no actuator");
    }
    if (!j.Movable() || !j.mimic.empty()) continue;
    const int kind = j.type == "prismatic" ? 1 : 0;
    const double mass = inertia.count(j.name) ? inertia.at(j.name) : 0;
    const bool effort = j.has_limit && j.effort > 0;
    std::string range;
    if (effort) range = " forcerange=\"" + Num(-j.effort) + " " + Num(j.effort) + "\"";
    if (!effort) {
      warnings_->push_back("joint '" + j.name +
                           "' has no effort limit: its actuator has no force limit");
    }
    if (options_.actuators == "position") {
      if (!j.HasRange() && j.type != "continuous") {
        throw Error("joint '" + j.name + "' (" + j.type + ") has no usable limits (lower " +
                    Num(j.lower) + ", upper " + Num(j.upper) +
                    "): a position actuator needs lower < upper; add them to its <limit> or "
                    "use --actuators velocity");
      }
      if (j.type == "continuous") {
        warnings_->push_back("joint '" + j.name +
                             "' is continuous (no limits): its position actuator has no "
                             "ctrlrange");
      }
      const double cap = mass * (0.5 / dt) * (0.5 / dt);
      double kp = options_.kp > 0 ? options_.kp
                  : effort        ? std::min(j.effort / kPositionError[kind], cap)
                                  : cap;
      if (options_.kp > 0 && kp > cap) {
        warnings_->push_back("joint '" + j.name + "': --kp " + Num(kp) +
                             " exceeds the explicit-integration bound " + Num(cap) +
                             " for its inertia " + Num(mass) + " at this time step");
      }
      x << "    <position name=\"" << Esc(j.name) << "\" joint=\"" << Esc(j.name) << "\" kp=\""
        << Num(kp) << "\"";
      if (options_.kv > 0) {
        x << " kv=\"" << Num(options_.kv) << "\"";
      } else {
        x << " dampratio=\"1\"";
      }
      if (j.HasRange()) x << " ctrlrange=\"" << Num(j.lower) << " " << Num(j.upper) << "\"";
      x << range << "/>\n";
    } else {
      const double kv = options_.kv > 0 ? options_.kv
                        : effort        ? j.effort / kVelocityError[kind]
                                        : mass / dt;
      x << "    <velocity name=\"" << Esc(j.name) << "\" joint=\"" << Esc(j.name) << "\" kv=\""
        << Num(kv) << "\"";
      if (j.has_limit && j.velocity > 0) {
        x << " ctrlrange=\"" << Num(-j.velocity) << " " << Num(j.velocity) << "\"";
      }
      x << range << "/>\n";
    }
    if (!j.HasRange() && j.type != "continuous") {
      warnings_->push_back("joint '" + j.name + "' (" + j.type + ") has no usable limits (lower " +
                           Num(j.lower) + ", upper " + Num(j.upper) + "): converted unlimited");
    }
  }
  if (x.str().empty()) return "";
  return "  <actuator>\n" + x.str() + "  </actuator>\n";
}

std::string SceneWriter::Scene(double lift, const std::string& actuators,
                               const std::string& note) const {
  std::vector<std::pair<std::string, std::string>> config = {{"model", options_.model},
                                                             {"medium", options_.medium}};
  if (!options_.phi.empty()) config.push_back({"phi", options_.phi});
  config.push_back({"surface", "bed"});
  config.push_back({"geoms", Join(tagged_geoms_, " ")});
  for (const auto& [key, value] : options_.config) {
    bool replaced = false;
    for (auto& kv : config) {
      if (kv.first == key) {
        kv.second = value;
        replaced = true;
      }
    }
    if (!replaced) config.push_back({key, value});
  }
  std::ostringstream x;
  x << MujocoHeader(robot_.name, options_) << note;
  x << "  <extension>\n    <plugin plugin=\"terradyn.granular\">\n      <instance name=\"bed\">\n";
  for (const auto& [key, value] : config) {
    x << "        <config key=\"" << Esc(key) << "\" value=\"" << Esc(value) << "\"/>\n";
  }
  x << "      </instance>\n    </plugin>\n  </extension>\n";
  x << Defaults() << Assets();
  x << "  <worldbody>\n"
    << "    <light pos=\"0 0 2\" dir=\"0 0 -1\" directional=\"true\"/>\n"
    << "    <!-- The bed: a visual plane marking the free surface (z = 0); the grains fill z < 0."
       " -->\n"
    << "    <geom name=\"bed\" type=\"plane\" size=\"2 2 0.01\" rgba=\"0.62 0.56 0.45 1\" "
       "contype=\"0\" conaffinity=\"0\"/>\n";
  if (options_.floor_depth > 0) {
    x << "    <!-- A rigid floor under the grains. -->\n"
      << "    <geom name=\"floor\" type=\"plane\" pos=\"0 0 " << Num(-options_.floor_depth)
      << "\" size=\"2 2 0.01\" rgba=\"0.3 0.3 0.3 1\" contype=\"1\" conaffinity=\"2\"/>\n";
  }
  x << RobotXml(lift) << "  </worldbody>\n" << Equality() << actuators << "</mujoco>\n";
  return x.str();
}

std::string SceneWriter::Write(Summary* summary) {
  if (options_.actuators != "position" && options_.actuators != "velocity" &&
      options_.actuators != "none") {
    throw Error("--actuators '" + options_.actuators + "'; accepted: position, velocity, none");
  }
  if (!(options_.timestep > 0)) throw Error("--timestep must be > 0");
  Prepare();
  MatchTags();
  double lift = 0, mass = 0;
  std::map<std::string, double> inertia;
  std::vector<std::string> before = *warnings_;
  Compile(&lift, &inertia, &mass);
  *warnings_ = before;  // Compile's Equality() warnings are repeated below
  const std::string actuators = Actuators(inertia);

  int bodies = 0, joints = 0, nact = 0;
  for (size_t i = 0; i < robot_.links.size(); ++i) {
    if (!(world_root_ && static_cast<int>(i) == robot_.root)) ++bodies;
  }
  for (const Joint& j : robot_.joints) joints += j.type == "fixed" ? 0 : 1;
  for (size_t at = 0; (at = actuators.find("joint=\"", at)) != std::string::npos; ++at) ++nact;

  std::ostringstream note;
  note << "  <!-- Written by terradyn_urdf from " << CommentText(robot_.file) << ".\n"
       << "       Every URDF link is a body of the same name (fixed joints weld, nothing is "
          "merged).\n"
       << "       Tagged for the grains: " << CommentText(Join(tagged_links_, " ")) << ".\n"
       << "       Actuators: " << options_.actuators << " servos";
  if (options_.actuators == "position") {
    note << " (kp: effort reached at 0.05 rad or 5 mm of error, at most (0.5/dt)^2 times the "
            "joint inertia; dampratio 1)";
  } else if (options_.actuators == "velocity") {
    note << " (kv: effort reached at 0.5 rad/s or 5 cm/s of error)";
  }
  note << ".\n       The lowest collision geometry starts " << Num(options_.height)
       << " m above the surface. -->\n";
  const std::string scene = Scene(lift, actuators, note.str());
  if (summary) {
    summary->bodies = bodies;
    summary->joints = joints;
    summary->actuators = nact;
    summary->tagged_links = tagged_links_;
    summary->tagged_geoms = tagged_geoms_;
    summary->total_mass = mass;
    summary->lift = lift;
  }
  return scene;
}

}  // namespace

std::string WriteScene(const urdf_scene::Robot& robot, const Options& options,
                       std::vector<std::string>* warnings, Summary* summary) {
  SceneWriter writer(robot, options, warnings);
  return writer.Write(summary);
}

}  // namespace terradyn::urdf_scene
