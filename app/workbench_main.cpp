// hdcg-workbench — the GUI client: a window on GLFW, or, with --screenshot,
// one frame rendered offscreen (EGL surfaceless, no display) to a PNG.
#include <GLFW/glfw3.h>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl3.h>
#include <imgui.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <ctime>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <set>
#include <unistd.h>
#include <string>
#include <vector>

#include "annotator/training.h"
#include "app/workbench.h"
#include "viz/training_panel.h"
#include "viz/inference_panel.h"
#include "core/factor_graph.h"
#include "core/train.h"
#include "core/version.h"
#include "corpus/formats.h"
#include "corpus/generator.h"
#include "viz/offscreen.h"

namespace {

void usage() {
  std::printf(
      "hdcg-workbench: annotate instructions, train DCG and HDCG grounding models and inspect them, in a window\n"
      "\n"
      "Usage: hdcg-workbench [OPTIONS] [CORPUS_DIR | WORLD | EXAMPLE]\n"
      "       hdcg-workbench --screenshot PANEL --out FILE.png [OPTIONS] [CORPUS_DIR | WORLD | EXAMPLE]\n"
      "\n"
      "With no argument the window opens the corpus of the last session, the bundled corpus the first time;\n"
      "--screenshot renders offscreen (no display needed) and always opens the bundled corpus unless given one.\n"
      "\n"
      "Options:\n"
      "  -h, --help           Print this help and exit\n"
      "  --version            Print the version, the git revision it was built from and the data folder, and exit\n"
      "  --data-dir DIR       The data folder (schemas/, corpus/); default $HDCG_DATA_DIR, else <prefix>/share/hdcg\n"
      "                       beside the executable, else the source tree's assets/ from a build folder in it\n"
      "  --model FILE         Open a model: the Annotation panel's suggestions\n"
      "  --phrase P           Select the phrase at path P: child indices from the root such as 0.0.1, or 'root'\n"
      "  --queue FILE         Open an annotation queue (hdcg queue new) in the Queue tab\n"
      "  --queue-next         With --queue: open its next sentence, the model's suggestions applied\n"
      "  --type TEXT          Type and parse this instruction in the open example or world; with --model the\n"
      "                       parse the model grounds best is preselected\n"
      "  --screenshot PANEL   Render PANEL (or all) offscreen to the --out file, and exit\n"
      "  --out FILE.png       Where --screenshot writes\n"
      "  --size WxH           Window or screenshot size (64-8192); the window's default: the last session's size\n"
      "                       fitted to the screen (1400x860 the first time), a screenshot's 1400x860\n"
      "  --font-scale S       Text size (0.6-3)\n"
      "  --frames N           Quit after N frames\n"
      "  --idle-report        Print CPU seconds and frames drawn on exit\n"
      "  --bench-training     Frame times while a model trains in the background, offscreen\n"
      "  --bench-ranking      Frame times while 500 queue sentences are ranked in the background, offscreen\n"
      "  --bench-graph        Frame times of the inference inspector on a generated factor graph (--nodes N)\n"
      "\n"
      "Panels (--screenshot all, or one of %s):\n",
      hdcg::viz::panel_ids().c_str());
  for (const auto& p : hdcg::viz::panel_table()) std::printf("  %-10s %s\n", p.id, p.help);
  std::printf("\nExit codes: 0 done, 1 bad input or usage, 2 an input cannot be read, 3 an output cannot be written.\n");
}

// The root window draws no background (one full-window blend less for a software renderer): the clear colour is it.
void clear_to_window_bg() {
  ImVec4 c = ImGui::GetStyleColorVec4(ImGuiCol_WindowBg);
  glClearColor(c.x, c.y, c.z, 1);
}

// The font is rebuilt at the text size (a scaled bitmap font would blur): DejaVu Sans when Debian's
// fonts-dejavu-core is installed, else Dear ImGui's built-in font at that size. Call between frames.
void load_fonts(float scale) {
  ImGuiIO& io = ImGui::GetIO();
  io.Fonts->Clear();
  const char* ttf = "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf";
  std::error_code ec;
  if (std::filesystem::exists(ttf, ec)) {
    // Latin-1, Greek (Γ, φ, λ, ρ), general punctuation (…), arrows (→) and mathematical operators (∅, ×, Σ).
    static const ImWchar ranges[] = {0x0020, 0x00FF, 0x0370, 0x03FF, 0x2000, 0x206F, 0x2190, 0x21FF, 0x2200, 0x22FF, 0};
    io.Fonts->AddFontFromFileTTF(ttf, 15.0f * scale, nullptr, ranges);
  } else {
    ImFontConfig cfg;
    cfg.SizePixels = 13.0f * scale;
    io.Fonts->AddFontDefault(&cfg);
  }
  io.Fonts->Build();
  ImGuiStyle& style = ImGui::GetStyle();
  style = ImGuiStyle();
  ImGui::StyleColorsDark(&style);
  style.ScaleAllSizes(scale);
}

// The model and the selected phrase given on the command line (window and screenshots alike). Returns "" or the error.
struct QueueStart {
  std::string file;   // --queue: open this annotation queue
  bool next = false;  // --queue-next: and its next sentence, the model's suggestions applied
};

std::string start_with(hdcg::app::Workbench& wb, const std::string& model, const std::string& phrase, const std::string& type,
                       const QueueStart& queue = {}) {
  hdcg::Session& s = wb.session();
  s.wait_for_jobs();
  if (!model.empty())
    if (std::string err = hdcg::open_model(s, model); !err.empty()) return err;
  if (!queue.file.empty()) {
    if (std::string err = s.queue.open(s, queue.file); !err.empty()) return "--queue: " + err;
    wb.raise("queue");
    s.wait_for_jobs();  // ranked, when there is a model
    if (queue.next) {
      if (std::string err = s.queue.open_next(s); !err.empty()) return "--queue-next: " + err;
      s.wait_for_jobs();  // parsed, then the suggestions applied
    }
  }
  if (!type.empty()) {  // typed into the open example, as the Tree panel's instruction field does
    s.parse_instruction(type);
    s.wait_for_jobs();
    s.poll();
    if (!s.doc.has_tree()) return "--type: " + (s.status.current() ? s.status.current()->text : std::string("not parsed"));
  }
  if (!phrase.empty()) {
    hdcg::PhrasePath p;
    if (phrase != "root") {
      std::string cur;
      for (size_t i = 0; i <= phrase.size(); ++i) {
        if (i == phrase.size() || phrase[i] == '.') {
          if (cur.empty() || cur.size() > 6 || cur.find_first_not_of("0123456789") != std::string::npos)
            return "--phrase wants child indices such as 0.0.1, or root, not '" + phrase + "'";
          p.push_back(std::stoi(cur));
          cur.clear();
        } else {
          cur += phrase[i];
        }
      }
    }
    if (!hdcg::phrase_at(s.doc.tree(), p)) return "--phrase " + phrase + ": the open example has no such phrase";
    s.selection.select_phrase(p);
  }
  return "";
}

int screenshot(const std::string& panel, const std::string& out, int w, int h, const std::string& path, float font_scale,
               const std::string& model, const std::string& phrase, const std::string& type, const QueueStart& queue) {
  std::string why;
  auto off = hdcg::viz::Offscreen::create(w, h, &why);
  if (!off) {
    std::fprintf(stderr, "error: no offscreen renderer: %s\n", why.c_str());
    return 2;
  }
  IMGUI_CHECKVERSION();
  ImGui::CreateContext();
  ImGuiIO& io = ImGui::GetIO();
  io.IniFilename = nullptr;
  io.DisplaySize = ImVec2(static_cast<float>(w), static_cast<float>(h));
  io.DeltaTime = 1.0f / 60;
  ImGui::StyleColorsDark();
  if (!ImGui_ImplOpenGL3_Init("#version 330 core")) {
    std::fprintf(stderr, "error: the OpenGL 3 renderer did not start\n");
    return 2;
  }
  int code = 0;
  {
    hdcg::app::Workbench wb(path);
    if (!wb.initial_error().empty()) {
      std::fprintf(stderr, "error: %s\n", wb.initial_error().c_str());
      code = 1;
    }
    if (font_scale > 0) wb.settings().font_scale = font_scale;
    load_fonts(wb.settings().font_scale);
    if (std::string err = start_with(wb, model, phrase, type, queue); !err.empty() && !code) {
      std::fprintf(stderr, "error: %s\n", err.c_str());
      code = 1;
    }
    std::string only = panel == "all" ? "" : panel;
    // A few frames let the layout and the first selection settle (and what they start, such as suggestions, end).
    for (int f = 0; f < 6; ++f) {
      if (f == 2) wb.session().wait_for_jobs();
      ImGui_ImplOpenGL3_NewFrame();
      ImGui::NewFrame();
      wb.draw(io.DisplaySize, only);
      ImGui::Render();
      glViewport(0, 0, w, h);
      clear_to_window_bg();
      glClear(GL_COLOR_BUFFER_BIT);
      ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
    }
    auto px = off->read_rgba();
    std::string err = code ? "" : hdcg::viz::write_png(out, w, h, px);
    if (code) {
    } else if (!err.empty()) {
      std::fprintf(stderr, "error: %s\n", err.c_str());
      code = 1;
    } else {
      std::printf("wrote %s (%dx%d, %zu colours)\n", out.c_str(), w, h, hdcg::viz::distinct_colours(px));
    }
  }
  ImGui_ImplOpenGL3_Shutdown();
  ImGui::DestroyContext();
  return code;
}

// Frames of the whole workbench drawn and rendered offscreen, timed (the background-work benchmarks).
struct FrameClock {
  hdcg::app::Workbench& wb;
  int w, h;
  std::string only;  // one panel alone ("" the whole workbench)
  double ui_ms = 0;  // the last frame's ImGui part (layout and draw lists), without the GL rendering
  double frame() {
    using clock = std::chrono::steady_clock;
    ImGuiIO& io = ImGui::GetIO();
    auto t0 = clock::now();
    io.DeltaTime = 1.0f / 60;
    ImGui_ImplOpenGL3_NewFrame();
    ImGui::NewFrame();
    wb.draw(io.DisplaySize, only);
    ImGui::Render();
    ui_ms = std::chrono::duration<double, std::milli>(clock::now() - t0).count();
    glViewport(0, 0, w, h);
    clear_to_window_bg();
    glClear(GL_COLOR_BUFFER_BIT);
    ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
    glFinish();
    return std::chrono::duration<double, std::milli>(clock::now() - t0).count();
  }
};

// Prints frame-time figures; 0 when the window stayed responsive (median < 16 ms, no frame > 50 ms).
int report_frames(const char* what, double secs, std::vector<double> ms, std::vector<double> ui, std::vector<double> idle, int w, int h) {
  if (ms.empty()) return 1;
  std::sort(ms.begin(), ms.end());
  auto pct = [&](double p) { return ms[std::min(ms.size() - 1, static_cast<size_t>(p * static_cast<double>(ms.size())))]; };
  std::printf("%s in the background: %.2f s, %zu frames drawn (%dx%d, the whole workbench)\n", what, secs, ms.size(), w, h);
  std::printf("frame time: median %.2f ms, p95 %.2f ms, max %.2f ms (targets: median < 16 ms, no frame > 50 ms)\n", pct(0.5), pct(0.95),
              ms.back());
  std::sort(idle.begin(), idle.end());
  std::sort(ui.begin(), ui.end());
  std::printf("of which ImGui (layout, draw lists): median %.2f ms, max %.2f ms; the rest is GL rendering (Mesa's software renderer here)\n",
              ui[ui.size() / 2], ui.back());
  std::printf("the same frames with nothing running: median %.2f ms\n", idle[idle.size() / 2]);
  return pct(0.5) < 16 && ms.back() <= 50 ? 0 : 1;
}

// The offscreen context the benchmarks draw into; false (after a message) when there is none.
std::unique_ptr<hdcg::viz::Offscreen> bench_context(int w, int h) {
  std::string why;
  auto off = hdcg::viz::Offscreen::create(w, h, &why);
  if (!off) {
    std::fprintf(stderr, "error: no offscreen renderer: %s\n", why.c_str());
    return nullptr;
  }
  ImGui::CreateContext();
  ImGuiIO& io = ImGui::GetIO();
  io.IniFilename = nullptr;
  io.DisplaySize = ImVec2(static_cast<float>(w), static_cast<float>(h));
  load_fonts(1.0f);
  ImGui_ImplOpenGL3_Init("#version 330 core");
  return off;
}

// Frame times while a model trains in the background (docs/benchmarks.md): the whole workbench drawn and
// rendered offscreen, frame after frame, from Train to the new model. Prints the figures.
int bench_training(const std::string& path, int w, int h) {
  auto off = bench_context(w, h);
  if (!off) return 2;
  int code = 0;
  {
    hdcg::app::Workbench wb(path);
    wb.session().wait_for_jobs();
    // The whole workbench, with the Training tab in front in the bottom area (the parse tree tab hidden).
    wb.settings().visible["training"] = true;
    wb.settings().visible["tree"] = false;
    auto* panel = wb.panel_as<hdcg::viz::TrainingPanel>("training");
    FrameClock fc{wb, w, h};
    std::vector<double> idle, ms, ui;
    for (int i = 0; i < 5; ++i) fc.frame();                    // warm up
    for (int i = 0; i < 30; ++i) idle.push_back(fc.frame());  // the same panel, nothing running
    auto start = std::chrono::steady_clock::now();
    panel->start(wb.session());
    if (!wb.session().task_running("training")) {
      std::fprintf(stderr, "error: training did not start: %s\n", wb.session().status.current() ? wb.session().status.current()->text.c_str() : "");
      code = 1;
    }
    while (code == 0 && wb.session().task_running("training")) ms.push_back(fc.frame()), ui.push_back(fc.ui_ms);
    double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    fc.frame();
    if (code == 0) {
      code = report_frames("training", secs, ms, ui, idle, w, h);
      std::printf("model generation %ld, %d curve points\n", wb.session().model_generation(), panel->curve ? static_cast<int>(panel->curve->size()) : 0);
    }
  }
  ImGui_ImplOpenGL3_Shutdown();
  ImGui::DestroyContext();
  return code;
}

// Ranking an annotation queue in the background (issue 29, docs/benchmarks.md): 500 distinct generated
// instructions over a generated 15-region world, a model trained on the bundled corpus, the Queue tab in
// front; the whole workbench drawn frame after frame while the "ranking" task runs. Prints the figures.
// With --queue Q --model M: that queue's pending sentences with that model instead (the grammar from the
// corpus opened, `path`).
int bench_ranking(const std::string& path, int w, int h, const std::string& queue_file, const std::string& model_file) {
  auto off = bench_context(w, h);
  if (!off) return 2;
  int code = 0;
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / ("hdcg-bench-ranking-" + std::to_string(::getpid()));
  {
    hdcg::app::Workbench wb(path);
    hdcg::Session& s = wb.session();
    s.wait_for_jobs();
    std::string world, text, where = "a generated 15-region world";
    const std::string sentences = (dir / "sentences.txt").string(), queue = (dir / "queue.json").string();
    std::filesystem::create_directories(dir);
    if (!model_file.empty()) {
      if (std::string err = hdcg::open_model(s, model_file); !err.empty()) {
        std::fprintf(stderr, "error: %s\n", err.c_str());
        return 1;
      }
    } else {
      std::vector<const hdcg::Example*> ex;
      for (const auto& e : s.corpus()->entries) ex.push_back(&e.example);
      s.set_model(std::make_shared<const hdcg::Model>(hdcg::train(ex, hdcg::SchemaLibrary::builtin().get("navigation"), hdcg::TrainOptions{})),
                  "bench");
    }
    if (!queue_file.empty()) {
      std::filesystem::copy_file(queue_file, queue, std::filesystem::copy_options::overwrite_existing);
      where = queue_file;
    } else {
      hdcg::GeneratorOptions go;
      go.regions = 15, go.examples = 3000, go.seed = 5;
      hdcg::GeneratedCorpus g = hdcg::generate_corpus(go, hdcg::SchemaLibrary::builtin().get("navigation"));
      hdcg::write_generated(hdcg::GeneratedCorpus{g.worlds, {}}, dir.string());
      world = (dir / "worlds" / (g.worlds[0].name + ".json")).string();
      std::set<std::string> seen;
      for (const auto& e : g.examples)
        if (seen.size() < 500 && seen.insert(e.instruction).second) text += e.instruction + "\n";
      hdcg::write_file_atomic(sentences, text);
    }
    wb.settings().visible["queue"] = true;
    FrameClock fc{wb, w, h};
    std::vector<double> idle, ms, ui;
    for (int i = 0; i < 5; ++i) fc.frame();
    for (int i = 0; i < 30; ++i) idle.push_back(fc.frame());
    auto start = std::chrono::steady_clock::now();
    if (!(queue_file.empty() ? s.queue.create(s, sentences, world, queue) : s.queue.open(s, queue)).empty()) code = 1;
    const int pending = s.queue.progress().fresh + s.queue.progress().suggested;
    wb.raise("queue");
    fc.frame();  // the frame that polls and starts the ranking
    if (!s.task_running("ranking")) {
      std::fprintf(stderr, "error: the ranking did not start: %s\n", s.status.current() ? s.status.current()->text.c_str() : "");
      code = 1;
    }
    while (code == 0 && s.task_running("ranking")) ms.push_back(fc.frame()), ui.push_back(fc.ui_ms);
    double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    fc.frame();
    if (code == 0) {
      const hdcg::QueueProgress p = s.queue.progress();
      code = report_frames(("ranking " + std::to_string(pending) + " sentences").c_str(), secs, ms, ui, idle, w, h);
      std::printf("%d of %d sentences scored, %s; %.1f ms a sentence (target: 500 in <= 30 s, 60 ms a sentence)\n", p.scored, p.total,
                  where.c_str(), 1000 * secs / std::max(1, pending));
      if (p.scored < pending || secs / std::max(1, pending) > 0.06) code = 1;
    }
  }
  std::error_code ec;
  std::filesystem::remove_all(dir, ec);
  ImGui_ImplOpenGL3_Shutdown();
  ImGui::DestroyContext();
  return code;
}

// Frame times of the inference inspector on a factor graph of at least `nodes` nodes (docs/benchmarks.md):
// the corpus's largest tree over a generated world big enough, DCG and HDCG with every variable drawn,
// offscreen. Prints the graph's size and the median and 99th-percentile frame times, at 100% and zoomed out.
int bench_graph(const std::string& path, int w, int h, long nodes) {
  auto off = bench_context(w, h);
  if (!off) return 2;
  int code = 0;
  {
    hdcg::app::Workbench wb(path);
    hdcg::Session& s = wb.session();
    s.wait_for_jobs();
    auto corpus = s.corpus();
    if (corpus->entries.empty()) {
      std::fprintf(stderr, "error: %s: no examples to train on\n", path.c_str());
      return 1;
    }
    // The largest tree; a world with enough regions that P + C + 2PC >= nodes (C = 10 per region in navigation).
    const hdcg::CorpusEntry* big = &corpus->entries[0];
    for (const auto& e : corpus->entries)
      if (e.example.tree.phrase_count() > big->example.tree.phrase_count()) big = &e;
    long P = static_cast<long>(big->example.tree.phrase_count());
    long regions = std::max(2L, (nodes - P + 10 * (2 * P + 1) - 1) / (10 * (2 * P + 1)));
    hdcg::Example ex = big->example;
    ex.world = hdcg::generate_world(static_cast<int>(regions), 7, "bench");
    ex.world_ref.clear();
    const hdcg::Schema* schema = hdcg::SchemaLibrary::builtin().find(ex.schema);
    std::vector<const hdcg::Example*> train_on;
    for (const auto& e : corpus->entries) train_on.push_back(&e.example);
    s.set_model(std::make_shared<hdcg::Model>(hdcg::train(train_on, *schema, hdcg::TrainOptions{}, nullptr)), "bench");
    s.doc.reset(ex, schema, "", "");
    auto* panel = wb.panel_as<hdcg::viz::InferencePanel>("inference");
    panel->only_active = false;
    FrameClock clock{wb, w, h, "inference"};
    auto frame = [&] { return clock.frame(); };
    frame();
    s.wait_for_jobs();
    for (int i = 0; i < 5; ++i) frame();
    auto in = s.inspection();
    if (!in || !in->dcg.result) {
      std::fprintf(stderr, "error: the inspection did not run\n");
      return 1;
    }
    hdcg::FactorGraph fg = hdcg::factor_graph(in->tree, *in->grounder, *in->dcg.result, hdcg::GraphKind::Symbols, false);
    std::printf("graph: the DCG factor graph of \"%s\" over a generated %ld-region world: %d phrases, %d constituents, %d variables, %d factors = %zu nodes, %zu edges\n",
                in->tree.text().c_str(), regions, fg.count(hdcg::GraphNode::Kind::Phrase), fg.count(hdcg::GraphNode::Kind::Constituent),
                fg.count(hdcg::GraphNode::Kind::Variable), fg.count(hdcg::GraphNode::Kind::Factor), fg.nodes.size(), fg.edges.size());
    auto measure = [&](const char* what) {
      std::vector<double> ms;
      for (int i = 0; i < 300; ++i) ms.push_back(frame());
      std::sort(ms.begin(), ms.end());
      double med = ms[ms.size() / 2], p99 = ms[std::min(ms.size() - 1, ms.size() * 99 / 100)];
      size_t drawn = panel->chips[0].size() + panel->chips[1].size();
      std::printf("%s: %zu variables drawn (the rest culled), frame time median %.2f ms, p99 %.2f ms (%dx%d; target >= 60 fps: median < 16.7 ms)\n",
                  what, drawn, med, p99, w, h);
      return med;
    };
    double a = measure("100%");
    panel->zoom = 0.4f;
    double b = measure("zoomed out to 40%");
    code = a < 16.7 && b < 16.7 ? 0 : 1;
  }
  ImGui_ImplOpenGL3_Shutdown();
  ImGui::DestroyContext();
  return code;
}

// Dear ImGui 1.86 reads the keys' state once a frame: a key pressed and released between two frames (a
// quick chord, or a burst of events after the window slept) was never seen down, so Ctrl+N was lost and
// the letters typed next went to the annotation shortcuts. Once a key has been pressed since the last
// frame, every release (the key's own, and a modifier's: Ctrl's release must not overtake the N it
// modifies) and every event after it is held back, in order, until a frame has been drawn; the held events
// are then replayed by the same rule, so that each press is seen by one frame with the keys as they were.
struct KeyDeferral {
  bool pressed = false;                             // a key was pressed since the last frame
  std::vector<std::array<int, 4>> held;             // events held back, in order: key, scancode, action, mods
  void key(GLFWwindow* w, int key, int scancode, int action, int mods) {
    if (!held.empty() || (action == GLFW_RELEASE && pressed)) {
      held.push_back({key, scancode, action, mods});
      return;
    }
    if (action == GLFW_PRESS) pressed = true;
    ImGui_ImplGlfw_KeyCallback(w, key, scancode, action, mods);
  }
  bool frame_drawn(GLFWwindow* w) {  // after a frame: the held events reach ImGui; true when a frame must show them
    pressed = false;
    std::vector<std::array<int, 4>> now;
    now.swap(held);
    for (const auto& k : now) key(w, k[0], k[1], k[2], k[3]);
    return !now.empty();
  }
};

// What the window's callbacks reach (glfwSetWindowUserPointer).
struct WindowState {
  hdcg::app::Workbench* wb = nullptr;
  KeyDeferral keys;
};

}  // namespace

