// The map builder driven headless, as a person uses it (acceptance 1 of the workbench issue).
#include "viz/map_canvas.h"
#include "viz/world_inspector.h"

#include <gtest/gtest.h>

#include <cmath>

#include "../test_util.h"
#include "corpus/formats.h"
#include "ui_driver.h"

using namespace hdcg;

struct MapBuilder : ::testing::Test {
  test::UiDriver ui;
  Session session;
  ExampleDocument& doc = session.doc;
  std::vector<std::string>& selection = session.selection.entities;
  viz::MapCanvas canvas;
  viz::WorldInspector inspector;
  viz::ImmediateHost host;
  std::function<void()> body = [this] {
    canvas.canvas(session, ImVec2(700, 600));
    ImGui::SameLine();
    ImGui::BeginChild("inspector", ImVec2(0, 0));
    inspector.draw(session, host);
    ImGui::EndChild();
  };
  void SetUp() override {
    doc.reset_world(test::fig2_world(), SchemaLibrary::builtin().find("navigation"), "");
    ui.move(ImVec2(1050, 700), body);  // lays out the canvas and fits the world
  }
};

TEST_F(MapBuilder, DragWithTheRegionToolAddsThatRegionAndUndoRedoWork) {
  canvas.tool = viz::MapCanvas::Tool::AddRegion;
  ImVec2 a(120, 90), b(260, 170);
  // Snapped to the 0.1 m grid (issue 26, item 5: the default; Alt places freely, below).
  Vec2 wa = viz::MapCanvas::on_grid(canvas.to_world(a)), wb = viz::MapCanvas::on_grid(canvas.to_world(b));
  ui.drag(a, b, body);
  ASSERT_EQ(doc.world().entities.size(), 9u);
  const Entity& e = doc.world().entities.back();
  EXPECT_EQ(e.id, "r8");
  EXPECT_EQ(e.cls, EntityClass::Region);
  EXPECT_EQ(e.shape, Shape::Rect);
  EXPECT_NEAR(e.rect[0], std::min(wa.x, wb.x), 1e-6);
  EXPECT_NEAR(e.rect[1], std::min(wa.y, wb.y), 1e-6);
  EXPECT_NEAR(e.rect[2], std::max(wa.x, wb.x), 1e-6);
  EXPECT_NEAR(e.rect[3], std::max(wa.y, wb.y), 1e-6);
  EXPECT_TRUE(doc.dirty());
  ASSERT_TRUE(doc.undo());
  EXPECT_EQ(doc.world().find("r8"), nullptr);
  ASSERT_TRUE(doc.redo());
  ASSERT_NE(doc.world().find("r8"), nullptr);
  EXPECT_NEAR(doc.world().find("r8")->rect[2], std::max(wa.x, wb.x), 1e-6);
  EXPECT_NEAR(std::remainder(doc.world().find("r8")->rect[0], 0.1), 0, 1e-9) << "on the grid";
  // Holding Alt: where the pointer is, off the grid.
  ImVec2 c(300, 100), d(380, 200);
  Vec2 fc = canvas.to_world(c), fd = canvas.to_world(d);
  ImGui::GetIO().KeyAlt = true;
  ui.drag(c, d, body);
  ImGui::GetIO().KeyAlt = false;
  ASSERT_NE(doc.world().find("r9"), nullptr);
  EXPECT_NEAR(doc.world().find("r9")->rect[0], std::min(fc.x, fd.x), 1e-6);
  EXPECT_NEAR(doc.world().find("r9")->rect[3], std::max(fc.y, fd.y), 1e-6);
}

