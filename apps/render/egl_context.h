// An OpenGL context for off-screen rendering through EGL, made without any display: no X, no
// window, no GLFW. Works with the NVIDIA driver (EGL device platform) and with Mesa, on a GPU or
// on the CPU (llvmpipe).
//
// How the display is found, first success wins:
//   1. EGL devices (EGL_EXT_device_enumeration): eglQueryDevicesEXT, then for each device
//      eglGetPlatformDisplayEXT(EGL_PLATFORM_DEVICE_EXT, device) and eglInitialize.
//   2. Mesa's surfaceless platform: eglGetPlatformDisplayEXT(EGL_PLATFORM_SURFACELESS_MESA).
// Then a config with RGBA8, depth 24, stencil 8 (EGL_PBUFFER_BIT, EGL_OPENGL_BIT), desktop
// OpenGL (eglBindAPI(EGL_OPENGL_API)), a context, and eglMakeCurrent with no surface: MuJoCo
// renders into its own framebuffer object (mjFB_OFFSCREEN).

#ifndef TERRADYN_APPS_RENDER_EGL_CONTEXT_H_
#define TERRADYN_APPS_RENDER_EGL_CONTEXT_H_

#include <memory>
#include <string>

namespace terradyn::render {

class EglContext {
 public:
  // Creates the context and makes it current on the calling thread. On failure returns nullptr
  // and writes to *error one message naming every display that was tried and why it failed.
  static std::unique_ptr<EglContext> Create(std::string* error);
  ~EglContext();
  EglContext(const EglContext&) = delete;
  EglContext& operator=(const EglContext&) = delete;

  // Makes the context current on the calling thread again.
  bool MakeCurrent() const;
  // Which display was used, and the GL renderer, e.g. "EGL device 0 of 2: Mesa, llvmpipe (...)".
  const std::string& description() const { return description_; }

 private:
  EglContext() = default;
  void* display_ = nullptr;  // EGLDisplay
  void* context_ = nullptr;  // EGLContext
  std::string description_;
};

}  // namespace terradyn::render

#endif  // TERRADYN_APPS_RENDER_EGL_CONTEXT_H_
