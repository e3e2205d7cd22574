#include "viz/tree_view.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "core/schema.h"

namespace hdcg::viz {

namespace {

// Layout metrics, in unscaled pixels.
constexpr float kPadX = 5, kPadY = 3;  // text inside a box
constexpr float kLineGap = 1;          // between a box's two lines
// View metrics.
constexpr float kMargin = 8;           // screen pixels around the tree
constexpr float kMinZoom = 0.25f, kMaxZoom = 4.0f;
constexpr float kStep = 1.25f;         // "-" / "+" buttons and keys
constexpr float kWheelStep = 1.1f;     // per Ctrl+wheel notch

float line_height(const std::function<ImVec2(const std::string&)>& measure) { return measure("Ag").y; }
float box_height(float line_h, int lines) { return 2 * kPadY + static_cast<float>(lines) * line_h + (lines > 1 ? kLineGap : 0); }
float row_pitch(float line_h, float gap) { return box_height(line_h, 2) + 2 * gap; }

struct Layouter {
  const std::function<ImVec2(const std::string&)>& measure;
  float gap, line_h, pitch;
  std::vector<TreeNodeBox>& out;

  // Lays out p's subtree from x0 on; returns the right edge of its span.
  float lay(const Phrase& p, PhrasePath& path, int depth, int parent, float x0) {
    const size_t me = out.size();
    const std::string summary = grounding_summary(p);
    const float y0 = static_cast<float>(depth) * pitch;
    out.push_back({path, false, -1, 0, y0, 0, y0 + box_height(line_h, summary.empty() ? 1 : 2), parent, p.label});
    const float w = std::max(measure(p.label).x, summary.empty() ? 0.0f : measure(summary).x) + 2 * kPadX;
    const float wy0 = y0 + pitch, wy1 = wy0 + box_height(line_h, 2);
    float cursor = x0, first = 0, last = 0;
    bool any = false;
    size_t wi = 0, ci = 0;
    for (bool is_word : p.effective_layout()) {
      float centre;
      if (is_word) {
        const Word& word = p.words[wi];
        const float bw = std::max(measure(word.text).x, measure(word.pos).x) + 2 * kPadX;
        out.push_back({path, true, static_cast<int>(wi), cursor + gap / 2, wy0, cursor + gap / 2 + bw, wy1,
                       static_cast<int>(me), word.text});
        centre = cursor + gap / 2 + bw / 2;
        cursor += bw + gap;
        ++wi;
      } else {
        const size_t child = out.size();
        path.push_back(static_cast<int>(ci));
        cursor = lay(p.children[ci], path, depth + 1, static_cast<int>(me), cursor);
        path.pop_back();
        centre = (out[child].x0 + out[child].x1) / 2;
        ++ci;
      }
      if (!any) first = centre;
      last = centre;
      any = true;
    }
    const float half = w / 2 + gap / 2;  // the phrase's box and its share of the gap
    float cx = any ? (first + last) / 2 : x0 + half;
    // A box wider than its children pushes them right, keeping it centred over them.
    if (const float shift = x0 - (cx - half); shift > 0) {
      for (size_t k = me + 1; k < out.size(); ++k) out[k].x0 += shift, out[k].x1 += shift;
      cx += shift;
      cursor += shift;
    }
    out[me].x0 = cx - w / 2;
    out[me].x1 = cx + w / 2;
    return std::max(cursor, cx + half);
  }
};

bool listed(const std::vector<PhrasePath>* v, const PhrasePath& p) { return v && std::find(v->begin(), v->end(), p) != v->end(); }

void outline(const Phrase& p, PhrasePath& path, const PhrasePath* selected, PhrasePath* clicked, const std::vector<PhrasePath>* pending,
             bool scroll) {
  std::string label = p.label + "  \"" + p.text() + "\"";
  ImGuiTreeNodeFlags flags = ImGuiTreeNodeFlags_DefaultOpen | ImGuiTreeNodeFlags_SpanAvailWidth;
  if (clicked) flags |= ImGuiTreeNodeFlags_OpenOnArrow | ImGuiTreeNodeFlags_OpenOnDoubleClick;
  if (selected && *selected == path) flags |= ImGuiTreeNodeFlags_Selected;
  bool open = ImGui::TreeNodeEx(&p, flags, "%s", label.c_str());
  if (scroll && selected && *selected == path && !ImGui::IsItemVisible()) ImGui::SetScrollHereY(0.3f);
  if (clicked && ImGui::IsItemClicked() && !ImGui::IsItemToggledOpen()) *clicked = path;
  if (listed(pending, path)) {
    ImGui::SameLine();
    ImGui::TextColored(ImVec4(0.78f, 0.6f, 1.0f, 1.0f), "suggestion");
  }
  if (open) {
    for (const auto& g : p.groundings) ImGui::BulletText("%s", g.str().c_str());
    if (!p.rules.empty()) {
      std::string rs;
      for (const auto& r : p.rules) rs += (rs.empty() ? "" : "  ") + r.str();
      ImGui::TextDisabled("rules%s: %s", p.rules_override ? " (set by hand)" : "", rs.c_str());
    }
    if (!p.reviewed) {
      ImGui::TextColored(ImVec4(0.75f, 0.55f, 1, 1), "(model, unreviewed)");
    }
    for (size_t i = 0; i < p.children.size(); ++i) {
      path.push_back(static_cast<int>(i));
      outline(p.children[i], path, selected, clicked, pending, scroll);
      path.pop_back();
    }
    ImGui::TreePop();
  }
}

std::string tooltip(const Phrase& p) {
  std::string tip = p.label + "  \"" + p.text() + "\"";
  if (p.groundings.empty()) tip += "\nno groundings";
  for (const auto& g : p.groundings) tip += "\n  " + g.str();
  if (!p.rules.empty()) tip += p.rules_override ? "\nrules (set by hand):" : "\nrules:";
  for (const auto& r : p.rules) tip += "\n  " + r.str();
  if (!p.reviewed) tip += "\nproposed by a model, not yet reviewed";
  return tip;
}

}  // namespace

std::string grounding_summary(const Phrase& p) {
  if (p.groundings.empty()) return "";
  // A set of members longer than a short label stands as its size ("container(group,12 members)"): H2SL's
  // ids ("O10-cube-cube-base") make a row of twelve 200 characters wide. The tooltip names them all.
  const Constituent& first = p.groundings[0];
  std::string s = first.kind + "(";
  for (size_t a = 0; a < first.args.size(); ++a) {
    const std::string& v = first.args[a];
    const size_t members = split_members(v).size();
    s += (a ? "," : "") + (members > 1 && v.size() > 24 ? std::to_string(members) + " members" : v);
  }
  s += ")";
  if (p.groundings.size() > 1) s += " +" + std::to_string(p.groundings.size() - 1);
  return s;
}

void tree_outline(const Phrase& root, const PhrasePath* selected, PhrasePath* clicked, const std::vector<PhrasePath>* pending,
                  bool scroll_to_selected) {
  PhrasePath path;
  outline(root, path, selected, clicked, pending, scroll_to_selected);
}

std::vector<TreeNodeBox> layout_tree(const Phrase& root, const std::function<ImVec2(const std::string&)>& measure,
                                     float gap) {
  std::vector<TreeNodeBox> out;
  out.reserve(root.phrase_count() + root.word_count());
  const float lh = line_height(measure);
  Layouter l{measure, gap, lh, row_pitch(lh, gap), out};
  PhrasePath path;
  l.lay(root, path, 0, -1, 0);
  return out;
}

ImVec2 layout_extent(const std::vector<TreeNodeBox>& boxes, float gap) {
  ImVec2 e(0, 0);
  for (const auto& b : boxes) e.x = std::max(e.x, b.x1 + gap / 2), e.y = std::max(e.y, b.y1);
  return e;
}

ImVec2 TreeView::to_screen(ImVec2 p) const { return ImVec2(origin.x + p.x * zoom, origin.y + p.y * zoom); }
ImVec2 TreeView::to_layout(ImVec2 s) const { return ImVec2((s.x - origin.x) / zoom, (s.y - origin.y) / zoom); }

std::optional<PhrasePath> TreeView::draw(const Phrase& root, ImVec2 size, const PhrasePath* selected,
                                         const std::vector<PhrasePath>* pending) {
  std::optional<PhrasePath> clicked;
  const auto measure = [](const std::string& s) { return ImGui::CalcTextSize(s.c_str()); };
  const std::vector<TreeNodeBox> boxes = layout_tree(root, measure, gap);
  const ImVec2 ext = layout_extent(boxes, gap);
  const bool fresh = !has_shown_ || !(root == shown_);
  if (fresh) shown_ = root, has_shown_ = true;

  ImGui::PushStyleVar(ImGuiStyleVar_WindowPadding, ImVec2(0, 0));
  ImGui::BeginChild("##tree_view", size, true, ImGuiWindowFlags_MenuBar | ImGuiWindowFlags_HorizontalScrollbar);
  ImGui::PopStyleVar();

  // Requests this frame: toolbar, keys, Ctrl+wheel.
  float want = zoom;
  bool fit_now = fit_pending;
  fit_pending = false;
  if (ImGui::BeginMenuBar()) {
    if (ImGui::Button("-")) want = zoom / kStep;
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("Zoom out (-, Ctrl+wheel)");
    if (ImGui::Button("+")) want = zoom * kStep;
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("Zoom in (+, Ctrl+wheel)");
    if (ImGui::Button("Fit")) fit_now = true;
    fit_button_min = ImGui::GetItemRectMin(), fit_button_max = ImGui::GetItemRectMax();
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("Show the whole tree (f)");
    ImGui::TextDisabled("%d%%", static_cast<int>(std::lround(zoom * 100)));
    ImGui::EndMenuBar();
  }
  const ImGuiIO& io = ImGui::GetIO();
  const ImVec2 start = ImGui::GetCursorScreenPos();  // content start: the view's corner minus the scroll
  const ImVec2 avail = ImGui::GetContentRegionAvail();
  const ImVec2 scroll(ImGui::GetScrollX(), ImGui::GetScrollY());
  const ImVec2 view(start.x + scroll.x, start.y + scroll.y);
  const bool hovered = ImGui::IsWindowHovered();
  ImVec2 about(view.x + avail.x / 2, view.y + avail.y / 2);
  if (hovered && io.KeyCtrl && io.MouseWheel != 0) {
    want = zoom * std::pow(kWheelStep, io.MouseWheel);
    about = io.MousePos;
  }
  if ((hovered || ImGui::IsWindowFocused()) && !io.WantTextInput && !io.KeyCtrl)
    for (ImWchar c : io.InputQueueCharacters) {
      if (c == '+' || c == '=') want *= kStep;
      if (c == '-') want /= kStep;
      if (c == '1') want = 1;
      if (c == 'f' || c == 'F') fit_now = true;
    }

  // The new view: zoom and scroll.
  ImVec2 next = scroll;
  // The view without scrollbars: what a fitted tree has.
  const float bar = ImGui::GetStyle().ScrollbarSize;
  const ImVec2 full(avail.x + (ImGui::GetScrollMaxY() > 0 ? bar : 0), avail.y + (ImGui::GetScrollMaxX() > 0 ? bar : 0));
  if (fresh) {
    next = ImVec2(0, 0);
    if (ext.x * zoom + 2 * kMargin > full.x) {
      float fx = (full.x - 2 * kMargin) / std::max(ext.x, 1.0f);
      if (ext.y * fx + 2 * kMargin > full.y) fx = (full.x - bar - 2 * kMargin) / std::max(ext.x, 1.0f);
      zoom = std::clamp(fx, 0.5f, 1.0f);
    }
    want = zoom;
  }
  if (hovered && ImGui::IsMouseClicked(ImGuiMouseButton_Middle)) panning_ = true;
  if (!ImGui::IsMouseDown(ImGuiMouseButton_Middle)) panning_ = false;
  if (panning_) next = ImVec2(next.x - io.MouseDelta.x, next.y - io.MouseDelta.y);
  if (fit_now) {
    const float fx = (full.x - 2 * kMargin) / std::max(ext.x, 1.0f), fy = (full.y - 2 * kMargin) / std::max(ext.y, 1.0f);
    zoom = std::clamp(std::min(fx, fy), kMinZoom, std::max(kMinZoom, fit_max_zoom));
    next = ImVec2(0, 0);
  } else if (want = std::clamp(want, kMinZoom, kMaxZoom); want != zoom) {
    // Keep the layout point under `about` where it is.
    const ImVec2 o(view.x + kMargin - next.x, view.y + kMargin - next.y);
    const ImVec2 l((about.x - o.x) / zoom, (about.y - o.y) / zoom);
    next = ImVec2(kMargin + l.x * want - (about.x - view.x), kMargin + l.y * want - (about.y - view.y));
    zoom = want;
  }
  content = ImVec2(ext.x * zoom + 2 * kMargin, ext.y * zoom + 2 * kMargin);
  // Whole pixels, as ImGui keeps its scroll.
  next.x = std::floor(std::clamp(next.x, 0.0f, std::max(0.0f, content.x - avail.x)));
  next.y = std::floor(std::clamp(next.y, 0.0f, std::max(0.0f, content.y - avail.y)));
  if (next.x != scroll.x) ImGui::SetScrollX(next.x);
  if (next.y != scroll.y) ImGui::SetScrollY(next.y);
  // Drawn at the new scroll already; ImGui applies it from the next frame.
  origin = ImVec2(view.x + kMargin - next.x, view.y + kMargin - next.y);
  view_min = view;
  view_max = ImVec2(view.x + avail.x, view.y + avail.y);

  // One item spans the tree: hover and clicks.
  const bool pressed = ImGui::InvisibleButton("##tree", ImVec2(std::max(content.x, 1.0f), std::max(content.y, 1.0f)));
  const bool item_hovered = ImGui::IsItemHovered();
  const TreeNodeBox* hit = nullptr;
  if (item_hovered || pressed) {
    const ImVec2 m = to_layout(io.MousePos);
    for (const auto& b : boxes)
      if (!b.is_word && m.x >= b.x0 && m.x <= b.x1 && m.y >= b.y0 && m.y <= b.y1) hit = &b;
  }
  if (pressed && hit) clicked = hit->path;
  if (item_hovered && hit && !panning_)
    if (const Phrase* p = phrase_at(root, hit->path)) ImGui::SetTooltip("%s", tooltip(*p).c_str());

  // Edges under boxes; text at the zoomed font size.
  ImDrawList* dl = ImGui::GetWindowDrawList();
  ImFont* font = ImGui::GetFont();
  const float fs = ImGui::GetFontSize() * zoom, lh = line_height(measure) * zoom;
  const float round = 4 * zoom, edge = std::max(1.0f, 1.5f * zoom);
  for (const auto& b : boxes)
    if (b.parent >= 0) {
      const TreeNodeBox& pa = boxes[static_cast<size_t>(b.parent)];
      dl->AddLine(to_screen(ImVec2((pa.x0 + pa.x1) / 2, pa.y1)), to_screen(ImVec2((b.x0 + b.x1) / 2, b.y0)),
                  IM_COL32(120, 125, 135, 255), edge);
    }
  auto text = [&](const std::string& s, float cx, float y, ImU32 col) {
    const float w = ImGui::CalcTextSize(s.c_str()).x * zoom;
    dl->AddText(font, fs, ImVec2(cx - w / 2, y), col, s.c_str());
  };
  for (const auto& b : boxes) {
    const ImVec2 a = to_screen(ImVec2(b.x0, b.y0)), z = to_screen(ImVec2(b.x1, b.y1));
    const float cx = (a.x + z.x) / 2, line1 = a.y + kPadY * zoom, line2 = line1 + lh + kLineGap * zoom;
    if (b.is_word) {
      dl->AddRectFilled(a, z, IM_COL32(34, 36, 40, 255), round);
      const Phrase* p = phrase_at(root, b.path);
      text(b.text, cx, line1, IM_COL32(250, 215, 120, 255));
      if (p && static_cast<size_t>(b.word_index) < p->words.size())
        text(p->words[static_cast<size_t>(b.word_index)].pos, cx, line2, IM_COL32(150, 150, 150, 255));
      continue;
    }
    const Phrase* p = phrase_at(root, b.path);
    const bool grounded = p && !p->groundings.empty();
    // A model's proposal not yet reviewed by a person is purple; a grounded phrase blue.
    const ImU32 fill = p && !p->reviewed ? IM_COL32(112, 64, 150, 255) : grounded ? IM_COL32(46, 98, 150, 255) : IM_COL32(60, 64, 72, 255);
    dl->AddRectFilled(a, z, fill, round);
    if (&b == hit) dl->AddRect(a, z, IM_COL32(200, 200, 210, 255), round);
    if (selected && b.path == *selected)
      dl->AddRect(ImVec2(a.x - 2, a.y - 2), ImVec2(z.x + 2, z.y + 2), IM_COL32(255, 200, 60, 255), round + 2, 0, 2.0f);
    if (listed(pending, b.path))  // a model's suggestion waits here (A accepts, R rejects, N goes to the next)
      dl->AddCircleFilled(ImVec2(z.x - 5 * zoom, a.y + 5 * zoom), 3.5f * zoom, IM_COL32(200, 153, 255, 255));
    text(b.text, cx, line1, IM_COL32(240, 240, 240, 255));
    if (grounded) text(grounding_summary(*p), cx, line2, IM_COL32(170, 210, 255, 255));
  }
  ImGui::EndChild();
  return clicked;
}

}  // namespace hdcg::viz
