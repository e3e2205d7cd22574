// The world inspector driven headless, as a person uses it: the entity list,
// the fields (Enter, Tab), the heading slider, renames, the symbol space.
#include "viz/world_inspector.h"

#include <gtest/gtest.h>

#include <cmath>

#include "../test_util.h"
#include "corpus/formats.h"
#include "ui_driver.h"

using namespace hdcg;

struct Inspector : ::testing::Test {
  test::UiDriver ui{ImVec2(420, 720)};
  Session session;
  ExampleDocument& doc = session.doc;
  viz::WorldInspector inspector;
  viz::ImmediateHost host;
  std::function<void()> body = [this] {
    session.poll();
    inspector.draw(session, host);
  };
  void SetUp() override {
    doc.reset_world(test::fig2_world(), SchemaLibrary::builtin().find("navigation"), "");
    ui.frame(body);
  }
  ImVec2 row(int k) const {  // the centre of the k-th entity row of the list
    return ImVec2(inspector.list_top.x + 120, inspector.list_top.y + ImGui::GetStyle().WindowPadding.y + (static_cast<float>(k) + 0.5f) * (ImGui::GetFontSize() + ImGui::GetStyle().ItemSpacing.y));
  }
  static ImVec2 mid(ImVec2 a, ImVec2 b) { return ImVec2((a.x + b.x) / 2, (a.y + b.y) / 2); }
  void type_into(ImVec2 field, const char* text) {
    ui.click(field, body);
    ImGuiIO& io = ImGui::GetIO();
    io.KeyCtrl = true;
    ui.key(ImGuiKey_A, body, true);
    io.KeyCtrl = false;
    ui.key(ImGuiKey_Backspace, body);
    ui.type(text, body);
  }
};

TEST_F(Inspector, ClickingARowSelectsAndShiftClickOnASelectedRowRemovesIt) {
  // Bug 5: shift+click on an already selected entity selected it twice.
  ui.click(row(0), body);
  ASSERT_EQ(session.selection.entities, (std::vector<std::string>{"r1"}));
  ImGui::GetIO().KeyShift = true;
  ui.click(row(2), body);
  EXPECT_EQ(session.selection.entities, (std::vector<std::string>{"r1", "r3"}));
  ui.click(row(2), body);
  ImGui::GetIO().KeyShift = false;
  EXPECT_EQ(session.selection.entities, (std::vector<std::string>{"r1"}));
}

TEST_F(Inspector, SelectingAnEntityDoesNotMoveTheListUnderTheCursor) {
  // Bug 16: the editor appeared above the list; a second click landed on the type box.
  ImVec2 before = inspector.list_top;
  ui.click(row(1), body);
  ASSERT_EQ(session.selection.entities, (std::vector<std::string>{"r2"}));
  ui.frame(body);
  EXPECT_EQ(inspector.list_top.x, before.x);
  EXPECT_EQ(inspector.list_top.y, before.y);
  ui.click(row(3), body);  // the same place on the screen is still a row of the list
  EXPECT_EQ(session.selection.entities, (std::vector<std::string>{"r4"}));
  EXPECT_EQ(doc.world(), test::fig2_world()) << "no field was edited by the second click";
}

TEST_F(Inspector, TabBetweenCoordinateFieldsKeepsTheValueTyped) {
  // Bug 14: only Enter committed; Tab threw the value away.
  session.selection.set("r4");
  ui.frame(body);
  ui.frame(body);
  type_into(mid(inspector.field_min[0], inspector.field_max[0]), "5.5");
  ui.key(ImGuiKey_Tab, body);
  ui.frame(body);
  EXPECT_DOUBLE_EQ(doc.world().find("r4")->rect[0], 5.5);
  EXPECT_EQ(doc.history().undo_name(), "edit r4");
  // Enter commits too.
  type_into(mid(inspector.field_min[3], inspector.field_max[3]), "9.25");
  ui.key(ImGuiKey_Enter, body);
  ui.frame(body);
  EXPECT_DOUBLE_EQ(doc.world().find("r4")->rect[3], 9.25);
}

TEST_F(Inspector, CoordinatesThatWouldMakeARegionDegenerateAreRefusedWithTheReason) {
  // Bug 10: x0 > x1 was accepted (and its message clipped).
  session.selection.set("r4");
  ui.frame(body);
  ui.frame(body);
  double x1 = doc.world().find("r4")->rect[2];
  type_into(mid(inspector.field_min[0], inspector.field_max[0]), std::to_string(x1 + 2).c_str());
  ui.key(ImGuiKey_Enter, body);
  ui.frame(body);
  EXPECT_LT(doc.world().find("r4")->rect[0], x1);
  ASSERT_EQ(session.status.current()->level, StatusLevel::Error);
  EXPECT_NE(session.status.current()->text.find("at least 0.1 m"), std::string::npos);
}

