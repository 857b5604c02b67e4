// terradyn_urdf: a URDF robot on granular ground in one step.
//
//   terradyn_urdf robot.urdf --list
//   terradyn_urdf robot.urdf --out scene.xml --tag "*_foot" --medium poppy_seeds --phi 0.6
//
// Reads the URDF with urdfdom, writes an MJCF scene (the robot as bodies, joints, geoms and
// inertials; servos on its movable joints; the bed and a terradyn.granular instance tagging the
// selected links), loads the written scene with MuJoCo and the plugin and steps it before putting
// it in place. Errors: one message, exit status 2, and no output file (the scene is written to a
// temporary file next to --out and renamed only once it loads and steps).

#include <mujoco/mujoco.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "apps/urdf/urdf_scene.h"

namespace terradyn {
namespace {
namespace fs = std::filesystem;
using urdf_scene::Error;

const char kUsage[] =
    R"(usage: terradyn_urdf ROBOT.urdf [--list] [--out SCENE.xml --tag PATTERN ...]

  --list                 print links, joints and collision geometry, write nothing
  --out PATH             the MJCF scene to write (required unless --list)
  --tag PATTERNS         links whose geoms feel the grains: names or fnmatch patterns ("*_foot"),
                         comma-separated; repeatable; each must match a link
  --package-path DIRS    folders searched for package://NAME/... meshes (':'-separated; a folder
                         holding NAME/, or NAME itself); repeatable
  --fixed-base           weld the root link to the world (default: a free joint on the root)
  --actuators KIND       position (default), velocity or none: one servo per movable joint
  --kp VALUE             position gain for every servo (default: from effort, see README)
  --kv VALUE             damping (position) or velocity gain (default: dampratio 1 / from effort)
  --armature VALUE       rotor inertia added to every movable joint, kg m^2 or kg (default 0)
  --height M             lowest collision geometry above the surface (default 0.01)
  --model NAME           force model: yield (default), rft, rft3d
  --medium NAME          medium preset (default poppy_seeds_loose)
  --phi VALUE            volume fraction, for phi-dependent media (poppy_seeds)
  --config K=V,...       more terradyn.granular config keys
  --floor-depth M        rigid floor this far below the surface; 0: none (default 0.3)
  --timestep S           simulation time step (default 0.001)
  --self-collision       let the robot's links collide with each other (default: off)
  --no-visuals           leave out the URDF's visual geometry
  --check-steps N        steps run on the written scene before it is kept (default 200)
)";

[[noreturn]] void Fail(const std::string& message) {
  std::fprintf(stderr, "terradyn_urdf: error: %s\n", message.c_str());
  std::exit(2);
}

double ParseNumber(const std::string& key, const std::string& text) {
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (text.empty() || *end != '\0' || !std::isfinite(v)) {
    Fail("option --" + key + " = '" + text + "' is not a number");
  }
  return v;
}

std::vector<std::string> Split(const std::string& text, char sep) {
  std::vector<std::string> out;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, sep)) {
    const size_t a = item.find_first_not_of(" \t"), b = item.find_last_not_of(" \t");
    if (a != std::string::npos) out.push_back(item.substr(a, b - a + 1));
  }
  return out;
}

// Makes sure terradyn.granular is registered (the app links libterradyn; $TERRADYN_PLUGIN or
// ../lib/libterradyn.so next to the executable otherwise).
void EnsurePlugin(const char* argv0) {
  if (mjp_getPlugin("terradyn.granular", nullptr)) return;
  std::vector<std::string> candidates;
  if (const char* env = std::getenv("TERRADYN_PLUGIN")) candidates.push_back(env);
  std::error_code ec;
  const fs::path self = fs::canonical("/proc/self/exe", ec);
  candidates.push_back(((ec ? fs::path(argv0) : self).parent_path() / "../lib/libterradyn.so")
                           .lexically_normal()
                           .string());
  for (const std::string& c : candidates) {
    if (fs::exists(c)) mj_loadPluginLibrary(c.c_str());
    if (mjp_getPlugin("terradyn.granular", nullptr)) return;
  }
  Fail("the terradyn.granular plugin is not available (set TERRADYN_PLUGIN to libterradyn.so)");
}

