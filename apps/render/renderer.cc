#include "apps/render/renderer.h"

#include <fcntl.h>
#include <mujoco/mjplugin.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>
#include <zlib.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <regex>
#include <utility>

#include "apps/render/egl_context.h"

extern char** environ;

namespace terradyn::render {
namespace {

constexpr char kPluginName[] = "terradyn.granular";

std::string Format(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof(buffer), "%g", v);
  return buffer;
}

// Creates the folder that will hold `path` (a file), if it has one.
bool MakeParent(const std::string& path, std::string* error) {
  const std::filesystem::path parent = std::filesystem::path(path).parent_path();
  if (parent.empty()) return true;
  std::error_code ec;
  std::filesystem::create_directories(parent, ec);
  if (ec) {
    *error = "cannot create folder '" + parent.string() + "': " + ec.message();
    return false;
  }
  return true;
}

// ---- PNG ---------------------------------------------------------------------------------------

void PutU32(std::string* out, uint32_t v) {
  for (int shift = 24; shift >= 0; shift -= 8)
    out->push_back(static_cast<char>((v >> shift) & 255));
}

uint32_t GetU32(const unsigned char* p) {
  return (uint32_t(p[0]) << 24) | (uint32_t(p[1]) << 16) | (uint32_t(p[2]) << 8) | uint32_t(p[3]);
}

void PutChunk(std::string* out, const char type[5], const std::string& data) {
  PutU32(out, static_cast<uint32_t>(data.size()));
  const std::string body = std::string(type, 4) + data;
  out->append(body);
  const uLong crc =
      crc32(0L, reinterpret_cast<const Bytef*>(body.data()), static_cast<uInt>(body.size()));
  PutU32(out, static_cast<uint32_t>(crc));
}

int Paeth(int a, int b, int c) {
  const int p = a + b - c, pa = std::abs(p - a), pb = std::abs(p - b), pc = std::abs(p - c);
  if (pa <= pb && pa <= pc) return a;
  return pb <= pc ? b : c;
}

// ---- Option parsing ----------------------------------------------------------------------------

bool ParseDouble(const std::string& text, double* out) {
  char* end = nullptr;
  errno = 0;
  const double v = std::strtod(text.c_str(), &end);
  if (text.empty() || end != text.c_str() + text.size() || errno == ERANGE || !std::isfinite(v)) {
    return false;
  }
  *out = v;
  return true;
}

bool ParseToggle(const std::string& key, const std::string& text, Toggle* out, std::string* error) {
  if (text.empty() || text == "scene") {
    *out = Toggle::kScene;
  } else if (text == "on") {
    *out = Toggle::kOn;
  } else if (text == "off") {
    *out = Toggle::kOff;
  } else {
    *error = "option --" + key + " = '" + text +
             "'; accepted: on, off, or scene (keep the scene's " + "config key)";
    return false;
  }
  return true;
}

bool EndsWith(const std::string& s, const std::string& tail) {
  if (s.size() < tail.size()) return false;
  for (size_t i = 0; i < tail.size(); ++i) {
    if (std::tolower(static_cast<unsigned char>(s[s.size() - tail.size() + i])) != tail[i]) {
      return false;
    }
  }
  return true;
}

// Sets <config key="key" value="value"/> in one instance's text (between <instance ...> and
// </instance>, or a self-closing <instance .../>).
std::string SetInstanceKey(const std::string& instance, const std::string& key,
                           const std::string& value) {
  const std::regex existing("<config\\s+key\\s*=\\s*\"" + key + "\"\\s+value\\s*=\\s*\"([^\"]*)\"");
  std::smatch match;
  if (std::regex_search(instance, match, existing)) {
    const size_t start = static_cast<size_t>(match.position(1));
    return instance.substr(0, start) + value + instance.substr(start + match.length(1));
  }
  const std::string config = "<config key=\"" + key + "\" value=\"" + value + "\"/>";
  const size_t open_end = instance.find('>');
  if (open_end == std::string::npos) return instance;
  if (open_end > 0 && instance[open_end - 1] == '/') {  // <instance .../>: open it up
    return instance.substr(0, open_end - 1) + ">" + config + "</instance>" +
           instance.substr(open_end + 1);
  }
  return instance.substr(0, open_end + 1) + config + instance.substr(open_end + 1);
}

const char* ToggleText(Toggle t) { return t == Toggle::kOn ? "true" : "false"; }

// Checks that every terradyn.granular instance of m carries the toggles that were asked for (the
// app must have compiled the scene through ApplyDrawToggles).
bool CheckDrawToggles(const mjModel* m, const RenderOptions& o, std::string* error) {
  const std::pair<const char*, Toggle> toggles[] = {{"draw_forces", o.draw_forces},
                                                    {"draw_elements", o.draw_elements},
                                                    {"draw_surface", o.draw_surface}};
  for (int i = 0; i < m->nplugin; ++i) {
    const mjpPlugin* p = mjp_getPluginAtSlot(m->plugin[i]);
    if (!p || std::string(p->name) != kPluginName) continue;
    for (const auto& [key, toggle] : toggles) {
      if (toggle == Toggle::kScene) continue;
      const char* value = mj_getPluginConfig(m, i, key);
      if (!value || std::string(value) != ToggleText(toggle)) {
        std::string option = key;
        std::replace(option.begin(), option.end(), '_', '-');
        const char* name = m->names + m->name_pluginadr[i];
        *error = "--" + option + " " + (toggle == Toggle::kOn ? "on" : "off") +
                 " did not reach the scene: its terradyn.granular instance '" + name + "' has " +
                 key + " = '" + (value ? value : "") +
                 "' (the scene is compiled without RenderOptions::ApplyDrawToggles, or its "
                 "instance is in an included file; set the key in the scene instead)";
        return false;
      }
    }
  }
  return true;
}

}  // namespace

