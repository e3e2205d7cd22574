#include "viz/tree_panel.h"

#include <algorithm>
#include <cstdio>
#include <cstring>

#include "annotator/annotation.h"
#include "viz/layout.h"

namespace hdcg::viz {

namespace {

// The Penn Treebank tags and the phrase labels the corpora use, for the combos.
constexpr const char* kTags[] = {"CC", "CD", "DT", "EX", "IN", "JJ", "JJR", "JJS", "MD", "NN", "NNS", "NNP", "NNPS", "PDT",
                                 "POS", "PRP", "PRP$", "RB", "RBR", "RBS", "RP", "TO", "UH", "VB", "VBD", "VBG", "VBN", "VBP",
                                 "VBZ", "WDT", "WP", "WP$", "WRB"};
constexpr const char* kLabels[] = {"VP", "NP", "PP", "SBAR", "S", "ADJP", "ADVP", "PRT", "WHNP", "WHADVP", "QP", "NX", "FRAG"};

void copy_to(char* buf, size_t n, const std::string& s) {
  std::snprintf(buf, n, "%s", s.c_str());
}

bool no_text_input() { return !ImGui::GetIO().WantTextInput; }

// One item of a phrase for the Group chips: a word's text or a child's label.
std::vector<std::string> item_names(const Phrase& p) {
  std::vector<std::string> out;
  size_t wi = 0, ci = 0;
  for (bool w : p.effective_layout()) out.push_back(w ? p.words[wi++].text : "[" + p.children[ci++].label + "]");
  return out;
}

}  // namespace

bool phrase_navigation_keys(Session& s) {
  if (!no_text_input() || ImGui::GetIO().KeyAlt || ImGui::GetIO().KeyCtrl || !s.doc.has_tree()) return false;
  const Phrase& root = s.doc.tree();
  Selection& sel = s.selection;
  std::optional<PhrasePath> to;
  PhrasePath cur = sel.phrase_selected && phrase_at(root, sel.phrase) ? sel.phrase : PhrasePath{};
  bool any = sel.phrase_selected;
  if (pressed(ImGuiKey_Home)) to = PhrasePath{};
  else if (pressed(ImGuiKey_UpArrow)) to = any ? parent_path(cur) : PhrasePath{};
  else if (pressed(ImGuiKey_DownArrow)) to = any ? first_child_path(root, cur) : PhrasePath{};
  else if (pressed(ImGuiKey_LeftArrow)) to = any ? sibling_path(root, cur, -1) : PhrasePath{};
  else if (pressed(ImGuiKey_RightArrow)) to = any ? sibling_path(root, cur, +1) : PhrasePath{};
  else return false;
  if (to) sel.select_phrase(*to);
  return true;
}

void TreePanel::draw(Session& s, PanelHost&) {
  const ExampleDocument& doc = s.doc;
  // The field follows the document unless the user is typing into it.
  bool focus_field = false;
  // Another document always refills it (the field is a new widget per document, so a field left active
  // never shows the last document's text).
  if (shown_opened != doc.opened() || (!ImGui::IsAnyItemActive() && shown_instruction != doc.example().instruction)) {
    // A new example (Ctrl+N) waits for its instruction: the keys go to the field at once; not one whose
    // instruction is being parsed already (the annotation queue's next sentence).
    focus_field = shown_opened != doc.opened() && !doc.has_tree() && shown_opened >= 0 && !s.task_running("parsing") &&
                  !s.queue.follows(s);
    copy_to(instruction, sizeof instruction, doc.example().instruction);
    shown_opened = doc.opened();
    shown_instruction = doc.example().instruction;
  }
  bool parsing = s.task_running("parsing");
  if (focus_field) ImGui::SetKeyboardFocusHere();
  ImGui::SetNextItemWidth(-1);
  ImGui::PushID(static_cast<int>(doc.opened()));
  bool go = ImGui::InputTextWithHint("##instruction", "type an instruction, e.g. go to the kitchen that is down the hall, and press Enter",
                                     instruction, sizeof instruction, ImGuiInputTextFlags_EnterReturnsTrue);
  ImGui::PopID();
  field_min = ImGui::GetItemRectMin(), field_max = ImGui::GetItemRectMax();
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("Enter parses it with the corpus's grammar: the n best parses, the first applied (undoable)");
  if (go && !parsing) {
    s.parse_instruction(instruction);
    shown_instruction = instruction;
  }
  if (parsing) ImGui::TextDisabled("parsing...");
  if (!doc.has_tree()) {
    ImGui::PushTextWrapPos(0);
    ImGui::TextDisabled("No instruction on this world yet: type one above and press Enter to parse it, or open an example from the corpus.");
    ImGui::PopTextWrapPos();
    return;
  }
  // The n best parses of what was typed.
  const auto& parses = s.parses();
  if (!parses.empty()) {
    ImGui::AlignTextToFramePadding();
    ImGui::TextDisabled("Parses:");
    const int picked_now = s.picked_parse();
    for (size_t i = 0; i < parses.size(); ++i) {
      char label[128];
      const char* model = parses[i].model_choice ? ", model's choice" : "";
      if (parses[i].fallback) std::snprintf(label, sizeof label, "flat##parse%zu", i);
      else if (!parses[i].backoff.empty()) std::snprintf(label, sizeof label, "%zu  (backoff, log P %.1f%s)##parse%zu", i + 1, parses[i].log_prob, model, i);
      else std::snprintf(label, sizeof label, "%zu  (log P %.1f%s)##parse%zu", i + 1, parses[i].log_prob, model, i);
      // The row wraps rather than hiding the last choices (the flat tree is always last): on the line of
      // the previous item when this one still fits before the window's right edge.
      const float w = ImGui::CalcTextSize(label, nullptr, true).x + ImGui::GetStyle().FramePadding.x * 2;
      const float right = ImGui::GetWindowPos().x + ImGui::GetWindowContentRegionMax().x;
      if (ImGui::GetItemRectMax().x + ImGui::GetStyle().ItemSpacing.x + w <= right) ImGui::SameLine();
      bool picked = static_cast<int>(i) == picked_now;
      if (picked) ImGui::PushStyleColor(ImGuiCol_Button, ImGui::GetStyleColorVec4(ImGuiCol_ButtonActive));
      if (ImGui::SmallButton(label)) s.pick_parse(static_cast<int>(i));
      if (picked) ImGui::PopStyleColor();
      if (ImGui::IsItemHovered()) {
        std::string tip = to_ptb(parses[i].tree);
        if (!parses[i].backoff.empty()) tip += "\nno exact parse: " + parses[i].backoff;
        if (parses[i].model_choice)
          tip += "\nthe model grounds this tree best: " + (parses[i].answer.empty() ? std::string("(nothing)") : parses[i].answer);
        ImGui::SetTooltip("%s", tip.c_str());
      }
    }
    if (picked_now < 0) {
      ImGui::SameLine();
      ImGui::TextDisabled("(edited)");
    }
  }
  const PhrasePath* sel = s.selection.phrase_selected ? &s.selection.phrase : nullptr;
  if (sel && !phrase_at(doc.tree(), *sel)) sel = nullptr;
  const std::vector<PhrasePath> pending = s.suggestions() ? pending_suggestions(*s.suggestions(), doc.tree()) : std::vector<PhrasePath>{};
  ImVec2 avail = ImGui::GetContentRegionAvail();
  // Side by side when there is room; else the edit column goes under the tree (both scroll).
  const bool stacked = avail.x < 480;
  float edit_w = stacked ? 0 : std::clamp(avail.x * 0.38f, 240.0f, 520.0f);
  ImVec2 tree_size = stacked ? ImVec2(0, std::max(90.0f, avail.y * 0.6f)) : ImVec2(avail.x - edit_w - 6, 0);
  if (ImGui::BeginChild("tree side", tree_size)) {
    if (ImGui::BeginTabBar("tree tabs")) {
      if (ImGui::BeginTabItem("Drawn")) {
        ImVec2 a = ImGui::GetContentRegionAvail();
        if (auto clicked = view.draw(doc.tree(), ImVec2(a.x, std::max(a.y, 80.0f)), sel, &pending)) s.selection.select_phrase(*clicked);
        ImGui::EndTabItem();
      }
      if (ImGui::BeginTabItem("Outline")) {
        if (ImGui::BeginChild("outline")) {
          PhrasePath clicked;
          clicked.push_back(-1);
          std::optional<PhrasePath> now = sel ? std::optional<PhrasePath>(*sel) : std::nullopt;
          tree_outline(doc.tree(), sel, &clicked, &pending, now != outline_selected_);  // the keys' phrase kept in sight
          outline_selected_ = now;
          if (clicked.empty() || clicked[0] != -1) s.selection.select_phrase(clicked);
        }
        ImGui::EndChild();
        ImGui::EndTabItem();
      }
      ImGui::EndTabBar();
    }
  }
  ImGui::EndChild();
  if (!stacked) ImGui::SameLine();
  if (ImGui::BeginChild("tree edit", ImVec2(0, 0))) edit_column(s);
  ImGui::EndChild();
  if (ImGui::IsWindowFocused(ImGuiFocusedFlags_ChildWindows)) keys(s);
  // Edits chosen while drawing run now: the tree they replace is no longer read this frame.
  if (act_) {
    auto a = std::move(act_);
    act_ = nullptr;
    a(s);
  }
}

void TreePanel::edit_column(Session& s) {
  const Phrase& root = s.doc.tree();
  // The selected phrase, else the root (as the Annotation panel does).
  const PhrasePath path = s.selection.phrase_selected && phrase_at(root, s.selection.phrase) ? s.selection.phrase : PhrasePath{};
  const Phrase* p = phrase_at(root, path);
  ImGui::PushTextWrapPos(0);
  {
    ImGui::Text("%s", p->label.c_str());
    ImGui::SameLine();
    ImGui::TextDisabled("\"%s\"", p->text().c_str());
    // Relabel.
    ImGui::SetNextItemWidth(90);
    if (ImGui::BeginCombo("label", p->label.c_str())) {
      for (const char* l : kLabels)
        if (ImGui::Selectable(l, p->label == l))
          act_ = [path, l](Session& ss) { ss.edit_tree([&](const Phrase& t) { return relabel_phrase(t, path, l); }, std::string("relabel as ") + l); };
      ImGui::EndCombo();
    }
    ImGui::SameLine();
    ImGui::SetNextItemWidth(70);
    if (ImGui::InputTextWithHint("##other label", "other", label_edit, sizeof label_edit, ImGuiInputTextFlags_EnterReturnsTrue)) {
      std::string l = label_edit;
      act_ = [path, l](Session& ss) { ss.edit_tree([&](const Phrase& t) { return relabel_phrase(t, path, l); }, "relabel as " + l); };
      label_edit[0] = 0;
    }
    // Retag its words.
    for (size_t i = 0; i < p->words.size(); ++i) {
      ImGui::PushID(static_cast<int>(i));
      ImGui::AlignTextToFramePadding();
      ImGui::Text("%s", p->words[i].text.c_str());
      ImGui::SameLine(std::max(ImGui::GetCursorPosX(), 90.0f));
      ImGui::SetNextItemWidth(80);
      if (ImGui::BeginCombo("##pos", p->words[i].pos.c_str())) {
        for (const char* t : kTags)
          if (ImGui::Selectable(t, p->words[i].pos == t)) {
            int wi = static_cast<int>(i);
            std::string what = "retag '" + p->words[i].text + "' as " + t;
            act_ = [path, wi, t, what](Session& ss) { ss.edit_tree([&](const Phrase& tr) { return retag_word(tr, path, wi, t); }, what); };
          }
        ImGui::EndCombo();
      }
      ImGui::PopID();
    }
    // Group: choose a run of items (click, Shift+click), then Group.
    if (group_for != path) group_first = group_last = -1, group_for = path;
    auto names = item_names(*p);
    ImGui::TextDisabled("items: click, Shift+click a run, G groups it");
    for (size_t i = 0; i < names.size(); ++i) {
      if (i) ImGui::SameLine();
      bool in = group_first >= 0 && static_cast<int>(i) >= group_first && static_cast<int>(i) <= group_last;
      if (in) ImGui::PushStyleColor(ImGuiCol_Button, ImGui::GetStyleColorVec4(ImGuiCol_ButtonActive));
      ImGui::PushID(static_cast<int>(i) + 1000);
      if (ImGui::SmallButton(names[i].c_str())) {
        int k = static_cast<int>(i);
        if (ImGui::GetIO().KeyShift && group_first >= 0) group_first = std::min(group_first, k), group_last = std::max(group_last, k);
        else group_first = group_last = k;
      }
      ImGui::PopID();
      if (in) ImGui::PopStyleColor();
      if (ImGui::GetContentRegionAvail().x < 60 && i + 1 < names.size()) ImGui::NewLine();
    }
    ImGui::SetNextItemWidth(70);
    if (ImGui::BeginCombo("##group label", group_label)) {
      for (const char* l : kLabels)
        if (ImGui::Selectable(l, std::strcmp(group_label, l) == 0)) copy_to(group_label, sizeof group_label, l);
      ImGui::EndCombo();
    }
    same_line_if_fits(button_width("Group (G)"));
    ImGui::BeginDisabled(group_first < 0);
    if (ImGui::Button("Group (G)")) act_ = [this](Session& ss) { group(ss); };
    ImGui::EndDisabled();
    same_line_if_fits(button_width("Dissolve (Del)"));
    ImGui::BeginDisabled(path.empty());
    if (ImGui::Button("Dissolve (Del)")) {
      std::string what = "dissolve " + p->label;
      act_ = [path, what](Session& ss) {
        PhrasePath parent = *parent_path(path);
        ss.edit_tree([&](const Phrase& t) { return dissolve_phrase(t, path); }, what, &parent);
      };
    }
    // Boundaries.
    auto edge = [&](const char* label, int side, bool grow, const char* tip) {
      ImGui::SameLine();
      if (ImGui::SmallButton(label))
        act_ = [path, side, grow](Session& ss) {
          PhrasePath moved;
          ss.edit_tree([&](const Phrase& t) { return move_boundary(t, path, side, grow, &moved); },
                       std::string(grow ? "grow " : "shrink ") + (side < 0 ? "left edge" : "right edge"), &moved);
        };
      if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", tip);
    };
    ImGui::TextDisabled("edges:");
    edge("<+", -1, true, "take the item on the left into this phrase (Alt+Left)");
    edge("+>", -1, false, "give this phrase's first item back to its parent (Alt+Shift+Left)");
    edge("<-", 1, false, "give this phrase's last item back to its parent (Alt+Shift+Right)");
    edge("->", 1, true, "take the item on the right into this phrase (Alt+Right)");
    ImGui::EndDisabled();
  }
  ImGui::PopTextWrapPos();
  // The bracket text, editable.
  ImGui::Separator();
  ImGui::TextDisabled("PTB brackets (edit, then Enter):");
  if (ptb_revision != s.doc.revision() && !ptb_active) {
    std::string text = to_ptb_indented(root);
    if (text.size() >= sizeof ptb) text = to_ptb(root);  // a huge tree: one line (the field holds 8 KB)
    ptb_too_long = text.size() >= sizeof ptb;
    ptb_error = ptb_too_long ? "the bracket text is longer than the field holds (8 KB): edit the drawn tree" : "";
    copy_to(ptb, sizeof ptb, text);
    ptb_revision = s.doc.revision();
  }
  bool enter = ImGui::InputTextMultiline("##ptb", ptb, sizeof ptb, ImVec2(-1, std::max(60.0f, ImGui::GetContentRegionAvail().y - 30)),
                                         ImGuiInputTextFlags_EnterReturnsTrue | ImGuiInputTextFlags_CtrlEnterForNewLine |
                                             (ptb_too_long ? ImGuiInputTextFlags_ReadOnly : 0));
  ptb_min = ImGui::GetItemRectMin(), ptb_max = ImGui::GetItemRectMax();
  ptb_active = ImGui::IsItemActive();
  bool edited = ImGui::IsItemEdited(), done = enter || ImGui::IsItemDeactivatedAfterEdit();
  if (edited || done) {
    try {
      Phrase t = tree_from_ptb(root, ptb);
      ptb_error.clear();
      if (done) {
        std::string text = ptb;
        act_ = [text](Session& ss) { ss.edit_tree([&](const Phrase& old) { return tree_from_ptb(old, text); }, "edit the bracket text"); };
        ptb_revision = -1;
      }
    } catch (const PtbError& e) {
      std::string text = ptb;
      size_t at = std::min(e.offset, text.size()), nl = at ? text.rfind('\n', at - 1) : std::string::npos;
      long line = 1 + std::count(text.begin(), text.begin() + static_cast<long>(at), '\n');
      size_t column = at - (nl == std::string::npos ? 0 : nl + 1) + 1;
      ptb_error = "line " + std::to_string(line) + ", column " + std::to_string(column) + ": " + e.what();
    }
  }
  if (!ptb_error.empty()) {
    // Said of the text, not of the example: the tree (what a save writes) is unchanged until the text parses.
    ImGui::PushTextWrapPos(0);
    ImGui::TextColored(ImVec4(1, 0.45f, 0.4f, 1), "%s%s", ptb_too_long ? "" : "not applied, the tree is unchanged: ", ptb_error.c_str());
    ImGui::PopTextWrapPos();
    if (!ptb_too_long && !ptb_active) {
      ImGui::SameLine();
      if (ImGui::SmallButton("Restore the tree's text")) ptb_revision = -1;
    }
  }
}

void TreePanel::group(Session& s) {
  if (!s.selection.phrase_selected || group_first < 0) {
    s.status.warn("choose the items to group first (click them in the edit column)");
    return;
  }
  PhrasePath path = s.selection.phrase, made;
  std::string l = group_label;
  int a = group_first, b = group_last;
  if (s.edit_tree([&](const Phrase& t) { return group_items(t, path, a, b, l, &made); }, "group as " + l, &made).empty())
    group_first = group_last = -1;
}

void TreePanel::keys(Session& s) {
  ImGuiIO& io = ImGui::GetIO();
  if (!no_text_input() || !s.doc.has_tree()) return;
  if (pressed(ImGuiKey_Escape)) {
    s.selection.phrase_selected = false;
    return;
  }
  if (io.KeyAlt && s.selection.phrase_selected && !s.selection.phrase.empty()) {
    int side = pressed(ImGuiKey_LeftArrow) ? -1 : pressed(ImGuiKey_RightArrow) ? 1 : 0;
    if (side) {
      bool grow = !io.KeyShift;
      PhrasePath path = s.selection.phrase, moved;
      s.edit_tree([&](const Phrase& t) { return move_boundary(t, path, side, grow, &moved); },
                  std::string(grow ? "grow " : "shrink ") + (side < 0 ? "left edge" : "right edge"), &moved);
    }
    return;
  }
  if (io.KeyCtrl) return;
  if (phrase_navigation_keys(s)) return;
  if (ImGui::IsKeyPressed('G', false)) group(s);
  // The suggestion keys (the checklist's J/K/Space are the Annotation panel's, wherever the focus is).
  PhrasePath at = s.selection.phrase_selected ? s.selection.phrase : PhrasePath{};
  if (ImGui::IsKeyPressed('A', false)) io.KeyShift ? (void)s.accept_all() : (void)s.accept_phrase(at);
  if (ImGui::IsKeyPressed('R', false)) s.reject(at);
  if (ImGui::IsKeyPressed('S', false)) s.suggest();
  if (pressed(ImGuiKey_Delete) && s.selection.phrase_selected && !s.selection.phrase.empty()) {
    PhrasePath path = s.selection.phrase, parent = *parent_path(s.selection.phrase);
    s.edit_tree([&](const Phrase& t) { return dissolve_phrase(t, path); }, "dissolve a phrase", &parent);
  }
}

}  // namespace hdcg::viz
