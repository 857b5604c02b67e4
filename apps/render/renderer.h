// Off-screen rendering of MuJoCo scenes for the headless apps: stills, PNG frame folders and MP4
// videos (through ffmpeg), with the terradyn.granular plugin's drawing.
//
// An app takes the render options (RenderOptionSpecs, ParseRenderOptions), applies the drawing
// toggles to its scene text before compiling it (ApplyDrawToggles), and hands every stepped state
// to a Recorder:
//
//   render::Recorder recorder(render::FromAppOptions(opt), app::Die);  // creates nothing yet
//   mjModel* m = app::LoadModelFromText(recorder.options().ApplyDrawToggles(xml), "scene");
//   ... recorder.BeginRun(m, "phi = 0.6");           // optional: names the run in the overlay
//   for (...) { mj_step(m, d); recorder.MaybeCapture(m, d); }
//   recorder.EndRun();                               // before m is deleted
//   recorder.Finish();                               // closes the video (the destructor too)
//
// Nothing (no EGL context, no buffer, no ffmpeg) is created unless an output is asked for; then
// the EGL context is made at the first capture, once, and the MuJoCo render context once per
// model. The offscreen size is the scene's <visual><global offwidth offheight> unless --size asks
// for another that fits it.

#ifndef TERRADYN_APPS_RENDER_RENDERER_H_
#define TERRADYN_APPS_RENDER_RENDERER_H_

#include <mujoco/mujoco.h>

#include <cstdint>
#include <functional>
#include <limits>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "apps/common/app.h"

namespace terradyn::render {

class EglContext;

// An RGB image, rows top to bottom, 3 bytes per pixel.
struct Image {
  int width = 0;
  int height = 0;
  std::vector<uint8_t> rgb;
  const uint8_t* At(int x, int y) const { return rgb.data() + 3 * (size_t(y) * width + x); }
};

// Writes an 8-bit RGB PNG, zlib level `level` (1: fastest, for frame folders; 9: smallest). False
// with a message in *error on failure.
bool WritePng(const std::string& path, const Image& image, std::string* error, int level = 6);
// Reads an 8-bit RGB PNG written by WritePng (any filter, no interlace); for tests and tools.
bool ReadPng(const std::string& path, Image* image, std::string* error);

// A plugin drawing switch from the command line: keep the scene's config key, or force it.
enum class Toggle { kScene, kOn, kOff };

struct RenderOptions {
  std::string video;   // MP4 (any container ffmpeg knows by its extension)
  std::string frames;  // folder of frame_000000.png, ...
  std::string still;   // one PNG, the frame at the window's start
  int width = 0;       // 0: the scene's offwidth
  int height = 0;      // 0: the scene's offheight
  double fps = 30;
  std::string camera = "free";  // free | fixed:NAME | track:BODY
  double t0 = 0;                // window of simulated time, per run: frames at t0 + k / fps < t1
  double t1 = std::numeric_limits<double>::infinity();
  Toggle draw_forces = Toggle::kScene;
  Toggle draw_elements = Toggle::kScene;
  Toggle draw_surface = Toggle::kScene;
  int maxgeom = 20000;  // abstract scene size (geoms of the model plus the plugin's drawing)
  bool fast = false;    // --quality fast: no shadows, no multisampling

  bool enabled() const { return !video.empty() || !frames.empty() || !still.empty(); }
  // The MJCF text with the toggles that are not kScene written as the config keys draw_forces,
  // draw_elements, draw_surface of every terradyn.granular instance (replacing or adding them).
  std::string ApplyDrawToggles(const std::string& xml) const;
};

// The options every app takes, as app::Options specs (merge them into the app's own). The
// default camera can differ per app (e.g. "track:intruder").
std::map<std::string, app::Options::Spec> RenderOptionSpecs(const std::string& camera = "free");
// An app's own specs with the render options added.
inline std::map<std::string, app::Options::Spec> WithRenderOptions(
    std::map<std::string, app::Options::Spec> spec, const std::string& camera = "free") {
  spec.merge(RenderOptionSpecs(camera));
  return spec;
}

// Parses the values of the RenderOptionSpecs keys. False with one message naming the option, the
// value and what is accepted.
bool ParseRenderOptions(const std::map<std::string, std::string>& values, RenderOptions* out,
                        std::string* error);

// From an app's parsed options; Die()s on a bad value.
inline RenderOptions FromAppOptions(const app::Options& opt) {
  std::map<std::string, std::string> values;
  for (const auto& [key, spec] : RenderOptionSpecs()) values[key] = opt.Text(key);
  RenderOptions out;
  std::string error;
  if (!ParseRenderOptions(values, &out, &error)) app::Die(error);
  return out;
}

// Sets up *cam for the spec "free", "fixed:NAME" or "track:BODY" (tracking from a distance of a
// few times the body's size). False with a message naming what the model has.
bool MakeCamera(const mjModel* m, const mjData* d, const std::string& spec, mjvCamera* cam,
                std::string* error);

// Renders frames of one model at a time in an EGL context of its own.
class Renderer {
 public:
  // Creates the EGL context (see egl_context.h). nullptr with the message on failure.
  static std::unique_ptr<Renderer> Create(std::string* error);
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  // Makes the MuJoCo scene and render context for m (freeing those of the previous model) with an
  // offscreen buffer of width x height (0: the model's offwidth x offheight), which must fit the
  // model's <visual><global offwidth offheight>. `fast`: no shadows and no multisampling, whatever
  // the model's <visual><quality> says (several times faster on a CPU renderer).
  bool SetModel(const mjModel* m, int width, int height, int maxgeom, std::string* error,
                bool fast = false);
  // Frees the MuJoCo objects of the current model (call before deleting it).
  void ClearModel();

