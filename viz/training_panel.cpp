#include "viz/training_panel.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>

#include "core/train_options.h"

namespace hdcg::viz {

// Model files go where the last one went, else the home folder (never into the corpus being edited).
std::string TrainingPanel::model_dir() const {
  if (!last_model_dir_.empty()) return last_model_dir_;
  const char* home = std::getenv("HOME");
  return home && *home ? home : ".";
}

void TrainingPanel::start(Session& s) {
  s.training_selection.filter = filter;
  auto c = std::make_shared<TrainingCurve>();
  auto slot = std::make_shared<std::shared_ptr<const TrainingOutcome>>();
  // The callback runs on the UI thread (Session::poll) once the new model is in.
  if (!start_training(s, s.train_options, s.training_selection, c, [slot](Session&, std::shared_ptr<const TrainingOutcome> r) { *slot = r; }).empty()) return;
  curve = c;
  result_slot_ = slot;
  started_ = std::chrono::steady_clock::now();
  elapsed_ = 0;
}

void TrainingPanel::options_column(Session& s, bool running) {
  bool ok = true;
  const float label_w = ImGui::GetFontSize() * 9;
  for (const auto& spec : train_option_table()) {
    ImGui::PushID(spec.name);
    ImGui::AlignTextToFramePadding();
    ImGui::TextUnformatted(spec.label);
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", spec.help);
    ImGui::SameLine(label_w);
    ImGui::SetNextItemWidth(-1);
    double v = spec.get(s.train_options);
    switch (spec.type) {
      case TrainOptionSpec::Type::Real:
        if (ImGui::InputDouble("##v", &v, 0, 0, "%g")) spec.set(s.train_options, v);
        break;
      case TrainOptionSpec::Type::Integer:
        // Typed as a number (an int field would wrap 99999999999); out-of-range values are refused below.
        if (ImGui::InputDouble("##v", &v, 1, 10, "%.0f")) spec.set(s.train_options, std::clamp(v, -1e9, 1e9));
        break;
      case TrainOptionSpec::Type::Flag: {
        bool b = v != 0;
        if (ImGui::Checkbox("##v", &b)) spec.set(s.train_options, b ? 1 : 0);
        break;
      }
    }
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", spec.help);
    if (std::string why = option_problem(spec, spec.get(s.train_options)); !why.empty()) {
      ok = false;
      ImGui::PushTextWrapPos(0);
      ImGui::TextColored(ImVec4(1, 0.45f, 0.4f, 1), "%s", why.c_str());
      ImGui::PopTextWrapPos();
    }
    ImGui::PopID();
  }
  ImGui::AlignTextToFramePadding();
  ImGui::TextUnformatted("hold out every");
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("Leave out examples K, 2K, ... (corpus order) for evaluation; 0 trains on all");
  ImGui::SameLine(label_w);
  ImGui::SetNextItemWidth(-1);
  if (ImGui::InputInt("##every", &s.training_selection.exclude_every)) s.training_selection.exclude_every = std::clamp(s.training_selection.exclude_every, 0, 1000);
  ImGui::AlignTextToFramePadding();
  ImGui::TextUnformatted("only matching");
  ImGui::SameLine(label_w);
  ImGui::SetNextItemWidth(-1);
  ImGui::InputTextWithHint("##filter", "instruction contains...", filter, sizeof filter);
  TrainingSelection sel = s.training_selection;
  sel.filter = filter;
  size_t n = training_entries(*s.corpus(), sel).size();
  ImGui::TextDisabled("%zu of %zu examples train", n, s.corpus()->entries.size());
  ImGui::BeginDisabled(running || !ok || n == 0);
  if (ImGui::Button("Train")) start(s);
  ImGui::EndDisabled();
  train_min = ImGui::GetItemRectMin(), train_max = ImGui::GetItemRectMax();
  ImGui::SameLine();
  ImGui::BeginDisabled(!running);
  if (ImGui::Button("Cancel")) s.cancel_task("training");
  ImGui::EndDisabled();
  cancel_min = ImGui::GetItemRectMin(), cancel_max = ImGui::GetItemRectMax();
  ImGui::Separator();
  // The session's model, and model files.
  if (auto m = s.model()) {
    ImGui::PushTextWrapPos(0);
    ImGui::Text("model: generation %ld, %d examples, schema %s%s", s.model_generation(), m->training_examples, m->schema.c_str(),
                m->has_rule_model() ? "" : " (no rule model: DCG only)");
    ImGui::PopTextWrapPos();
  } else {
    ImGui::TextDisabled("no model yet");
  }
  ImGui::BeginDisabled(!s.model());
  if (ImGui::Button("Save model...")) {
    dialog.open(FileDialog::Mode::Save, "Save model", model_dir(), {".json"}, false, "model.json");
    dialog_for_ = DialogFor::SaveModel;
  }
  ImGui::EndDisabled();
  ImGui::SameLine();
  if (ImGui::Button("Open model...")) {
    dialog.open(FileDialog::Mode::Open, "Open model", model_dir(), {".json"});
    dialog_for_ = DialogFor::OpenModel;
  }
}

void TrainingPanel::run_column(Session& s, bool running) {
  std::vector<CurvePoint> pts = curve ? curve->points() : std::vector<CurvePoint>{};
  if (running) elapsed_ = std::chrono::duration<double>(std::chrono::steady_clock::now() - started_).count();
  int last_iter[2] = {0, 0};
  double fraction[2] = {0, 0};
  for (const auto& p : pts) last_iter[p.model] = std::max(last_iter[p.model], p.iteration), fraction[p.model] = std::max(fraction[p.model], p.fraction);
  const char* names[2] = {"symbols", "rules"};
  for (int m = 0; m < 2; ++m) {
    bool rules_ran = false;
    for (const auto& p : pts) rules_ran |= p.model == 1;
    if (m == 1 && !s.train_options.train_rules && !rules_ran) continue;
    float f = static_cast<float>(fraction[m]);
    bool finished = !running && curve && last && !result_slot_;
    if (finished || (m == 0 && last_iter[1] > 0)) f = 1;
    char label[96];
    std::snprintf(label, sizeof label, "%s: iteration %d%s", names[m], last_iter[m], f >= 1 ? " (done)" : "");
    ImGui::ProgressBar(f, ImVec2(-1, 0), label);
  }
  if (curve && !running && result_slot_)  // the run ended without a new model: cancelled or failed
    ImGui::TextColored(ImVec4(0.95f, 0.8f, 0.4f, 1), "stopped after %.1f s without a new model (cancelled or failed: see the status bar)", elapsed_);
  else if (curve) ImGui::Text("%s %.1f s", running ? "elapsed" : "took", elapsed_);
  else ImGui::TextDisabled("Press Train: the objective and the gradient norm appear here as L-BFGS runs.");
  std::vector<PlotSeries> obj, grad;
  ImU32 col[2] = {IM_COL32(110, 170, 255, 255), IM_COL32(255, 170, 80, 255)};
  for (int m = 0; m < 2; ++m) {
    PlotSeries o{names[m], col[m], {}, {}}, g{names[m], col[m], {}, {}};
    for (const auto& p : pts)
      if (p.model == m) o.x.push_back(p.iteration), o.y.push_back(p.objective), g.x.push_back(p.iteration), g.y.push_back(p.gradient_norm);
    if (!o.x.empty()) obj.push_back(o), grad.push_back(g);
  }
  ImVec2 avail = ImGui::GetContentRegionAvail();
  float h = std::max(60.0f, (avail.y - ImGui::GetFrameHeightWithSpacing() * (last ? 2.5f : 0.5f)) / 2);
  objective_plot.title = "objective";
  gradient_plot.title = "|gradient|";
  objective_plot.draw("##objective", obj, ImVec2(avail.x, h));
  gradient_plot.draw("##gradient", grad, ImVec2(avail.x, h));
  if (last && !running && !result_slot_) {
    ImGui::PushTextWrapPos(0);
    for (int m = 0; m < 2; ++m) {
      const TrainReport& r = m == 0 ? last->symbols : last->rules;
      if (m == 1 && !last->model.has_rule_model()) continue;
      ImGui::TextDisabled("%s: %zu pairs, %zu weights, %d iterations, objective %.6g, %.2f s%s", names[m], r.pairs, r.weights, r.iterations,
                          r.objective, r.seconds, r.failure.empty() ? "" : (" - stopped early: " + r.failure).c_str());
    }
    ImGui::PopTextWrapPos();
  }
}

void TrainingPanel::draw(Session& s, PanelHost&) {
  bool running = s.task_running("training");
  if (result_slot_ && *result_slot_) last = *result_slot_, result_slot_.reset();  // a run finished: its reports
  const float col = std::min(ImGui::GetFontSize() * 20, ImGui::GetContentRegionAvail().x * 0.45f);
  ImGui::BeginChild("options", ImVec2(col, 0), false);
  options_column(s, running);
  ImGui::EndChild();
  ImGui::SameLine();
  ImGui::BeginChild("run", ImVec2(0, 0), false);
  run_column(s, running);
  ImGui::EndChild();
  if (dialog.draw()) {
    std::string path = dialog.chosen();
    last_model_dir_ = std::filesystem::path(path).parent_path().string();
    if (dialog_for_ == DialogFor::SaveModel) save_model(s, path);
    else if (dialog_for_ == DialogFor::OpenModel) open_model(s, path);
    dialog_for_ = DialogFor::None;
  }
}

}  // namespace hdcg::viz
