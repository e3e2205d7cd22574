// ExampleDocument: commands on the whole example, unbounded undo/redo, the
// revision counter, validated atomic saves.
#include "annotator/example_document.h"

#include <gtest/gtest.h>

#include <filesystem>

#include "../test_util.h"
#include "corpus/formats.h"

using namespace hdcg;
namespace fs = std::filesystem;

using test::rect_region;

static const Schema* nav() { return SchemaLibrary::builtin().find("navigation"); }

// "go to the kitchen that is down the hall": the root grounds to the back of the hallway r5 and the goal r1.
static Example fig2_example() {
  Example ex;
  ex.schema = "navigation";
  ex.world = test::fig2_world();
  ex.instruction = "go to the hall";
  ex.tree = parse_ptb("(VP (VB go) (PP (TO to) (NP (DT the) (NN hall))))");
  ex.tree.groundings = {parse_constituent("spatial_relation(back,r5)"), parse_constituent("goal(r1)")};
  ex.tree.children[0].children[0].groundings = {parse_constituent("region(r5)")};
  return ex;
}

static ExampleDocument doc_with(World w) {
  ExampleDocument d;
  d.reset_world(std::move(w), nav(), "");
  return d;
}

TEST(History, UndoRedoIsExactAndUnbounded) {
  ExampleDocument d = doc_with(test::fig2_world());
  World original = d.world();
  for (int i = 0; i < 200; ++i) d.execute(move_entities({"r1"}, 0.5, 0));
  d.execute(add_entity(rect_region("r8", "office", 30, 0, 34, 4)));
  d.execute(remove_entities({"r2", "r3"}));
  EXPECT_EQ(d.world().entities.size(), 7u);
  EXPECT_EQ(d.history().undo_name(), "delete 2 entities");
  while (d.undo()) {
  }
  EXPECT_EQ(d.world(), original);
  EXPECT_FALSE(d.dirty());
  EXPECT_TRUE(d.redo());
  EXPECT_DOUBLE_EQ(d.world().find("r1")->rect[0], 0.5);
  EXPECT_TRUE(d.dirty());
  // A new edit drops the redo branch.
  d.execute(move_entities({"r5"}, 0, 1));
  EXPECT_FALSE(d.history().can_redo());
}

TEST(History, RemoveRestoresOrderAndReplaceRestoresTheEntity) {
  ExampleDocument d = doc_with(test::fig2_world());
  World original = d.world();
  d.execute(remove_entities({"r7", "r2", "r4"}));
  EXPECT_EQ(d.world().entities.size(), 5u);
  d.undo();
  EXPECT_EQ(d.world(), original);
  Entity renamed = d.world().entities[1];
  renamed.id = "far_kitchen";
  d.execute(replace_entity(1, renamed, "rename r2"));
  EXPECT_EQ(d.world().entities[1].id, "far_kitchen");
  d.undo();
  EXPECT_EQ(d.world(), original);
}

TEST(History, DeletingAnEntityTwiceInOneCommandRemovesItOnce) {
  // Bug 5 of the foundation issue: a doubled id in the selection said "delete 2 entities".
  ExampleDocument d = doc_with(test::fig2_world());
  auto c = remove_entities({"r3", "r3"});
  EXPECT_EQ(c->name(), "delete r3");
  d.execute(std::move(c));
  EXPECT_EQ(d.world().entities.size(), 7u);
}

TEST(ExampleDocument, AWorldEditAndTheAnnotationsThatDependOnItUndoTogether) {
  ExampleDocument d;
  d.reset(fig2_example(), nav(), "ex.json", "");
  Example original = d.example();
  d.execute(remove_entities({"r5"}));
  EXPECT_EQ(d.world().find("r5"), nullptr);
  // spatial_relation(back,r5) and region(r5) went with it; goal(r1) stays.
  ASSERT_EQ(d.tree().groundings.size(), 1u);
  EXPECT_EQ(d.tree().groundings[0].str(), "goal(r1)");
  EXPECT_TRUE(d.tree().children[0].children[0].groundings.empty());
  ASSERT_TRUE(d.undo());
  EXPECT_EQ(d.example(), original);
  ASSERT_TRUE(d.redo());
  EXPECT_EQ(d.tree().groundings.size(), 1u);
}