// Snapping to neighbouring edges (issue 26, item 5): a corner drawn, dragged or resized, or a moved
// region's side, within 8 px of another region's side takes its coordinate exactly (the grid elsewhere);
// a guide line shows the edge during the drag; Alt places freely.
TEST_F(MapBuilder, CornersAndMovedSidesSnapToNeighbouringEdges) {
  const float px = static_cast<float>(1.0 / canvas.scale);  // metres per pixel
  auto at = [&](double x, double y, float dx_px = 0, float dy_px = 0) {
    ImVec2 p = canvas.to_screen({x, y});
    return ImVec2(p.x + dx_px, p.y - dy_px);
  };
  // A new region drawn from 5 px right of r3's right side (x = 4) to 3 px left of r4's left side (x = 8).
  canvas.tool = viz::MapCanvas::Tool::AddRegion;
  ui.move(at(4, 9.3, 5), body);
  ui.press(body);
  ui.move(at(8, 10.6, -3), body);
  ASSERT_TRUE(canvas.guide_x.has_value()) << "a guide while the corner is on an edge";
  EXPECT_EQ(*canvas.guide_x, 8);
  EXPECT_FALSE(canvas.guide_y.has_value());
  ui.release(body);
  ui.frame(body);
  const Entity* r8 = doc.world().find("r8");
  ASSERT_NE(r8, nullptr);
  EXPECT_EQ(r8->rect[0], 4) << "snapped to r3's side, not the grid";
  EXPECT_EQ(r8->rect[2], 8) << "snapped to r4's side";
  EXPECT_NEAR(std::remainder(r8->rect[1], 0.1), 0, 1e-9) << "y: no edge near, on the grid";
  EXPECT_NEAR(r8->rect[3], 10.6, 0.1);
  EXPECT_FALSE(canvas.guide_x.has_value()) << "no guide once the drag is over";
  doc.undo();

  // Moving r4 left until its left side is 5 px right of x = 4: it lands on 4 exactly, its size kept.
  canvas.tool = viz::MapCanvas::Tool::Select;
  ui.click(at(10, 6), body);
  ASSERT_EQ(selection, (std::vector<std::string>{"r4"}));
  ui.drag(at(10, 6), at(6, 6, 5), body);
  EXPECT_EQ(doc.world().find("r4")->rect[0], 4);
  EXPECT_EQ(doc.world().find("r4")->rect[2], 8);
  EXPECT_EQ(doc.world().find("r4")->rect[1], 4) << "not moved up or down";
  doc.undo();
  EXPECT_EQ(doc.world(), test::fig2_world());

  // With Alt held the same move is free: 5 px short of the edge.
  ImGui::GetIO().KeyAlt = true;
  ui.drag(at(10, 6), at(6, 6, 5), body);
  ImGui::GetIO().KeyAlt = false;
  EXPECT_NEAR(doc.world().find("r4")->rect[0], 4 + 5 * px, 1.5 * px);
  EXPECT_GT(doc.world().find("r4")->rect[0], 4 + 2 * px);
  doc.undo();

  // Resizing r4 by its bottom-left corner to 3 px off (4, 3), r5's top side and r3's right side.
  ui.click(at(10, 6), body);
  ASSERT_EQ(selection, (std::vector<std::string>{"r4"}));
  ui.drag(at(8, 4), at(4, 3, 3, -3), body);
  EXPECT_EQ(doc.world().find("r4")->rect[0], 4);
  EXPECT_EQ(doc.world().find("r4")->rect[1], 3);
  EXPECT_EQ(doc.world().find("r4")->rect[2], 12) << "the opposite corner stays";
  EXPECT_EQ(doc.world().find("r4")->rect[3], 8);

  // Farther than 8 px from any edge: the grid alone.
  doc.undo();
  canvas.tool = viz::MapCanvas::Tool::AddRegion;
  ui.drag(at(4, 9.3, 20), at(8, 10.6, -20), body);
  ASSERT_NE(doc.world().find("r8"), nullptr);
  EXPECT_NE(doc.world().find("r8")->rect[0], 4);
  EXPECT_NEAR(std::remainder(doc.world().find("r8")->rect[0], 0.1), 0, 1e-9);
  EXPECT_NEAR(std::remainder(doc.world().find("r8")->rect[2], 0.1), 0, 1e-9);
}

TEST_F(MapBuilder, ATypedRenameChangesTheName) {
  canvas.tool = viz::MapCanvas::Tool::Select;
  ui.click(canvas.to_screen({10, 2}), body);  // inside the hallway r5
  ASSERT_EQ(selection, (std::vector<std::string>{"r5"}));
  ui.frame(body);
  ImVec2 field((inspector.name_min.x + inspector.name_max.x) / 2, (inspector.name_min.y + inspector.name_max.y) / 2);
  ui.click(field, body);
  ui.key(ImGuiKey_End, body);
  ui.key(ImGuiKey_Backspace, body);
  ui.key(ImGuiKey_Backspace, body);
  ui.type("hall", body);
  ui.key(ImGuiKey_Enter, body);
  EXPECT_EQ(doc.world().find("r5"), nullptr);
  ASSERT_NE(doc.world().find("hall"), nullptr);
  EXPECT_EQ(doc.world().find("hall")->type, "hallway");
  EXPECT_EQ(selection, (std::vector<std::string>{"hall"}));
  doc.undo();
  EXPECT_NE(doc.world().find("r5"), nullptr);
}

