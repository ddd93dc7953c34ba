#include "sf/gl/context.h"

#include <epoxy/egl.h>
#include <epoxy/gl.h>

#include <string>
#include <vector>

namespace sf::gl {
namespace {

class EglContext final : public Context {
 public:
  EglContext(EGLDisplay d, EGLContext c) : display_(d), context_(c) {}
  ~EglContext() override {
    eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    eglDestroyContext(display_, context_);
    eglTerminate(display_);
  }
  void makeCurrent() override { eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, context_); }
  std::string description() const override {
    const char* r = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
    const char* v = reinterpret_cast<const char*>(glGetString(GL_VERSION));
    return std::string(r ? r : "?") + ", OpenGL " + (v ? v : "?");
  }

 private:
  EGLDisplay display_;
  EGLContext context_;
};

bool hasExtension(const char* list, const char* ext) {
  if (!list) return false;
  std::string l(list), e(ext);
  std::size_t pos = 0;
  while ((pos = l.find(e, pos)) != std::string::npos) {
    bool startOk = pos == 0 || l[pos - 1] == ' ';
    bool endOk = pos + e.size() == l.size() || l[pos + e.size()] == ' ';
    if (startOk && endOk) return true;
    pos += e.size();
  }
  return false;
}

// Tries a display: initialise EGL, bind the GL API and create a 4.5 core context.
EGLContext tryCreate(EGLDisplay dpy, std::string& why) {
  EGLint major = 0, minor = 0;
  if (!eglInitialize(dpy, &major, &minor)) {
    why = "eglInitialize failed";
    return EGL_NO_CONTEXT;
  }
  if (!eglBindAPI(EGL_OPENGL_API)) {
    why = "EGL cannot bind the desktop OpenGL API";
    eglTerminate(dpy);
    return EGL_NO_CONTEXT;
  }
  const EGLint cfgAttrs[] = {EGL_SURFACE_TYPE, EGL_PBUFFER_BIT, EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT,
                             EGL_NONE};
  EGLConfig cfg = nullptr;
  EGLint n = 0;
  eglChooseConfig(dpy, cfgAttrs, &cfg, 1, &n);
  const EGLint ctxAttrs[] = {EGL_CONTEXT_MAJOR_VERSION, 4, EGL_CONTEXT_MINOR_VERSION, 5,
                             EGL_CONTEXT_OPENGL_PROFILE_MASK, EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT,
                             EGL_NONE};
  EGLContext ctx = eglCreateContext(dpy, n > 0 ? cfg : EGL_NO_CONFIG_KHR, EGL_NO_CONTEXT, ctxAttrs);
  if (ctx == EGL_NO_CONTEXT) {
    why = "the driver offers no OpenGL 4.5 core context";
    eglTerminate(dpy);
    return EGL_NO_CONTEXT;
  }
  if (!eglMakeCurrent(dpy, EGL_NO_SURFACE, EGL_NO_SURFACE, ctx)) {
    why = "surfaceless eglMakeCurrent failed";
    eglDestroyContext(dpy, ctx);
    eglTerminate(dpy);
    return EGL_NO_CONTEXT;
  }
  return ctx;
}

}  // namespace

Result<std::unique_ptr<Context>> createHeadlessContext() {
  const char* clientExts = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
  std::vector<EGLDisplay> candidates;
  auto getPlatformDisplay =
      reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(eglGetProcAddress("eglGetPlatformDisplayEXT"));
  // A real GPU first (EGL_EXT_platform_device), then Mesa's surfaceless platform (llvmpipe).
  if (getPlatformDisplay && hasExtension(clientExts, "EGL_EXT_platform_device")) {
    auto queryDevices =
        reinterpret_cast<PFNEGLQUERYDEVICESEXTPROC>(eglGetProcAddress("eglQueryDevicesEXT"));
    auto queryDeviceString = reinterpret_cast<PFNEGLQUERYDEVICESTRINGEXTPROC>(
        eglGetProcAddress("eglQueryDeviceStringEXT"));
    EGLDeviceEXT devices[16];
    EGLint count = 0;
    if (queryDevices && queryDevices(16, devices, &count)) {
      for (EGLint i = 0; i < count; ++i) {
        const char* exts = queryDeviceString ? queryDeviceString(devices[i], EGL_EXTENSIONS) : nullptr;
        // Mesa's software device advertises EGL_MESA_device_software: try it last.
        if (hasExtension(exts, "EGL_MESA_device_software")) continue;
        candidates.push_back(getPlatformDisplay(EGL_PLATFORM_DEVICE_EXT, devices[i], nullptr));
      }
    }
  }
  if (getPlatformDisplay && hasExtension(clientExts, "EGL_MESA_platform_surfaceless"))
    candidates.push_back(getPlatformDisplay(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr));
  std::string why = "no EGL display found";
  for (EGLDisplay d : candidates) {
    if (d == EGL_NO_DISPLAY) continue;
    EGLContext ctx = tryCreate(d, why);
    if (ctx != EGL_NO_CONTEXT) {
      GLint maj = 0, min = 0;
      glGetIntegerv(GL_MAJOR_VERSION, &maj);
      glGetIntegerv(GL_MINOR_VERSION, &min);
      if (maj * 10 + min >= 45) return std::unique_ptr<Context>(new EglContext(d, ctx));
      why = "OpenGL " + std::to_string(maj) + "." + std::to_string(min) + " is below 4.5";
      eglDestroyContext(d, ctx);
      eglTerminate(d);
    }
  }
  return Error{"cannot create a headless OpenGL 4.5 core context (" + why +
               "); install Mesa's EGL and DRI drivers (libegl-mesa0 libgl1-mesa-dri) or a GPU driver"};
}

}  // namespace sf::gl