int main(int argc, char** argv) {
  std::string path;  // what it is given; else (the window) the last corpus; else the bundled corpus
  std::string shot, out, model, phrase, type;
  QueueStart queue;
  long bench_graph_nodes = 0;
  int max_frames = -1, sw = 1400, sh = 860;
  float font_scale = 0;
  bool idle_report = false, bench = false, bench_rank = false, size_given = false;
  for (int i = 1; i < argc; ++i) {
    std::string a = argv[i];
    auto next = [&]() -> std::string {
      if (i + 1 >= argc) {
        std::fprintf(stderr, "error: %s needs a value\n", a.c_str());
        std::exit(1);
      }
      return argv[++i];
    };
    if (a == "--help" || a == "-h") {
      usage();
      return 0;
    } else if (a == "--version") {
      std::printf("%s\ndata: %s\n", hdcg::version_line("hdcg-workbench").c_str(), hdcg::assets_dir().c_str());
      return 0;
    } else if (a == "--data-dir") {
      std::string d = next();
      std::error_code ec;
      if (!std::filesystem::is_directory(d, ec)) {
        std::fprintf(stderr, "error: --data-dir: '%s' is not a folder\n", d.c_str());
        return 1;
      }
      setenv("HDCG_DATA_DIR", d.c_str(), 1);  // corpus/formats.h assets_dir()
    } else if (a == "--frames") {
      max_frames = std::atoi(next().c_str());
    } else if (a == "--bench-training") {
      bench = true;
    } else if (a == "--bench-ranking") {
      bench_rank = true;
    } else if (a == "--bench-graph") {
      bench_graph_nodes = 5000;
    } else if (a == "--nodes") {
      bench_graph_nodes = std::atol(next().c_str());
      if (bench_graph_nodes < 10 || bench_graph_nodes > 2000000) {
        std::fprintf(stderr, "error: --nodes wants 10 to 2000000\n");
        return 1;
      }
    } else if (a == "--idle-report") {
      idle_report = true;
    } else if (a == "--font-scale") {
      font_scale = std::strtof(next().c_str(), nullptr);
      if (!(font_scale >= 0.6f && font_scale <= 3.0f)) {
        std::fprintf(stderr, "error: --font-scale wants a number from 0.6 to 3\n");
        return 1;
      }
    } else if (a == "--screenshot") {
      shot = next();
    } else if (a == "--model") {
      model = next();
    } else if (a == "--phrase") {
      phrase = next();
    } else if (a == "--type") {
      type = next();
    } else if (a == "--queue") {
      queue.file = next();
    } else if (a == "--queue-next") {
      queue.next = true;
    } else if (a == "--out") {
      out = next();
    } else if (a == "--size") {
      size_given = true;
      std::string s = next();
      if (std::sscanf(s.c_str(), "%dx%d", &sw, &sh) != 2 || sw < 64 || sh < 64 || sw > 8192 || sh > 8192) {
        std::fprintf(stderr, "error: --size wants WxH, e.g. 1400x860 (64-8192), not '%s'\n", s.c_str());
        return 1;  // a usage error (README "Exit codes")
      }
    } else if (!a.empty() && a[0] == '-') {
      std::fprintf(stderr, "error: unknown option '%s'\n", a.c_str());
      usage();
      return 1;
    } else {
      path = a;
    }
  }
  const std::string bundled = hdcg::assets_dir() + "/corpus/navigation";
  bool given = !path.empty();
  if (!given) path = bundled;  // screenshots and benchmarks: the bundled corpus, whatever the settings say
  if (bench) return bench_training(path, sw, sh);
  if (bench_rank) return bench_ranking(path, sw, sh, queue.file, model);
  if (bench_graph_nodes > 0) return bench_graph(path, sw, sh, bench_graph_nodes);
  if (!shot.empty()) {
    if (shot != "all" && !hdcg::viz::find_panel(shot)) {
      std::fprintf(stderr, "error: unknown panel '%s' (all, %s)\n", shot.c_str(), hdcg::viz::panel_ids().c_str());
      return 1;
    }
    if (out.empty()) {
      std::fprintf(stderr, "error: --screenshot needs --out FILE.png\n");
      return 1;
    }
    if (queue.next && queue.file.empty()) {
      std::fprintf(stderr, "error: --queue-next goes with --queue FILE\n");
      return 1;
    }
    return screenshot(shot, out, sw, sh, path, font_scale, model, phrase, type, queue);
  }
  if (!glfwInit()) {
    std::fprintf(stderr, "error: cannot open a window (no display?); --screenshot renders without one\n");
    return 2;
  }
  hdcg::app::Workbench* wb_ptr = nullptr;
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
  glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
  hdcg::app::Settings initial;
  initial.load();
  std::error_code ec;
  if (!given && !initial.last_corpus.empty() && std::filesystem::is_directory(initial.last_corpus, ec)) path = initial.last_corpus;
  // The window: --size when given, else the last session's size, made to fit the screen's work area (a
  // laptop's 1366x768 after a session on a large monitor; the first start's 1400x860 on a 1280x800 screen).
  int win_w = initial.width, win_h = initial.height;
  if (size_given) {
    win_w = sw, win_h = sh;
  } else if (GLFWmonitor* mon = glfwGetPrimaryMonitor()) {
    int mx = 0, my = 0, mw = 0, mh = 0;
    glfwGetMonitorWorkarea(mon, &mx, &my, &mw, &mh);
    if (mw > 0 && mh > 0) win_w = std::min(win_w, mw), win_h = std::min(win_h, mh - 32);  // 32: the title bar
  }
  GLFWwindow* win = glfwCreateWindow(std::max(win_w, 320), std::max(win_h, 240), "HDCG Workbench", nullptr, nullptr);
  if (!win) {
    std::fprintf(stderr, "error: cannot create a window\n");
    glfwTerminate();
    return 2;
  }
  glfwMakeContextCurrent(win);
  glfwSwapInterval(1);
  IMGUI_CHECKVERSION();
  ImGui::CreateContext();
  ImGui::GetIO().IniFilename = nullptr;
  ImGui::StyleColorsDark();
  // Set before the ImGui backend installs its callbacks, which chain to this one.
  WindowState state;
  glfwSetWindowUserPointer(win, &state);
  glfwSetWindowFocusCallback(win, [](GLFWwindow* w, int focused) {
    if (auto* st = static_cast<WindowState*>(glfwGetWindowUserPointer(w)); st && st->wb && !focused) st->wb->focus_lost();
  });
  ImGui_ImplGlfw_InitForOpenGL(win, true);
  // The keys go through the deferral (which calls the backend's callback); the backend's other callbacks stay.
  glfwSetKeyCallback(win, [](GLFWwindow* w, int key, int scancode, int action, int mods) {
    static_cast<WindowState*>(glfwGetWindowUserPointer(w))->keys.key(w, key, scancode, action, mods);
  });
  ImGui_ImplOpenGL3_Init("#version 330 core");
  {
    hdcg::app::Workbench wb(path, /*journal=*/true);
    wb_ptr = &wb;
    if (std::string err = start_with(wb, model, phrase, type, queue); !err.empty()) wb.session().status.error(err);
    if (font_scale > 0) wb.settings().font_scale = font_scale;
    state.wb = wb_ptr;
    glfwSetWindowCloseCallback(win, [](GLFWwindow* w) {
      auto* st = static_cast<WindowState*>(glfwGetWindowUserPointer(w));
      if (!st->wb->request_quit()) glfwSetWindowShouldClose(w, GLFW_FALSE);
    });

    float fonts_at = -1;
    std::string title = "HDCG Workbench";
    long frames = 0;
    // An idle window waits for events: after an event a few frames settle ImGui's state (hover, popups
    // opening next frame), then the loop sleeps in glfwWaitEvents. While a job runs it draws at about 30
    // frames a second for the progress bar.
    int settle = 3;
    for (int frame = 0; !wb.quit_now() && !glfwWindowShouldClose(win) && frame != max_frames; ++frame) {
      if (settle > 0) {
        glfwPollEvents();
        --settle;
      } else if (wb.animating()) {
        glfwWaitEventsTimeout(1.0 / 30);
        settle = 3;  // a popup asked for opens next frame and shows the frame after (auto-resize)
      } else if (double wait = wb.wake_in(); wait >= 0) {
        glfwWaitEventsTimeout(wait + 0.01);  // the crash journal is due: wake for it, then sleep again
        settle = 1;
      } else {
        glfwWaitEvents();  // nothing animates and no job runs: sleep until the user does something
        settle = 3;
      }
      if (fonts_at != wb.settings().font_scale) {
        fonts_at = wb.settings().font_scale;
        load_fonts(fonts_at);
        ImGui_ImplOpenGL3_DestroyFontsTexture();
        ImGui_ImplOpenGL3_CreateFontsTexture();
      }
      ImGui_ImplOpenGL3_NewFrame();
      ImGui_ImplGlfw_NewFrame();
      ImGui::NewFrame();
      wb.draw(ImGui::GetMainViewport()->WorkSize);
      ImGui::Render();
      if (std::string t = wb.window_title(); t != title) title = t, glfwSetWindowTitle(win, title.c_str());
      int w, h;
      glfwGetFramebufferSize(win, &w, &h);
      glViewport(0, 0, w, h);
      clear_to_window_bg();
      glClear(GL_COLOR_BUFFER_BIT);
      ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
      glfwSwapBuffers(win);
      ++frames;
      if (state.keys.frame_drawn(win)) settle = std::max(settle, 1);  // the held key events need a frame of their own
    }
    glfwGetWindowSize(win, &wb.settings().width, &wb.settings().height);
    wb.save_settings();
    state.wb = nullptr;
    if (idle_report) {
      std::clock_t c = std::clock();
      std::printf("frames drawn: %ld, CPU seconds: %.2f\n", frames, static_cast<double>(c) / CLOCKS_PER_SEC);
    }
  }
  ImGui_ImplOpenGL3_Shutdown();
  ImGui_ImplGlfw_Shutdown();
  ImGui::DestroyContext();
  glfwDestroyWindow(win);
  glfwTerminate();
  return 0;
}
