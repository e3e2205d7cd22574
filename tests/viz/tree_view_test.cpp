// The drawn parse tree: its layout never overlaps, and the view is driven headless as a person uses it.
#include "viz/tree_view.h"

#include <gtest/gtest.h>
#include <imgui_internal.h>

#include <cmath>
#include <string>
#include <vector>

#include "ui_driver.h"

using namespace hdcg;
using hdcg::PhrasePath;
using viz::TreeNodeBox;

namespace {

// "go to the kitchen that is down the hall past the office near the lobby
// beside the stairs and pick up the red box on the table by the window in
// the corner":
// right-branching, with NPs, PPs, an SBAR, a coordination; 33 phrases.
Phrase long_tree() {
  Phrase t = parse_ptb(
      "(S (VP (VP (VB go) (PP (TO to) (NP (NP (DT the) (NN kitchen)) (SBAR (WHNP (WDT that)) (S (VP (VBZ is)"
      " (ADVP (RB down) (NP (NP (DT the) (NN hall)) (PP (IN past) (NP (NP (DT the) (NN office)) (PP (IN near)"
      " (NP (NP (DT the) (NN lobby)) (PP (IN beside) (NP (DT the) (NNS stairs))))))))))))))) (CC and)"
      " (VP (VB pick) (PRT (RP up)) (NP (NP (DT the) (JJ red) (NN box)) (PP (IN on) (NP (NP (DT the) (NN table))"
      " (PP (IN by) (NP (NP (DT the) (NN window)) (PP (IN in) (NP (DT the) (NN corner)))))))))))");
  Phrase* kitchen = &t.children[0].children[0].children[0].children[0].children[0];  // NP "the kitchen"
  kitchen->groundings = {parse_constituent("region(r1)")};
  kitchen->rules = {parse_rule("region_type:kitchen")};
  Phrase* hall = &t.children[0].children[0].children[0].children[0];  // NP "the kitchen that is ..."
  hall->groundings = {parse_constituent("region(r1)"), parse_constituent("spatial_relation(down,r5)")};
  t.children[0].children[0].groundings = {parse_constituent("goal(r1)")};  // VP "go to ..."
  return t;
}

bool overlap(const TreeNodeBox& a, const TreeNodeBox& b) {
  return a.x0 < b.x1 && b.x0 < a.x1 && a.y0 < b.y1 && b.y0 < a.y1;
}

// Every pair of boxes, reported by text when they overlap.
std::vector<std::string> overlaps(const std::vector<TreeNodeBox>& boxes) {
  std::vector<std::string> out;
  for (size_t i = 0; i < boxes.size(); ++i)
    for (size_t j = i + 1; j < boxes.size(); ++j)
      if (overlap(boxes[i], boxes[j])) out.push_back(boxes[i].text + " / " + boxes[j].text);
  return out;
}

ImVec2 centre(const TreeNodeBox& b) { return ImVec2((b.x0 + b.x1) / 2, (b.y0 + b.y1) / 2); }

// A monospace stand-in for a font: layout_tree needs no ImGui.
ImVec2 mono(const std::string& s) { return ImVec2(7.0f * static_cast<float>(s.size()), 13); }

const TreeNodeBox& box_of(const std::vector<TreeNodeBox>& boxes, const PhrasePath& path) {
  for (const auto& b : boxes)
    if (!b.is_word && b.path == path) return b;
  throw std::runtime_error("no box for the path");
}

// The layout with ImGui's own font metrics, measured inside a frame.
std::vector<TreeNodeBox> imgui_layout(test::UiDriver& ui, const Phrase& t) {
  std::vector<TreeNodeBox> boxes;
  ui.frame([&] { boxes = viz::layout_tree(t, [](const std::string& s) { return ImGui::CalcTextSize(s.c_str()); }); });
  return boxes;
}

}  // namespace

// [SECTION] Layout

