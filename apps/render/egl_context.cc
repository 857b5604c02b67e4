#include "apps/render/egl_context.h"

#define EGL_NO_X11
#include <EGL/egl.h>
#include <EGL/eglext.h>

#include <cstdio>
#include <cstring>
#include <vector>

namespace terradyn::render {
namespace {

std::string EglErrorName(EGLint code) {
  switch (code) {
    case EGL_SUCCESS:
      return "EGL_SUCCESS";
    case EGL_NOT_INITIALIZED:
      return "EGL_NOT_INITIALIZED";
    case EGL_BAD_ACCESS:
      return "EGL_BAD_ACCESS";
    case EGL_BAD_ALLOC:
      return "EGL_BAD_ALLOC";
    case EGL_BAD_ATTRIBUTE:
      return "EGL_BAD_ATTRIBUTE";
    case EGL_BAD_CONFIG:
      return "EGL_BAD_CONFIG";
    case EGL_BAD_CONTEXT:
      return "EGL_BAD_CONTEXT";
    case EGL_BAD_DISPLAY:
      return "EGL_BAD_DISPLAY";
    case EGL_BAD_MATCH:
      return "EGL_BAD_MATCH";
    case EGL_BAD_PARAMETER:
      return "EGL_BAD_PARAMETER";
    case EGL_BAD_SURFACE:
      return "EGL_BAD_SURFACE";
    default:
      break;
  }
  char buffer[32];
  std::snprintf(buffer, sizeof(buffer), "EGL error 0x%04x", static_cast<unsigned>(code));
  return buffer;
}

bool HasExtension(const char* list, const char* name) {
  if (!list) return false;
  const size_t n = std::strlen(name);
  for (const char* p = list; (p = std::strstr(p, name)) != nullptr; p += n) {
    const bool starts = p == list || p[-1] == ' ';
    const bool ends = p[n] == '\0' || p[n] == ' ';
    if (starts && ends) return true;
  }
  return false;
}

// eglInitialize, then a config, the desktop OpenGL API and a current context on `display`. On
// failure terminates the display and returns false with the reason in *why.
bool MakeContext(EGLDisplay display, EGLContext* context, std::string* why) {
  EGLint major = 0, minor = 0;
  if (!eglInitialize(display, &major, &minor)) {
    *why = "eglInitialize failed (" + EglErrorName(eglGetError()) + ")";
    return false;
  }
  const EGLint config_attributes[] = {EGL_RED_SIZE,
                                      8,
                                      EGL_GREEN_SIZE,
                                      8,
                                      EGL_BLUE_SIZE,
                                      8,
                                      EGL_ALPHA_SIZE,
                                      8,
                                      EGL_DEPTH_SIZE,
                                      24,
                                      EGL_STENCIL_SIZE,
                                      8,
                                      EGL_SURFACE_TYPE,
                                      EGL_PBUFFER_BIT,
                                      EGL_RENDERABLE_TYPE,
                                      EGL_OPENGL_BIT,
                                      EGL_NONE};
  EGLConfig config = nullptr;
  EGLint count = 0;
  if (!eglChooseConfig(display, config_attributes, &config, 1, &count) || count < 1) {
    *why = "eglChooseConfig found no RGBA8/depth 24/stencil 8 OpenGL config (" +
           EglErrorName(eglGetError()) + ")";
    eglTerminate(display);
    return false;
  }
  if (!eglBindAPI(EGL_OPENGL_API)) {
    *why = "eglBindAPI(EGL_OPENGL_API) failed (" + EglErrorName(eglGetError()) + ")";
    eglTerminate(display);
    return false;
  }
  *context = eglCreateContext(display, config, EGL_NO_CONTEXT, nullptr);
  if (*context == EGL_NO_CONTEXT) {
    *why = "eglCreateContext failed (" + EglErrorName(eglGetError()) + ")";
    eglTerminate(display);
    return false;
  }
  if (!eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, *context)) {
    *why = "eglMakeCurrent without a surface failed (" + EglErrorName(eglGetError()) + ")";
    eglDestroyContext(display, *context);
    eglTerminate(display);
    return false;
  }
  return true;
}

std::string GlRenderer() {
  using GetString = const unsigned char* (*)(unsigned);
  constexpr unsigned kGlVendor = 0x1F00, kGlRenderer = 0x1F01;
  const auto get = reinterpret_cast<GetString>(eglGetProcAddress("glGetString"));
  if (!get) return "unknown GL renderer";
  const unsigned char* vendor = get(kGlVendor);
  const unsigned char* renderer = get(kGlRenderer);
  std::string s = vendor ? reinterpret_cast<const char*>(vendor) : "unknown vendor";
  s += ", ";
  s += renderer ? reinterpret_cast<const char*>(renderer) : "unknown renderer";
  return s;
}

}  // namespace