TEST_F(MapBuilder, DeleteRemovesTheSelection) {
  canvas.tool = viz::MapCanvas::Tool::Select;
  ui.click(canvas.to_screen({2, 6}), body);                // r3
  ImGui::GetIO().KeyShift = true;
  ui.click(canvas.to_screen({10, 6}), body);               // shift-click adds r4
  ImGui::GetIO().KeyShift = false;
  EXPECT_EQ(selection.size(), 2u);
  ui.move(canvas.to_screen({15, 6}), body);
  ui.key(ImGuiKey_Delete, body);
  EXPECT_EQ(doc.world().find("r3"), nullptr);
  EXPECT_EQ(doc.world().find("r4"), nullptr);
  EXPECT_EQ(doc.world().entities.size(), 6u);
  EXPECT_TRUE(selection.empty());
  doc.undo();
  EXPECT_EQ(doc.world(), test::fig2_world());
}

TEST_F(MapBuilder, MoveZoomAndPan) {
  canvas.tool = viz::MapCanvas::Tool::Select;
  ImVec2 p = canvas.to_screen({18, 2});  // r2
  ImVec2 q(p.x + 3 * static_cast<float>(canvas.scale), p.y);
  ui.drag(p, q, body);
  EXPECT_NEAR(doc.world().find("r2")->rect[0], 19, 1.0 / canvas.scale);  // ImGui floors the mouse to whole pixels
  double before = canvas.scale;
  Vec2 under = canvas.to_world(ImVec2(300, 300));
  ImGui::GetIO().MouseWheel = 1;
  ui.move(ImVec2(300, 300), body);
  ImGui::GetIO().MouseWheel = 0;
  EXPECT_GT(canvas.scale, before);
  Vec2 still = canvas.to_world(ImVec2(300, 300));
  EXPECT_NEAR(still.x, under.x, 1e-6);  // zoom about the cursor
  EXPECT_NEAR(still.y, under.y, 1e-6);
}

TEST_F(MapBuilder, AWorldWithoutARobotGetsOneFromTheRobotTool) {
  // Bug 9: the Robot tool said there was none, and the type list offered only "box".
  doc.execute(remove_entities({"robot"}));
  ASSERT_EQ(doc.world().robot(), nullptr);
  canvas.tool = viz::MapCanvas::Tool::Robot;
  ui.click(canvas.to_screen({12, 1}), body);
  ASSERT_NE(doc.world().robot(), nullptr);
  EXPECT_NEAR(doc.world().robot()->position.x, 12, 2.0 / canvas.scale);
  EXPECT_EQ(session.status.current()->text.find("placed the robot"), 0u);
  // Dragging with the tool now turns it.
  ui.drag(canvas.to_screen({12, 1}), canvas.to_screen({12, 5}), body);
  EXPECT_NEAR(yaw_of(doc.world().robot()->orientation), M_PI / 2, 0.05);
}

// Issue 26, item 5: with a robot in the world, the Robot tool only turned it; a click now places it
// there (its heading kept), a drag from there places and turns it, each one undo.
TEST_F(MapBuilder, TheRobotToolPlacesTheRobotWhereClickedAndADragTurnsIt) {
  ASSERT_NE(doc.world().robot(), nullptr);
  canvas.tool = viz::MapCanvas::Tool::Robot;
  const double yaw = yaw_of(doc.world().robot()->orientation);
  ui.click(canvas.to_screen({8, 2}), body);
  EXPECT_NEAR(doc.world().robot()->position.x, 8, 2.0 / canvas.scale);
  EXPECT_NEAR(doc.world().robot()->position.y, 2, 2.0 / canvas.scale);
  EXPECT_NEAR(yaw_of(doc.world().robot()->orientation), yaw, 1e-9) << "a click keeps the heading";
  EXPECT_EQ(session.status.current()->text.find("placed the robot"), 0u);
  ui.drag(canvas.to_screen({14, 2}), canvas.to_screen({14, -3}), body);
  EXPECT_NEAR(doc.world().robot()->position.x, 14, 2.0 / canvas.scale);
  EXPECT_NEAR(yaw_of(doc.world().robot()->orientation), -M_PI / 2, 0.05);
  EXPECT_EQ(doc.history().undo_name(), "place and turn the robot");
  ASSERT_TRUE(doc.undo());
  EXPECT_NEAR(doc.world().robot()->position.x, 8, 2.0 / canvas.scale) << "one undo takes back the place and the turn";
  EXPECT_NEAR(yaw_of(doc.world().robot()->orientation), yaw, 1e-9);
}