TEST_F(Inspector, TheHeadingSliderKeepsTheValueItWasDraggedTo) {
  // Bug 3: the slider snapped back on release.
  session.selection.set("robot");
  ui.frame(body);
  ui.frame(body);
  ImVec2 a = inspector.heading_min, b = inspector.heading_max;
  ASSERT_GT(b.x, a.x);
  double before = yaw_of(doc.world().robot()->orientation);
  ui.drag(ImVec2(a.x + (b.x - a.x) * 0.5f, (a.y + b.y) / 2), ImVec2(a.x + (b.x - a.x) * 0.75f, (a.y + b.y) / 2), body);
  ui.frame(body);
  double after = yaw_of(doc.world().robot()->orientation) * 180 / M_PI;
  EXPECT_NE(yaw_of(doc.world().robot()->orientation), before);
  EXPECT_GT(after, 30) << "dragged right of the middle (0 deg)";
  EXPECT_EQ(doc.history().undo_name(), "turn the robot");
  ui.frame(body);
  EXPECT_NEAR(inspector.heading_deg, after, 0.5);
}

TEST_F(Inspector, RenamesAreCheckedAndRenameTheGroundings) {
  // Bug 15: "my box" was accepted and broke region(my box).
  Example ex;
  ex.schema = "navigation";
  ex.world = test::fig2_world();
  ex.instruction = "go to the hall";
  ex.tree = parse_ptb("(VP (VB go) (PP (TO to) (NP (DT the) (NN hall))))");
  ex.tree.groundings = {parse_constituent("goal(r5)")};
  doc.reset(ex, SchemaLibrary::builtin().find("navigation"), "ex.json", "");
  session.selection.set("r5");
  ui.frame(body);
  ui.frame(body);
  type_into(mid(inspector.name_min, inspector.name_max), "my hall");
  ui.key(ImGuiKey_Enter, body);
  EXPECT_NE(doc.world().find("r5"), nullptr);
  EXPECT_EQ(session.status.current()->level, StatusLevel::Error);
  EXPECT_NE(session.status.current()->text.find("contains a space"), std::string::npos);
  type_into(mid(inspector.name_min, inspector.name_max), "hall");
  ui.key(ImGuiKey_Tab, body);  // Tab commits a rename as well
  ui.frame(body);
  ASSERT_NE(doc.world().find("hall"), nullptr);
  EXPECT_EQ(doc.tree().groundings[0].str(), "goal(hall)");
  EXPECT_EQ(session.selection.entities, (std::vector<std::string>{"hall"}));
  doc.undo();
  EXPECT_EQ(doc.tree().groundings[0].str(), "goal(r5)");
}

TEST_F(Inspector, SymbolSpaceCountsFollowEveryNewDocument) {
  // Bug 1: open tests/data/bad, then the bundled corpus: fig2 showed 10 constituents and 9 rules.
  session.open(test::source_dir() + "/tests/data/bad");
  session.wait_for_jobs();
  ui.frame(body);
  session.open(test::source_dir() + "/assets/corpus/navigation/fig2_0001.json");
  session.wait_for_jobs();
  ui.frame(body);
  ASSERT_EQ(doc.world().name, "fig2");
  EXPECT_EQ(inspector.constituents(), 70);
  EXPECT_EQ(inspector.rules(), 13);
  // A 14-region world shows its own counts at once, not the previous world's.
  World big = test::fig2_world();
  for (int i = 0; i < 7; ++i) {
    Entity e = big.entities[static_cast<size_t>(i)];
    e.id = "x" + std::to_string(i);
    e.rect[0] += 40, e.rect[2] += 40;
    big.entities.push_back(e);
  }
  doc.reset_world(big, SchemaLibrary::builtin().find("navigation"), "");
  ui.frame(body);
  EXPECT_EQ(inspector.constituents(), 14 * 10);
}

// Issue 26, item 5: a world name field, undoable; Save world as names the file after it.
TEST_F(Inspector, TheWorldNameFieldRenamesTheWorldAndUndoTakesItBack) {
  const std::string before = doc.world().name;
  ui.frame(body);
  type_into(mid(inspector.world_name_min, inspector.world_name_max), "garage");
  ui.key(ImGuiKey_Enter, body);
  ui.frame(body);
  EXPECT_EQ(doc.world().name, "garage");
  EXPECT_EQ(doc.history().undo_name(), "name the world");
  EXPECT_TRUE(doc.dirty());
  doc.undo();
  ui.frame(body);
  EXPECT_EQ(doc.world().name, before);
  EXPECT_EQ(std::string(inspector.world_name_buf), before) << "the field follows the document";
}