  // Renders the state in d (kinematics as after mj_step or mj_forward) into *image. `overlay`
  // (may be empty) is drawn in the top left corner.
  bool Render(const mjModel* m, mjData* d, const mjvCamera& cam, const mjvOption& opt,
              const std::string& overlay, Image* image, std::string* error);

  int width() const { return width_; }
  int height() const { return height_; }
  // The abstract scene of the last frame (its geoms; camera[0] is the camera used).
  const mjvScene& scene() const { return scene_; }
  const std::string& description() const;
  // Frames in which the scene's geom buffer was full (some geoms were not drawn).
  long long full_frames() const { return full_frames_; }

 private:
  Renderer() = default;
  std::unique_ptr<EglContext> egl_;
  const mjModel* model_ = nullptr;
  mjvScene scene_;
  mjrContext context_;
  int width_ = 0;
  int height_ = 0;
  long long full_frames_ = 0;
};

// Writes a stream of frames to ffmpeg (rgb24 on its standard input) as an H.264/yuv420p video.
class VideoWriter {
 public:
  // Starts `ffmpeg -f rawvideo -pix_fmt rgb24 -s WxH -r FPS -i - -pix_fmt yuv420p FILE`.
  static std::unique_ptr<VideoWriter> Open(const std::string& path, int width, int height,
                                           double fps, std::string* error);
  ~VideoWriter();
  bool Write(const Image& image, std::string* error);
  // Closes ffmpeg's input and waits for it; false when ffmpeg failed.
  bool Close(std::string* error);
  long long frames() const { return frames_; }

 private:
  VideoWriter() = default;
  std::string path_;
  int fd_ = -1;
  int pid_ = -1;
  int width_ = 0, height_ = 0;
  long long frames_ = 0;
};

// Captures the frames an app's run asks for (see the top of this file).
class Recorder {
 public:
  // `fail` receives every error (app::Die in apps: it does not return). If it returns, the
  // Recorder stops recording and error() keeps the message.
  using FailHandler = std::function<void(const std::string&)>;
  Recorder(RenderOptions options, FailHandler fail);
  ~Recorder();

  const RenderOptions& options() const { return options_; }
  bool enabled() const { return options_.enabled() && error_.empty(); }

  // Starts a run of model m (frames at t0 + k / fps of its simulated time); `label` is shown in
  // the overlay. Optional: MaybeCapture starts a run itself. Creates nothing.
  void BeginRun(const mjModel* m, const std::string& label = "");
  // Captures the frames due at d->time (the first call creates the renderer). A step that jumps
  // over several frame times repeats the frame so that the video keeps its time base.
  void MaybeCapture(const mjModel* m, mjData* d);
  // Ends the run; frees the MuJoCo render context of its model. Call before deleting the model.
  void EndRun();
  // Ends the run and closes every output; prints what was written. Called by the destructor.
  void Finish();

  const std::string& error() const { return error_; }
  long long frames_written() const { return frames_written_; }
  const Renderer* renderer() const { return renderer_.get(); }

 private:
  bool Fail(const std::string& message);
  bool Capture(const mjModel* m, mjData* d, int repeat);

  RenderOptions options_;
  FailHandler fail_;
  std::string error_;
  std::unique_ptr<Renderer> renderer_;
  std::unique_ptr<VideoWriter> video_;
  bool in_run_ = false;
  bool model_ready_ = false;
  bool still_done_ = false;
  bool finished_ = false;
  const mjModel* model_ = nullptr;
  const mjData* data_ = nullptr;
  std::string label_;
  long long run_frame_ = 0;  // next frame index of this run
  long long frames_written_ = 0;
  long long frame_files_ = 0;
  mjvCamera camera_;
  mjvOption option_;
  Image image_;
};

}  // namespace terradyn::render

#endif  // TERRADYN_APPS_RENDER_RENDERER_H_