TEST(TreeLayout, ALongSentenceHasNoOverlappingBoxesWithImGuisFont) {
  test::UiDriver ui;
  Phrase t = long_tree();
  ASSERT_EQ(t.phrase_count(), 33u);
  std::vector<TreeNodeBox> boxes = imgui_layout(ui, t);
  ASSERT_EQ(boxes.size(), t.phrase_count() + t.word_count());
  EXPECT_EQ(overlaps(boxes), std::vector<std::string>{});
  const ImVec2 ext = viz::layout_extent(boxes);
  for (const auto& b : boxes) EXPECT_TRUE(b.x0 >= 0 && b.y0 >= 0 && b.x1 <= ext.x && b.y1 <= ext.y) << b.text;
  ui.frame([&] {
    for (const auto& b : boxes) {
      if (!b.is_word) continue;
      const Word& w = hdcg::phrase_at(t, b.path)->words[static_cast<size_t>(b.word_index)];
      EXPECT_GE(b.x1 - b.x0, ImGui::CalcTextSize(w.text.c_str()).x) << w.text;
      EXPECT_GE(b.x1 - b.x0, ImGui::CalcTextSize(w.pos.c_str()).x) << w.pos;
    }
  });
}

TEST(TreeLayout, ParentsLieAboveTheirChildrenAndAreCentredOverThem) {
  test::UiDriver ui;
  Phrase t = long_tree();
  std::vector<TreeNodeBox> boxes = imgui_layout(ui, t);
  ASSERT_FALSE(boxes.empty());
  EXPECT_EQ(boxes[0].parent, -1);
  EXPECT_EQ(boxes[0].path, PhrasePath{});
  for (size_t i = 0; i < boxes.size(); ++i) {
    const TreeNodeBox& b = boxes[i];
    if (!b.is_word) {
      const Phrase* p = hdcg::phrase_at(t, b.path);
      ASSERT_NE(p, nullptr);
      EXPECT_EQ(b.text, p->label);
      // Centred over its first and last item.
      std::vector<size_t> kids;
      for (size_t j = 0; j < boxes.size(); ++j)
        if (boxes[j].parent == static_cast<int>(i)) kids.push_back(j);
      ASSERT_EQ(kids.size(), p->words.size() + p->children.size());
      EXPECT_NEAR(centre(b).x, (centre(boxes[kids.front()]).x + centre(boxes[kids.back()]).x) / 2, 0.01);
    }
    if (b.parent < 0) continue;
    const TreeNodeBox& pa = boxes[static_cast<size_t>(b.parent)];
    EXPECT_FALSE(pa.is_word);
    EXPECT_LT(pa.y1, b.y0) << pa.text << " over " << b.text;
  }
}

TEST(TreeLayout, LeavesReadTheSentenceLeftToRight) {
  test::UiDriver ui;
  Phrase t = long_tree();
  std::vector<TreeNodeBox> boxes = imgui_layout(ui, t);
  std::vector<const TreeNodeBox*> leaves;
  for (const auto& b : boxes)
    if (b.is_word) leaves.push_back(&b);
  std::vector<const Word*> yield = t.yield();
  ASSERT_EQ(leaves.size(), yield.size());
  for (size_t i = 0; i < leaves.size(); ++i) {
    EXPECT_EQ(leaves[i]->text, yield[i]->text);
    EXPECT_EQ(&hdcg::phrase_at(t, leaves[i]->path)->words[static_cast<size_t>(leaves[i]->word_index)], yield[i]);
    if (i) {
      EXPECT_LT(leaves[i - 1]->x1, leaves[i]->x0) << leaves[i - 1]->text << " then " << leaves[i]->text;
    }
  }
}

