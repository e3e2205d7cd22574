// offscreen.h — rendering without any display, through Mesa's EGL
// "surfaceless" platform (a pbuffer; no X server), and PNG output.
//
// Contract
// - create() returns null with a reason when EGL cannot give a GL 3.3 core
//   context; the caller reports it and exits non-zero.
// - The same ImGui drawing code renders into it as into the window: the
//   caller runs ImGui frames and ImGui_ImplOpenGL3_RenderDrawData as usual.
#pragma once

#include <memory>
#include <string>
#include <vector>

namespace hdcg::viz {

class Offscreen {
 public:
  static std::unique_ptr<Offscreen> create(int width, int height, std::string* why);
  ~Offscreen();
  int width() const { return w_; }
  int height() const { return h_; }
  // Reads the framebuffer (top row first, alpha forced to 255).
  std::vector<unsigned char> read_rgba() const;

 private:
  Offscreen() = default;
  void* display_ = nullptr;
  void* surface_ = nullptr;
  void* context_ = nullptr;
  int w_ = 0, h_ = 0;
};

// Writes RGBA pixels (top row first) as PNG, atomically. Returns "" or the error.
std::string write_png(const std::string& path, int width, int height, const std::vector<unsigned char>& rgba);
// Distinct colours in an image (tests use it to tell a panel from a blank one).
size_t distinct_colours(const std::vector<unsigned char>& rgba);

}  // namespace hdcg::viz
