#include "viz/evaluation_panel.h"

#include <algorithm>
#include <cctype>
#include <string>

namespace hdcg::viz {

static std::string join(const std::vector<std::string>& v) {
  std::string out;
  for (const auto& x : v) out += (out.empty() ? "" : " ") + x;
  return out.empty() ? "(nothing)" : out;
}

void EvaluationPanel::start(Session& s) {
  EvaluationRequest req;
  req.engines.clear();
  if (dcg) req.engines.push_back(Engine::DCG);
  if (hdcg) req.engines.push_back(Engine::HDCG);
  req.held_out_only = held_out && folds < 2;
  req.selection = s.training_selection;
  req.folds = folds;
  req.train = s.train_options;  // cross-validation trains with the Training tab's options
  req.engine.beam = beam;
  auto slot = std::make_shared<std::shared_ptr<const EvaluationOutcome>>();
  if (start_evaluation(s, req, [slot](Session&, std::shared_ptr<const EvaluationOutcome> r) { *slot = r; }).empty()) slot_ = slot;
}

void EvaluationPanel::draw(Session& s, PanelHost& host) {
  if (slot_ && *slot_) result = *slot_, slot_.reset();
  bool running = s.task_running("evaluation");
  // First row: the action and the engines; second: the numbers (no step buttons, so they fit narrow panels).
  std::string why_not = running ? "" : !dcg && !hdcg ? "tick DCG, HDCG or both" : folds == 1 ? "folds: 0 (the model) or 2 and more" : "";
  ImGui::BeginDisabled(running || !why_not.empty());
  if (ImGui::Button(folds >= 2 ? "Cross-validate" : "Evaluate")) start(s);
  ImGui::EndDisabled();
  run_min = ImGui::GetItemRectMin(), run_max = ImGui::GetItemRectMax();
  if (!why_not.empty() && ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled)) ImGui::SetTooltip("%s", why_not.c_str());
  if (running) {
    ImGui::SameLine();
    if (ImGui::Button("Cancel")) s.cancel_task("evaluation");
  }
  ImGui::SameLine();
  ImGui::Checkbox("DCG", &dcg);
  ImGui::SameLine();
  ImGui::Checkbox("HDCG", &hdcg);
  const float num_w = ImGui::GetFontSize() * 3;
  ImGui::SetNextItemWidth(num_w);
  if (ImGui::InputInt("beam", &beam, 0)) beam = std::clamp(beam, 1, 64);
  ImGui::SameLine();
  ImGui::BeginDisabled(folds >= 2 || s.training_selection.exclude_every <= 0);
  std::string ho = "held-out part" + (s.training_selection.exclude_every > 0 ? " (every " + std::to_string(s.training_selection.exclude_every) + "th)" : "");
  ImGui::Checkbox(ho.c_str(), &held_out);
  ImGui::EndDisabled();
  if (ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled))
    ImGui::SetTooltip("%s", folds >= 2 ? "cross-validation tests every example once, in its fold"
                                      : "only the examples Training holds out (set \"hold out every\" in the Training tab)");
  ImGui::SameLine();
  ImGui::SetNextItemWidth(num_w);
  if (ImGui::InputInt("folds", &folds, 0)) folds = std::clamp(folds, 0, 100);
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("0: evaluate the session's model; K >= 2: K-fold cross-validation, training each fold with the Training tab's options");
  if (!why_not.empty()) {
    ImGui::SameLine();
    ImGui::TextColored(ImVec4(0.95f, 0.8f, 0.4f, 1), "(%s)", why_not.c_str());
  }
  if (running)
    for (const auto& t : s.tasks())
      if (t.name == "evaluation") ImGui::ProgressBar(std::max(0.0f, t.progress.fraction), ImVec2(-1, 0), t.progress.message.c_str());
  if (!result) {
    ImGui::TextDisabled(s.model() ? "Evaluate the model on the open corpus, or cross-validate." : "No model yet: train one (Training) or open one, or cross-validate.");
    return;
  }
  // Totals, per engine (and per fold for cross-validation).
  ImGui::PushTextWrapPos(0);
  for (Engine e : result->engines) {
    EvaluationTotals t = totals(result->rows, e);
    int n = t.examples;
    ImGui::Text("%s: root %d/%d (%.1f%%), complete %d/%d (%.1f%%), %lld factor evaluations, %.1f ms%s", to_string(e), t.root_correct, n,
                n ? 100.0 * t.root_correct / n : 0.0, t.complete_correct, n, n ? 100.0 * t.complete_correct / n : 0.0, t.factor_evaluations,
                t.cpu_seconds * 1e3, t.refused ? (", " + std::to_string(t.refused) + " refused").c_str() : "");
  }
  ImGui::PopTextWrapPos();
  if (result->folds >= 2) {
    std::string line;
    for (int f = 0; f < result->folds; ++f) {
      line += "fold " + std::to_string(f + 1) + ":";
      for (Engine e : result->engines) {
        std::vector<ExampleResult> in;
        for (const auto& r : result->rows)
          if (r.fold == f) in.push_back(r);
        EvaluationTotals t = totals(in, e);
        line += std::string(" ") + to_string(e) + " " + std::to_string(t.root_correct) + "/" + std::to_string(t.examples);
      }
      line += "   ";
    }
    ImGui::PushTextWrapPos(0);
    ImGui::TextDisabled("%s", line.c_str());
    ImGui::PopTextWrapPos();
  }
  if (result->corpus_dir != s.corpus()->dir)
    ImGui::TextColored(ImVec4(0.95f, 0.8f, 0.4f, 1), "these results are of %s; the open corpus is now %s: evaluate again", result->corpus_dir.c_str(),
                       s.corpus()->dir.c_str());
  if (result->trained_on_overlap > 0)
    ImGui::TextColored(ImVec4(0.95f, 0.8f, 0.4f, 1), "%d of the examples evaluated trained this model: not a held-out figure", result->trained_on_overlap);
  else if (result->trained_on_overlap < 0)
    ImGui::TextDisabled("the model came from a file: which examples trained it is not known");
  if (result->folds < 2 && result->model_generation != s.model_generation()) {
    ImGui::TextColored(ImVec4(0.95f, 0.8f, 0.4f, 1), "these results are of model generation %ld; the model is now generation %ld",
                       result->model_generation, s.model_generation());
  }
  ImGui::SetNextItemWidth(ImGui::GetFontSize() * 16);
  ImGui::InputTextWithHint("##filter", "filter instructions", filter, sizeof filter);
  ImGui::SameLine();
  ImGui::Checkbox("wrong only", &wrong_only);
  const auto& rows = result->rows;
  shown.clear();
  std::string f = to_lower(filter);
  for (size_t i = 0; i < rows.size(); ++i) {
    if (wrong_only && rows[i].root_correct && rows[i].error.empty()) continue;
    if (!f.empty() && to_lower(rows[i].instruction).find(f) == std::string::npos) continue;
    shown.push_back(static_cast<int>(i));
  }
  ImGuiTableFlags flags = ImGuiTableFlags_Sortable | ImGuiTableFlags_RowBg | ImGuiTableFlags_ScrollY | ImGuiTableFlags_BordersInnerV |
                          ImGuiTableFlags_Resizable | ImGuiTableFlags_SizingStretchProp;
  table_min = ImGui::GetCursorScreenPos();
  int clicked = -1;
  if (ImGui::BeginTable("results", 8, flags, ImVec2(0, std::max(80.0f, ImGui::GetContentRegionAvail().y)))) {
    ImGui::TableSetupScrollFreeze(0, 1);
    ImGui::TableSetupColumn("instruction", ImGuiTableColumnFlags_DefaultSort, 3.0f, 0);
    ImGui::TableSetupColumn("engine", 0, 0.6f, 1);
    ImGui::TableSetupColumn("root", 0, 0.5f, 2);
    ImGui::TableSetupColumn("complete", 0, 0.7f, 3);
    ImGui::TableSetupColumn("expected", 0, 2.0f, 4);
    ImGui::TableSetupColumn("inferred", 0, 2.0f, 5);
    ImGui::TableSetupColumn("evaluations", 0, 0.9f, 6);
    ImGui::TableSetupColumn("ms", 0, 0.6f, 7);
    ImGui::TableHeadersRow();
    if (ImGuiTableSortSpecs* sp = ImGui::TableGetSortSpecs(); sp && sp->SpecsCount > 0)
      sort_column_ = static_cast<int>(sp->Specs[0].ColumnUserID), ascending_ = sp->Specs[0].SortDirection == ImGuiSortDirection_Ascending;
    auto less = [&](int a, int b) {
      const ExampleResult &x = rows[static_cast<size_t>(a)], &y = rows[static_cast<size_t>(b)];
      switch (sort_column_) {
        case 1: return x.engine < y.engine;
        case 2: return x.root_correct < y.root_correct;
        case 3: return x.complete_correct < y.complete_correct;
        case 4: return join(x.expected) < join(y.expected);
        case 5: return join(x.inferred) < join(y.inferred);
        case 6: return x.factor_evaluations < y.factor_evaluations;
        case 7: return x.cpu_seconds < y.cpu_seconds;
        default: return x.instruction < y.instruction;
      }
    };
    std::stable_sort(shown.begin(), shown.end(), [&](int a, int b) { return ascending_ ? less(a, b) : less(b, a); });
    ImGuiListClipper clip;
    clip.Begin(static_cast<int>(shown.size()));
    while (clip.Step())
      for (int k = clip.DisplayStart; k < clip.DisplayEnd; ++k) {
        const ExampleResult& r = rows[static_cast<size_t>(shown[static_cast<size_t>(k)])];
        ImGui::TableNextRow();
        ImGui::TableNextColumn();
        ImGui::PushID(k);
        if (ImGui::Selectable(r.instruction.c_str(), false, ImGuiSelectableFlags_SpanAllColumns)) clicked = r.index;
        if (ImGui::IsItemHovered())
          ImGui::SetTooltip("%s%s\nexpected: %s\ninferred: %s%s", r.file.c_str(), r.fold >= 0 ? (" (fold " + std::to_string(r.fold + 1) + ")").c_str() : "",
                            join(r.expected).c_str(), join(r.inferred).c_str(), r.error.empty() ? "" : ("\nrefused: " + r.error).c_str());
        ImGui::PopID();
        ImGui::TableNextColumn();
        ImGui::TextUnformatted(to_string(r.engine));
        if (!r.error.empty()) {
          ImGui::TableNextColumn();
          ImGui::TextColored(ImVec4(1, 0.45f, 0.4f, 1), "refused: %s", r.error.c_str());
          continue;
        }
        ImGui::TableNextColumn();
        ImGui::TextColored(r.root_correct ? ImVec4(0.5f, 0.85f, 0.5f, 1) : ImVec4(1, 0.45f, 0.4f, 1), r.root_correct ? "ok" : "wrong");
        ImGui::TableNextColumn();
        ImGui::TextColored(r.complete_correct ? ImVec4(0.5f, 0.85f, 0.5f, 1) : ImVec4(1, 0.45f, 0.4f, 1), r.complete_correct ? "ok" : "wrong");
        ImGui::TableNextColumn();
        ImGui::TextUnformatted(join(r.expected).c_str());
        ImGui::TableNextColumn();
        ImGui::TextUnformatted(join(r.inferred).c_str());
        ImGui::TableNextColumn();
        ImGui::Text("%lld", r.factor_evaluations);
        ImGui::TableNextColumn();
        ImGui::Text("%.2f", r.cpu_seconds * 1e3);
      }
    ImGui::EndTable();
  }
  if (clicked >= 0 && static_cast<size_t>(clicked) < result->entry.size()) {
    int entry = result->entry[static_cast<size_t>(clicked)];
    std::string dir = result->corpus_dir;
    host.guard([&s, entry, dir] {
      if (s.corpus()->dir != dir) s.status.error("the corpus changed since this evaluation: evaluate again");
      else s.open_example(entry);
    });
  }
}

}  // namespace hdcg::viz
