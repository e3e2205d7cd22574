#include "viz/corpus_browser.h"

#include <algorithm>
#include <cctype>

namespace hdcg::viz {

CorpusLoader::~CorpusLoader() {
  cancel_ = true;
  if (worker_.joinable()) worker_.join();
}

void CorpusLoader::start(const std::string& dir) {
  cancel_ = true;
  if (worker_.joinable()) worker_.join();
  cancel_ = false;
  done_ = false;
  read_ = 0;
  {
    std::lock_guard<std::mutex> l(m_);
    entries_ = std::make_shared<std::vector<Entry>>();
    issues_.clear();
    dir_ = dir;
  }
  worker_ = std::thread([this, dir] {
    std::vector<std::string> files;
    try {
      files = expand_paths({dir});
    } catch (const std::exception& e) {
      std::lock_guard<std::mutex> l(m_);
      issues_.push_back({dir, 0, e.what(), false});
    }
    total_ = files.size();
    const SchemaLibrary& lib = SchemaLibrary::builtin();
    auto loaded = std::make_shared<std::vector<Entry>>();
    for (const auto& f : files) {
      if (cancel_) break;
      Corpus c = load_corpus({f}, lib);
      for (auto& ex : c.examples) {
        Entry e;
        if (const Schema* s = lib.find(ex.schema)) e.problems = validate_example(ex, *s);
        ex.tree.visit_postorder([&](const Phrase& p) { e.annotated |= !p.groundings.empty(); });
        e.example = std::move(ex);
        loaded->push_back(std::move(e));
      }
      std::lock_guard<std::mutex> l(m_);
      for (auto& i : c.issues) issues_.push_back(i);
      ++read_;
    }
    {
      std::lock_guard<std::mutex> l(m_);
      entries_ = loaded;
    }
    done_ = true;
  });
}

void CorpusLoader::wait() {
  if (worker_.joinable()) worker_.join();
}

float CorpusLoader::progress() const { return total_ ? static_cast<float>(read_) / static_cast<float>(total_) : (done_ ? 1.f : 0.f); }
std::string CorpusLoader::dir() const {
  std::lock_guard<std::mutex> l(m_);
  return dir_;
}
std::shared_ptr<const std::vector<CorpusLoader::Entry>> CorpusLoader::entries() const {
  std::lock_guard<std::mutex> l(m_);
  return entries_;
}
std::vector<LoadIssue> CorpusLoader::issues() const {
  std::lock_guard<std::mutex> l(m_);
  return issues_;
}
size_t CorpusLoader::count() const {
  std::lock_guard<std::mutex> l(m_);
  return entries_->size();
}

static std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

bool CorpusBrowser::draw(const CorpusLoader& loader, ImVec2 size) {
  bool changed = false;
  if (!loader.done()) {
    ImGui::ProgressBar(loader.progress(), ImVec2(-1, 0), "loading...");
  }
  ImGui::SetNextItemWidth(-1);
  ImGui::InputTextWithHint("##filter", "filter instructions (Ctrl+F)", filter, sizeof filter);
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("Show only examples whose instruction contains this text");
  // A copy of the entries' display fields (cheap: a few hundred rows).
  auto shared = loader.entries();
  const auto& entries = *shared;
  std::vector<int> rows;
  std::string f = lower(filter);
  for (int i = 0; i < static_cast<int>(entries.size()); ++i)
    if (f.empty() || lower(entries[static_cast<size_t>(i)].example.instruction).find(f) != std::string::npos) rows.push_back(i);
  ImGuiTableFlags flags = ImGuiTableFlags_Sortable | ImGuiTableFlags_RowBg | ImGuiTableFlags_ScrollY |
                          ImGuiTableFlags_BordersInnerV | ImGuiTableFlags_Resizable;
  ImVec2 table_size(size.x, std::max(60.0f, size.y - ImGui::GetFrameHeightWithSpacing() * 2));
  if (ImGui::BeginTable("examples", 4, flags, table_size)) {
    ImGui::TableSetupScrollFreeze(0, 1);
    ImGui::TableSetupColumn("instruction", ImGuiTableColumnFlags_DefaultSort | ImGuiTableColumnFlags_WidthStretch);
    ImGui::TableSetupColumn("world", ImGuiTableColumnFlags_WidthFixed, 90);
    ImGui::TableSetupColumn("phrases", ImGuiTableColumnFlags_WidthFixed, 56);
    ImGui::TableSetupColumn("state", ImGuiTableColumnFlags_WidthFixed, 64);
    ImGui::TableHeadersRow();
    if (ImGuiTableSortSpecs* specs = ImGui::TableGetSortSpecs())
      if (specs->SpecsCount > 0) {
        sort_column = specs->Specs[0].ColumnIndex;
        sort_ascending = specs->Specs[0].SortDirection == ImGuiSortDirection_Ascending;
      }
    auto key = [&](int i) {
      const auto& e = entries[static_cast<size_t>(i)];
      switch (sort_column) {
        case 1: return e.example.world.name;
        case 2: return std::to_string(1000000 + e.example.tree.phrase_count());
        case 3: return std::string(e.problems.empty() ? "b" : "a");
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
        if (ImGui::Selectable(e.example.instruction.c_str(), selected == i, ImGuiSelectableFlags_SpanAllColumns)) {
          changed = selected != i;
          selected = i;
        }
        if (ImGui::IsItemHovered()) {
          std::string tip = e.example.source_path;
          for (const auto& p : e.problems) tip += "\nline " + std::to_string(p.line) + ": " + p.message;
          ImGui::SetTooltip("%s", tip.c_str());
        }
        ImGui::PopID();
        ImGui::TableNextColumn();
        ImGui::TextUnformatted(e.example.world.name.c_str());
        ImGui::TableNextColumn();
        ImGui::Text("%zu", e.example.tree.phrase_count());
        ImGui::TableNextColumn();
        if (!e.problems.empty()) ImGui::TextColored(ImVec4(1, 0.45f, 0.4f, 1), "%zu issues", e.problems.size());
        else if (e.annotated) ImGui::TextColored(ImVec4(0.5f, 0.85f, 0.5f, 1), "valid");
        else ImGui::TextDisabled("plain");
      }
    ImGui::EndTable();
  }
  auto issues = loader.issues();
  ImGui::TextDisabled("%zu examples%s%s", entries.size(), issues.empty() ? "" : ", ",
                      issues.empty() ? "" : (std::to_string(issues.size()) + " files not loaded").c_str());
  return changed;
}

}  // namespace hdcg::viz
