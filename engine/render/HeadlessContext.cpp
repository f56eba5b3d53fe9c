#include "render/HeadlessContext.h"

#include "render/Renderer.h"

#include <epoxy/egl.h>
#include <epoxy/gl.h>

#include <cstring>
#include <map>
#include <mutex>
#include <vector>

namespace btv {

namespace {

// eglInitialize is not reference counted: one eglTerminate ends every context on the display.
// Views render on threads of their own, each with a context on the same display, so the display
// is terminated only when its last context goes.
std::mutex g_displayMutex;
std::map<EGLDisplay, int> g_displayRefs;

void releaseDisplay(EGLDisplay display) {
  const std::lock_guard lock(g_displayMutex);
  if (--g_displayRefs[display] <= 0) {
    g_displayRefs.erase(display);
    eglTerminate(display);
  }
}

bool hasExtension(const char *list, const char *name) {
  if (list == nullptr)
    return false;
  const std::size_t n = std::strlen(name);
  for (const char *p = list; (p = std::strstr(p, name)) != nullptr; p += n)
    if ((p == list || p[-1] == ' ') && (p[n] == ' ' || p[n] == '\0'))
      return true;
  return false;
}

/// Tries to create a 4.3 core context on `display`; returns it or EGL_NO_CONTEXT.
/// On success the display holds one more reference (releaseDisplay gives it back).
EGLContext tryContext(EGLDisplay display) {
  EGLint major = 0, minor = 0;
  if (display == EGL_NO_DISPLAY)
    return EGL_NO_CONTEXT;
  {
    const std::lock_guard lock(g_displayMutex);
    if (eglInitialize(display, &major, &minor) != EGL_TRUE)
      return EGL_NO_CONTEXT;
    ++g_displayRefs[display];
  }
  if (eglBindAPI(EGL_OPENGL_API) != EGL_TRUE) {
    releaseDisplay(display);
    return EGL_NO_CONTEXT;
  }
  const EGLint attribs[] = {EGL_CONTEXT_MAJOR_VERSION,
                            4,
                            EGL_CONTEXT_MINOR_VERSION,
                            3,
                            EGL_CONTEXT_OPENGL_PROFILE_MASK,
                            EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT,
                            EGL_NONE};
  EGLContext ctx = EGL_NO_CONTEXT;
  if (hasExtension(eglQueryString(display, EGL_EXTENSIONS), "EGL_KHR_no_config_context"))
    ctx = eglCreateContext(display, EGL_NO_CONFIG_KHR, EGL_NO_CONTEXT, attribs);
  if (ctx == EGL_NO_CONTEXT) {
    const EGLint cfgAttribs[] = {EGL_SURFACE_TYPE, EGL_PBUFFER_BIT, EGL_RENDERABLE_TYPE,
                                 EGL_OPENGL_BIT, EGL_NONE};
    EGLConfig cfg = nullptr;
    EGLint n = 0;
    if (eglChooseConfig(display, cfgAttribs, &cfg, 1, &n) == EGL_TRUE && n > 0)
      ctx = eglCreateContext(display, cfg, EGL_NO_CONTEXT, attribs);
  }
  if (ctx != EGL_NO_CONTEXT &&
      eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, ctx) != EGL_TRUE) {
    eglDestroyContext(display, ctx);
    ctx = EGL_NO_CONTEXT;
  }
  if (ctx == EGL_NO_CONTEXT)
    releaseDisplay(display);
  return ctx;
}

} // namespace

Result<std::unique_ptr<HeadlessContext>> HeadlessContext::create() {
  const char *clientExt = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
  struct Candidate {
    EGLDisplay display;
    std::string name;
  };
  std::vector<Candidate> candidates;
  if (hasExtension(clientExt, "EGL_MESA_platform_surfaceless"))
    candidates.push_back(
        {eglGetPlatformDisplayEXT(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr),
         "EGL surfaceless"});
  if (hasExtension(clientExt, "EGL_EXT_platform_device") &&
      hasExtension(clientExt, "EGL_EXT_device_enumeration")) {
    EGLDeviceEXT devices[8];
    EGLint count = 0;
    if (eglQueryDevicesEXT(8, devices, &count) == EGL_TRUE)
      for (EGLint i = 0; i < count; ++i)
        candidates.push_back(
            {eglGetPlatformDisplayEXT(EGL_PLATFORM_DEVICE_EXT, devices[i], nullptr),
             "EGL device " + std::to_string(i)});
  }
  candidates.push_back({eglGetDisplay(EGL_DEFAULT_DISPLAY), "EGL default display"});
  for (const Candidate &c : candidates) {
    EGLContext ctx = tryContext(c.display);
    if (ctx == EGL_NO_CONTEXT)
      continue;
    if (epoxy_gl_version() < 43) {
      eglMakeCurrent(c.display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
      eglDestroyContext(c.display, ctx);
      releaseDisplay(c.display);
      continue;
    }
    std::unique_ptr<HeadlessContext> out(new HeadlessContext);
    out->m_display = c.display;
    out->m_context = ctx;
    out->m_description = currentContextDescription();
    out->m_description.append(", ").append(c.name);
    return out;
  }
  return makeError("OpenGL: no EGL display offers an OpenGL 4.3 core context (tried " +
                   std::to_string(candidates.size()) +
                   " displays; on Mesa install libegl-mesa0 and libgl1-mesa-dri)");
}

HeadlessContext::~HeadlessContext() {
  auto display = static_cast<EGLDisplay>(m_display);
  eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
  eglDestroyContext(display, static_cast<EGLContext>(m_context));
  releaseDisplay(display);
}

} // namespace btv
