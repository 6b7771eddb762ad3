// Headless OpenGL context on Mesa's surfaceless EGL platform (no X server, no window).
// RAII: the context is destroyed and the display terminated on every path. The EGL display of
// a platform is one process-wide object, so it is reference-counted: the last EglContext
// alive terminates it (several renderers can live at once, e.g. one per Monte-Carlo thread).
#pragma once

namespace gf::sim {

class EglContext {
 public:
  /// Creates a desktop-OpenGL context (RGBA8 + depth 24) and makes it current on this thread.
  /// Throws std::runtime_error naming the failing EGL call when EGL is unavailable.
  EglContext();
  ~EglContext();
  EglContext(const EglContext&) = delete;
  EglContext& operator=(const EglContext&) = delete;

  /// Make this context current on the calling thread (a context is current on one thread at a
  /// time). Throws std::runtime_error on failure.
  void makeCurrent() const;

 private:
  void* display_ = nullptr;  // EGLDisplay
  void* context_ = nullptr;  // EGLContext
};

}  // namespace gf::sim