// Issue 26: deleting r1 (the lobby) dropped its groundings but left region_type:lobby in the rules,
// with no warning, and that is what a save wrote.
static bool has_rule(const Phrase& p, const std::string& r) {
  for (const auto& x : p.rules)
    if (x.str() == r) return true;
  return false;
}
static int stale_warnings(const Example& ex) {
  int n = 0;
  for (const auto& pr : validate_example(ex, *nav())) n += pr.message.find("stale rules") != std::string::npos;
  return n;
}

TEST(ExampleDocument, DeletingAnEntityReDerivesTheRulesItsGroundingsRequiredAndUndoRestoresThem) {
  Example ex = fig2_example();
  derive_rules(*nav(), ex.world, ex.tree);
  const Phrase& np = ex.tree.children[0].children[0];
  ASSERT_TRUE(has_rule(np, "region_type:hallway"));
  ASSERT_TRUE(has_rule(ex.tree, "spatial_relation:back"));
  ASSERT_TRUE(has_rule(ex.tree, "region_type:lobby"));
  ExampleDocument d;
  d.reset(ex, nav(), "ex.json", "");
  d.execute(remove_entities({"r5"}));
  const Phrase& np_after = d.tree().children[0].children[0];
  EXPECT_TRUE(np_after.rules.empty());
  EXPECT_FALSE(has_rule(d.tree(), "spatial_relation:back"));
  EXPECT_FALSE(has_rule(d.tree(), "region_type:hallway"));
  EXPECT_TRUE(has_rule(d.tree(), "region_type:lobby"));  // goal(r1) still requires it
  EXPECT_EQ(stale_warnings(d.example()), 0);
  ASSERT_TRUE(d.undo());
  EXPECT_EQ(d.example(), ex);
  ASSERT_TRUE(d.redo());
  EXPECT_TRUE(d.tree().children[0].children[0].rules.empty());
}

TEST(ExampleDocument, RetypingAnEntityReDerivesItsRulesAndRulesSetByHandThatNoLongerAdmitItAreAnError) {
  Example ex = fig2_example();
  derive_rules(*nav(), ex.world, ex.tree);
  Phrase& np = ex.tree.children[0].children[0];
  np.rules_override = true;  // set by hand: kept, and checked
  ExampleDocument d;
  d.reset(ex, nav(), "ex.json", "");
  int i = d.world().index_of("r1");
  Entity e = d.world().entities[static_cast<size_t>(i)];
  e.type = "kitchen";
  d.execute(replace_entity(i, e, "set r1 to kitchen"));
  EXPECT_TRUE(has_rule(d.tree(), "region_type:kitchen"));  // goal(r1)
  EXPECT_FALSE(has_rule(d.tree(), "region_type:lobby"));
  EXPECT_FALSE(has_errors(validate_example(d.example(), *nav())));
  // r5, which the phrase set by hand grounds to, retyped: its rules no longer admit region(r5).
  i = d.world().index_of("r5");
  e = d.world().entities[static_cast<size_t>(i)];
  e.type = "office";
  d.execute(replace_entity(i, e, "set r5 to office"));
  EXPECT_TRUE(has_rule(d.tree().children[0].children[0], "region_type:hallway"));  // kept as set
  auto ps = validate_example(d.example(), *nav());
  ASSERT_TRUE(has_errors(ps));
  bool named = false;
  for (const auto& pr : ps)
    named |= !pr.warning && pr.message.find("do not admit region(r5)") != std::string::npos && pr.phrase == PhrasePath{0, 0};
  EXPECT_TRUE(named);
  d.undo(), d.undo();
  EXPECT_EQ(d.example(), ex);
}

TEST(ExampleDocument, RulesLeftStaleByAnEditOutsideTheAnnotatorAreAWarningOnTheirPhrase) {
  Example ex = fig2_example();
  derive_rules(*nav(), ex.world, ex.tree);
  EXPECT_EQ(stale_warnings(ex), 0);
  Phrase& np = ex.tree.children[0].children[0];
  np.groundings.clear();  // region(r5) removed, region_type:hallway left
  auto ps = validate_example(ex, *nav());
  EXPECT_FALSE(has_errors(ps));
  ASSERT_EQ(stale_warnings(ex), 1);
  for (const auto& pr : ps)
    if (pr.message.find("stale rules") != std::string::npos) {
      EXPECT_TRUE(pr.warning);
      EXPECT_EQ(pr.phrase, (PhrasePath{0, 0}));
      EXPECT_NE(pr.message.find("region_type:hallway"), std::string::npos) << pr.message;
    }
  // A grounding added without its rules: the rule it requires is named.
  ex = fig2_example();
  derive_rules(*nav(), ex.world, ex.tree);
  ex.tree.children[0].children[0].groundings.push_back(parse_constituent("region(r4)"));
  ASSERT_EQ(stale_warnings(ex), 1);
  for (const auto& pr : validate_example(ex, *nav())) {
    if (pr.message.find("stale rules") != std::string::npos) {
      EXPECT_NE(pr.message.find("require region_type:office"), std::string::npos) << pr.message;
    }
  }
}

