#include "viz/corpus_panel.h"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <string>

namespace hdcg::viz {

static std::string plural(size_t n, const char* one, const char* many) { return std::to_string(n) + " " + (n == 1 ? one : many); }

void CorpusPanel::draw(Session& s, PanelHost& host) {
  ImGuiIO& io = ImGui::GetIO();
  ImGui::PushTextWrapPos(0);
  ImGui::TextDisabled("%s", s.corpus_dir().empty() ? "no corpus open (File > Open)" : s.corpus_dir().c_str());
  ImGui::PopTextWrapPos();
  if (s.queue.is_open()) ImGui::TextDisabled("queue: %s (the Queue tab)", progress_text(s.queue.progress()).c_str());
  if (s.corpus_loading()) {
    JobProgress p = s.corpus_progress();
    std::string label = "loading " + p.message;
    ImGui::ProgressBar(std::max(0.0f, p.fraction), ImVec2(-1, 0), label.c_str());
  }
  if (io.KeyCtrl && ImGui::IsKeyPressed('F')) ImGui::SetKeyboardFocusHere();
  ImGui::SetNextItemWidth(-1);
  ImGui::InputTextWithHint("##filter", "filter instructions (Ctrl+F)", filter, sizeof filter);
  filter_min = ImGui::GetItemRectMin(), filter_max = ImGui::GetItemRectMax();
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("Show only examples whose instruction contains this text");
  auto snap = s.corpus();
  if (snap->dir != seen_dir) {  // another folder: its own filter and issue list
    seen_dir = snap->dir;
    filter[0] = 0;
    show_issues = false;
  }
  const auto& entries = snap->entries;
  rows.clear();
  std::string f = to_lower(filter);
  for (int i = 0; i < static_cast<int>(entries.size()); ++i)
    if (f.empty() || to_lower(entries[static_cast<size_t>(i)].example.instruction).find(f) != std::string::npos) rows.push_back(i);
  ImGuiTableFlags flags = ImGuiTableFlags_Sortable | ImGuiTableFlags_RowBg | ImGuiTableFlags_ScrollY |
                          ImGuiTableFlags_BordersInnerV | ImGuiTableFlags_Resizable;
  float footer = ImGui::GetFrameHeightWithSpacing() * (show_issues ? 6.0f : 1.2f);
  ImVec2 table_size(0, std::max(60.0f, ImGui::GetContentRegionAvail().y - footer));
  int clicked = -1;
  // Narrow panels show the instruction and its state; the world and the phrase count come back when there is room.
  const float ch = ImGui::CalcTextSize("0").x;
  const bool wide = ImGui::GetContentRegionAvail().x >= ch * 52;
  if (ImGui::BeginTable("examples", wide ? 4 : 2, flags, table_size)) {
    ImGui::TableSetupScrollFreeze(0, 1);
    ImGui::TableSetupColumn("instruction", ImGuiTableColumnFlags_DefaultSort | ImGuiTableColumnFlags_WidthStretch, 0, 0);
    if (wide) {
      ImGui::TableSetupColumn("world", ImGuiTableColumnFlags_WidthFixed, ch * 11, 1);
      ImGui::TableSetupColumn("phrases", ImGuiTableColumnFlags_WidthFixed, ch * 7, 2);
    }
    ImGui::TableSetupColumn("state", ImGuiTableColumnFlags_WidthFixed, ch * 7, 3);
    ImGui::TableHeadersRow();
    if (ImGuiTableSortSpecs* specs = ImGui::TableGetSortSpecs())
      if (specs->SpecsCount > 0) {
        sort_column = static_cast<int>(specs->Specs[0].ColumnUserID);
        sort_ascending = specs->Specs[0].SortDirection == ImGuiSortDirection_Ascending;
      }
    auto key = [&](int i) {
      const auto& e = entries[static_cast<size_t>(i)];
      switch (sort_column) {
        case 1: return e.example.world.name;
        case 2: return std::to_string(1000000 + e.example.tree.phrase_count());
        case 3: return std::string(has_errors(e.problems) ? "a" : e.problems.empty() ? "c" : "b");
        default: return e.example.instruction;
      }
    };
    std::stable_sort(rows.begin(), rows.end(), [&](int a, int b) { return sort_ascending ? key(a) < key(b) : key(b) < key(a); });
    ImGuiListClipper clip;
    clip.Begin(static_cast<int>(rows.size()));
    while (clip.Step())
      for (int r = clip.DisplayStart; r < clip.DisplayEnd; ++r) {
        int i = rows[static_cast<size_t>(r)];
        const auto& e = entries[static_cast<size_t>(i)];
        ImGui::TableNextRow();
        ImGui::TableNextColumn();
        ImGui::PushID(i);
        if (ImGui::Selectable(e.example.instruction.c_str(), s.shown_example() == i, ImGuiSelectableFlags_SpanAllColumns) &&
            s.shown_example() != i)
          clicked = i;
        if (ImGui::IsItemHovered()) {
          std::string tip = e.example.instruction + "\n" + e.example.source_path + "\nworld " + e.example.world.name + ", " +
                            plural(e.example.tree.phrase_count(), "phrase", "phrases");
          for (const auto& p : e.problems) tip += "\nline " + std::to_string(p.line) + ": " + p.message;
          ImGui::BeginTooltip();
          ImGui::PushTextWrapPos(ImGui::GetFontSize() * 35);
          ImGui::TextUnformatted(tip.c_str());
          ImGui::PopTextWrapPos();
          ImGui::EndTooltip();
        }
        ImGui::PopID();
        if (wide) {
          ImGui::TableNextColumn();
          ImGui::TextUnformatted(e.example.world.name.c_str());
          ImGui::TableNextColumn();
          ImGui::Text("%zu", e.example.tree.phrase_count());
        }
        ImGui::TableNextColumn();
        if (has_errors(e.problems)) ImGui::TextColored(ImVec4(1, 0.45f, 0.4f, 1), "draft");
        else if (!e.problems.empty()) ImGui::TextColored(ImVec4(1, 0.8f, 0.3f, 1), "warning");
        else if (e.unreviewed) ImGui::TextColored(ImVec4(0.78f, 0.6f, 1, 1), "unreviewed");
        else if (e.annotated) ImGui::TextColored(ImVec4(0.5f, 0.85f, 0.5f, 1), "valid");
        else ImGui::TextDisabled("plain");
      }
    ImGui::EndTable();
  }
  if (rows.size() == entries.size()) ImGui::TextDisabled("%s", plural(entries.size(), "example", "examples").c_str());
  else ImGui::TextDisabled("%zu of %s shown", rows.size(), plural(entries.size(), "example", "examples").c_str());
  if (!snap->issues.empty()) {
    ImGui::SameLine();
    size_t skipped = std::count_if(snap->issues.begin(), snap->issues.end(), [](const LoadIssue& i) { return i.skipped; });
    size_t failed = snap->issues.size() - skipped;
    std::string label = failed ? plural(failed, "file", "files") + " not loaded" : "";
    if (skipped) label += (label.empty() ? "" : ", ") + std::to_string(skipped) + " skipped (unsupported constructs)";
    label += show_issues ? " (hide)" : "...";
    if (ImGui::SmallButton(label.c_str())) show_issues = !show_issues;
    issues_min = ImGui::GetItemRectMin(), issues_max = ImGui::GetItemRectMax();
    if (show_issues && ImGui::BeginChild(("issues" + snap->dir).c_str(), ImVec2(0, 0), true)) {
      // The reason first, then where: a long path must not hide why.
      ImGui::PushTextWrapPos(0);
      for (const auto& i : snap->issues) {
        std::string file = std::filesystem::path(i.file).filename().string();
        ImGui::TextColored(i.skipped ? ImVec4(0.8f, 0.8f, 0.5f, 1) : ImVec4(1, 0.55f, 0.5f, 1), "%s%s (%s:%d)", i.skipped ? "skipped: " : "",
                           i.message.c_str(), file.c_str(), i.line);
        if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s:%d", i.file.c_str(), i.line);
      }
      ImGui::PopTextWrapPos();
    }
    if (show_issues) ImGui::EndChild();
  }
  if (clicked >= 0) host.guard([&s, clicked] { s.open_example(clicked); });
}

}  // namespace hdcg::viz
