#include "viz/inference_panel.h"
#include "viz/layout.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "core/factor_graph.h"
#include "corpus/formats.h"
#include "corpus/graph_dot.h"

namespace hdcg::viz {

namespace {

const ImU32 kActive = IM_COL32(240, 150, 40, 255), kIdle = IM_COL32(80, 86, 96, 255), kPending = IM_COL32(60, 62, 66, 255);
const ImVec4 kGrey(0.55f, 0.55f, 0.58f, 1), kDiff(1.0f, 0.45f, 0.4f, 1);


const EngineRun& run_of(const Inspection& in, int side) { return side == 0 ? in.dcg : in.hdcg; }

// The item's name in the pass's space: rules in HDCG's rule pass, constituents otherwise.
std::string item_name(const Inspection& in, int pass, int item) {
  return pass == 1 ? in.grounder->space().rules()[item].str() : in.grounder->space()[item].str();
}

// The items of a pass's space: all constituents (pass 0), all rules (1), or Γ(P) of the k-th kept set (2+k).
std::vector<int> pass_items(const Inspection& in, const EngineRun& r, int pass) {
  std::vector<int> out;
  if (pass == 1) {
    for (int i = 0; i < in.grounder->space().rules().size(); ++i) out.push_back(i);
  } else if (pass >= 2 && r.result) {
    for (const auto& e : r.result->trace.events)
      if (const auto* rs = std::get_if<TraceRuleSet>(&e); rs && rs->kept && rs->pass == pass) return rs->space;
  } else {
    for (int i = 0; i < in.grounder->space().size(); ++i) out.push_back(i);
  }
  return out;
}

}  // namespace

size_t InferencePanel::shown_step(const Session& s, int side) const {
  auto in = s.inspection();
  if (!in) return 0;
  const EngineRun& r = run_of(*in, side);
  size_t n = by_factor ? r.factors.size() : r.steps.size();
  return step[side] == kEnd ? n : std::min(step[side], n);
}

void InferencePanel::set_by_factor(const Session& s, bool on) {
  auto in = s.inspection();
  size_t at[2] = {shown_step(s, 0), shown_step(s, 1)};
  bool end[2] = {step[0] == kEnd, step[1] == kEnd};
  by_factor = on;
  if (!in) return;
  for (int k = 0; k < 2; ++k) {
    const EngineRun& r = run_of(*in, k);
    if (end[k]) continue;
    if (on) {  // the factors evaluated before the phrase step's beam
      size_t ev = at[k] == 0 ? 0 : r.steps[at[k] - 1].event;
      step[k] = static_cast<size_t>(std::lower_bound(r.factors.begin(), r.factors.end(), ev) - r.factors.begin());
    } else {   // the phrase steps finished before that factor
      step[k] = at[k] == 0 ? 0 : r.steps_before(r.factors[at[k] - 1]);
    }
  }
}

int InferencePanel::chosen_entry(const Session& s, int side, int phrase, int pass) const {
  auto in = s.inspection();
  const EngineRun& r = run_of(*in, side);
  const TraceBeam* b = r.beam_after(phrase_steps(s, side), phrase, pass);
  if (!b || b->entries.empty()) return -1;
  // At the end of the pass that gave the answer, the entry the answer traced back through (not always the
  // phrase's best: a parent may extend a lower one); while stepping, the best kept so far.
  bool final_pass = side == 0 || (r.result->best_reduced >= 0 && pass == 2 + r.result->best_reduced);
  if (step[side] == kEnd && final_pass) {
    const auto& chosen = r.result->phrases[static_cast<size_t>(phrase)].chosen;
    for (size_t e = 0; e < b->entries.size(); ++e)
      if (b->entries[e].on == chosen) return static_cast<int>(e);
  }
  if (step[side] == kEnd && side == 1 && pass == 1) {  // the rule pass: the rules the phrase expressed
    std::vector<int> ids;
    for (const auto& rule : r.result->phrases[static_cast<size_t>(phrase)].rules) ids.push_back(in->grounder->space().rules().find(rule));
    std::sort(ids.begin(), ids.end());
    for (size_t e = 0; e < b->entries.size(); ++e)
      if (b->entries[e].on == ids) return static_cast<int>(e);
  }
  return 0;
}

long long InferencePanel::evaluations_done(const Session& s, int side) const {
  auto in = s.inspection();
  if (!in || !run_of(*in, side).result) return 0;
  const EngineRun& r = run_of(*in, side);
  const size_t shown = shown_step(s, side), k = phrase_steps(s, side);
  // The finished phrase steps' own counts (exact when the trace left factors out), then, stepping by factor
  // through a phrase that has not finished, its factors recorded so far.
  long long evals = 0;
  for (size_t i = 0; i < k && i < r.steps.size(); ++i) evals += std::get<TraceBeam>(r.result->trace.events[r.steps[i].event]).factor_evaluations;
  if (by_factor && shown > 0 && k < r.steps.size()) {
    const size_t from = k == 0 ? 0 : r.steps[k - 1].event;
    evals += static_cast<long long>(shown) - (std::lower_bound(r.factors.begin(), r.factors.end(), from) - r.factors.begin());
  }
  return evals;
}

size_t InferencePanel::phrase_steps(const Session& s, int side) const {
  auto in = s.inspection();
  if (!in) return 0;
  const EngineRun& r = run_of(*in, side);
  size_t k = shown_step(s, side);
  if (!by_factor) return k;
  // Past the last factor every phrase is done, unless the trace left the later factors out: then the last
  // recorded one is not the end (only kEnd is).
  if (k >= r.factors.size() && (step[side] == kEnd || !r.result->trace.factors_truncated)) return r.steps.size();
  return k == 0 ? 0 : r.steps_before(r.factors[std::min(k, r.factors.size()) - 1]);
}

int InferencePanel::shown_pass(const Session& s, int side) const {
  auto in = s.inspection();
  if (!in || side == 0) return 0;
  if (hdcg_pass >= 1) return hdcg_pass;
  // While stepping, the pass the current step is in (the rule pass first, then each Γ(P)); at the end the winning one.
  if (step[1] != kEnd && in->hdcg.result) {
    size_t k = phrase_steps(s, 1);
    return k == 0 ? 1 : in->hdcg.pass_of_step(k);
  }
  return in->hdcg.result && in->hdcg.result->best_reduced >= 0 ? 2 + in->hdcg.result->best_reduced : 1;
}

void InferencePanel::step_by(const Session& s, int side, long delta) {
  for (int k = 0; k < 2; ++k) {
    if (!lockstep && k != side) continue;
    auto in = s.inspection();
    long n = in ? static_cast<long>(by_factor ? run_of(*in, k).factors.size() : run_of(*in, k).steps.size()) : 0;
    // Stepping by factor through a trace that left the later factors out, the last one kept is a step of its
    // own and the end (every phrase done) one more.
    const EngineRun* r = in ? &run_of(*in, k) : nullptr;
    if (by_factor && r && r->result && r->result->trace.factors_truncated) ++n;
    long now = step[k] == kEnd ? n : static_cast<long>(shown_step(s, k));
    step[k] = static_cast<size_t>(std::clamp(now + delta, 0L, n));
    if (step[k] == static_cast<size_t>(n)) step[k] = kEnd;
  }
}

std::vector<std::pair<double, std::vector<std::string>>> InferencePanel::beam_rows(const Session& s, int side) const {
  std::vector<std::pair<double, std::vector<std::string>>> out;
  auto in = s.inspection();
  if (!in) return out;
  int j = in->index_of(s.selection.phrase_selected ? s.selection.phrase : PhrasePath{});
  int pass = shown_pass(s, side);
  const TraceBeam* b = j < 0 ? nullptr : run_of(*in, side).beam_after(phrase_steps(s, side), j, pass);
  if (!b) return out;
  for (const auto& e : b->entries) {
    std::vector<std::string> on;
    for (int id : e.on) on.push_back(item_name(*in, pass, id));
    out.push_back({e.log_prob, std::move(on)});
  }
  return out;
}

void InferencePanel::draw(Session& s, PanelHost&) {
  if (!s.doc.has_tree()) {
    ImGui::TextDisabled("No tree to inspect: open an example, or type an instruction in the Parse tree panel.");
    return;
  }
  if (!s.model()) {
    ImGui::PushTextWrapPos(0);
    ImGui::TextDisabled("No model: train one (Training tab) or open a model file; DCG and HDCG then run here side by side.");
    ImGui::PopTextWrapPos();
    return;
  }
  // Run when the tree's structure, the model or the document changed.
  std::string key = to_ptb(s.doc.tree()) + "|" + std::to_string(s.model_generation()) + "|" + std::to_string(s.doc.opened());
  if (checked_revision_ != s.doc.revision()) {  // a world edit (a region moved, deleted, retyped) changes the answer too
    checked_revision_ = s.doc.revision();
    if (!(s.doc.world() == ran_world_)) ran_for_.clear();
  }
  if (auto_run && key != ran_for_ && !s.task_running("inspecting")) {
    ran_for_ = key;
    ran_world_ = s.doc.world();
    step[0] = step[1] = kEnd;
    hdcg_pass = -1;
    s.inspect();
  }
  toolbar(s);
  if (dot_dialog.draw()) export_dot(s, dot_side, dot_dialog.chosen());
  auto in = s.inspection();
  if (!in) {
    ImGui::TextDisabled(s.task_running("inspecting") ? "running DCG and HDCG..." : "press Run");
    return;
  }
  // Playing: one step every 1/speed seconds, until both ends.
  if (playing) {
    double now = ImGui::GetTime();
    if (now - last_tick_ >= 1.0 / std::max(0.5f, speed)) {
      last_tick_ = now;
      step_by(s, 1, 1);
      if (!lockstep) step_by(s, 0, 1);
      if (step[0] == kEnd && step[1] == kEnd) playing = false;
    }
  }
  ImVec2 avail = ImGui::GetContentRegionAvail();
  float bottom = std::clamp(avail.y * 0.34f, 90.0f, 260.0f);
  float half = (avail.x - ImGui::GetStyle().ItemSpacing.x) / 2;
  ImVec2 gsize(half, std::max(120.0f, avail.y - bottom));
  graph(s, 0, gsize);
  ImGui::SameLine();
  graph(s, 1, gsize);
  if (ImGui::BeginChild("inspector bottom", ImVec2(0, 0))) {
    if (ImGui::BeginTable("bottom", 2, ImGuiTableFlags_Resizable | ImGuiTableFlags_BordersInnerV)) {
      ImGui::TableNextColumn();
      beam_table(s);
      ImGui::TableNextColumn();
      rule_sets(s);
      ImGui::EndTable();
    }
  }
  ImGui::EndChild();
  if (ImGui::IsWindowFocused(ImGuiFocusedFlags_ChildWindows) && !ImGui::GetIO().WantTextInput) {
    if (ImGui::IsKeyPressed('.', true)) step_by(s, 1, 1);
    if (ImGui::IsKeyPressed(',', true)) step_by(s, 1, -1);
    if (pressed(ImGuiKey_Home)) step_by(s, 1, -1000000000L);
    if (pressed(ImGuiKey_End)) step_by(s, 1, 1000000000L);
    if (ImGui::IsKeyPressed('P', false)) playing = !playing, last_tick_ = ImGui::GetTime();
  }
}

void InferencePanel::toolbar(Session& s) {
  // The next item beside the last one when it fits, else on a new line (narrow windows keep every control).
  auto sl = [](const char* next) {
    float w = ImGui::CalcTextSize(next).x + ImGui::GetStyle().FramePadding.x * 2 + ImGui::GetFrameHeight() + ImGui::GetStyle().ItemSpacing.x;
    if (ImGui::GetItemRectMax().x + w < ImGui::GetWindowPos().x + ImGui::GetWindowContentRegionMax().x) ImGui::SameLine();
  };
  if (ImGui::SmallButton("Run")) ran_for_.clear(), ran_world_ = s.doc.world(), s.inspect();
  sl("auto");
  ImGui::Checkbox("auto", &auto_run);
  sl("only active");
  ImGui::Checkbox("only active", &only_active);
  sl("lockstep");
  ImGui::Checkbox("lockstep", &lockstep);
  sl("by factor");
  bool bf = by_factor;
  if (ImGui::Checkbox("by factor", &bf)) set_by_factor(s, bf);
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("step factor by factor (every evaluation), else phrase by phrase");
  auto in = s.inspection();
  if (!in) return;
  sl("|<");
  if (ImGui::SmallButton("|<")) step_by(s, 1, -1000000000L), step_by(s, 0, lockstep ? 0 : -1000000000L);
  sl("<");
  if (ImGui::SmallButton("<")) step_by(s, 1, -1);
  sl("pause");
  if (ImGui::SmallButton(playing ? "pause" : "play")) playing = !playing, last_tick_ = ImGui::GetTime();
  sl(">");
  if (ImGui::SmallButton(">")) step_by(s, 1, 1);
  sl(">|");
  if (ImGui::SmallButton(">|")) step_by(s, 1, 1000000000L), step_by(s, 0, lockstep ? 0 : 1000000000L);
  sl("xxxxxxxxxxxxxx");
  ImGui::SetNextItemWidth(ImGui::GetFontSize() * 6);
  ImGui::SliderFloat("##speed", &speed, 0.5f, 30, "%.1f steps/s", ImGuiSliderFlags_AlwaysClamp);
  sl("xxxxxxxxxx");
  char z[32];
  std::snprintf(z, sizeof z, "%d%%##zoom", static_cast<int>(std::lround(zoom * 100)));
  if (ImGui::SmallButton(z)) zoom = 1;
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("the graphs' zoom (Ctrl+wheel over a graph); click: 100%%");
  if (!lockstep) {
    sl("keys step HDCG");
    ImGui::TextDisabled("keys step HDCG");
  }
  sl("Export DOT...");
  if (ImGui::SmallButton("Export DOT...")) ImGui::OpenPopup("export_dot_menu");
  export_button[0] = ImGui::GetItemRectMin(), export_button[1] = ImGui::GetItemRectMax();
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("a graph as Graphviz DOT, to a file you choose (beside the example by default)");
  export_item[0][0] = export_item[0][1] = export_item[1][0] = export_item[1][1] = ImVec2(0, 0);
  if (ImGui::BeginPopup("export_dot_menu")) {
    for (int side = 0; side < 2; ++side) {
      bool ran = run_of(*in, side).result.has_value();
      if (ImGui::MenuItem(side == 0 ? "DCG graph..." : "HDCG graph...", nullptr, false, ran)) open_dot_dialog(s, side);
      export_item[side][0] = ImGui::GetItemRectMin(), export_item[side][1] = ImGui::GetItemRectMax();
    }
    ImGui::EndPopup();
  }
  auto diffs = in->differences();
  if (!diffs.empty()) {
    sl("DCG and HDCG differ on zu phrases");
    ImGui::TextColored(kDiff, "DCG and HDCG differ on %zu phrase%s", diffs.size(), diffs.size() == 1 ? "" : "s");
  } else if (in->hdcg.result) {
    sl("DCG and HDCG agree");
    ImGui::TextDisabled("DCG and HDCG agree");
  }
}

void InferencePanel::graph(Session& s, int side, ImVec2 size) {
  auto in = s.inspection();
  const EngineRun& r = run_of(*in, side);
  rows[side].clear();
  chips[side].clear();
  ImGui::BeginChild(side == 0 ? "dcg graph" : "hdcg graph", size, true, ImGuiWindowFlags_HorizontalScrollbar);
  // Ctrl+wheel zooms both graphs (text and boxes scale together).
  if (ImGui::IsWindowHovered() && ImGui::GetIO().KeyCtrl && ImGui::GetIO().MouseWheel != 0)
    zoom = std::clamp(zoom * (ImGui::GetIO().MouseWheel > 0 ? 1.15f : 1 / 1.15f), 0.4f, 3.0f);
  ImGui::SetWindowFontScale(zoom);
  const ImVec2 clip_min = ImGui::GetWindowPos(), clip_max(clip_min.x + ImGui::GetWindowSize().x, clip_min.y + ImGui::GetWindowSize().y);
  const int pass = shown_pass(s, side);
  const size_t shown = shown_step(s, side), k = phrase_steps(s, side);
  const size_t total = by_factor ? r.factors.size() : r.steps.size();
  // Header: the engine, its step and counters as they grow.
  long long evals = 0;
  const TraceFactor* current = nullptr;  // stepping by factor: the one evaluated at this step
  if (r.result && shown > 0) {
    evals = evaluations_done(s, side);
    if (by_factor && (shown < total || (step[side] != kEnd && r.result->trace.factors_truncated)))
      current = &std::get<TraceFactor>(r.result->trace.events[r.factors[shown - 1]]);
  }
  ImGui::Text("%s", side == 0 ? "DCG" : "HDCG");
  ImGui::SameLine();
  if (!r.result) {
    ImGui::PushTextWrapPos(0);
    ImGui::TextColored(kDiff, "did not run: %s", r.error.c_str());
    ImGui::PopTextWrapPos();
    ImGui::EndChild();
    return;
  }
  std::string pass_name = pass == 0 ? "Γ(Υ)" : pass == 1 ? "rule pass" : "Γ(P) pass";
  double ms = r.untraced_cpu_seconds * 1e3, share = r.result->factor_evaluations ? static_cast<double>(evals) / static_cast<double>(r.result->factor_evaluations) : 1;
  // Wrapped at the visible edge: the graph below scrolls sideways, and wrap position 0 would be its width.
  const ImGuiStyle& st = ImGui::GetStyle();
  ImGui::PushTextWrapPos(ImGui::GetScrollX() + ImGui::GetWindowWidth() - st.WindowPadding.x - (ImGui::GetScrollMaxY() > 0 ? st.ScrollbarSize : 0));
  ImGui::TextDisabled("%s, %s %zu/%zu, %lld of %lld factor evaluations, CPU ≈ %.2f of %.2f ms (without the trace)", pass_name.c_str(), by_factor ? "factor" : "step",
                      shown, total, evals, r.result->factor_evaluations, ms * share, ms);
  // An incomplete trace says what it left out (a large world: the factors past the inspector's limit).
  // Short, the whole message on hover: in a narrow pane it would push the graph down.
  if (const std::string why = r.result->trace.message(); !why.empty()) {
    const Trace& t = r.result->trace;
    if (t.truncated) ImGui::TextColored(ImVec4(0.95f, 0.75f, 0.3f, 1), "note: the trace stopped at %zu events (hover)", t.size());
    else ImGui::TextColored(ImVec4(0.95f, 0.75f, 0.3f, 1), "note: the first %zu factors traced, every step (hover)", t.factors);
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", why.c_str());
  }
  ImGui::PopTextWrapPos();
  if (current)
    ImGui::TextColored(ImVec4(0.9f, 0.9f, 1, 1), "evaluating %s for %s \"%s\": p(φ = true) = %.3f (pass %d)", item_name(*in, current->pass, current->item).c_str(),
                       r.result->phrases[static_cast<size_t>(current->phrase)].label.c_str(), r.result->phrases[static_cast<size_t>(current->phrase)].text.c_str(),
                       current->p_true, current->pass);
  std::vector<int> items = pass_items(*in, r, pass);
  ImDrawList* dl = ImGui::GetWindowDrawList();
  const float fs = ImGui::GetFontSize(), indent = fs * 1.2f, row_h = ImGui::GetTextLineHeightWithSpacing() + 6;
  const int selected = in->index_of(s.selection.phrase_selected ? s.selection.phrase : PhrasePath{});
  auto diffs = in->differences();
  // Rows in reading order (pre-order): the post-order indices of the paths sorted.
  std::vector<int> order(in->paths.size());
  for (size_t j = 0; j < order.size(); ++j) order[j] = static_cast<int>(j);
  std::sort(order.begin(), order.end(), [&](int a, int b) { return in->paths[static_cast<size_t>(a)] < in->paths[static_cast<size_t>(b)]; });
  std::vector<ImVec2> anchor(in->paths.size());
  ImVec2 origin = ImGui::GetCursorScreenPos();
  float width = 0;
  for (size_t row = 0; row < order.size(); ++row) {
    const int j = order[row];
    const PhrasePath& path = in->paths[static_cast<size_t>(j)];
    const PhraseResult& pr = r.result->phrases[static_cast<size_t>(j)];
    const TraceBeam* b = r.beam_after(k, j, pass);  // k: the phrase steps done
    ImVec2 a(origin.x + static_cast<float>(path.size()) * indent, origin.y + static_cast<float>(row) * row_h);
    std::string label = pr.label + "  " + pr.text;
    if (label.size() > 40) label = label.substr(0, 37) + "...";
    ImVec2 ts = ImGui::CalcTextSize(label.c_str());
    ImVec2 z(a.x + ts.x + 10, a.y + row_h - 4);
    anchor[static_cast<size_t>(j)] = ImVec2(a.x + 4, z.y);
    if (z.y < clip_min.y || a.y > clip_max.y) continue;  // culled: off screen
    bool diff = std::find(diffs.begin(), diffs.end(), j) != diffs.end();
    bool running = current && current->phrase == j;
    dl->AddRectFilled(a, z, b ? IM_COL32(46, 70, 110, 255) : running ? IM_COL32(70, 70, 40, 255) : kPending, 4);
    if (j == selected) dl->AddRect(ImVec2(a.x - 2, a.y - 2), ImVec2(z.x + 2, z.y + 2), IM_COL32(255, 200, 60, 255), 5, 0, 2);
    if (diff) dl->AddRect(a, z, IM_COL32(255, 110, 100, 255), 4, 0, 1.5f);
    dl->AddText(ImVec2(a.x + 5, a.y + 2), b ? IM_COL32(240, 240, 240, 255) : IM_COL32(150, 150, 150, 255), label.c_str());
    rows[side].push_back({j, a, z});
    // Its variables: the best kept assignment's (φ = true), or every item of the pass as a small square.
    int ce = chosen_entry(s, side, j, pass);
    std::vector<int> on = ce >= 0 ? b->entries[static_cast<size_t>(ce)].on : std::vector<int>{};
    float x = z.x + 10;
    const float cy = a.y + 2;
    if (only_active) {
      if (!on.empty()) dl->AddLine(ImVec2(z.x, (a.y + z.y) / 2), ImVec2(x, (a.y + z.y) / 2), IM_COL32(120, 110, 90, 255));  // to the first chip only
      for (int id : on) {
        std::string n = item_name(*in, pass, id);
        ImVec2 cs = ImGui::CalcTextSize(n.c_str());
        ImVec2 ca(x, cy), cz(x + cs.x + 8, cy + row_h - 8);
        dl->AddRectFilled(ca, cz, kActive, 3);
        dl->AddText(ImVec2(x + 4, cy), IM_COL32(20, 20, 20, 255), n.c_str());
        chips[side].push_back({j, id, true, ca, cz});
        x = cz.x + 6;
      }
      if (b && on.empty()) dl->AddText(ImVec2(x, cy), IM_COL32(130, 130, 130, 255), "(nothing)");
    } else if (zoom < 0.5f) {
      // Far out: a phrase's variables collapse into a count (level of detail).
      char n[64];
      std::snprintf(n, sizeof n, "%zu φ, %zu on", items.size(), on.size());
      dl->AddText(ImVec2(x, cy), on.empty() ? IM_COL32(150, 150, 150, 255) : kActive, n);
      x += ImGui::CalcTextSize(n).x;
    } else {
      const float sq = std::max(5.0f, fs * 0.45f);
      for (int id : items) {
        if (x > clip_max.x) break;  // culled: the rest of the row is off screen
        bool act = std::binary_search(on.begin(), on.end(), id);
        ImVec2 ca(x, cy + 3), cz(x + sq, cy + 3 + sq);
        dl->AddRectFilled(ca, cz, act ? kActive : b ? kIdle : kPending);
        if (running && current->item == id) dl->AddRect(ImVec2(ca.x - 1, ca.y - 1), ImVec2(cz.x + 1, cz.y + 1), IM_COL32(255, 255, 255, 255));
        chips[side].push_back({j, id, act, ca, cz});
        x += sq + 2;
      }
      x = std::max(x, z.x + 10 + static_cast<float>(items.size()) * (sq + 2));  // the row's full width, for the scrollbar
    }
    width = std::max(width, x - origin.x);
  }
  // Edges: each phrase to its parent.
  for (size_t j = 0; j < in->paths.size(); ++j)
    if (!in->paths[j].empty()) {
      int parent = in->index_of(PhrasePath(in->paths[j].begin(), in->paths[j].end() - 1));
      if (parent < 0) continue;
      ImVec2 pa = anchor[static_cast<size_t>(parent)], ca = rows[side].empty() ? ImVec2() : anchor[j];
      dl->AddLine(pa, ImVec2(pa.x, ca.y - row_h / 2 + 2), IM_COL32(110, 115, 125, 255));
      dl->AddLine(ImVec2(pa.x, ca.y - row_h / 2 + 2), ImVec2(ca.x - 4, ca.y - row_h / 2 + 2), IM_COL32(110, 115, 125, 255));
    }
  ImGui::Dummy(ImVec2(width + 20, static_cast<float>(order.size()) * row_h + 4));
  ImGui::SetWindowFontScale(1);
  // Hover and click.
  if (ImGui::IsWindowHovered()) {
    ImVec2 m = ImGui::GetIO().MousePos;
    auto in_rect = [&](ImVec2 a, ImVec2 z) { return m.x >= a.x && m.x <= z.x && m.y >= a.y && m.y <= z.y; };
    for (const auto& c : chips[side])
      if (in_rect(c.a, c.b)) {
        tooltip(s, side, c.phrase, c.item);
        break;
      }
    for (const auto& rw : rows[side])
      if (in_rect(rw.a, rw.b)) {
        ImGui::SetTooltip("%s \"%s\"\nclick: select it everywhere", r.result->phrases[static_cast<size_t>(rw.phrase)].label.c_str(),
                          r.result->phrases[static_cast<size_t>(rw.phrase)].text.c_str());
        if (ImGui::IsMouseClicked(0)) s.selection.select_phrase(in->paths[static_cast<size_t>(rw.phrase)]);
      }
  }
  ImGui::EndChild();
}

void InferencePanel::tooltip(const Session& s, int side, int phrase, int item) {
  auto in = s.inspection();
  const EngineRun& r = run_of(*in, side);
  int pass = shown_pass(s, side);
  const TraceBeam* b = r.beam_after(phrase_steps(s, side), phrase, pass);
  // The factor in the context of the phrase's best kept assignment: its children's entries.
  std::vector<std::vector<int>> child_sets;
  int ce = chosen_entry(s, side, phrase, pass);
  bool ok = ce >= 0;
  const auto& kids = in->children[static_cast<size_t>(phrase)];
  for (size_t c = 0; ok && c < kids.size(); ++c) {
    const TraceBeam* cb = r.beam_after(phrase_steps(s, side), kids[c], pass);
    const auto& entry = b->entries[static_cast<size_t>(ce)];
    int e = entry.child.size() > c ? entry.child[c] : -1;
    if (!cb || e < 0 || static_cast<size_t>(e) >= cb->entries.size()) ok = false;
    else child_sets.push_back(cb->entries[static_cast<size_t>(e)].on);
  }
  ImGui::BeginTooltip();
  ImGui::Text("%s", item_name(*in, pass, item).c_str());
  // Stepping by factor through a phrase that has not finished: the p of its factors evaluated so far.
  const TraceFactor* seen = nullptr;
  if (!ok && by_factor && r.result && shown_step(s, side) > 0)
    for (size_t f = 0; f < shown_step(s, side) && f < r.factors.size(); ++f) {
      const auto& tf = std::get<TraceFactor>(r.result->trace.events[r.factors[f]]);
      if (tf.phrase == phrase && tf.item == item && tf.pass == pass) seen = &tf;
    }
  if (seen) {
    ImGui::Text("p(φ = true) = %.3f in the context being evaluated", seen->p_true);
  } else if (!ok) {
    ImGui::TextDisabled("not evaluated yet at this step");
  } else {
    try {
      Grounder::Explanation x = in->grounder->explain(in->tree, phrase, child_sets, item, pass == 1, ws_);
      ImGui::Text("p(φ = true) = %.3f   (logit %.2f)", x.p_true, x.logit);
      ImGui::TextDisabled("top contributions (language × grounding feature):");
      for (size_t t = 0; t < x.terms.size() && t < 8; ++t)
        ImGui::TextColored(x.terms[t].weight >= 0 ? ImVec4(0.5f, 0.85f, 0.5f, 1) : kDiff, "%+.3f  %s × %s", x.terms[t].weight,
                           x.terms[t].language.c_str(), x.terms[t].grounding.c_str());
      if (x.terms.size() > 8) ImGui::TextDisabled("... %zu more", x.terms.size() - 8);
    } catch (const std::exception& e) {
      ImGui::TextColored(kDiff, "%s", e.what());
    }
  }
  ImGui::EndTooltip();
}

void InferencePanel::open_dot_dialog(const Session& s, int side) {
  namespace fs = std::filesystem;
  // Beside the example; a new one is named from its instruction, in the corpus folder (never after the shared world).
  std::string base = !s.doc.path().empty() ? s.doc.path() : s.proposed_example_path();
  int pass = shown_pass(s, side);
  std::string name = fs::path(base).stem().string() + (side == 0 ? ".dcg.dot" : pass == 1 ? ".hdcg-rules.dot" : ".hdcg.dot");
  dot_side = side;
  dot_dialog.open(FileDialog::Mode::Save, side == 0 ? "Export the DCG graph (DOT)" : "Export the HDCG graph (DOT)",
                  fs::path(base).parent_path().string(), {".dot", ".gv"}, false, name);
}

void InferencePanel::export_dot(Session& s, int side, const std::string& to) {
  auto in = s.inspection();
  if (!in || side < 0) return;
  const EngineRun& r = run_of(*in, side);
  if (!r.result) {
    s.status.error("export: the " + std::string(side == 0 ? "DCG" : "HDCG") + " run is gone (the tree changed): export it again");
    return;
  }
  try {
    int pass = shown_pass(s, side);
    FactorGraph fg = factor_graph(in->tree, *in->grounder, *r.result, pass == 1 ? GraphKind::Rules : GraphKind::Symbols, only_active);
    write_file_atomic(to, factor_graph_to_dot(fg, std::string(side == 0 ? "DCG" : "HDCG") + ": \"" + in->tree.text() + "\""));
    s.status.info("wrote " + to);
  } catch (const std::exception& e) {
    s.status.error(std::string("export: ") + e.what());
  }
}

void InferencePanel::beam_table(Session& s) {
  auto in = s.inspection();
  // Where the two engines disagree: click one to select it.
  auto diffs = in->differences();
  if (!diffs.empty()) {
    ImGui::TextColored(kDiff, "DCG and HDCG differ on:");
    for (int d : diffs) {
      const PhraseResult& p = in->dcg.result->phrases[static_cast<size_t>(d)];
      ImGui::PushID(d);
      if (ImGui::Selectable(("  " + p.label + " \"" + p.text + "\"").c_str())) s.selection.select_phrase(in->paths[static_cast<size_t>(d)]);
      ImGui::PopID();
    }
  }
  int j = in->index_of(s.selection.phrase_selected ? s.selection.phrase : PhrasePath{});
  if (j < 0) return;
  ImGui::Text("Beam of %s \"%s\"", in->dcg.result ? in->dcg.result->phrases[static_cast<size_t>(j)].label.c_str() : "",
              in->dcg.result ? in->dcg.result->phrases[static_cast<size_t>(j)].text.c_str() : "");
  for (int side = 0; side < 2; ++side) {
    auto rows_now = beam_rows(s, side);
    const TraceBeam* b = run_of(*in, side).beam_after(phrase_steps(s, side), j, shown_pass(s, side));
    ImGui::TextDisabled("%s (%s %zu):", side == 0 ? "DCG" : "HDCG", by_factor ? "factor" : "step", shown_step(s, side));
    if (!run_of(*in, side).result) ImGui::TextDisabled("  did not run");
    else if (rows_now.empty()) ImGui::TextDisabled("  not run yet");
    for (size_t e = 0; e < rows_now.size(); ++e) {
      std::string on, kids;
      for (const auto& n : rows_now[e].second) on += (on.empty() ? "" : ", ") + n;
      if (b && e < b->entries.size())
        for (int c : b->entries[e].child) kids += (kids.empty() ? "" : ",") + std::to_string(c + 1);
      ImGui::PushTextWrapPos(0);
      ImGui::Text("  %zu. log p %.2f  %s%s", e + 1, rows_now[e].first, on.empty() ? "(nothing)" : on.c_str(),
                  kids.empty() ? "" : ("   <- children's entries " + kids).c_str());
      ImGui::PopTextWrapPos();
    }
  }
}

void InferencePanel::rule_sets(Session& s) {
  auto in = s.inspection();
  if (!in->hdcg.result) {
    ImGui::TextDisabled("HDCG: %s", in->hdcg.error.c_str());
    return;
  }
  const InferenceResult& r = *in->hdcg.result;
  ImGui::Text("HDCG rule sets P (|Γ(Υ)| = %d)", r.space_size);
  ImGui::SameLine();
  if (ImGui::SmallButton(hdcg_pass == 1 ? "showing the rule pass" : "show the rule pass")) hdcg_pass = hdcg_pass == 1 ? -1 : 1;
  ImGui::TextDisabled("threshold: sets under %.3g × the best one's p(P) are skipped", s.inspect_options.rule_threshold);
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip("p(P) here is among every set the rule pass's root beam expressed; HDCG scores solutions with p(P)\n"
                      "renormalised over the kept sets (hdcg infer --json: reduced_spaces.p_rules)");
  for (const auto& e : r.trace.events) {
    const auto* rs = std::get_if<TraceRuleSet>(&e);
    if (!rs) continue;
    std::string rules;
    for (int id : rs->rules) rules += (rules.empty() ? "" : ", ") + in->grounder->space().rules()[id].str();
    char line[96];
    if (rs->kept) std::snprintf(line, sizeof line, "p(P) %.3f  %d -> %zu  ", std::exp(rs->log_p), r.space_size, rs->space.size());
    else std::snprintf(line, sizeof line, "p(P) %.3f  skipped  ", std::exp(rs->log_p));
    ImGui::PushID(&e);
    if (!rs->kept) ImGui::PushStyleColor(ImGuiCol_Text, kGrey);
    bool shown = rs->kept && shown_pass(s, 1) == rs->pass;
    if (ImGui::Selectable((std::string(line) + "{" + rules + "}").c_str(), shown) && rs->kept) hdcg_pass = rs->pass;
    if (!rs->kept) ImGui::PopStyleColor();
    ImGui::PopID();
  }
  // The final ranking (Eq. 4): identical solutions found under several P are summed.
  ImGui::Separator();
  ImGui::Text("Solutions, marginalised over P");
  // Solutions differing only below the root have the same Γ*: one row each Γ*, p summed, the count said;
  // the answer's row marked (the first unless an empty root was passed over, core/engine.h).
  solution_rows.clear();
  for (const auto& so : r.solutions) {
    auto it = std::find_if(solution_rows.begin(), solution_rows.end(), [&](const SolutionRow& m) { return m.root == so.root; });
    if (it == solution_rows.end()) {
      const bool answer = !r.phrases.empty() && so.root == r.phrases.back().chosen;
      solution_rows.push_back({so.root, 0, 0, answer, r.empty_root_passed_over && so.root.empty()});
      it = solution_rows.end() - 1;
    }
    it->p += std::exp(so.log_prob), ++it->solutions;
  }
  for (size_t k = 0; k < solution_rows.size() && k < 8; ++k) {
    const SolutionRow& row = solution_rows[k];
    std::string root;
    for (int id : row.root) root += (root.empty() ? "" : ", ") + in->grounder->space()[id].str();
    std::string note = row.solutions > 1 ? "  (" + std::to_string(row.solutions) + " solutions differing below the root)" : "";
    if (row.answer) note += "  <- the answer";
    if (row.passed_over) note += "  (passed over: no training root of the model grounds to nothing)";
    ImGui::PushTextWrapPos(0);
    ImGui::Text("%zu. p %.3f  Γ* = {%s}%s", k + 1, row.p, root.c_str(), note.c_str());
    ImGui::PopTextWrapPos();
  }
}

}  // namespace hdcg::viz
