// Surfaceless Mesa EGL context. See egl_context.hpp.
#include "sim/render/egl_context.hpp"

#include <EGL/egl.h>
#include <EGL/eglext.h>

#include <cstdio>
#include <mutex>
#include <stdexcept>
#include <string>

namespace gf::sim {
namespace {

std::string eglErrorText(const char* what) {
  char code[16];
  std::snprintf(code, sizeof(code), "0x%04X", static_cast<unsigned>(eglGetError()));
  return std::string("EGL unavailable: ") + what + " failed (error " + code +
         "); headless rendering needs Mesa's EGL with the surfaceless platform "
         "(packages libegl1, libegl-mesa0, libgl1-mesa-dri)";
}

// The surfaceless display is a process-wide singleton inside EGL; count its users so that
// eglTerminate runs only when the last one is gone.
struct DisplayRefs {
  std::mutex mutex;
  int users = 0;
};
DisplayRefs& displayRefs() {
  static DisplayRefs refs;
  return refs;
}

EGLDisplay acquireDisplay() {
  auto get_platform_display = reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(
      eglGetProcAddress("eglGetPlatformDisplayEXT"));
  if (!get_platform_display)
    throw std::runtime_error(eglErrorText("eglGetProcAddress(eglGetPlatformDisplayEXT)"));
  EGLDisplay dpy =
      get_platform_display(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
  if (dpy == EGL_NO_DISPLAY)
    throw std::runtime_error(eglErrorText("eglGetPlatformDisplayEXT(SURFACELESS_MESA)"));
  std::lock_guard<std::mutex> lock(displayRefs().mutex);
  EGLint major = 0, minor = 0;
  if (!eglInitialize(dpy, &major, &minor)) throw std::runtime_error(eglErrorText("eglInitialize"));
  ++displayRefs().users;
  return dpy;
}

void releaseDisplay(EGLDisplay dpy) {
  std::lock_guard<std::mutex> lock(displayRefs().mutex);
  if (--displayRefs().users == 0) eglTerminate(dpy);
}

EGLContext createContext(EGLDisplay dpy) {
  const EGLint config_attribs[] = {EGL_SURFACE_TYPE, EGL_PBUFFER_BIT, EGL_RED_SIZE, 8,
                                   EGL_GREEN_SIZE, 8, EGL_BLUE_SIZE, 8, EGL_ALPHA_SIZE, 8,
                                   EGL_DEPTH_SIZE, 24, EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT,
                                   EGL_NONE};
  EGLConfig config = nullptr;
  EGLint n = 0;
  if (!eglChooseConfig(dpy, config_attribs, &config, 1, &n) || n < 1)
    throw std::runtime_error(eglErrorText("eglChooseConfig(RGBA8, depth 24, OpenGL)"));
  if (!eglBindAPI(EGL_OPENGL_API)) throw std::runtime_error(eglErrorText("eglBindAPI(OpenGL)"));
  EGLContext ctx = eglCreateContext(dpy, config, EGL_NO_CONTEXT, nullptr);
  if (ctx == EGL_NO_CONTEXT) throw std::runtime_error(eglErrorText("eglCreateContext"));
  return ctx;
}

}  // namespace

EglContext::EglContext() {
  EGLDisplay dpy = acquireDisplay();
  try {
    EGLContext ctx = createContext(dpy);
    display_ = dpy;
    context_ = ctx;
    makeCurrent();
  } catch (...) {
    if (context_) eglDestroyContext(dpy, static_cast<EGLContext>(context_));
    releaseDisplay(dpy);
    throw;
  }
}

EglContext::~EglContext() {
  auto dpy = static_cast<EGLDisplay>(display_);
  if (eglGetCurrentContext() == static_cast<EGLContext>(context_))
    eglMakeCurrent(dpy, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
  eglDestroyContext(dpy, static_cast<EGLContext>(context_));
  releaseDisplay(dpy);
}

void EglContext::makeCurrent() const {
  auto dpy = static_cast<EGLDisplay>(display_);
  auto ctx = static_cast<EGLContext>(context_);
  if (eglGetCurrentContext() == ctx) return;
  if (!eglMakeCurrent(dpy, EGL_NO_SURFACE, EGL_NO_SURFACE, ctx))
    throw std::runtime_error(eglErrorText("eglMakeCurrent(surfaceless)"));
}

}  // namespace gf::sim