TEST(ExampleDocument, ARenameRenamesTheGroundingsUndoably) {
  // Bug 15: examples that referenced the old id silently pointed at nothing.
  ExampleDocument d;
  d.reset(fig2_example(), nav(), "ex.json", "");
  int i = d.world().index_of("r5");
  Entity e = d.world().entities[static_cast<size_t>(i)];
  e.id = "hall";
  EXPECT_EQ(d.ids_in_tree("r5").size(), 2u);
  d.execute(replace_entity(i, e, "rename r5 to hall"));
  EXPECT_EQ(d.tree().groundings[0].str(), "spatial_relation(back,hall)");
  EXPECT_EQ(d.tree().children[0].children[0].groundings[0].str(), "region(hall)");
  EXPECT_TRUE(d.ids_in_tree("r5").empty());
  d.undo();
  EXPECT_EQ(d.example(), fig2_example());
}

TEST(ExampleDocument, TheRevisionGrowsOnEveryChangeAndIsNeverReset) {
  ExampleDocument d;
  std::vector<long> seen = {d.revision()};
  d.reset(fig2_example(), nav(), "ex.json", "");
  seen.push_back(d.revision());
  d.execute(move_entities({"r1"}, 1, 0));
  seen.push_back(d.revision());
  d.undo();
  seen.push_back(d.revision());
  d.redo();
  seen.push_back(d.revision());
  EXPECT_FALSE(d.redo());  // nothing to redo: no change, no new revision
  EXPECT_EQ(d.revision(), seen.back());
  d.reset_world(test::fig2_world(), nav(), "");  // a new document: the history is new, the revision goes on
  seen.push_back(d.revision());
  EXPECT_FALSE(d.history().can_undo());
  for (size_t k = 1; k < seen.size(); ++k) EXPECT_GT(seen[k], seen[k - 1]);
  // The same world again is still a new revision (views cached by revision must refresh).
  long before = d.revision();
  d.reset_world(test::fig2_world(), nav(), "");
  EXPECT_GT(d.revision(), before);
}

TEST(ExampleDocument, SetTreeReplacesTheAnnotationAndUndoes) {
  ExampleDocument d;
  d.reset(fig2_example(), nav(), "ex.json", "");
  Phrase t = parse_ptb("(VP (VB stop))");
  d.execute(set_tree(t, "stop", "set the tree"));
  EXPECT_EQ(d.tree(), t);
  EXPECT_EQ(d.example().instruction, "stop");
  d.undo();
  EXPECT_EQ(d.example(), fig2_example());
}

TEST(ExampleDocument, AWorldAloneHasNoTree) {
  ExampleDocument d = doc_with(test::fig2_world());
  EXPECT_FALSE(d.has_tree());
  d.reset(fig2_example(), nav(), "ex.json", "");
  EXPECT_TRUE(d.has_tree());
  d.reset_world(test::fig2_world(), nav(), "w.json");
  EXPECT_FALSE(d.has_tree()) << "bug 13: opening a world kept the previous example's tree";
  EXPECT_TRUE(d.tree().groundings.empty());
}