TEST(TreeLayout, AWideGroundingWidensItsSubtreeRatherThanOverlapping) {
  Phrase t = parse_ptb("(S (VP (VB put) (NP (DT the) (NN box)) (PP (IN on) (NP (DT the) (NN table)))))");
  std::vector<TreeNodeBox> before = viz::layout_tree(t, mono);
  Phrase& box = t.children[0].children[0];  // NP "the box", between "put" and the PP
  box.groundings = {parse_constituent("object(the_box_object_with_a_very_long_identifier)"),
                    parse_constituent("region(r1)")};
  EXPECT_EQ(viz::grounding_summary(box), "object(the_box_object_with_a_very_long_identifier) +1");
  std::vector<TreeNodeBox> after = viz::layout_tree(t, mono);
  EXPECT_EQ(overlaps(after), std::vector<std::string>{});
  const TreeNodeBox& np = box_of(after, {0, 0});
  // The box holds the summary on a second line, is wider than the words under it, and stays centred over them.
  EXPECT_GE(np.x1 - np.x0, mono(viz::grounding_summary(box)).x);
  EXPECT_GT(np.y1 - np.y0, box_of(before, {0, 0}).y1 - box_of(before, {0, 0}).y0);
  std::vector<const TreeNodeBox*> words;
  for (const auto& b : after)
    if (b.is_word && b.path == PhrasePath{0, 0}) words.push_back(&b);
  ASSERT_EQ(words.size(), 2u);
  EXPECT_GT(np.x1 - np.x0, words[1]->x1 - words[0]->x0);
  EXPECT_NEAR(centre(np).x, (centre(*words[0]).x + centre(*words[1]).x) / 2, 0.01);
  // Its neighbours keep clear by the gap: "put" on the left, the PP's subtree on the right.
  float pp_left = 1e9f;
  for (const auto& b : after) {
    if (b.text == "put") {
      EXPECT_LE(b.x1 + 12, np.x0 + 0.01);
    }
    if (b.path.size() >= 2 && b.path[1] == 1) pp_left = std::min(pp_left, b.x0);
  }
  EXPECT_GE(pp_left, np.x1 + 12 - 0.01);
  EXPECT_GT(viz::layout_extent(after).x, viz::layout_extent(before).x);
  for (const auto& b : after) EXPECT_GE(b.x0, 0) << b.text;
}

TEST(TreeLayout, AWideLabelWidensItsSubtreeRatherThanOverlapping) {
  Phrase t = parse_ptb("(S (VP (VB go) (PP (TO to) (NP (DT the) (NN door)))) (NP (PRP you)))");
  std::vector<TreeNodeBox> before = viz::layout_tree(t, mono);
  t.children[0].children[0].label = "PP-DIRECTIONAL-WITH-A-LONG-FUNCTION-TAG";
  std::vector<TreeNodeBox> after = viz::layout_tree(t, mono);
  EXPECT_EQ(overlaps(after), std::vector<std::string>{});
  const TreeNodeBox& pp = box_of(after, {0, 0});
  EXPECT_GE(pp.x1 - pp.x0, mono(t.children[0].children[0].label).x);
  // "go" on the left and "you" on the right keep clear of it.
  for (const auto& b : after)
    if (b.is_word && (b.text == "go" || b.text == "you")) {
      EXPECT_FALSE(b.x1 > pp.x0 && b.x0 < pp.x1) << b.text;
    }
  const TreeNodeBox& you = box_of(after, {1});
  EXPECT_GE(you.x0, pp.x1 + 12 - 0.01);
  EXPECT_GT(viz::layout_extent(after).x, viz::layout_extent(before).x);
}

TEST(TreeLayout, APhraseWithoutItemsStillGetsItsOwnColumn) {
  Phrase t = parse_ptb("(S (NP (DT the) (NN box)) (VP (VB go)))");
  t.children.insert(t.children.begin() + 1, Phrase{"X", {}, {}, {}, {}, {}, 0});
  t.layout.clear();
  std::vector<TreeNodeBox> boxes = viz::layout_tree(t, mono);
  EXPECT_EQ(boxes.size(), 7u);
  EXPECT_EQ(overlaps(boxes), std::vector<std::string>{});
}

// [SECTION] TreeView