// ---- PNG ---------------------------------------------------------------------------------------

bool WritePng(const std::string& path, const Image& image, std::string* error, int level) {
  if (image.width <= 0 || image.height <= 0 ||
      image.rgb.size() != size_t(image.width) * image.height * 3) {
    *error = "cannot write '" + path + "': empty or inconsistent image";
    return false;
  }
  if (!MakeParent(path, error)) return false;
  // Rows with filter 1 (sub): each byte minus the byte one pixel to its left.
  const size_t stride = size_t(image.width) * 3;
  std::string raw;
  raw.reserve((stride + 1) * image.height);
  for (int y = 0; y < image.height; ++y) {
    const uint8_t* row = image.rgb.data() + y * stride;
    raw.push_back(1);
    for (size_t i = 0; i < stride; ++i) {
      raw.push_back(static_cast<char>(row[i] - (i >= 3 ? row[i - 3] : 0)));
    }
  }
  uLongf packed_size = compressBound(static_cast<uLong>(raw.size()));
  std::string packed(packed_size, '\0');
  if (compress2(reinterpret_cast<Bytef*>(&packed[0]), &packed_size,
                reinterpret_cast<const Bytef*>(raw.data()), static_cast<uLong>(raw.size()),
                level) != Z_OK) {
    *error = "cannot write '" + path + "': zlib compression failed";
    return false;
  }
  packed.resize(packed_size);
  std::string png = "\x89PNG\r\n\x1a\n";
  std::string header;
  PutU32(&header, static_cast<uint32_t>(image.width));
  PutU32(&header, static_cast<uint32_t>(image.height));
  header += std::string("\x08\x02\x00\x00\x00", 5);  // 8 bits, RGB, deflate, filters, no interlace
  PutChunk(&png, "IHDR", header);
  PutChunk(&png, "IDAT", packed);
  PutChunk(&png, "IEND", "");
  std::ofstream out(path, std::ios::binary);
  out.write(png.data(), static_cast<std::streamsize>(png.size()));
  if (!out) {
    *error = "cannot write '" + path + "': " + std::strerror(errno);
    return false;
  }
  return true;
}