// Loads the written scene as a user would and steps it; returns a one-line report or throws.
std::string CheckScene(const std::string& path, int steps) {
  char error[2048] = "";
  mjModel* m = mj_loadXML(path.c_str(), nullptr, error, sizeof(error));
  if (!m) throw Error(std::string("the written scene does not load: ") + error);
  mjData* d = mj_makeData(m);
  bool finite = true;
  int step = 0;
  for (; step < steps && finite; ++step) {
    mj_step(m, d);
    for (int i = 0; i < m->nq; ++i) finite = finite && std::isfinite(d->qpos[i]);
    for (int i = 0; i < m->nv; ++i) finite = finite && std::isfinite(d->qvel[i]);
  }
  const double time = d->time;
  int bad = 0;
  for (int w : {mjWARN_BADQACC, mjWARN_BADQVEL, mjWARN_BADQPOS}) bad += d->warning[w].number;
  mj_deleteData(d);
  mj_deleteModel(m);
  if (!finite || bad > 0) {
    throw Error("the written scene goes unstable within " + std::to_string(step) +
                " steps (non-finite state); try a smaller --timestep, lower gains or --height");
  }
  char line[160];
  std::snprintf(line, sizeof(line), "loads with the plugin and steps %d times (%.3g s): finite",
                steps, time);
  return line;
}