struct TreeViewUi : ::testing::Test {
  test::UiDriver ui;
  viz::TreeView view;
  Phrase tree = long_tree();
  PhrasePath selected;
  std::optional<PhrasePath> clicked;
  ImVec2 size{700, 500};
  std::function<void()> body = [this] {
    if (auto p = view.draw(tree, size, &selected)) clicked = *p;
  };
  std::vector<TreeNodeBox> boxes;
  void SetUp() override {
    ui.move(ImVec2(1050, 700), body);  // outside the view
    ui.frame(body);
    boxes = imgui_layout(ui, tree);
  }
  ImVec2 view_centre() const {
    return ImVec2((view.view_min.x + view.view_max.x) / 2, (view.view_min.y + view.view_max.y) / 2);
  }
  // Where a layout point is on screen: the child's origin plus the point times the zoom.
  ImVec2 screen(ImVec2 p) const { return ImVec2(view.origin.x + p.x * view.zoom, view.origin.y + p.y * view.zoom); }
  bool visible(ImVec2 s) const {
    return s.x > view.view_min.x && s.x < view.view_max.x && s.y > view.view_min.y && s.y < view.view_max.y;
  }
  void wheel(ImVec2 at, float notches, bool ctrl, bool shift = false) {
    ui.move(at, body);
    ImGuiIO& io = ImGui::GetIO();
    io.KeyCtrl = ctrl, io.KeyShift = shift;
    io.MouseWheel = notches;
    ui.frame(body);
    io.KeyCtrl = io.KeyShift = false;
    ui.frame(body);  // the scroll set on the wheel's frame takes effect
  }
};

TEST_F(TreeViewUi, TheFirstDrawOfAWideTreeFitsItsWidthWithinHalfToOne) {
  EXPECT_GE(view.zoom, 0.5f);
  EXPECT_LT(view.zoom, 1.0f);
  const float width = view.view_max.x - view.view_min.x;
  EXPECT_TRUE(view.content.x <= width + 0.5f || view.zoom == 0.5f) << view.content.x << " in " << width;
  // It starts at the top left.
  EXPECT_NEAR(view.origin.x, view.view_min.x + 8, 0.5);
  EXPECT_NEAR(view.origin.y, view.view_min.y + 8, 0.5);

  // A small tree that fits keeps the zoom.
  viz::TreeView small_view;
  Phrase small = parse_ptb("(VP (VB go) (PP (TO to) (NP (DT the) (NN door))))");
  ui.frame([&] { small_view.draw(small, size); });
  EXPECT_EQ(small_view.zoom, 1.0f);
}

TEST_F(TreeViewUi, ClickingAPhraseBoxReturnsItsPath) {
  int tried = 0;
  for (const auto& b : boxes) {
    if (b.is_word) continue;
    ImVec2 s = screen(centre(b));
    if (!visible(s)) continue;
    clicked.reset();
    ui.click(s, body);
    ASSERT_TRUE(clicked.has_value()) << b.text;
    EXPECT_EQ(*clicked, b.path) << b.text;
    ++tried;
  }
  EXPECT_GE(tried, 5);
  // A word, or the space between boxes, is no phrase.
  for (const auto& b : boxes)
    if (b.is_word && visible(screen(centre(b)))) {
      clicked.reset();
      ui.click(screen(centre(b)), body);
      EXPECT_FALSE(clicked.has_value()) << b.text;
      break;
    }
  clicked.reset();
  ui.click(screen(ImVec2(boxes[0].x0 - 4, boxes[0].y1 + 4)), body);
  EXPECT_FALSE(clicked.has_value());
}

TEST_F(TreeViewUi, ClicksLandAfterZoomingAndScrolling) {
  view.zoom = 2.0f;
  ui.frame(body);
  wheel(view_centre(), -3, false);  // scrolls down
  const TreeNodeBox* target = nullptr;
  for (const auto& b : boxes)
    if (!b.is_word && b.path.size() >= 3 && visible(screen(centre(b)))) target = &b;
  ASSERT_NE(target, nullptr);
  ui.click(screen(centre(*target)), body);
  ASSERT_TRUE(clicked.has_value());
  EXPECT_EQ(*clicked, target->path);
}

TEST_F(TreeViewUi, HoveringAPhraseShowsATooltip) {
  ui.move(screen(centre(boxes[0])), body);
  ui.frame(body);
  ImGuiWindow* tip = ImGui::FindWindowByName("##Tooltip_00");
  ASSERT_NE(tip, nullptr);
  EXPECT_TRUE(tip->Active);
  ui.move(ImVec2(1050, 700), body);
  EXPECT_FALSE(tip->Active);
}

