#include "viz/annotation_panel.h"

#include <algorithm>
#include <map>
#include <cstdio>

#include "annotator/annotation.h"
#include "viz/guide_panel.h"
#include "viz/layout.h"
#include "viz/tree_panel.h"

namespace hdcg::viz {

namespace {

constexpr int kMaxSpace = 200000;  // larger symbol spaces are not listed (the engines refuse them too)
const ImVec4 kModel(0.78f, 0.6f, 1.0f, 1.0f);  // the model's proposals
const ImVec4 kWarn(1.0f, 0.7f, 0.3f, 1.0f);
const ImVec4 kError(1.0f, 0.45f, 0.4f, 1.0f);



double suggested_p(const PhraseSuggestion* ps, const Constituent& c) {
  if (!ps || ps->rejected) return -1;
  for (const auto& sc : ps->on)
    if (sc.constituent == c) return sc.p;
  return -1;
}

std::string join_rules(const std::vector<Rule>& rs) {
  std::string out;
  for (const auto& r : rs) out += (out.empty() ? "" : ", ") + r.str();
  return out;
}

}  // namespace

int AnnotationPanel::row_of(const Constituent& c) const {
  if (!space_ok) return -1;
  int id = space.find(c);
  auto it = std::find(rows.begin(), rows.end(), id);
  return id < 0 || it == rows.end() ? -1 : static_cast<int>(it - rows.begin());
}

void AnnotationPanel::rebuild(const Session& s) {
  if (space_revision != s.doc.revision()) {
    // The space depends on the world only: rebuilt when it changed (a tick does not change it).
    // Open domains (Domain::open) hold the values the example uses and those the session's model was
    // trained with, so a loaded "seven blocks" lists number(7).
    OpenValues open;
    if (s.doc.schema()) {
      collect_open_values(*s.doc.schema(), s.doc.tree(), open);
      auto add = [&](const std::string& d, const std::string& v) {
        if (std::find(open[d].begin(), open[d].end(), v) == open[d].end()) open[d].push_back(v);
      };
      if (auto m = s.model())
        for (const auto& [d, vs] : m->open_values)
          for (const auto& v : vs) add(d, v);
      // A count or an index can be as large as the world's largest group of one type (at most 64), so a
      // new "the seventh block" can be ticked before any model has seen 7.
      std::map<std::string, int> per_type;
      int most = 0;
      for (const auto& e : s.doc.world().entities) most = std::max(most, ++per_type[e.type]);
      for (const auto& d : s.doc.schema()->domains)
        if (d.open == Domain::Open::Integer)
          for (int n = 1; n <= std::min(most, 64); ++n) add(d.name, std::to_string(n));
    }
    bool same_world = space_ok && space_revision >= 0 && s.doc.world() == space_world_ && open == space_open_;
    if (!same_world) {
      space_ok = false;
      space_error.clear();
      if (!s.doc.schema()) space_error = "the document has no schema";
      else {
        try {
          space = SymbolSpace::build(extend_open_domains(*s.doc.schema(), open), s.doc.world());
          if (space.size() > kMaxSpace) space_error = "the symbol space has " + std::to_string(space.size()) + " constituents (the list shows at most " + std::to_string(kMaxSpace) + ")";
          else space_ok = true;
        } catch (const std::exception& e) {
          space_error = e.what();
        }
      }
      space_world_ = s.doc.world();
      space_open_ = open;
      rows_key.clear();
    }
    space_revision = s.doc.revision();
  }
}

void AnnotationPanel::draw(Session& s, PanelHost& host) {
  s.selection.hovered.clear();
  const ExampleDocument& doc = s.doc;
  if (!doc.has_tree()) {
    ImGui::PushTextWrapPos(0);
    ImGui::TextDisabled("No tree to annotate: type the instruction in the Parse tree panel (Ctrl+N starts a new example on this world).");
    ImGui::PopTextWrapPos();
    return;
  }
  rebuild(s);
  maybe_suggest(s);
  PhrasePath path = s.selection.phrase_selected && phrase_at(doc.tree(), s.selection.phrase) ? s.selection.phrase : PhrasePath{};
  const Phrase& p = *phrase_at(doc.tree(), path);
  // The search, kind and entity filters are the phrase's: another phrase or example starts without them,
  // unless they are pinned (a filter that hid a phrase's ticks on the next one said "1 ticked" and hid it).
  if (path != filters_phrase_ || doc.opened() != filters_opened_) {
    if (!pin_filters) filter[0] = '\0', kind = -1, entity.clear();
    all_suggestions = false, above_checklist_ = 0;
    editing_rules = false, rules_error.clear();  // an override being typed was the other phrase's
    filters_phrase_ = path, filters_opened_ = doc.opened();
  }
  // Header: the phrase, on one line whatever its length (a wrapping header moved the panel under the
  // pointer from one phrase to the next): the text cut with "..." to fit, whole in the tooltip.
  ImGui::Text("%s", p.label.c_str());
  ImGui::SameLine();
  {
    const std::string whole = "\"" + p.text() + "\"" + (path.empty() ? "  (the root)" : "");
    const float room = ImGui::GetContentRegionAvail().x;
    std::string shown = whole;
    if (ImGui::CalcTextSize(whole.c_str()).x > room) {
      const std::string tail = std::string("...\"") + (path.empty() ? " (root)" : "");
      size_t lo = 0, hi = p.text().size();  // the longest prefix of the text that fits with the tail
      while (lo < hi) {
        size_t mid = (lo + hi + 1) / 2;
        if (ImGui::CalcTextSize(("\"" + p.text().substr(0, mid) + tail).c_str()).x <= room) lo = mid;
        else hi = mid - 1;
      }
      while (lo > 0 && (static_cast<unsigned char>(p.text()[lo]) & 0xC0) == 0x80) --lo;  // not inside a UTF-8 sequence
      shown = "\"" + p.text().substr(0, lo) + tail;
    }
    ImGui::TextDisabled("%s", shown.c_str());
    if (shown != whole && ImGui::IsItemHovered()) ImGui::SetTooltip("%s", whole.c_str());
  }
  if (!p.reviewed) {
    ImGui::TextColored(kModel, "proposed by a model, not yet reviewed");
    ImGui::SameLine();
    if (ImGui::SmallButton("Mark reviewed"))
      act_ = [path](Session& ss) { ss.edit_tree([&](const Phrase& t) { return mark_reviewed(t, path, true); }, "mark reviewed"); };
  }
  // The suggestion, the rules and the problems above the checklist only grow while one phrase is worked on:
  // a warning that goes away as the phrase is ticked leaves its room, so the list does not jump under the
  // pointer (a fresh-eyes trial clicked the wrong row, or collapsed the header, when it moved up a line).
  const float top0 = ImGui::GetCursorPosY();
  suggestions(s, p, path);
  const bool rules_open = ImGui::CollapsingHeader("Rules", ImGuiTreeNodeFlags_DefaultOpen);
  if (rules_open) rules(s, p, path);
  problems(s, host);
  const int folds = (rules_open ? 1 : 0) | (problems_open_ ? 2 : 0);
  if (folds != folds_) above_checklist_ = 0, folds_ = folds;  // a header folded or unfolded: the room follows it
  const float used = ImGui::GetCursorPosY() - top0;
  if (used < above_checklist_) ImGui::SetCursorPosY(top0 + above_checklist_);
  above_checklist_ = std::max(above_checklist_, used);
  checklist_top = ImGui::GetCursorScreenPos().y;
  checklist_open = ImGui::CollapsingHeader("Constituents", ImGuiTreeNodeFlags_DefaultOpen);
  if (checklist_open) checklist(s, p, path);
  if (checklist_open) drawn_frame_ = ImGui::GetFrameCount(), drawn_path_ = path;
  if (ImGui::IsWindowFocused(ImGuiFocusedFlags_ChildWindows) && ImGui::GetIO().WantTextInput &&
      (pressed(ImGuiKey_Escape) || pressed(ImGuiKey_Enter)))
    ImGui::SetWindowFocus();  // leave the search field for the list
  // Edits chosen while drawing run now, when `p` (a reference into the tree they replace) is no longer read.
  if (act_) {
    auto a = std::move(act_);
    act_ = nullptr;
    a(s);
  }
}

void AnnotationPanel::maybe_suggest(Session& s) {
  if (!auto_suggest || !s.model() || s.task_running("suggesting")) return;
  // A world edit (a region deleted, moved, retyped) changes what the model proposes: run again.
  if (!(s.doc.world() == suggested_world_)) suggested_for.clear(), suggested_world_ = s.doc.world();
  Phrase bare = s.doc.tree();
  std::string key = to_ptb(bare) + "|" + std::to_string(s.model_generation()) + "|" + std::to_string(s.doc.opened()) + "|" +
                    to_string(s.suggest_engine);
  if (key == suggested_for) return;
  suggested_for = key;
  s.suggest();
}

void AnnotationPanel::suggestions(Session& s, const Phrase& p, const PhrasePath& path) {
  const Suggestions* sg = s.suggestions();
  const PhraseSuggestion* ps = sg ? suggestion_for(*sg, s.doc.tree(), path) : nullptr;
  suggestions_listed = 0, more_button = ImVec2(-1, -1), model_warnings_shown = 0;
  ImGui::AlignTextToFramePadding();
  ImGui::TextDisabled("Model:");
  ImGui::SameLine();
  int e = s.suggest_engine == Engine::DCG ? 1 : 0;
  ImGui::SetNextItemWidth(70);
  if (ImGui::Combo("##engine", &e, "HDCG\0DCG\0")) s.suggest_engine = e == 1 ? Engine::DCG : Engine::HDCG;
  same_line_if_fits(small_button_width("Suggest (S)"));
  ImGui::BeginDisabled(!s.model());
  if (ImGui::SmallButton("Suggest (S)")) suggested_for.clear(), s.suggest();
  ImGui::EndDisabled();
  same_line_if_fits(checkbox_width("auto"));
  ImGui::Checkbox("auto", &auto_suggest);
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("run the model again whenever the tree's structure or the model changes");
  if (!s.model()) {
    wrapped_disabled("no model: train one (Training) or open a model file for suggestions");
    return;
  }
  if (s.task_running("suggesting")) {
    ImGui::TextDisabled("the model is running...");
    return;
  }
  if (!sg) return;
  if (!ps) {
    ImGui::TextDisabled("no suggestion for this phrase (it changed since the model ran)");
    return;
  }
  if (ps->on.empty()) {
    ImGui::TextColored(kModel, "%s suggests nothing for this phrase", to_string(sg->engine));
  } else {
    if (ps->rejected) ImGui::TextDisabled("rejected: %s suggested", to_string(sg->engine));
    else ImGui::TextColored(kModel, "%s suggests:", to_string(sg->engine));
    size_t& shown = suggestions_listed;
    shown = 0;
    for (const auto& sc : ps->on) {  // one per line: a constituent and its p never break apart
      if (!all_suggestions && shown == kShownSuggestions) {
        std::string more = "+" + std::to_string(ps->on.size() - shown) + " more";
        ImGui::SameLine();
        if (ImGui::GetContentRegionAvail().x < ImGui::CalcTextSize(more.c_str()).x + 16) ImGui::NewLine();
        if (ImGui::SmallButton(more.c_str())) all_suggestions = true;
        more_button = ImVec2((ImGui::GetItemRectMin().x + ImGui::GetItemRectMax().x) / 2,
                             (ImGui::GetItemRectMin().y + ImGui::GetItemRectMax().y) / 2);
        if (ImGui::IsItemHovered()) ImGui::SetTooltip("show all %zu suggested constituents of this phrase", ps->on.size());
        break;
      }
      ++shown;
      ImGui::SameLine();
      std::string item = sc.constituent.str();
      char b[32];
      std::snprintf(b, sizeof b, " %.2f", sc.p);
      item += b;
      if (ImGui::GetContentRegionAvail().x < ImGui::CalcTextSize(item.c_str()).x + 8) ImGui::NewLine();
      if (ps->rejected) ImGui::TextDisabled("%s", item.c_str());
      else ImGui::TextColored(kModel, "%s", item.c_str());
    }
  }
  for (const auto& w : path.empty() ? sg->warnings : std::vector<std::string>{}) {  // on the root: the model's doubts about its answer
    ImGui::PushStyleColor(ImGuiCol_Text, kWarn);
    ImGui::TextWrapped("model: %s", w.c_str());
    ImGui::PopStyleColor();
    ++model_warnings_shown;
  }
  auto fits = [](const char* label) {  // the next small button fits on this line
    return ImGui::GetContentRegionAvail().x > ImGui::CalcTextSize(label).x + ImGui::GetStyle().FramePadding.x * 2 + 8;
  };
  if (!ps->on.empty() && !ps->rejected) {
    if (ImGui::SmallButton("Accept (A)")) act_ = [path](Session& ss) { ss.accept_phrase(path); };
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("add this phrase's suggested constituents to its groundings");
    ImGui::SameLine();
  }
  if (fits("Accept all (Shift+A)")) {
    if (ImGui::SmallButton("Accept all (Shift+A)")) act_ = [](Session& ss) { ss.accept_all(); };
  } else {
    ImGui::NewLine();
    if (ImGui::SmallButton("Accept all (Shift+A)")) act_ = [](Session& ss) { ss.accept_all(); };
  }
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("every phrase without groundings takes its suggestion; yours stay as they are");
  if (!ps->on.empty()) {
    // Beside the last button when it fits there.
    float w = ImGui::CalcTextSize("Reject (R)").x + ImGui::GetStyle().FramePadding.x * 2 + ImGui::GetStyle().ItemSpacing.x;
    if (ImGui::GetItemRectMax().x + w < ImGui::GetWindowPos().x + ImGui::GetWindowContentRegionMax().x) ImGui::SameLine();
    if (ImGui::SmallButton(ps->rejected ? "Restore (R)" : "Reject (R)")) act_ = [path](Session& ss) { ss.reject(path); };
    if (ImGui::IsItemHovered()) ImGui::SetTooltip(ps->rejected ? "the suggestion is offered again" : "Accept all leaves this phrase alone");
  }
  (void)p;
}

void AnnotationPanel::rules(Session& /*s*/, const Phrase& p, const PhrasePath& path) {
  if (p.rules_override) ImGui::TextColored(kWarn, "set by hand (kept when groundings change)");
  else wrapped_disabled(path.empty() ? "derived: the union over the tree (paper, Fig. 8)" : "derived from this phrase's groundings");
  ImGui::PushTextWrapPos(0);
  ImGui::Text("%s", p.rules.empty() ? "(none)" : join_rules(p.rules).c_str());
  ImGui::PopTextWrapPos();
  if (!editing_rules) {
    if (ImGui::SmallButton("Override...")) {
      editing_rules = true;
      std::snprintf(rules_text, sizeof rules_text, "%s", join_rules(p.rules).c_str());
    }
  } else {
    ImGui::SetNextItemWidth(-1);
    bool enter = ImGui::InputTextWithHint("##rules", "region_type:kitchen, spatial_relation:back", rules_text, sizeof rules_text,
                                          ImGuiInputTextFlags_EnterReturnsTrue);
    if (enter || ImGui::SmallButton("Apply")) {
      std::vector<Rule> rs;
      std::string text = rules_text, cur;
      try {
        for (size_t i = 0; i <= text.size(); ++i) {
          if (i == text.size() || text[i] == ',' || text[i] == ' ') {
            if (!cur.empty()) rs.push_back(parse_rule(cur));
            cur.clear();
          } else {
            cur += text[i];
          }
        }
        act_ = [path, rs](Session& ss) { ss.edit_tree([&](const Phrase& t) { return override_rules(t, path, rs); }, "override the rules"); };
        editing_rules = false;
        rules_error.clear();
      } catch (const std::invalid_argument& e) {
        rules_error = e.what();  // said here, under the field, until the text is applied or cancelled
      }
    }
    ImGui::SameLine();
    if (ImGui::SmallButton("Cancel")) editing_rules = false, rules_error.clear();
    if (!rules_error.empty()) {
      ImGui::PushTextWrapPos(0);
      ImGui::TextColored(kError, "not applied: %s", rules_error.c_str());
      ImGui::PopTextWrapPos();
    }
  }
  if (p.rules_override) {
    ImGui::SameLine();
    if (ImGui::SmallButton("Use derived"))
      act_ = [path](Session& ss) {
        if (const Schema* sc = ss.doc.schema())
          ss.edit_tree([&](const Phrase& t) { return clear_rules_override(*sc, ss.doc.world(), t, path); }, "derive the rules again");
      };
  }
}

void AnnotationPanel::problems(Session& s, PanelHost& host) {
  if (problems_revision != s.doc.revision()) {
    problem_list = s.doc.example_problems();
    problems_revision = s.doc.revision();
  }
  guide_link = ImVec2(-1, -1);
  if (problem_list.empty()) {
    ImGui::TextDisabled("no problems: the example validates");
    problems_open_ = true;
    return;
  }
  const bool errors = has_errors(problem_list);
  ImGui::PushStyleColor(ImGuiCol_Text, errors ? kError : ImVec4(1, 0.8f, 0.3f, 1));
  bool open = ImGui::CollapsingHeader(((errors ? "Problems (" + std::to_string(problem_list.size()) + "): saved as a draft"
                                               : "Warnings (" + std::to_string(problem_list.size()) + "): the example validates") +
                                       "###problems")
                                          .c_str(),
                                      ImGuiTreeNodeFlags_DefaultOpen);
  ImGui::PopStyleColor();
  problems_open_ = open;
  if (!open) return;
  for (size_t i = 0; i < problem_list.size() && i < 50; ++i) {
    const Problem& pr = problem_list[i];
    ImGui::PushID(static_cast<int>(i));
    std::string where = std::string(pr.warning ? "warning: " : "") + (pr.in_tree ? "[" + path_str(pr.phrase) + "] " : "");
    std::string section = guide_section_for(pr.message);
    if (!section.empty()) {
      if (ImGui::SmallButton("guide")) host.open_guide(section);
      if (guide_link.x < 0) {
        ImVec2 a = ImGui::GetItemRectMin(), b = ImGui::GetItemRectMax();
        guide_link = ImVec2((a.x + b.x) / 2, (a.y + b.y) / 2);
      }
      if (ImGui::IsItemHovered()) ImGui::SetTooltip("Annotation guide: %s", section.c_str());
      ImGui::SameLine();
    }
    if (ImGui::Selectable((where + pr.message).c_str(), false) && pr.in_tree) s.selection.select_phrase(pr.phrase);
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s%s", (where + pr.message).c_str(), pr.in_tree ? "\nclick: select the phrase" : "");
    ImGui::PopID();
  }
}

void AnnotationPanel::checklist(Session& s, const Phrase& p, const PhrasePath& path) {
  if (!space_ok) {
    ImGui::TextColored(kError, "%s", space_error.empty() ? "no symbol space" : space_error.c_str());
    return;
  }
  const Schema& schema = *s.doc.schema();
  const Suggestions* sg = s.suggestions();
  const PhraseSuggestion* ps = sg ? suggestion_for(*sg, s.doc.tree(), path) : nullptr;
  // Filters: text, kind, entity, only marked.
  if (focus_filter) ImGui::SetKeyboardFocusHere(), focus_filter = false;
  // One line when the three fit at their natural widths, else the search on its own line and the two
  // combos sharing the next.
  const char* kind_name = kind >= 0 && static_cast<size_t>(kind) < schema.kinds.size() ? schema.kinds[static_cast<size_t>(kind)].name.c_str() : "any kind";
  const std::string entity_name = entity.empty() ? "any entity" : entity;
  const float gap = ImGui::GetStyle().ItemSpacing.x, full = ImGui::GetContentRegionAvail().x;
  const float kind_w = std::max(combo_width(kind_name), combo_width("any kind")),
              entity_w = std::max(combo_width(entity_name.c_str()), combo_width("any entity"));
  const bool one_line = full >= ImGui::CalcTextSize("search (/)").x * 1.6f + kind_w + entity_w + 2 * gap;
  ImGui::SetNextItemWidth(one_line ? full - kind_w - entity_w - 2 * gap : full);
  ImGui::InputTextWithHint("##filter", "search (/)", filter, sizeof filter);
  if (one_line) ImGui::SameLine();
  ImGui::SetNextItemWidth(one_line ? kind_w : (full - gap) / 2);
  if (ImGui::BeginCombo("##kind", kind_name)) {
    if (ImGui::Selectable("any kind", kind < 0)) kind = -1;
    for (size_t k = 0; k < schema.kinds.size(); ++k)
      if (ImGui::Selectable(schema.kinds[k].name.c_str(), kind == static_cast<int>(k))) kind = static_cast<int>(k);
    ImGui::EndCombo();
  }
  ImGui::SameLine();
  ImGui::SetNextItemWidth(one_line ? entity_w : (full - gap) / 2);
  if (ImGui::BeginCombo("##entity", entity_name.c_str())) {
    if (ImGui::Selectable("any entity", entity.empty())) entity.clear();
    for (const auto& en : s.doc.world().entities)
      if (ImGui::Selectable((en.id + "  " + en.type).c_str(), entity == en.id)) entity = en.id;
    ImGui::EndCombo();
  }
  ImGui::Checkbox("ticked and suggested only", &only_marked);
  same_line_if_fits(checkbox_width("pin"));  // a narrow panel clipped it to "pi"
  ImGui::Checkbox("pin", &pin_filters);
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("Keep the search, kind and entity filters when another phrase or example is selected");
  // Rows.
  std::string key = std::string(filter) + "|" + std::to_string(kind) + "|" + entity + "|" + (only_marked ? "1" : "0") + "|" + path_str(path) +
                    "|" + std::to_string(space_revision) + "|" + std::to_string(s.doc.revision()) + "|" + (ps ? "s" : "");
  if (key != rows_key) {
    rows.clear();
    std::string needle = to_lower(filter);
    for (int id = 0; id < space.size(); ++id) {
      const Constituent& c = space[id];
      if (kind >= 0 && space.kind_of(id) != kind) continue;
      if (!entity.empty()) {
        const std::vector<std::string> ids = ids_named(c);  // containers with the entity among their members too
        if (std::find(ids.begin(), ids.end(), entity) == ids.end()) continue;
      }
      if (!needle.empty() && to_lower(c.str()).find(needle) == std::string::npos) continue;
      bool on = std::find(p.groundings.begin(), p.groundings.end(), c) != p.groundings.end();
      if (only_marked && !on && suggested_p(ps, c) < 0) continue;
      rows.push_back(id);
    }
    rows_key = key;
  }
  cursor = rows.empty() ? 0 : std::clamp(cursor, 0, static_cast<int>(rows.size()) - 1);
  int ticked = static_cast<int>(p.groundings.size());
  ticked_hidden = ticked;
  for (int id : rows)
    if (std::find(p.groundings.begin(), p.groundings.end(), space[id]) != p.groundings.end()) --ticked_hidden;
  ImGui::PushTextWrapPos(0);
  bool open_numbers = false;  // the list holds counts and indices up to the world's largest group (above)
  if (const Schema* sc = s.doc.schema())
    for (const auto& d : sc->domains) open_numbers |= d.open == Domain::Open::Integer;
  ImGui::TextDisabled("%zu of %d shown%s, %d ticked. J/K move, Space ticks", rows.size(), space.size(),
                      open_numbers ? " (counts and indices up to the world's largest group)" : "", ticked);
  if (ticked_hidden > 0) {
    ImGui::SameLine();
    ImGui::TextColored(ImVec4(1, 0.8f, 0.3f, 1), "(%d ticked hidden by the filters)", ticked_hidden);
  }
  ImGui::PopTextWrapPos();
  if (ImGui::BeginChild("checklist", ImVec2(0, 0), true)) {
    list_min = ImGui::GetWindowPos();
    list_max = ImVec2(list_min.x + ImGui::GetWindowSize().x, list_min.y + ImGui::GetWindowSize().y);
    ImGuiListClipper clip;
    clip.Begin(static_cast<int>(rows.size()));
    if (cursor_moved_) clip.ForceDisplayRangeByIndices(cursor, cursor + 1);
    while (clip.Step())
      for (int r = clip.DisplayStart; r < clip.DisplayEnd; ++r) {
        int id = rows[static_cast<size_t>(r)];
        const Constituent& c = space[id];
        bool on = std::find(p.groundings.begin(), p.groundings.end(), c) != p.groundings.end();
        double sp = suggested_p(ps, c);
        ImGui::PushID(id);
        if (r == cursor) {
          ImVec2 a = ImGui::GetCursorScreenPos();
          ImGui::GetWindowDrawList()->AddRectFilled(a, ImVec2(a.x + ImGui::GetContentRegionAvail().x, a.y + ImGui::GetFrameHeight()),
                                                    IM_COL32(70, 80, 100, 255));
          if (cursor_moved_) ImGui::SetScrollHereY(0.5f), cursor_moved_ = false;
        }
        bool v = on;
        if (ImGui::Checkbox("##on", &v)) cursor = r, act_ = [this, path, id](Session& ss) { toggle(ss, path, id); };
        bool hovered = ImGui::IsItemHovered();
        ImGui::SameLine();
        if (sp >= 0 && !on) ImGui::TextColored(kModel, "%s", c.str().c_str());
        else ImGui::TextUnformatted(c.str().c_str());
        hovered |= ImGui::IsItemHovered();
        if (sp >= 0) {
          ImGui::SameLine();
          ImGui::TextColored(kModel, on ? "model %.2f, accepted" : "model %.2f", sp);
        }
        if (hovered) {
          for (const auto& a : ids_named(c))  // a container's members too
            if (s.doc.world().find(a)) s.selection.hovered.push_back(a);
          if (ImGui::IsMouseClicked(0)) cursor = r;
        }
        ImGui::PopID();
      }
  }
  ImGui::EndChild();
}

void AnnotationPanel::toggle(Session& s, const PhrasePath& path, int id) {
  const Schema* sc = s.doc.schema();
  const Phrase* p = phrase_at(s.doc.tree(), path);
  if (!sc || !p || !space_ok) return;
  Constituent c = space[id];
  bool on = std::find(p->groundings.begin(), p->groundings.end(), c) == p->groundings.end();
  s.edit_tree([&](const Phrase& t) { return set_grounding(*sc, s.doc.world(), t, path, c, on); }, (on ? "tick " : "untick ") + c.str());
}

void AnnotationPanel::keys(Session& s, PanelHost& host) {
  ImGuiIO& io = ImGui::GetIO();
  if (io.WantTextInput || !s.doc.has_tree()) return;
  const std::string focus = host.focused_panel();
  const PhrasePath path = s.selection.phrase_selected && phrase_at(s.doc.tree(), s.selection.phrase) ? s.selection.phrase : PhrasePath{};
  // The checklist's keys act on the rows drawn this frame, for the phrase selected now.
  const bool list = checklist_open && drawn_frame_ == ImGui::GetFrameCount() && drawn_path_ == path;
  bool down = ImGui::IsKeyPressed('J') || (io.KeyCtrl && pressed(ImGuiKey_DownArrow));
  bool up = ImGui::IsKeyPressed('K') || (io.KeyCtrl && pressed(ImGuiKey_UpArrow));
  if ((down || up) && list) {
    if (!rows.empty()) cursor = std::clamp(cursor + (down ? 1 : -1), 0, static_cast<int>(rows.size()) - 1);
    cursor_moved_ = true;
    return;
  }
  if (io.KeyCtrl || io.KeyAlt) return;
  if (pressed(ImGuiKey_Space) && list && !rows.empty()) return toggle(s, path, rows[static_cast<size_t>(std::clamp(cursor, 0, static_cast<int>(rows.size()) - 1))]);
  if (ImGui::IsKeyPressed('/', false) && list) {
    focus_filter = true;
    return;
  }
  if (ImGui::IsKeyPressed('N', false)) {  // the next phrase with a pending suggestion
    const Suggestions* sg = s.suggestions();
    if (auto next = sg ? next_pending(*sg, s.doc.tree(), path) : std::nullopt) s.selection.select_phrase(*next), cursor = 0;
    else s.status.info(sg ? "no phrase has a pending suggestion" : "no suggestions yet (S suggests, with a model loaded)");
  }
  if (focus == "tree") return;  // it answers the phrase keys itself
  if (!(focus == "inference" && pressed(ImGuiKey_Home)) && phrase_navigation_keys(s)) {
    cursor = 0;
    return;
  }
  if (ImGui::IsKeyPressed('A', false)) io.KeyShift ? (void)s.accept_all() : (void)s.accept_phrase(path);
  else if (ImGui::IsKeyPressed('R', false)) s.reject(path);
  else if (ImGui::IsKeyPressed('S', false)) suggested_for.clear(), s.suggest();
}

}  // namespace hdcg::viz
