// ui_driver.h — drives Dear ImGui without a display, as a person would:
// the mouse moves, presses and releases; keys go down and up; text is typed.
#pragma once

#include <imgui.h>

#include <functional>

namespace hdcg::test {

struct UiDriver {
  ImGuiContext* ctx;
  ImVec2 size;
  explicit UiDriver(ImVec2 display = ImVec2(1100, 720)) : size(display) {
    ctx = ImGui::CreateContext();
    ImGuiIO& io = ImGui::GetIO();
    io.DisplaySize = display;
    io.DeltaTime = 1.0f / 60;
    io.IniFilename = nullptr;
    unsigned char* px;
    int w, h;
    io.Fonts->GetTexDataAsRGBA32(&px, &w, &h);
    for (int k = 0; k < ImGuiKey_COUNT; ++k) io.KeyMap[k] = 100 + k;
  }
  ~UiDriver() { ImGui::DestroyContext(ctx); }
  // One frame: `body` draws inside a full-size window.
  void frame(const std::function<void()>& body) {
    ImGui::NewFrame();
    ImGui::SetNextWindowPos(ImVec2(0, 0));
    ImGui::SetNextWindowSize(size);
    ImGui::Begin("test", nullptr, ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoMove);
    body();
    ImGui::End();
    ImGui::Render();
  }
  void move(ImVec2 p, const std::function<void()>& body) {
    ImGui::GetIO().MousePos = p;
    frame(body);
  }
  void press(const std::function<void()>& body) {
    ImGui::GetIO().MouseDown[0] = true;
    frame(body);
  }
  void release(const std::function<void()>& body) {
    ImGui::GetIO().MouseDown[0] = false;
    frame(body);
  }
  void click(ImVec2 p, const std::function<void()>& body) {
    move(p, body);
    press(body);
    release(body);
  }
  void drag(ImVec2 a, ImVec2 b, const std::function<void()>& body) {
    move(a, body);
    press(body);
    for (int i = 1; i <= 4; ++i) move(ImVec2(a.x + (b.x - a.x) * i / 4, a.y + (b.y - a.y) * i / 4), body);
    release(body);
  }
  void key(ImGuiKey k, const std::function<void()>& body, bool ctrl = false, bool shift = false) {
    ImGuiIO& io = ImGui::GetIO();
    io.KeyCtrl = ctrl, io.KeyShift = shift;
    io.KeysDown[io.KeyMap[k]] = true;
    frame(body);
    io.KeysDown[io.KeyMap[k]] = false;
    frame(body);
    io.KeyCtrl = io.KeyShift = false;
  }
  void type(const char* text, const std::function<void()>& body) {
    ImGui::GetIO().AddInputCharactersUTF8(text);
    frame(body);
  }
};

}  // namespace hdcg::test