TEST_F(TreeViewUi, CtrlWheelZoomsAboutTheCursor) {
  const ImVec2 m(view.view_min.x + 200, view.view_min.y + 150);
  ui.move(m, body);
  const float z0 = view.zoom;
  const ImVec2 before((m.x - view.origin.x) / view.zoom, (m.y - view.origin.y) / view.zoom);
  wheel(m, 2, true);
  EXPECT_NEAR(view.zoom, z0 * 1.1f * 1.1f, 1e-3);
  const ImVec2 after((m.x - view.origin.x) / view.zoom, (m.y - view.origin.y) / view.zoom);
  // Within the whole screen pixel ImGui keeps its scroll to.
  EXPECT_NEAR(after.x, before.x, 1.0 / view.zoom);
  EXPECT_NEAR(after.y, before.y, 1.0 / view.zoom);
  // The size on screen follows the zoom.
  const ImVec2 ext = viz::layout_extent(boxes);
  EXPECT_NEAR(view.content.x, ext.x * view.zoom + 16, 0.5);
  wheel(m, -1, true);
  EXPECT_NEAR(view.zoom, z0 * 1.1f, 1e-3);
  for (int i = 0; i < 40; ++i) wheel(m, 1, true);
  EXPECT_FLOAT_EQ(view.zoom, 4.0f);
  for (int i = 0; i < 40; ++i) wheel(m, -1, true);
  EXPECT_FLOAT_EQ(view.zoom, 0.25f);
}

TEST_F(TreeViewUi, TheWheelScrollsShiftWheelScrollsSidewaysMiddleDragPans) {
  view.zoom = 1.5f;
  ui.frame(body);
  const float z = view.zoom;
  ImVec2 o = view.origin;
  wheel(view_centre(), -2, false);
  EXPECT_EQ(view.zoom, z);
  EXPECT_LT(view.origin.y, o.y - 10);
  EXPECT_NEAR(view.origin.x, o.x, 0.01);
  o = view.origin;
  wheel(view_centre(), -2, false, true);
  EXPECT_LT(view.origin.x, o.x - 10);
  EXPECT_NEAR(view.origin.y, o.y, 0.01);
  o = view.origin;
  ImGuiIO& io = ImGui::GetIO();
  const ImVec2 a = view_centre(), b(a.x - 60, a.y - 40);
  ui.move(a, body);
  io.MouseDown[2] = true;
  for (int i = 1; i <= 4; ++i) ui.move(ImVec2(a.x + (b.x - a.x) * i / 4, a.y + (b.y - a.y) * i / 4), body);
  io.MouseDown[2] = false;
  ui.frame(body);
  EXPECT_NEAR(view.origin.x, o.x - 60, 0.5);
  EXPECT_NEAR(view.origin.y, o.y - 40, 0.5);
}

TEST_F(TreeViewUi, FitMakesTheWholeTreeFit) {
  view.zoom = 3.0f;
  ui.frame(body);
  ASSERT_GT(view.content.x, view.view_max.x - view.view_min.x);
  ui.click(ImVec2((view.fit_button_min.x + view.fit_button_max.x) / 2, (view.fit_button_min.y + view.fit_button_max.y) / 2),
           body);
  ui.frame(body);
  EXPECT_LE(view.zoom, 1.0f);
  EXPECT_LE(view.content.x, view.view_max.x - view.view_min.x + 0.5f);
  EXPECT_LE(view.content.y, view.view_max.y - view.view_min.y + 0.5f);
  for (const auto& b : boxes) {
    ImVec2 a = screen(ImVec2(b.x0, b.y0)), z = screen(ImVec2(b.x1, b.y1));
    EXPECT_TRUE(a.x >= view.view_min.x && a.y >= view.view_min.y && z.x <= view.view_max.x && z.y <= view.view_max.y)
        << b.text;
  }
  // Keys: + zooms in, - out, f fits again.
  ui.move(view_centre(), body);
  const float fitted = view.zoom;
  ui.type("+", body);
  EXPECT_NEAR(view.zoom, fitted * 1.25f, 1e-3);
  ui.type("-", body);
  EXPECT_NEAR(view.zoom, fitted, 1e-3);
  ui.type("++f", body);
  EXPECT_FLOAT_EQ(view.zoom, fitted);
}