bool ReadPng(const std::string& path, Image* image, std::string* error) {
  std::ifstream in(path, std::ios::binary);
  const std::string file((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const auto* p = reinterpret_cast<const unsigned char*>(file.data());
  if (file.size() < 8 || file.compare(0, 8, "\x89PNG\r\n\x1a\n") != 0) {
    *error = "'" + path + "' is not a PNG file";
    return false;
  }
  std::string idat;
  int width = 0, height = 0;
  for (size_t at = 8; at + 12 <= file.size();) {
    const uint32_t length = GetU32(p + at);
    const std::string type = file.substr(at + 4, 4);
    if (at + 12 + length > file.size()) break;
    const unsigned char* data = p + at + 8;
    if (type == "IHDR") {
      width = static_cast<int>(GetU32(data));
      height = static_cast<int>(GetU32(data + 4));
      if (data[8] != 8 || data[9] != 2 || data[12] != 0) {
        *error = "'" + path + "': only 8-bit RGB non-interlaced PNG is read";
        return false;
      }
    } else if (type == "IDAT") {
      idat.append(reinterpret_cast<const char*>(data), length);
    }
    at += 12 + length;
  }
  const size_t stride = size_t(width) * 3;
  uLongf raw_size = static_cast<uLongf>((stride + 1) * height);
  std::vector<uint8_t> raw(raw_size);
  if (width <= 0 || height <= 0 ||
      uncompress(raw.data(), &raw_size, reinterpret_cast<const Bytef*>(idat.data()),
                 static_cast<uLong>(idat.size())) != Z_OK ||
      raw_size != raw.size()) {
    *error = "'" + path + "': bad or truncated PNG data";
    return false;
  }
  image->width = width;
  image->height = height;
  image->rgb.assign(stride * height, 0);
  for (int y = 0; y < height; ++y) {
    const uint8_t filter = raw[y * (stride + 1)];
    const uint8_t* src = raw.data() + y * (stride + 1) + 1;
    uint8_t* row = image->rgb.data() + y * stride;
    const uint8_t* up = y > 0 ? row - stride : nullptr;
    for (size_t i = 0; i < stride; ++i) {
      const int a = i >= 3 ? row[i - 3] : 0, b = up ? up[i] : 0, c = (up && i >= 3) ? up[i - 3] : 0;
      int v = src[i];
      switch (filter) {
        case 0:
          break;
        case 1:
          v += a;
          break;
        case 2:
          v += b;
          break;
        case 3:
          v += (a + b) / 2;
          break;
        case 4:
          v += Paeth(a, b, c);
          break;
        default:
          *error = "'" + path + "': bad PNG filter";
          return false;
      }
      row[i] = static_cast<uint8_t>(v & 255);
    }
  }
  return true;
}

// ---- Options -----------------------------------------------------------------------------------

std::map<std::string, app::Options::Spec> RenderOptionSpecs(const std::string& camera) {
  return {
      {"video", {"", "render an MP4 video to this file (through ffmpeg)"}},
      {"frames", {"", "render PNG frames into this folder (frame_000000.png, ...)"}},
      {"still", {"", "render one PNG, the frame at the window's start T0"}},
      {"size", {"", "frame size WxH in pixels (none: the scene's offwidth x offheight)"}},
      {"fps", {"30", "frames per second of simulated time"}},
      {"camera", {camera, "free, fixed:NAME (a camera of the scene) or track:BODY"}},
      {"window", {"0:", "simulated time window T0:T1 of each run (s); T1 may be left out"}},
      {"quality", {"full", "full (the scene's shadows and multisampling) or fast (neither)"}},
      {"maxgeom", {"20000", "scene size in geoms: the model's own plus the plugin's drawing"}},
      {"draw-forces", {"scene", "granular force arrows: on, off, or scene (its draw_forces key)"}},
      {"draw-elements", {"scene", "submerged element markers: on, off, or scene"}},
      {"draw-surface", {"scene", "granular free surface patch: on, off, or scene"}},
  };
}

bool ParseRenderOptions(const std::map<std::string, std::string>& values, RenderOptions* out,
                        std::string* error) {
  const auto get = [&](const char* key) {
    const auto it = values.find(key);
    return it == values.end() ? std::string() : it->second;
  };
  RenderOptions o;
  o.video = get("video");
  o.frames = get("frames");
  o.still = get("still");
  if (!o.still.empty() && !EndsWith(o.still, ".png")) {
    *error = "option --still = '" + o.still + "'; accepted: a file name ending in .png";
    return false;
  }
  const std::string size = get("size");
  if (!size.empty()) {
    std::smatch match;
    const std::regex form("([0-9]{1,5})x([0-9]{1,5})");
    if (!std::regex_match(size, match, form) || std::stoi(match[1]) < 1 ||
        std::stoi(match[2]) < 1) {
      *error = "option --size = '" + size + "'; accepted: WxH in pixels, e.g. 640x480";
      return false;
    }
    o.width = std::stoi(match[1]);
    o.height = std::stoi(match[2]);
  }
  const std::string fps = get("fps");
  if (!fps.empty() && (!ParseDouble(fps, &o.fps) || !(o.fps > 0) || o.fps > 1000)) {
    *error = "option --fps = '" + fps + "'; accepted: a frame rate in (0, 1000]";
    return false;
  }
  const std::string camera = get("camera");
  if (!camera.empty()) {
    const bool ok = camera == "free" || (camera.rfind("fixed:", 0) == 0 && camera.size() > 6) ||
                    (camera.rfind("track:", 0) == 0 && camera.size() > 6);
    if (!ok) {
      *error = "option --camera = '" + camera +
               "'; accepted: free, fixed:NAME (a camera of the scene), track:BODY";
      return false;
    }
    o.camera = camera;
  }
  const std::string window = get("window");
  if (!window.empty()) {
    const size_t colon = window.find(':');
    const std::string a = window.substr(0, colon);
    const std::string b = colon == std::string::npos ? "" : window.substr(colon + 1);
    const bool ok = (a.empty() || ParseDouble(a, &o.t0)) && (b.empty() || ParseDouble(b, &o.t1)) &&
                    o.t0 >= 0 && o.t1 >= o.t0 && (a.size() + b.size() > 0);
    if (!ok) {
      *error = "option --window = '" + window +
               "'; accepted: T0:T1, T0: or T0 in seconds of simulated time, 0 <= T0 <= T1";
      return false;
    }
    if ((!o.video.empty() || !o.frames.empty()) && !(o.t1 > o.t0)) {
      *error = "option --window = '" + window +
               "' is empty; accepted with --video or --frames: T0:T1 with T1 > T0";
      return false;
    }
  }
  const std::string quality = get("quality");
  if (!quality.empty() && quality != "full" && quality != "fast") {
    *error = "option --quality = '" + quality +
             "'; accepted: full (the scene's shadows and multisampling) or fast (neither)";
    return false;
  }
  o.fast = quality == "fast";
  const std::string maxgeom = get("maxgeom");
  if (!maxgeom.empty()) {
    double v;
    if (!ParseDouble(maxgeom, &v) || v != std::floor(v) || v < 100 || v > 1e7) {
      *error = "option --maxgeom = '" + maxgeom + "'; accepted: a whole number in [100, 1e7]";
      return false;
    }
    o.maxgeom = static_cast<int>(v);
  }
  if (!ParseToggle("draw-forces", get("draw-forces"), &o.draw_forces, error) ||
      !ParseToggle("draw-elements", get("draw-elements"), &o.draw_elements, error) ||
      !ParseToggle("draw-surface", get("draw-surface"), &o.draw_surface, error)) {
    return false;
  }
  *out = o;
  return true;
}

std::string RenderOptions::ApplyDrawToggles(const std::string& xml) const {
  const std::pair<const char*, Toggle> toggles[] = {{"draw_forces", draw_forces},
                                                    {"draw_elements", draw_elements},
                                                    {"draw_surface", draw_surface}};
  std::string out = xml;
  const std::regex block_start("<plugin\\s+plugin\\s*=\\s*\"terradyn\\.granular\"\\s*>");
  const std::regex instance_start("<instance\\b");
  for (const auto& [key, toggle] : toggles) {
    if (toggle == Toggle::kScene) continue;
    std::string result;
    std::string rest = out;
    std::smatch block;
    while (std::regex_search(rest, block, block_start)) {
      const size_t body = static_cast<size_t>(block.position(0) + block.length(0));
      const size_t end = rest.find("</plugin>", body);
      if (end == std::string::npos) break;
      result += rest.substr(0, body);
      std::string inside = rest.substr(body, end - body), edited;
      std::smatch inst;
      while (std::regex_search(inside, inst, instance_start)) {
        const size_t start = static_cast<size_t>(inst.position(0));
        const size_t open_end = inside.find('>', start);
        if (open_end == std::string::npos) break;
        size_t stop = open_end + 1;  // self-closing: the tag alone
        if (inside[open_end - 1] != '/') {
          const size_t close = inside.find("</instance>", open_end);
          if (close == std::string::npos) break;
          stop = close + std::strlen("</instance>");
        }
        edited += inside.substr(0, start) +
                  SetInstanceKey(inside.substr(start, stop - start), key, ToggleText(toggle));
        inside = inside.substr(stop);
      }
      result += edited + inside;
      rest = rest.substr(end);
    }
    out = result + rest;
  }
  return out;
}

// ---- Camera ------------------------------------------------------------------------------------

bool MakeCamera(const mjModel* m, const mjData* d, const std::string& spec, mjvCamera* cam,
                std::string* error) {
  mjv_defaultFreeCamera(m, cam);
  const auto names = [m](mjtObj type, mjtSize count) {
    const int n = static_cast<int>(count);
    std::string list;
    for (int i = 0; i < n && i < 30; ++i) {
      const char* name = mj_id2name(m, type, i);
      if (name && name[0]) list += (list.empty() ? "" : ", ") + std::string(name);
    }
    if (n > 30) list += ", ...";
    return list.empty() ? std::string("none") : list;
  };
  if (spec == "free") return true;
  if (spec.rfind("fixed:", 0) == 0) {
    const std::string name = spec.substr(6);
    const int id = mj_name2id(m, mjOBJ_CAMERA, name.c_str());
    if (id < 0) {
      *error = "--camera " + spec + ": the scene has no camera '" + name +
               "'; its cameras: " + names(mjOBJ_CAMERA, m->ncam);
      return false;
    }
    cam->type = mjCAMERA_FIXED;
    cam->fixedcamid = id;
    return true;
  }
  if (spec.rfind("track:", 0) == 0) {
    const std::string name = spec.substr(6);
    const int id = mj_name2id(m, mjOBJ_BODY, name.c_str());
    if (id < 0) {
      *error = "--camera " + spec + ": the scene has no body '" + name +
               "'; its bodies: " + names(mjOBJ_BODY, m->nbody);
      return false;
    }
    // The size of the body's subtree around its centre of mass: its geoms' bounding spheres.
    double radius = 0;
    for (int g = 0; g < m->ngeom; ++g) {
      int b = m->geom_bodyid[g];
      while (b > 0 && b != id) b = m->body_parentid[b];
      if (b != id) continue;
      double r = m->geom_rbound[g];
      if (d) {
        double dx[3];
        mju_sub3(dx, d->geom_xpos + 3 * g, d->subtree_com + 3 * id);
        r += mju_norm3(dx);
      }
      radius = std::max(radius, r);
    }
    cam->type = mjCAMERA_TRACKING;
    cam->trackbodyid = id;
    cam->distance = std::max(4.0 * radius, 0.05);
    return true;
  }
  *error = "--camera '" + spec + "'; accepted: free, fixed:NAME, track:BODY";
  return false;
}

// ---- Renderer ----------------------------------------------------------------------------------

std::unique_ptr<Renderer> Renderer::Create(std::string* error) {
  std::unique_ptr<EglContext> egl = EglContext::Create(error);
  if (!egl) return nullptr;
  std::unique_ptr<Renderer> r(new Renderer());
  r->egl_ = std::move(egl);
  mjv_defaultScene(&r->scene_);
  mjr_defaultContext(&r->context_);
  return r;
}

Renderer::~Renderer() { ClearModel(); }

const std::string& Renderer::description() const { return egl_->description(); }

void Renderer::ClearModel() {
  if (!model_) return;
  egl_->MakeCurrent();
  mjr_freeContext(&context_);
  mjv_freeScene(&scene_);
  model_ = nullptr;
}

bool Renderer::SetModel(const mjModel* m, int width, int height, int maxgeom, std::string* error,
                        bool fast) {
  ClearModel();
  if (!egl_->MakeCurrent()) {
    *error = "cannot make the EGL context current";
    return false;
  }
  const int offwidth = m->vis.global.offwidth, offheight = m->vis.global.offheight;
  const int w = width > 0 ? width : offwidth, h = height > 0 ? height : offheight;
  if (w > offwidth || h > offheight) {
    *error = "the frame size " + std::to_string(w) + "x" + std::to_string(h) +
             " does not fit the scene's offscreen buffer " + std::to_string(offwidth) + "x" +
             std::to_string(offheight) + "; set <visual><global offwidth=\"" + std::to_string(w) +
             "\" offheight=\"" + std::to_string(h) + "\"/></visual> in the scene, or ask for " +
             "--size " + std::to_string(std::min(w, offwidth)) + "x" +
             std::to_string(std::min(h, offheight)) + " or smaller";
    return false;
  }
  mjv_defaultScene(&scene_);
  mjv_makeScene(m, &scene_, maxgeom);
  mjr_defaultContext(&context_);
  const int font = h <= 600 ? mjFONTSCALE_100 : (h <= 1200 ? mjFONTSCALE_150 : mjFONTSCALE_200);
  if (fast) {
    // mjr_makeContext reads the shadow map size and the multisampling from the model: give it a
    // copy without them (textures and meshes are uploaded from the copy; the copy then goes).
    mjModel* copy = mj_copyModel(nullptr, m);
    copy->vis.quality.shadowsize = 0;
    copy->vis.quality.offsamples = 0;
    mjr_makeContext(copy, &context_, font);
    mj_deleteModel(copy);
  } else {
    mjr_makeContext(m, &context_, font);
  }
  mjr_setBuffer(mjFB_OFFSCREEN, &context_);
  model_ = m;
  if (context_.currentBuffer != mjFB_OFFSCREEN) {
    ClearModel();
    *error = "MuJoCo has no offscreen framebuffer in this OpenGL context";
    return false;
  }
  width_ = w;
  height_ = h;
  return true;
}

bool Renderer::Render(const mjModel* m, mjData* d, const mjvCamera& cam, const mjvOption& opt,
                      const std::string& overlay, Image* image, std::string* error) {
  if (m != model_) {
    *error = "Renderer::Render: SetModel was not called for this model";
    return false;
  }
  mjvCamera camera = cam;
  mjv_updateScene(m, d, &opt, nullptr, &camera, mjCAT_ALL, &scene_);
  if (scene_.ngeom >= scene_.maxgeom) ++full_frames_;
  const mjrRect viewport = {0, 0, width_, height_};
  mjr_render(viewport, &scene_, &context_);
  if (!overlay.empty()) {
    mjr_overlay(mjFONT_NORMAL, mjGRID_TOPLEFT, viewport, overlay.c_str(), nullptr, &context_);
  }
  image->width = width_;
  image->height = height_;
  const size_t stride = size_t(width_) * 3;
  image->rgb.resize(stride * height_);
  mjr_readPixels(image->rgb.data(), nullptr, viewport, &context_);
  // OpenGL rows run bottom-up: flip.
  std::vector<uint8_t> row(stride);
  for (int y = 0; y < height_ / 2; ++y) {
    uint8_t* a = image->rgb.data() + y * stride;
    uint8_t* b = image->rgb.data() + (height_ - 1 - y) * stride;
    std::memcpy(row.data(), a, stride);
    std::memcpy(a, b, stride);
    std::memcpy(b, row.data(), stride);
  }
  return true;
}

// ---- VideoWriter -------------------------------------------------------------------------------

std::unique_ptr<VideoWriter> VideoWriter::Open(const std::string& path, int width, int height,
                                               double fps, std::string* error) {
  if (width % 2 || height % 2) {
    *error = "a video needs an even frame size (yuv420p); got " + std::to_string(width) + "x" +
             std::to_string(height) + " (ask for --size with even numbers)";
    return nullptr;
  }
  if (!MakeParent(path, error)) return nullptr;
  int fds[2];
  if (pipe(fds) != 0) {
    *error = std::string("cannot create a pipe to ffmpeg: ") + std::strerror(errno);
    return nullptr;
  }
  fcntl(fds[1], F_SETFD, FD_CLOEXEC);
  const std::string size = std::to_string(width) + "x" + std::to_string(height);
  char rate[32];
  std::snprintf(rate, sizeof(rate), "%.6g", fps);
  std::vector<std::string> args = {"ffmpeg", "-hide_banner", "-loglevel", "error",    "-nostdin",
                                   "-y",     "-f",           "rawvideo",  "-pix_fmt", "rgb24",
                                   "-s",     size,           "-r",        rate,       "-i",
                                   "-",      "-an",          "-pix_fmt",  "yuv420p",  path};
  // ffmpeg reads frames from the pipe, not from our terminal: -nostdin is for its keys only.
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, fds[0], STDIN_FILENO);
  posix_spawn_file_actions_addclose(&actions, fds[0]);
  pid_t pid = -1;
  const int rc = posix_spawnp(&pid, "ffmpeg", &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  close(fds[0]);
  if (rc != 0) {
    close(fds[1]);
    *error = std::string("cannot start ffmpeg for --video (") + std::strerror(rc) +
             "); install it (Debian package ffmpeg) or write --frames instead";
    return nullptr;
  }
  std::unique_ptr<VideoWriter> v(new VideoWriter());
  v->path_ = path;
  v->fd_ = fds[1];
  v->pid_ = pid;
  v->width_ = width;
  v->height_ = height;
  return v;
}

VideoWriter::~VideoWriter() {
  std::string ignored;
  Close(&ignored);
}

bool VideoWriter::Write(const Image& image, std::string* error) {
  if (fd_ < 0) {
    *error = "the video '" + path_ + "' is closed";
    return false;
  }
  if (image.width != width_ || image.height != height_) {
    *error = "frame size changed within the video '" + path_ + "'";
    return false;
  }
  // A dead ffmpeg must not kill us with SIGPIPE: block it on this thread while writing, and
  // discard it if it was raised.
  sigset_t block, old;
  sigemptyset(&block);
  sigaddset(&block, SIGPIPE);
  pthread_sigmask(SIG_BLOCK, &block, &old);
  const char* p = reinterpret_cast<const char*>(image.rgb.data());
  size_t left = image.rgb.size();
  int failure = 0;
  while (left > 0) {
    const ssize_t n = write(fd_, p, left);
    if (n < 0) {
      if (errno == EINTR) continue;
      failure = errno;
      break;
    }
    p += n;
    left -= static_cast<size_t>(n);
  }
  if (failure == EPIPE) {
    const timespec zero = {0, 0};
    sigtimedwait(&block, nullptr, &zero);
  }
  pthread_sigmask(SIG_SETMASK, &old, nullptr);
  if (failure) {
    *error = "ffmpeg stopped reading frames for '" + path_ + "' (" + std::strerror(failure) +
             "); see its message above";
    return false;
  }
  ++frames_;
  return true;
}

bool VideoWriter::Close(std::string* error) {
  if (fd_ < 0) return true;
  close(fd_);
  fd_ = -1;
  int status = 0;
  while (waitpid(pid_, &status, 0) < 0 && errno == EINTR) {
  }
  pid_ = -1;
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    *error = "ffmpeg failed to encode '" + path_ + "' (exit status " +
             std::to_string(WIFEXITED(status) ? WEXITSTATUS(status) : -1) + ")";
    return false;
  }
  return true;
}

// ---- Recorder ----------------------------------------------------------------------------------

Recorder::Recorder(RenderOptions options, FailHandler fail)
    : options_(std::move(options)), fail_(std::move(fail)) {
  mjv_defaultCamera(&camera_);
  mjv_defaultOption(&option_);
}

Recorder::~Recorder() { Finish(); }

bool Recorder::Fail(const std::string& message) {
  if (error_.empty()) error_ = message;
  EndRun();
  if (video_) {
    std::string ignored;
    video_->Close(&ignored);
  }
  if (fail_) fail_(message);
  return false;
}

void Recorder::BeginRun(const mjModel* m, const std::string& label) {
  if (!enabled() || finished_) return;
  if (in_run_) EndRun();
  in_run_ = true;
  model_ = m;
  data_ = nullptr;
  label_ = label;
  run_frame_ = 0;
}

void Recorder::EndRun() {
  if (renderer_ && model_ready_) renderer_->ClearModel();
  model_ready_ = false;
  in_run_ = false;
  model_ = nullptr;
  data_ = nullptr;
}

void Recorder::MaybeCapture(const mjModel* m, mjData* d) {
  if (!enabled() || finished_) return;
  const bool stream = !options_.video.empty() || !options_.frames.empty();
  const bool want_still = !options_.still.empty() && !still_done_;
  if (!stream && !want_still) return;
  if (!in_run_ || m != model_) BeginRun(m);
  if (data_ != d) {  // a new mjData: a new run of the same model
    if (data_) run_frame_ = 0;
    data_ = d;
  }
  const double fps = options_.fps, t0 = options_.t0;
  const double now = d->time + 0.5 * m->opt.timestep;
  if (now < t0 + static_cast<double>(run_frame_) / fps)
    return;  // nothing due yet (the common case)
  const long long due = static_cast<long long>(std::floor((now - t0) * fps + 1e-9));
  long long last = due;
  if (std::isfinite(options_.t1)) {
    const long long total = static_cast<long long>(std::ceil((options_.t1 - t0) * fps - 1e-9));
    last = std::min(last, total - 1);
  }
  const int repeat = stream && last >= run_frame_ ? static_cast<int>(last - run_frame_ + 1) : 0;
  if (repeat == 0 && !(want_still && run_frame_ == 0)) return;
  if (!Capture(m, d, repeat)) return;
  run_frame_ = std::max(run_frame_ + repeat, 1LL);
}

bool Recorder::Capture(const mjModel* m, mjData* d, int repeat) {
  std::string error;
  if (!renderer_) {
    renderer_ = Renderer::Create(&error);
    if (!renderer_) return Fail(error);
    std::printf("render: %s\n", renderer_->description().c_str());
    std::fflush(stdout);
  }
  if (!model_ready_) {
    if (!CheckDrawToggles(m, options_, &error)) return Fail(error);
    // The first model fixes the frame size of every output.
    const int w = frames_written_ > 0 || video_ ? renderer_->width() : options_.width;
    const int h = frames_written_ > 0 || video_ ? renderer_->height() : options_.height;
    if (!renderer_->SetModel(m, w, h, options_.maxgeom, &error, options_.fast)) return Fail(error);
    if (!MakeCamera(m, d, options_.camera, &camera_, &error)) return Fail(error);
    model_ready_ = true;
  }
  char text[160];
  std::snprintf(text, sizeof(text), "%s%st = %.3f s", label_.c_str(), label_.empty() ? "" : "   ",
                d->time);
  if (!renderer_->Render(m, d, camera_, option_, text, &image_, &error)) return Fail(error);
  if (!options_.still.empty() && !still_done_) {
    if (!WritePng(options_.still, image_, &error, Z_BEST_COMPRESSION)) return Fail(error);
    still_done_ = true;
  }
  for (int i = 0; i < repeat; ++i) {
    if (!options_.frames.empty()) {
      char name[32];
      std::snprintf(name, sizeof(name), "/frame_%06lld.png", frame_files_++);
      if (!WritePng(options_.frames + name, image_, &error, Z_BEST_SPEED)) return Fail(error);
    }
    if (!options_.video.empty()) {
      if (!video_) {
        video_ =
            VideoWriter::Open(options_.video, image_.width, image_.height, options_.fps, &error);
        if (!video_) return Fail(error);
      }
      if (!video_->Write(image_, &error)) return Fail(error);
    }
    ++frames_written_;
  }
  return true;
}

void Recorder::Finish() {
  if (finished_) return;
  finished_ = true;
  if (!options_.enabled() || !error_.empty()) return;
  EndRun();
  std::string error;
  if (video_ && !video_->Close(&error)) {
    Fail(error);
    return;
  }
  const std::string size =
      renderer_ ? std::to_string(renderer_->width()) + "x" + std::to_string(renderer_->height())
                : "";
  if (!options_.still.empty()) {
    if (!still_done_) {
      Fail("no frame for --still " + options_.still +
           ": no run reached t = " + Format(options_.t0) + " s (the window's start)");
      return;
    }
    std::printf("render: wrote %s (%s)\n", options_.still.c_str(), size.c_str());
  }
  if (!options_.frames.empty()) {
    std::printf("render: wrote %lld frames (%s) to %s/\n", frame_files_, size.c_str(),
                options_.frames.c_str());
  }
  if (!options_.video.empty()) {
    if (!video_) {
      Fail("no frame for --video " + options_.video +
           ": no run reached the window's start t = " + Format(options_.t0) + " s");
      return;
    }
    std::printf("render: wrote %s (%lld frames, %s, %s fps)\n", options_.video.c_str(),
                video_->frames(), size.c_str(), Format(options_.fps).c_str());
  }
  if (renderer_ && renderer_->full_frames() > 0) {
    std::fprintf(stderr,
                 "render: warning: the scene's geom buffer (%d) was full in %lld frames; some "
                 "geoms were not drawn (raise --maxgeom)\n",
                 options_.maxgeom, renderer_->full_frames());
  }
  std::fflush(stdout);
}

}  // namespace terradyn::render