TEST(ExampleDocument, RefusesInvalidWorldsWithTheReasonAndKeepsTheOldFile) {
  fs::path dir = test::test_dir("hdcg_doc_test_");
  fs::create_directories(dir);
  std::string f = (dir / "w.json").string();
  ExampleDocument d = doc_with(test::fig2_world());
  ASSERT_EQ(d.save_world(f), "");
  std::string before = read_file(f);
  EXPECT_FALSE(d.dirty());
  d.execute(add_entity(rect_region("r1", "kitchen", 0, 0, 1, 1)));  // duplicate id
  EXPECT_NE(d.save_world(f).find("duplicate entity id 'r1'"), std::string::npos);
  d.undo();
  d.execute(add_entity(rect_region("r9", "garage", 0, 0, 1, 1)));
  EXPECT_NE(d.save_world(f).find("unknown type 'garage'"), std::string::npos);
  d.undo();
  d.execute(add_entity(rect_region("r9", "office", 2, 2, 2, 5)));
  EXPECT_NE(d.save_world(f).find("degenerate"), std::string::npos);
  d.undo();
  d.execute(add_entity(rect_region("r9", "office", 2, 2, 2.02, 5)));  // bug 10: 2 cm wide
  EXPECT_NE(d.save_world(f).find("smaller than 0.1 m"), std::string::npos);
  d.undo();
  d.execute(add_entity(rect_region("my box", "office", 2, 2, 4, 5)));  // bug 15: breaks region(my box)
  EXPECT_NE(d.save_world(f).find("contains a space"), std::string::npos);
  EXPECT_EQ(read_file(f), before) << "the old file is intact";
  // A failing write (folder gone) leaves nothing half-written either.
  d.undo();
  d.execute(move_entities({"r1"}, 1, 0));
  EXPECT_NE(d.save_world((dir / "missing" / "w.json").string()), "");
  EXPECT_EQ(read_file(f), before);
  fs::remove_all(dir);
}

TEST(ExampleDocument, SavesAndLoadsJsonAndH2slXml) {
  fs::path dir = test::test_dir("hdcg_doc_xml_");
  fs::create_directories(dir);
  Entity box;
  box.id = "o1";
  box.type = "box";
  box.position = {1, 2, 0};
  Entity robot;
  robot.id = "o0";
  robot.type = "robot";
  World w;
  w.entities = {robot, box};
  ExampleDocument d;
  d.reset_world(w, SchemaLibrary::builtin().find("h2sl"), "");
  std::string x = (dir / "w.xml").string();
  ASSERT_EQ(d.save_world(x), "");
  EXPECT_EQ(d.world_path(), x);
  World back;
  ASSERT_EQ(ExampleDocument::load_world(x, back), "");
  EXPECT_EQ(back.entities, w.entities);
  // Bug 11: what the workbench saves as XML, `hdcg validate` reads as a world.
  EXPECT_EQ(classify(x, read_file(x)), FileKind::World);
  EXPECT_EQ(read_world_any(x).entities, w.entities);
  // Regions cannot go to H2SL XML.
  ExampleDocument n = doc_with(test::fig2_world());
  EXPECT_NE(n.save_world((dir / "nav.xml").string()).find("objects only"), std::string::npos);
  EXPECT_FALSE(fs::exists(dir / "nav.xml"));
  ASSERT_EQ(n.save_world((dir / "nav.json").string()), "");
  ASSERT_EQ(ExampleDocument::load_world((dir / "nav.json").string(), back), "");
  EXPECT_EQ(back.entities, n.world().entities);
  EXPECT_NE(ExampleDocument::load_world((dir / "missing.json").string(), back), "");
  fs::remove_all(dir);
}

TEST(ExampleDocument, TypesComeFromTheSchemaAndTheRobotIsAlwaysOffered) {
  ExampleDocument d = doc_with(World{});
  EXPECT_EQ(d.region_types().size(), 10u);
  // Bug 9: with the robot deleted, the object types offered only "box".
  auto ot = d.object_types();
  EXPECT_NE(std::find(ot.begin(), ot.end(), "robot"), ot.end());
  // An empty world is not "valid" without comment.
  ASSERT_FALSE(d.warnings().empty());
  EXPECT_NE(d.warnings()[0].find("empty"), std::string::npos);
  d = doc_with(test::fig2_world());
  EXPECT_EQ(d.unique_id("r"), "r8");
  d.execute(remove_entities({"robot"}));
  ASSERT_FALSE(d.warnings().empty());
  EXPECT_NE(d.warnings()[0].find("no robot"), std::string::npos);
}