std::unique_ptr<EglContext> EglContext::Create(std::string* error) {
  std::vector<std::string> tried;
  const char* client_extensions = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
  const auto get_platform_display = reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(
      eglGetProcAddress("eglGetPlatformDisplayEXT"));
  std::unique_ptr<EglContext> out(new EglContext());
  EGLContext context = EGL_NO_CONTEXT;

  // 1. The device platform: every EGL device in turn.
  const auto query_devices =
      reinterpret_cast<PFNEGLQUERYDEVICESEXTPROC>(eglGetProcAddress("eglQueryDevicesEXT"));
  const auto query_device_string = reinterpret_cast<PFNEGLQUERYDEVICESTRINGEXTPROC>(
      eglGetProcAddress("eglQueryDeviceStringEXT"));
  if (!HasExtension(client_extensions, "EGL_EXT_platform_device") || !query_devices ||
      !get_platform_display) {
    tried.push_back(
        "EGL device platform: not available (no EGL_EXT_platform_device / eglQueryDevicesEXT)");
  } else {
    EGLint count = 0;
    if (!query_devices(0, nullptr, &count) || count <= 0) {
      tried.push_back("EGL device platform: eglQueryDevicesEXT found no device (" +
                      EglErrorName(eglGetError()) + ")");
    } else {
      std::vector<EGLDeviceEXT> devices(static_cast<size_t>(count));
      query_devices(count, devices.data(), &count);
      for (EGLint i = 0; i < count; ++i) {
        std::string label = "EGL device " + std::to_string(i) + " of " + std::to_string(count);
        const char* device_extensions =
            query_device_string ? query_device_string(devices[i], EGL_EXTENSIONS) : nullptr;
        if (HasExtension(device_extensions, "EGL_EXT_device_drm") && query_device_string) {
          const char* file = query_device_string(devices[i], EGL_DRM_DEVICE_FILE_EXT);
          if (file) label += std::string(" (") + file + ")";
        } else if (HasExtension(device_extensions, "EGL_MESA_device_software")) {
          label += " (Mesa software)";
        }
        EGLDisplay display = get_platform_display(EGL_PLATFORM_DEVICE_EXT, devices[i], nullptr);
        std::string why;
        if (display == EGL_NO_DISPLAY) {
          tried.push_back(label + ": eglGetPlatformDisplayEXT failed (" +
                          EglErrorName(eglGetError()) + ")");
          continue;
        }
        if (!MakeContext(display, &context, &why)) {
          tried.push_back(label + ": " + why);
          continue;
        }
        out->display_ = display;
        out->context_ = context;
        out->description_ = label + ": " + GlRenderer();
        return out;
      }
    }
  }

  // 2. Mesa's surfaceless platform.
  if (!HasExtension(client_extensions, "EGL_MESA_platform_surfaceless") || !get_platform_display) {
    tried.push_back(
        "EGL_PLATFORM_SURFACELESS_MESA: not available (no EGL_MESA_platform_surfaceless)");
  } else {
    EGLDisplay display =
        get_platform_display(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
    std::string why;
    if (display == EGL_NO_DISPLAY) {
      tried.push_back("EGL_PLATFORM_SURFACELESS_MESA: eglGetPlatformDisplayEXT failed (" +
                      EglErrorName(eglGetError()) + ")");
    } else if (!MakeContext(display, &context, &why)) {
      tried.push_back("EGL_PLATFORM_SURFACELESS_MESA: " + why);
    } else {
      out->display_ = display;
      out->context_ = context;
      out->description_ = "EGL_PLATFORM_SURFACELESS_MESA: " + GlRenderer();
      return out;
    }
  }

  std::string message = "cannot create an OpenGL context through EGL without a display; tried:";
  for (const std::string& t : tried) message += "\n  - " + t;
  message +=
      "\n(needs libEGL with a vendor library: Debian packages libegl1, libegl-mesa0, "
      "libgl1-mesa-dri; on NVIDIA, the driver's EGL vendor file "
      "/usr/share/glvnd/egl_vendor.d/10_nvidia.json)";
  if (error) *error = message;
  return nullptr;
}

EglContext::~EglContext() {
  if (!display_) return;
  eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
  if (context_) eglDestroyContext(display_, context_);
  // No eglTerminate: an EGLDisplay is shared by every context of the process on that device, and
  // terminating it would break another EglContext still in use.
}

bool EglContext::MakeCurrent() const {
  return display_ && eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, context_);
}

}  // namespace terradyn::render