TEST_F(MapBuilder, ResizingNeverMakesARegionSmallerThanNewRegionsMayBe) {
  // Bug 10: regions could be resized to 0.02 m and stayed valid; new ones must be >= 0.1 m.
  ui.click(canvas.to_screen({19, 2}), body);  // r2
  ASSERT_EQ(selection, (std::vector<std::string>{"r2"}));
  const Entity r2 = *doc.world().find("r2");
  // Drag the top-right corner far past the bottom-left one.
  ImVec2 corner = canvas.to_screen({r2.rect[2], r2.rect[3]});
  ui.drag(corner, canvas.to_screen({r2.rect[0] - 3, r2.rect[1] - 3}), body);
  const Entity* after = doc.world().find("r2");
  EXPECT_GE(after->rect[2] - after->rect[0], kMinRegionSize - 1e-9);
  EXPECT_GE(after->rect[3] - after->rect[1], kMinRegionSize - 1e-9);
  EXPECT_TRUE(validate_world(doc.world()).empty());
  // And a 2 cm region read from a file is flagged.
  World w = test::fig2_world();
  w.entities[0].rect[2] = w.entities[0].rect[0] + 0.02;
  auto ps = validate_world(w);
  ASSERT_EQ(ps.size(), 1u);
  EXPECT_NE(ps[0].message.find("smaller than 0.1 m"), std::string::npos);
}

TEST_F(MapBuilder, TheSelectedPhrasesGroundingsAreOutlinedAndAWorldAloneOutlinesNothing) {
  Example ex;
  ex.schema = "navigation";
  ex.world = test::fig2_world();
  ex.tree = parse_ptb("(VP (VB go) (PP (TO to) (NP (DT the) (NN kitchen))))");
  ex.tree.groundings = {parse_constituent("goal(r2)")};
  ex.tree.children[0].children[0].groundings = {parse_constituent("region(r2)"), parse_constituent("region(r3)")};
  doc.reset(ex, SchemaLibrary::builtin().find("navigation"), "ex.json", "");
  EXPECT_EQ(viz::MapCanvas::outlined(session), (std::vector<std::string>{"r2"}));
  session.selection.select_phrase({0, 0});
  EXPECT_EQ(viz::MapCanvas::outlined(session), (std::vector<std::string>{"r2", "r3"}));
  doc.reset_world(test::fig2_world(), SchemaLibrary::builtin().find("navigation"), "");
  session.poll();
  EXPECT_TRUE(viz::MapCanvas::outlined(session).empty()) << "bug 13: the previous example's outline stayed";
}

TEST_F(MapBuilder, LabelsThatWouldOverlapAreLeftOut) {
  // A 60-region world zoomed out: labels hide rather than pile up.
  World w;
  for (int i = 0; i < 60; ++i) {
    Entity e;
    e.id = "r" + std::to_string(i + 1);
    e.cls = EntityClass::Region;
    e.type = i % 2 ? "kitchen" : "hallway";
    e.shape = Shape::Rect;
    double x = (i % 10) * 3.0, y = (i / 10) * 3.0;
    e.rect[0] = x, e.rect[1] = y, e.rect[2] = x + 2.5, e.rect[3] = y + 2.5;
    w.entities.push_back(e);
  }
  doc.reset_world(w, SchemaLibrary::builtin().find("navigation"), "");
  ui.frame(body);
  ui.frame(body);
  EXPECT_EQ(canvas.labels_hidden, 0) << "fitted, every region's label fits";
  ImGui::GetIO().MouseWheel = -8;
  ui.move(ImVec2(350, 300), body);
  ImGui::GetIO().MouseWheel = 0;
  ui.frame(body);
  EXPECT_GT(canvas.labels_hidden, 0);
  EXPECT_LT(canvas.labels_hidden, 60) << "some labels still show";
}

// Objects are filled with their own colour when it names one (H2SL's object_color), else with their type's.
TEST(MapCanvas, ObjectsWithAColourAreFilledWithIt) {
  ASSERT_TRUE(hdcg::viz::named_colour("red"));
  EXPECT_EQ(*hdcg::viz::named_colour("red"), IM_COL32(220, 50, 47, 255));
  EXPECT_TRUE(hdcg::viz::named_colour("white"));
  EXPECT_FALSE(hdcg::viz::named_colour("na")) << "H2SL's 'no colour'";
  EXPECT_FALSE(hdcg::viz::named_colour("Red")) << "colours are lower case, as the corpora write them";
}

// Issue 26, item 5: an object in a schema that ignores objects (navigation) was drawn like any other;
// it is greyed, and its tooltip says why. Under h2sl, whose kinds take objects, it is not.
TEST_F(MapBuilder, ObjectsASchemaIgnoresAreGreyed) {
  Entity box;
  box.id = "o1", box.type = "box", box.position = {6, 6, 0};
  doc.execute(add_entity(box));
  ui.frame(body);
  EXPECT_EQ(canvas.objects_greyed, 1) << "the robot is the viewpoint, the box is ignored";
  World w = doc.world();
  doc.reset_world(w, SchemaLibrary::builtin().find("h2sl"), "");
  ui.frame(body);
  EXPECT_EQ(canvas.objects_greyed, 0);
}