TEST(ExampleDocument, SavingAnExampleWritesItsWorldFileOnlyWhenTheWorldChanged) {
  fs::path dir = test::test_dir("hdcg_doc_world_");
  std::string world = (dir / "w.json").string(), example = (dir / "e.json").string();
  // The world file as another tool wrote it: the same world, other bytes (a trailing comment-free newline run).
  write_file_atomic(world, world_to_json_text(test::fig2_world()) + "\n\n");
  Example ex = fig2_example();
  ex.world_ref = "w.json";
  ExampleDocument d;
  d.reset(ex, nav(), "", world);
  EXPECT_FALSE(d.world_changed());
  d.execute(set_tree(d.tree(), "go to the hall", "same tree"));
  ASSERT_EQ(d.save_example(example), "");
  EXPECT_EQ(read_file(world), world_to_json_text(test::fig2_world()) + "\n\n") << "an unchanged world was rewritten";
  // A world edit is written with the example.
  d.execute(move_entities({"r1"}, 1, 0));
  EXPECT_TRUE(d.world_changed());
  ASSERT_EQ(d.save_example(example), "");
  EXPECT_FALSE(d.world_changed());
  EXPECT_EQ(read_world(world), d.world());
  // A restored journal does not know the file: the world is written.
  ExampleDocument r;
  r.restore(d.example(), nav(), example, world);
  EXPECT_TRUE(r.world_changed());
  fs::remove_all(dir);
}

// Containers (issue 15): a rename reaches a container's members; removing a member removes the container.
TEST(ExampleDocument, ContainersFollowTheirMembers) {
  Example ex;
  ex.schema = "containers";
  ex.world = test::cone_row_world();
  ex.tree = parse_ptb("(NP (DT the) (NN row))");
  ex.tree.groundings = {parse_constituent("container(row,c0+c1+c2)")};
  Schema s = test::container_schema();
  ExampleDocument d;
  d.reset(ex, &s, "ex.json", "");
  EXPECT_EQ(d.ids_in_tree("c1").size(), 1u);
  int i = d.world().index_of("c1");
  Entity e = d.world().entities[static_cast<size_t>(i)];
  e.id = "mid";
  d.execute(replace_entity(i, e, "rename c1 to mid"));
  EXPECT_EQ(d.tree().groundings[0].str(), "container(row,c0+mid+c2)");
  d.execute(remove_entities({"c2"}));
  EXPECT_TRUE(d.tree().groundings.empty());
  d.undo();
  d.undo();
  EXPECT_EQ(d.example(), ex);
}

// A schema whose object types come from the world (h2sl: "from_world": "object.type") knows every type its
// worlds hold: H2SL's manipulation blocks are not "unknown types", and such an example saves.
TEST(ExampleDocument, TypesTakenFromTheWorldAreKnownTypes) {
  World w = test::cone_row_world();
  Entity block;
  block.id = "O1-cube-cube-base", block.cls = EntityClass::Object, block.type = "block", block.position = {1, 0, 0};
  w.entities.push_back(block);
  ExampleDocument d;
  d.reset_world(w, &SchemaLibrary::builtin().get("h2sl"), "");
  auto ot = d.object_types();
  EXPECT_NE(std::find(ot.begin(), ot.end(), "block"), ot.end());
  for (const auto& p : d.problems()) ADD_FAILURE() << p.message;
  // A closed list still refuses what it does not hold: navigation's region types.
  World nav = test::fig2_world();
  nav.entities[0].type = "garage";
  d.reset_world(nav, &SchemaLibrary::builtin().get("navigation"), "");
  ASSERT_FALSE(d.problems().empty());
  EXPECT_NE(d.problems()[0].message.find("unknown type 'garage'"), std::string::npos);
}

// Issue 26, item 4: the unsaved prompt for a new example named the world file, as if the world had
// changed. unsaved_what() says what has changes.
TEST(ExampleDocument, WhatHasUnsavedChangesIsNamedExampleOrWorld) {
  ExampleDocument d;
  d.reset(fig2_example(), nav(), "/c/a.json", "/c/worlds/fig2.json");
  EXPECT_EQ(d.unsaved_what(), "");
  d.execute(move_entities({"r1"}, 1, 0));
  EXPECT_EQ(d.unsaved_what(), "the world /c/worlds/fig2.json");
  d.undo();
  Phrase t = d.tree();
  t.groundings.clear();
  d.execute(set_tree(t, d.example().instruction, "clear the root"));
  EXPECT_EQ(d.unsaved_what(), "the example /c/a.json");
  d.execute(move_entities({"r1"}, 1, 0));
  EXPECT_EQ(d.unsaved_what(), "the example /c/a.json and its world /c/worlds/fig2.json");
  // A new example in a saved world: the example, not the world.
  ExampleDocument n;
  n.reset(Example{}, nav(), "", "/c/worlds/fig2.json");
  n.execute(set_tree(fig2_example().tree, "go to the hall", "type"));
  EXPECT_EQ(n.unsaved_what(), "the new example (not saved yet)");
}
