// hdcg-workbench — the GUI client. For now one panel: the corpus and, for the
// selected example, its parse tree, annotations and symbol space. The full
// shell (map builder, browser, annotator, inspector) builds on this.
#include <GLFW/glfw3.h>
#include <imgui.h>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl3.h>

#include <cstdio>
#include <cstring>
#include <string>

#include "core/symbols.h"
#include "corpus/formats.h"

namespace {

struct CorpusPanel {
  hdcg::Corpus corpus;
  int selected = 0;
  char filter[128] = "";

  static void tree_node(const hdcg::Phrase& p) {
    std::string label = p.label + "  \"" + p.text() + "\"";
    if (ImGui::TreeNodeEx(&p, ImGuiTreeNodeFlags_DefaultOpen, "%s", label.c_str())) {
      for (const auto& g : p.groundings) ImGui::BulletText("%s", g.str().c_str());
      if (!p.rules.empty()) {
        std::string rs;
        for (const auto& r : p.rules) rs += (rs.empty() ? "" : "  ") + r.str();
        ImGui::TextDisabled("rules: %s", rs.c_str());
      }
      for (const auto& c : p.children) tree_node(c);
      ImGui::TreePop();
    }
  }

  void draw() {
    ImGui::InputTextWithHint("##filter", "filter instructions", filter, sizeof filter);
    ImGui::BeginChild("list", ImVec2(420, 0), true);
    for (int i = 0; i < static_cast<int>(corpus.examples.size()); ++i) {
      const auto& ex = corpus.examples[i];
      if (filter[0] && ex.instruction.find(filter) == std::string::npos) continue;
      if (ImGui::Selectable((ex.id + "  " + ex.instruction).c_str(), selected == i)) selected = i;
    }
    for (const auto& is : corpus.issues)
      ImGui::TextColored(ImVec4(1, 0.6f, 0.3f, 1), "%s: %s", is.file.c_str(), is.message.c_str());
    ImGui::EndChild();
    ImGui::SameLine();
    ImGui::BeginChild("detail", ImVec2(0, 0), true);
    if (selected < static_cast<int>(corpus.examples.size())) {
      const auto& ex = corpus.examples[selected];
      ImGui::TextWrapped("%s", ex.instruction.c_str());
      if (const auto* s = hdcg::SchemaLibrary::builtin().find(ex.schema)) {
        auto sp = hdcg::SymbolSpace::build(*s, ex.world);
        ImGui::Text("schema %s: %d constituents, %d rules, %zu entities", s->name.c_str(), sp.size(),
                    sp.rules().size(), ex.world.entities.size());
      }
      ImGui::Separator();
      tree_node(ex.tree);
    }
    ImGui::EndChild();
  }
};

}  // namespace

int main(int argc, char** argv) {
  std::string corpus_dir = std::string(HDCG_ASSETS_DIR_GUI) + "/corpus";
  int max_frames = -1;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--frames") && i + 1 < argc) max_frames = std::atoi(argv[++i]);
    else if (!std::strcmp(argv[i], "--help")) {
      std::printf("usage: hdcg-workbench [CORPUS_DIR] [--frames N]\n");
      return 0;
    } else corpus_dir = argv[i];
  }
  CorpusPanel panel;
  try {
    panel.corpus = hdcg::load_corpus({corpus_dir});
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 2;
  }
  if (!glfwInit()) {
    std::fprintf(stderr, "error: cannot initialise GLFW (no display?)\n");
    return 2;
  }
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
  glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
  GLFWwindow* win = glfwCreateWindow(1280, 800, "HDCG Workbench", nullptr, nullptr);
  if (!win) {
    std::fprintf(stderr, "error: cannot open a window\n");
    glfwTerminate();
    return 2;
  }
  glfwMakeContextCurrent(win);
  glfwSwapInterval(1);
  IMGUI_CHECKVERSION();
  ImGui::CreateContext();
  ImGui::GetIO().IniFilename = nullptr;
  ImGui::StyleColorsDark();
  ImGui_ImplGlfw_InitForOpenGL(win, true);
  ImGui_ImplOpenGL3_Init("#version 330 core");
  for (int frame = 0; !glfwWindowShouldClose(win) && frame != max_frames; ++frame) {
    glfwPollEvents();
    ImGui_ImplOpenGL3_NewFrame();
    ImGui_ImplGlfw_NewFrame();
    ImGui::NewFrame();
    const ImGuiViewport* vp = ImGui::GetMainViewport();
    ImGui::SetNextWindowPos(vp->WorkPos);
    ImGui::SetNextWindowSize(vp->WorkSize);
    ImGui::Begin("Corpus", nullptr, ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoMove);
    panel.draw();
    ImGui::End();
    ImGui::Render();
    int w, h;
    glfwGetFramebufferSize(win, &w, &h);
    glViewport(0, 0, w, h);
    glClearColor(0.1f, 0.1f, 0.12f, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
    glfwSwapBuffers(win);
  }
  ImGui_ImplOpenGL3_Shutdown();
  ImGui_ImplGlfw_Shutdown();
  ImGui::DestroyContext();
  glfwDestroyWindow(win);
  glfwTerminate();
  return 0;
}
