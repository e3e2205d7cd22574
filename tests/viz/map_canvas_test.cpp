// The map builder driven headless, as a person uses it (acceptance 1 of the workbench issue).
#include "viz/map_canvas.h"
#include "viz/world_inspector.h"

#include <gtest/gtest.h>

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
  Vec2 wa = canvas.to_world(a), wb = canvas.to_world(b);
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
