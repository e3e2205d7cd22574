#include "viz/offscreen.h"

#include <EGL/egl.h>
#include <EGL/eglext.h>
#include <GL/gl.h>
#include <stb/stb_image_write.h>

#include <cstdio>
#include <filesystem>
#include <unordered_set>

namespace hdcg::viz {

std::unique_ptr<Offscreen> Offscreen::create(int width, int height, std::string* why) {
  auto fail = [&](const char* m) {
    if (why) *why = m;
    return std::unique_ptr<Offscreen>();
  };
  auto get_platform_display =
      reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(eglGetProcAddress("eglGetPlatformDisplayEXT"));
  if (!get_platform_display) return fail("EGL has no eglGetPlatformDisplayEXT");
  EGLDisplay dpy = get_platform_display(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
  if (dpy == EGL_NO_DISPLAY) return fail("no EGL surfaceless display (is Mesa installed?)");
  EGLint major, minor;
  if (!eglInitialize(dpy, &major, &minor)) return fail("eglInitialize failed");
  const EGLint cfg_attr[] = {EGL_SURFACE_TYPE, EGL_PBUFFER_BIT, EGL_RED_SIZE, 8, EGL_GREEN_SIZE, 8, EGL_BLUE_SIZE, 8,
                             EGL_ALPHA_SIZE, 8, EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_NONE};
  EGLConfig cfg;
  EGLint n = 0;
  if (!eglChooseConfig(dpy, cfg_attr, &cfg, 1, &n) || n < 1) return fail("no EGL config with a pbuffer");
  const EGLint pb[] = {EGL_WIDTH, width, EGL_HEIGHT, height, EGL_NONE};
  EGLSurface surf = eglCreatePbufferSurface(dpy, cfg, pb);
  if (surf == EGL_NO_SURFACE) return fail("cannot create an EGL pbuffer");
  if (!eglBindAPI(EGL_OPENGL_API)) return fail("EGL cannot bind OpenGL");
  const EGLint ctx_attr[] = {EGL_CONTEXT_MAJOR_VERSION, 3, EGL_CONTEXT_MINOR_VERSION, 3,
                             EGL_CONTEXT_OPENGL_PROFILE_MASK, EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT, EGL_NONE};
  EGLContext ctx = eglCreateContext(dpy, cfg, EGL_NO_CONTEXT, ctx_attr);
  if (ctx == EGL_NO_CONTEXT) return fail("cannot create a GL 3.3 core context");
  if (!eglMakeCurrent(dpy, surf, surf, ctx)) return fail("eglMakeCurrent failed");
  std::unique_ptr<Offscreen> o(new Offscreen());
  o->display_ = dpy, o->surface_ = surf, o->context_ = ctx, o->w_ = width, o->h_ = height;
  return o;
}

Offscreen::~Offscreen() {
  if (!display_) return;
  eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
  eglDestroyContext(display_, context_);
  eglDestroySurface(display_, surface_);
  eglTerminate(display_);
}

std::vector<unsigned char> Offscreen::read_rgba() const {
  std::vector<unsigned char> px(static_cast<size_t>(w_) * h_ * 4), out(px.size());
  glFinish();
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, w_, h_, GL_RGBA, GL_UNSIGNED_BYTE, px.data());
  const size_t row = static_cast<size_t>(w_) * 4;
  for (int y = 0; y < h_; ++y)
    std::copy(px.begin() + static_cast<long>(row * static_cast<size_t>(h_ - 1 - y)),
              px.begin() + static_cast<long>(row * static_cast<size_t>(h_ - y)), out.begin() + static_cast<long>(row * static_cast<size_t>(y)));
  for (size_t i = 3; i < out.size(); i += 4) out[i] = 255;
  return out;
}

std::string write_png(const std::string& path, int width, int height, const std::vector<unsigned char>& rgba) {
  namespace fs = std::filesystem;
  fs::path target(path);
  fs::path tmp = (target.parent_path().empty() ? fs::path(".") : target.parent_path()) / ("." + target.filename().string() + ".tmp");
  if (!stbi_write_png(tmp.c_str(), width, height, 4, rgba.data(), width * 4)) return path + ": cannot write the PNG";
  std::error_code ec;
  fs::rename(tmp, target, ec);
  if (ec) {
    fs::remove(tmp, ec);
    return path + ": cannot replace: " + ec.message();
  }
  return "";
}

size_t distinct_colours(const std::vector<unsigned char>& rgba) {
  std::unordered_set<unsigned> seen;
  for (size_t i = 0; i + 3 < rgba.size(); i += 4)
    seen.insert(static_cast<unsigned>(rgba[i]) << 16 | static_cast<unsigned>(rgba[i + 1]) << 8 | rgba[i + 2]);
  return seen.size();
}

}  // namespace hdcg::viz
