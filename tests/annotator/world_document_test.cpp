#include "annotator/world_document.h"

#include <gtest/gtest.h>

#include <filesystem>

#include "../test_util.h"
#include "corpus/formats.h"

using namespace hdcg;
namespace fs = std::filesystem;

static Entity rect_region(const std::string& id, const std::string& type, double x0, double y0, double x1, double y1) {
  Entity e;
  e.id = id;
  e.cls = EntityClass::Region;
  e.type = type;
  e.shape = Shape::Rect;
  e.rect[0] = x0, e.rect[1] = y0, e.rect[2] = x1, e.rect[3] = y1;
  return e;
}

TEST(History, UndoRedoIsExactAndUnbounded) {
  WorldDocument d;
  d.world = test::fig2_world();
  World original = d.world;
  for (int i = 0; i < 200; ++i) d.execute(move_entities({"r1"}, 0.5, 0));
  d.execute(add_entity(rect_region("r8", "office", 30, 0, 34, 4)));
  d.execute(remove_entities({"r2", "r3"}));
  EXPECT_EQ(d.world.entities.size(), 7u);
  EXPECT_EQ(d.history.undo_name(), "delete 2 entities");
  while (d.undo()) {
  }
  EXPECT_EQ(d.world, original);
  EXPECT_FALSE(d.dirty());
  EXPECT_TRUE(d.redo());
  EXPECT_DOUBLE_EQ(d.world.find("r1")->rect[0], 0.5);
  EXPECT_TRUE(d.dirty());
  // A new edit drops the redo branch.
  d.execute(move_entities({"r5"}, 0, 1));
  EXPECT_FALSE(d.history.can_redo());
}

TEST(History, RemoveRestoresOrderAndReplaceRestoresTheEntity) {
  WorldDocument d;
  d.world = test::fig2_world();
  World original = d.world;
  d.execute(remove_entities({"r7", "r2", "r4"}));
  EXPECT_EQ(d.world.entities.size(), 5u);
  d.undo();
  EXPECT_EQ(d.world, original);
  Entity renamed = d.world.entities[1];
  renamed.id = "far_kitchen";
  d.execute(replace_entity(1, renamed, "rename r2"));
  EXPECT_EQ(d.world.entities[1].id, "far_kitchen");
  d.undo();
  EXPECT_EQ(d.world, original);
}

TEST(WorldDocument, RefusesInvalidWorldsWithTheReasonAndKeepsTheOldFile) {
  fs::path dir = fs::temp_directory_path() / "hdcg_doc_test";
  fs::create_directories(dir);
  std::string f = (dir / "w.json").string();
  WorldDocument d;
  d.schema = SchemaLibrary::builtin().find("navigation");
  d.world = test::fig2_world();
  ASSERT_EQ(d.save(f), "");
  std::string before = read_file(f);
  EXPECT_FALSE(d.dirty());
  d.execute(add_entity(rect_region("r1", "kitchen", 0, 0, 1, 1)));  // duplicate id
  EXPECT_NE(d.save(f).find("duplicate entity id 'r1'"), std::string::npos);
  d.undo();
  d.execute(add_entity(rect_region("r9", "garage", 0, 0, 1, 1)));
  EXPECT_NE(d.save(f).find("unknown type 'garage'"), std::string::npos);
  d.undo();
  d.execute(add_entity(rect_region("r9", "office", 2, 2, 2, 5)));
  EXPECT_NE(d.save(f).find("degenerate"), std::string::npos);
  EXPECT_EQ(read_file(f), before) << "the old file is intact";
  // A failing write (folder gone) leaves nothing half-written either.
  d.undo();
  d.execute(move_entities({"r1"}, 1, 0));
  EXPECT_NE(d.save((dir / "missing" / "w.json").string()), "");
  EXPECT_EQ(read_file(f), before);
  fs::remove_all(dir);
}

TEST(WorldDocument, SavesAndLoadsJsonAndH2slXml) {
  fs::path dir = fs::temp_directory_path() / "hdcg_doc_xml";
  fs::create_directories(dir);
  WorldDocument d;
  Entity box;
  box.id = "o1";
  box.type = "box";
  box.position = {1, 2, 0};
  Entity robot;
  robot.id = "o0";
  robot.type = "robot";
  d.world.entities = {robot, box};
  std::string x = (dir / "w.xml").string();
  ASSERT_EQ(d.save(x), "");
  WorldDocument e;
  ASSERT_EQ(e.load(x), "");
  EXPECT_EQ(e.world.entities, d.world.entities);
  // Regions cannot go to H2SL XML.
  WorldDocument nav;
  nav.world = test::fig2_world();
  EXPECT_NE(nav.save((dir / "nav.xml").string()).find("objects only"), std::string::npos);
  EXPECT_FALSE(fs::exists(dir / "nav.xml"));
  ASSERT_EQ(nav.save((dir / "nav.json").string()), "");
  WorldDocument back;
  ASSERT_EQ(back.load((dir / "nav.json").string()), "");
  EXPECT_EQ(back.world.entities, nav.world.entities);
  EXPECT_NE(back.load((dir / "missing.json").string()), "");
  fs::remove_all(dir);
}

TEST(WorldDocument, TypesComeFromTheSchema) {
  WorldDocument d;
  d.schema = SchemaLibrary::builtin().find("navigation");
  EXPECT_EQ(d.region_types().size(), 10u);
  d.world = test::fig2_world();
  EXPECT_EQ(d.unique_id("r"), "r8");
}
