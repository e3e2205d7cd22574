#include "viz/queue_panel.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <string>

namespace hdcg::viz {

namespace {

ImVec4 state_colour(QueueState s) {
  switch (s) {
    case QueueState::New: return ImVec4(0.75f, 0.75f, 0.75f, 1);
    case QueueState::Suggested: return ImVec4(0.78f, 0.6f, 1, 1);  // the unreviewed purple
    case QueueState::Annotated: return ImVec4(0.55f, 0.8f, 1, 1);
    case QueueState::Reviewed: return ImVec4(0.5f, 0.85f, 0.5f, 1);
    case QueueState::Skipped: return ImVec4(0.6f, 0.6f, 0.5f, 1);
  }
  return ImVec4(1, 1, 1, 1);
}

std::string num(double x) {
  char b[16];
  std::snprintf(b, sizeof b, "%.2f", x);
  return b;
}

}  // namespace

void QueuePanel::draw(Session& s, PanelHost& host) {
  AnnotationQueue& aq = s.queue;
  if (!aq.is_open()) {
    ImGui::PushTextWrapPos(0);
    ImGui::TextDisabled("No annotation queue open.");
    ImGui::TextDisabled("File > Open queue... opens one; File > New queue from sentences... makes one from a text file "
                        "(one sentence a line, or world<TAB>sentence), or: hdcg queue new --from FILE.txt --world W --out Q.json");
    ImGui::PopTextWrapPos();
    rows.clear();
    return;
  }
  const Queue& q = aq.queue();
  const QueueProgress p = aq.progress();
  ImGui::PushTextWrapPos(0);
  ImGui::TextDisabled("%s", aq.path().c_str());
  ImGui::PopTextWrapPos();
  const std::string label = progress_text(p);
  ImGui::PushStyleColor(ImGuiCol_PlotHistogram, ImVec4(0.22f, 0.5f, 0.3f, 1));  // dark green: the text stays readable over it
  ImGui::ProgressBar(p.total ? static_cast<float>(p.done() + p.skipped) / static_cast<float>(p.total) : 0, ImVec2(-1, 0), label.c_str());
  ImGui::PopStyleColor();
  bool ranking = false;
  for (const auto& t : s.tasks())
    if (t.name == "ranking") {
      ranking = true;
      std::string m = t.progress.message.empty() ? std::string("ranking") : t.progress.message;
      const float cancel_w = ImGui::CalcTextSize("Cancel").x + ImGui::GetStyle().FramePadding.x * 2 + ImGui::GetStyle().ItemSpacing.x;
      ImGui::ProgressBar(std::max(0.0f, t.progress.fraction), ImVec2(std::max(40.0f, ImGui::GetContentRegionAvail().x - cancel_w), 0),
                         m.c_str());
      ImGui::SameLine();
      if (ImGui::SmallButton("Cancel")) s.cancel_task("ranking");
      if (ImGui::IsItemHovered()) ImGui::SetTooltip("Stop ranking: the scores stay as they were");
    }
  // Next, and the order it follows.
  const bool any_pending = p.fresh + p.suggested > 0;
  ImGui::BeginDisabled(!any_pending);
  if (ImGui::Button("Next sentence")) host.guard([&s] { s.queue.open_next(s); });
  ImGui::EndDisabled();
  next_min = ImGui::GetItemRectMin(), next_max = ImGui::GetItemRectMax();
  if (ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled))
    ImGui::SetTooltip(any_pending ? "Ctrl+Enter: the next pending sentence as a new example, the model's suggestions applied "
                                    "(unreviewed); saving it (Ctrl+S) marks it annotated and opens the next"
                                  : "nothing is pending");
  // The order beside it when there is room, else on its own line.
  const float beside = ImGui::GetContentRegionAvail().x - (next_max.x - next_min.x) - ImGui::GetStyle().ItemSpacing.x;
  if (beside > ImGui::CalcTextSize("in order of arrival").x + ImGui::GetFrameHeight() * 2) ImGui::SameLine();
  const char* orders[] = {"by uncertainty", "in order of arrival", "at random"};
  int o = static_cast<int>(aq.order);
  ImGui::SetNextItemWidth(std::max(80.0f, ImGui::GetContentRegionAvail().x));
  if (ImGui::Combo("##order", &o, orders, 3)) aq.order = static_cast<QueueOrder>(o);
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip("The order of the list and of Next. Uncertainty: the model's doubt about the sentence (parse "
                      "agreement, margin of the best two answers, DCG vs HDCG, empty answer), highest first");
  // The active entry: skip it with a reason.
  if (const QueueEntry* e = aq.active() ? q.find(aq.active()) : nullptr) {
    ImGui::PushTextWrapPos(0);
    ImGui::Text("#%d: \"%s\"%s", e->id, e->sentence.c_str(), aq.preparing() ? " (the model is suggesting...)" : "");
    ImGui::PopTextWrapPos();
    if (is_pending(e->state)) {
      ImGui::SetNextItemWidth(std::max(60.0f, ImGui::GetContentRegionAvail().x - ImGui::CalcTextSize("Skip").x -
                                                  ImGui::GetStyle().FramePadding.x * 2 - ImGui::GetStyle().ItemSpacing.x));
      const bool enter = ImGui::InputTextWithHint("##reason", "why skip it (not an instruction, ambiguous, ...)", reason, sizeof reason,
                                                  ImGuiInputTextFlags_EnterReturnsTrue);
      if (ImGui::IsItemHovered()) ImGui::SetTooltip("Enter skips it with this reason");
      ImGui::SameLine();
      if (ImGui::Button("Skip") || enter) {
        const int id = e->id;
        std::string why = reason;
        reason[0] = 0;
        s.queue.skip(s, id, why);
      }
      skip_min = ImGui::GetItemRectMin(), skip_max = ImGui::GetItemRectMax();
      if (ImGui::IsItemHovered()) ImGui::SetTooltip("Mark it skipped with the reason (its unsaved draft is dropped) and open the next");
    }
  }
  // Retraining.
  retrain_every = aq.retrain_every;
  ImGui::SetNextItemWidth(ImGui::GetFontSize() * 5);
  if (ImGui::InputInt("retrain every N saved", &retrain_every, 1, 5))
    aq.retrain_every = std::clamp(retrain_every, 0, 10000);
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip("0: never. Train again in the background after every N sentences saved (the Training panel's options); the "
                      "pending ones are ranked again with the new model. %d saved since the last training",
                      aq.saved_since_training());
  // The sentences.
  rows = queue_order(q, aq.order);
  const float ch = ImGui::CalcTextSize("0").x;
  int clicked = 0, restore = 0;
  ImGuiTableFlags flags = ImGuiTableFlags_RowBg | ImGuiTableFlags_ScrollY | ImGuiTableFlags_BordersInnerV | ImGuiTableFlags_Resizable;
  const bool narrow_list = ImGui::GetContentRegionAvail().x < ch * 52;  // (the table's own test, below)
  ImVec2 size(0, std::max(60.0f, ImGui::GetContentRegionAvail().y - ImGui::GetFrameHeightWithSpacing() * (narrow_list ? 3 : 1)));
  // Narrow (the left area of a laptop screen): the sentence, coloured by its state, and its doubt; the id
  // and the state's name come back when there is room.
  const bool wide = !narrow_list;
  if (ImGui::BeginTable(wide ? "queue" : "queue narrow", wide ? 4 : 2, flags, size)) {
    ImGui::TableSetupScrollFreeze(0, 1);
    if (wide) ImGui::TableSetupColumn("#", ImGuiTableColumnFlags_WidthFixed, ch * 4);
    ImGui::TableSetupColumn("sentence", ImGuiTableColumnFlags_WidthStretch);
    ImGui::TableSetupColumn("doubt", ImGuiTableColumnFlags_WidthFixed, ch * 5);
    if (wide) ImGui::TableSetupColumn("state", ImGuiTableColumnFlags_WidthFixed, ch * 9);
    ImGui::TableHeadersRow();
    ImGuiListClipper clip;
    clip.Begin(static_cast<int>(rows.size()));
    bool first = true;
    while (clip.Step())
      for (int r = clip.DisplayStart; r < clip.DisplayEnd; ++r) {
        const QueueEntry& e = q.entries[static_cast<size_t>(rows[static_cast<size_t>(r)])];
        ImGui::TableNextRow();
        ImGui::TableNextColumn();
        if (first && r == 0) table_min = ImGui::GetCursorScreenPos();
        first = false;
        ImGui::PushID(e.id);
        if (wide) {
          ImGui::Text("%d", e.id);
          ImGui::TableNextColumn();
        }
        if (!wide) ImGui::PushStyleColor(ImGuiCol_Text, state_colour(e.state));
        if (ImGui::Selectable(e.sentence.c_str(), aq.active() == e.id, ImGuiSelectableFlags_SpanAllColumns) && aq.active() != e.id &&
            e.state != QueueState::Skipped)
          clicked = e.id;
        if (!wide) ImGui::PopStyleColor();
        if (ImGui::BeginPopupContextItem("entry")) {
          if (ImGui::MenuItem("Restore (pending again)", nullptr, false, e.state == QueueState::Skipped)) restore = e.id;
          ImGui::EndPopup();
        }
        if (ImGui::IsItemHovered()) {
          std::string tip = "#" + std::to_string(e.id) + " (" + to_string(e.state) + "): " + e.sentence + "\nworld " + e.world;
          if (e.score) {
            const Uncertainty& u = *e.score;
            tip += "\ndoubt " + num(u.score) + " = 1 - (1 - parse " + num(u.parse_doubt) + ")(1 - margin " + num(u.margin_doubt) +
                   ")(1 - engines " + num(u.disagreement) + "/2)(1 - empty " + num(u.empty_root) + ")";
            tip += u.found ? "\nthe model: " + (u.answer.empty() ? std::string("nothing") : u.answer) : "\nnot grounded: " + u.problem;
          } else {
            tip += "\nnot scored yet (a model ranks it)";
          }
          if (!e.example.empty()) tip += "\nsaved as " + e.example;
          if (e.state == QueueState::Skipped) tip += "\nskipped: " + e.skip_reason + " (right click to restore)";
          ImGui::BeginTooltip();
          ImGui::PushTextWrapPos(ImGui::GetFontSize() * 35);
          ImGui::TextUnformatted(tip.c_str());
          ImGui::PopTextWrapPos();
          ImGui::EndTooltip();
        }
        ImGui::PopID();
        ImGui::TableNextColumn();
        if (e.score) ImGui::TextUnformatted(num(e.score->score).c_str());
        else ImGui::TextDisabled("-");
        if (wide) {
          ImGui::TableNextColumn();
          ImGui::TextColored(state_colour(e.state), "%s", to_string(e.state));
        }
      }
    ImGui::EndTable();
  }
  if (!wide) {  // the states' colours, since the column is not shown; as many a line as fit
    const float room = ImGui::GetContentRegionAvail().x, gap = ImGui::GetStyle().ItemSpacing.x;
    float used = -1;
    for (QueueState st : {QueueState::New, QueueState::Suggested, QueueState::Annotated, QueueState::Reviewed, QueueState::Skipped}) {
      const float w = ImGui::CalcTextSize(to_string(st)).x;
      if (used >= 0 && used + gap + w <= room) ImGui::SameLine(), used += gap + w;
      else used = w;
      ImGui::TextColored(state_colour(st), "%s", to_string(st));
    }
  }
  if (ImGui::SmallButton("Close queue")) aq.close();
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("Stop working through it (the file keeps every state)");
  if (s.model() && !ranking && p.fresh + p.suggested > 0) {
    ImGui::SameLine();
    if (ImGui::SmallButton("Rank again")) aq.rank(s);
    if (ImGui::IsItemHovered())
      ImGui::SetTooltip("Score the pending sentences again with the model and the corpus as they are now (the grammar grows "
                        "with every example saved; a new model ranks again by itself)");
  }
  if (p.scored < p.total && !s.model()) {
    ImGui::SameLine();
    ImGui::TextDisabled("no model: not ranked");
  }
  if (restore) s.queue.restore(s, restore);
  if (clicked) host.guard([&s, clicked] { s.queue.open_entry(s, clicked); });
}

}  // namespace hdcg::viz