int Main(int argc, char** argv) {
  const std::set<std::string> flags = {"list", "fixed-base", "self-collision", "no-visuals"};
  const std::set<std::string> valued = {
      "out",    "tag", "package-path", "actuators",   "kp",       "kv",          "height",  "model",
      "medium", "phi", "config",       "floor-depth", "timestep", "check-steps", "armature"};
  std::string urdf;
  std::map<std::string, std::vector<std::string>> values;
  std::set<std::string> set_flags;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--help" || arg == "-h") {
      std::printf("%s", kUsage);
      return 0;
    }
    if (arg.rfind("--", 0) == 0) {
      const std::string key = arg.substr(2);
      if (flags.count(key)) {
        set_flags.insert(key);
      } else if (valued.count(key)) {
        if (i + 1 >= argc) Fail("option '" + arg + "' needs a value");
        values[key].push_back(argv[++i]);
      } else {
        Fail("unknown option '" + arg + "' (--help lists them)");
      }
    } else if (urdf.empty()) {
      urdf = arg;
    } else {
      Fail("more than one URDF given ('" + urdf + "', '" + arg + "')");
    }
  }
  if (urdf.empty()) Fail("no URDF given\n" + std::string(kUsage));
  auto last = [&](const std::string& key, const std::string& fallback) {
    return values.count(key) ? values[key].back() : fallback;
  };

  std::vector<std::string> warnings;
  auto flush_warnings = [&] {
    for (const std::string& w : warnings)
      std::fprintf(stderr, "terradyn_urdf: warning: %s\n", w.c_str());
    warnings.clear();
  };
  try {
    const urdf_scene::Robot robot = urdf_scene::LoadRobot(urdf, &warnings);
    if (set_flags.count("list")) {
      flush_warnings();
      std::printf("%s", urdf_scene::ListRobot(robot).c_str());
      return 0;
    }
    const std::string out = last("out", "");
    if (out.empty()) Fail("give --out SCENE.xml (or --list)");

    urdf_scene::Options o;
    for (const std::string& t : values["tag"]) {
      for (const std::string& p : Split(t, ',')) o.tags.push_back(p);
    }
    for (const std::string& t : values["package-path"]) {
      for (const std::string& p : Split(t, ':')) o.package_path.push_back(p);
    }
    o.fixed_base = set_flags.count("fixed-base") > 0;
    o.self_collision = set_flags.count("self-collision") > 0;
    o.visuals = set_flags.count("no-visuals") == 0;
    o.actuators = last("actuators", "position");
    if (values.count("kp")) o.kp = ParseNumber("kp", last("kp", ""));
    if (values.count("kv")) o.kv = ParseNumber("kv", last("kv", ""));
    if (o.kp < 0 || o.kv < 0) Fail("--kp and --kv must be > 0");
    if (values.count("armature")) o.armature = ParseNumber("armature", last("armature", ""));
    if (o.armature < 0) Fail("--armature must be >= 0");
    o.height = ParseNumber("height", last("height", "0.01"));
    o.model = last("model", "yield");
    o.medium = last("medium", "poppy_seeds_loose");
    o.phi = last("phi", "");
    for (const std::string& c : values["config"]) {
      for (const std::string& item : Split(c, ',')) {
        const size_t eq = item.find('=');
        if (eq == std::string::npos || eq == 0) {
          Fail("option --config item '" + item + "'; accepted: key=value");
        }
        o.config.push_back({item.substr(0, eq), item.substr(eq + 1)});
      }
    }
    o.floor_depth = ParseNumber("floor-depth", last("floor-depth", "0.3"));
    o.timestep = ParseNumber("timestep", last("timestep", "0.001"));
    if (!(o.timestep > 0)) Fail("--timestep must be a time step > 0 s");
    const double steps = ParseNumber("check-steps", last("check-steps", "200"));
    if (!(steps >= 1) || steps != std::floor(steps))
      Fail("--check-steps must be a whole number >= 1");

    urdf_scene::Summary summary;
    const std::string scene = urdf_scene::WriteScene(robot, o, &warnings, &summary);

    // Write next to the destination, check, then rename: never a half-written scene.
    const fs::path target = fs::absolute(out);
    if (!fs::is_directory(target.parent_path())) {
      Fail("cannot write '" + out + "': folder '" + target.parent_path().string() +
           "' does not exist");
    }
    std::string temp =
        (target.parent_path() / ("." + target.filename().string() + ".XXXXXX.xml")).string();
    const int fd = mkstemps(temp.data(), 4);
    if (fd < 0) Fail("cannot create a temporary file next to '" + out + "'");
    const mode_t mask = umask(0);  // mkstemps makes the file 0600; give it the usual mode
    umask(mask);
    fchmod(fd, static_cast<mode_t>(0666 & ~mask));
    close(fd);
    std::string check;
    {
      std::ofstream file(temp, std::ios::binary | std::ios::trunc);
      file << scene;
      file.close();
      if (!file) {
        std::remove(temp.c_str());
        Fail("cannot write '" + temp + "'");
      }
    }
    try {
      EnsurePlugin(argv[0]);
      check = CheckScene(temp, static_cast<int>(steps));
    } catch (...) {
      std::remove(temp.c_str());
      throw;
    }
    if (std::rename(temp.c_str(), target.c_str()) != 0) {
      std::remove(temp.c_str());
      Fail("cannot rename the scene into '" + out + "'");
    }
    flush_warnings();
    std::string tagged;
    for (const std::string& t : summary.tagged_links) tagged += (tagged.empty() ? "" : " ") + t;
    std::printf(
        "wrote %s: robot '%s', %d bodies, %d joints, %d actuators (%s), mass %.6g kg\n"
        "  tagged for the grains (%s, %s): %s\n"
        "  lowest collision geometry %.6g m above the surface\n"
        "  check: %s\n",
        out.c_str(), robot.name.c_str(), summary.bodies, summary.joints, summary.actuators,
        o.actuators.c_str(), summary.total_mass, o.medium.c_str(), o.model.c_str(), tagged.c_str(),
        o.height, check.c_str());
    return 0;
  } catch (const Error& e) {
    flush_warnings();
    Fail(e.what());
  }
}

}  // namespace
}  // namespace terradyn

int main(int argc, char** argv) { return terradyn::Main(argc, argv); }