TEST_F(TreeViewUi, FitNeverZoomsASmallTreeAboveOne) {
  tree = parse_ptb("(VP (VB go) (PP (TO to) (NP (DT the) (NN door))))");
  ui.frame(body);
  view.zoom = 0.5f;
  view.fit_pending = true;
  ui.frame(body);
  EXPECT_EQ(view.zoom, 1.0f);
}

TEST_F(TreeViewUi, ANewTreeStartsAtTheTopLeft) {
  view.zoom = 2.0f;
  ui.frame(body);
  wheel(view_centre(), -3, false);
  wheel(view_centre(), -3, false, true);
  ASSERT_LT(view.origin.y, view.view_min.y);
  ASSERT_LT(view.origin.x, view.view_min.x);
  tree.children[0].children[1].label = "VP-PICK";  // a different tree
  ui.frame(body);
  ui.frame(body);
  EXPECT_NEAR(view.origin.x, view.view_min.x + 8, 0.5);
  EXPECT_NEAR(view.origin.y, view.view_min.y + 8, 0.5);
}

TEST(TreeOutline, ClickingANodeReportsItsPathAndOldCallsStillWork) {
  test::UiDriver ui;
  Phrase t = parse_ptb("(VP (VB go) (PP (TO to) (NP (DT the) (NN door))))");
  ui.frame([&] { viz::tree_outline(t); });  // the call as it was
  PhrasePath clicked{9}, selected{0};
  ImVec2 start;
  auto body = [&] {
    start = ImGui::GetCursorScreenPos();
    viz::tree_outline(t, &selected, &clicked);
  };
  ui.frame(body);
  // One row per node (these phrases have no groundings or rules): the PP is the second row.
  const float row = ImGui::GetTextLineHeightWithSpacing();
  ui.click(ImVec2(start.x + 80, start.y + row + ImGui::GetFontSize() / 2), body);
  EXPECT_EQ(clicked, PhrasePath{0});
  ui.click(ImVec2(start.x + 80, start.y + 2 * row + ImGui::GetFontSize() / 2), body);
  EXPECT_EQ(clicked, (PhrasePath{0, 0}));
}

// A phrase selected with the keys far down a long outline is scrolled into view (the trial's P9), when
// asked (the selection changed); otherwise a scroll of the user's own is left alone.
TEST(TreeOutline, TheSelectedPhraseIsScrolledIntoViewWhenAsked) {
  test::UiDriver ui;
  std::string ptb = "(VP (VB go)";
  for (int i = 0; i < 60; ++i) ptb += " (NP (DT the) (NN door))";
  Phrase t = parse_ptb(ptb + ")");
  PhrasePath last{59};
  float scroll = -1;
  bool ask = false;
  auto body = [&] {
    ImGui::BeginChild("outline", ImVec2(300, 200));
    viz::tree_outline(t, &last, nullptr, nullptr, ask);
    scroll = ImGui::GetScrollY();
    ImGui::EndChild();
  };
  ui.frame(body);
  ui.frame(body);
  EXPECT_EQ(scroll, 0) << "not asked: the outline stays at the top";
  ask = true;
  ui.frame(body);
  ask = false;
  ui.frame(body);
  EXPECT_GT(scroll, 60 * ImGui::GetTextLineHeightWithSpacing() - 400) << "the 61st row is in view";
}

// A container of many members is summarised by its size in the drawn tree (H2SL's ids are long: a row of
// twelve blocks would be a 200-character label); a short set and every other argument stay as they are.
TEST(TreeLayout, ALongSetStandsAsItsSizeInTheSummary) {
  Phrase np = parse_ptb("(NP (DT the) (NNS blocks))");
  std::string members;
  for (int i = 1; i <= 12; ++i) members += (i > 1 ? "+O" : "O") + std::to_string(i) + "-cube-cube-base";
  np.groundings = {parse_constituent("container(group," + members + ")"), parse_constituent("object(O1-cube-cube-base)")};
  EXPECT_EQ(viz::grounding_summary(np), "container(group,12 members) +1");
  np.groundings = {parse_constituent("container(row,a+b)")};
  EXPECT_EQ(viz::grounding_summary(np), "container(row,a+b)");
}
