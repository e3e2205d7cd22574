// The crash journal: written a moment after a change (never over the user's file), removed when the
// document is clean, read back with every edit; the workbench-process kill test is in tests/app.
#include "annotator/autosave.h"

#include <gtest/gtest.h>

#include <filesystem>

#include "../test_util.h"
#include "corpus/formats.h"

using namespace hdcg;
namespace fs = std::filesystem;

struct Journalling : ::testing::Test {
  fs::path dir;
  ExampleDocument doc;
  void SetUp() override {
    dir = test::test_dir("hdcg_journal_");
    doc.reset_world(test::fig2_world(), &SchemaLibrary::builtin().get("navigation"), (dir / "w.json").string());
  }
  void TearDown() override { fs::remove_all(dir); }
};

TEST_F(Journalling, AChangeIsJournalledAfterTheDelayAndReadBack) {
  Autosave a((dir / "state" / "journal.json").string(), 1.0);
  EXPECT_EQ(a.tick(doc, "/corpus", 0.0), "");
  EXPECT_FALSE(fs::exists(a.path()));  // clean: nothing to journal
  doc.execute(add_entity(test::rect_region("r8", "office", 30, 30, 34, 34)));
  EXPECT_EQ(a.tick(doc, "/corpus", 10.0), "");
  EXPECT_TRUE(a.pending());
  EXPECT_FALSE(fs::exists(a.path()));  // not yet: 0 s old
  doc.execute(move_entities({"r8"}, 1, 0));
  EXPECT_EQ(a.tick(doc, "/corpus", 10.5), "");
  EXPECT_FALSE(fs::exists(a.path()));
  EXPECT_EQ(a.tick(doc, "/corpus", 11.0), "");  // 1 s after the first unjournalled change, although the second is newer
  ASSERT_TRUE(fs::exists(a.path()));
  EXPECT_FALSE(a.pending());
  std::string err;
  auto j = Autosave::read(a.path(), &err);
  ASSERT_TRUE(j) << err;
  EXPECT_EQ(j->example.world, doc.world());
  EXPECT_EQ(j->world_path, doc.world_path());
  EXPECT_EQ(j->corpus_dir, "/corpus");
  EXPECT_GT(j->written_at, 0);
  EXPECT_FALSE(fs::exists(doc.world_path()));  // the user's file was never written
}

TEST_F(Journalling, FocusLossWritesAtOnceAndACleanDocumentRemovesTheJournal) {
  Autosave a((dir / "journal.json").string(), 1.0);
  doc.execute(add_entity(test::rect_region("r8", "office", 30, 30, 34, 34)));
  a.tick(doc, "", 5.0, /*flush=*/true);
  ASSERT_TRUE(fs::exists(a.path()));
  doc.undo();  // back to the state on disk: clean
  a.tick(doc, "", 5.1);
  a.tick(doc, "", 7.0);
  EXPECT_FALSE(fs::exists(a.path()));
}

TEST_F(Journalling, RestoringGivesADirtyDocumentWithTheTreeAndThePaths) {
  Example ex = doc.example();
  ex.instruction = "go to the kitchen";
  ex.tree = parse_ptb("(VP (VB go) (PP (TO to) (NP (DT the) (NN kitchen))))");
  ex.tree.children[0].groundings = {parse_constituent("region(r2)")};
  ex.tree.reviewed = false;
  doc.reset(ex, doc.schema(), (dir / "e.json").string(), doc.world_path());
  doc.execute(set_tree(doc.tree(), "go to the kitchen", "same"));  // dirty
  ASSERT_EQ(Autosave::write((dir / "j.json").string(), doc, "c"), "");
  auto j = Autosave::read((dir / "j.json").string(), nullptr);
  ASSERT_TRUE(j);
  EXPECT_EQ(j->example.tree, doc.tree());
  EXPECT_EQ(j->path, doc.path());
  ExampleDocument back;
  back.restore(j->example, doc.schema(), j->path, j->world_path);
  EXPECT_TRUE(back.dirty());
  EXPECT_EQ(back.tree(), doc.tree());
}

TEST_F(Journalling, AnUnreadableJournalSaysWhy) {
  write_file_atomic((dir / "bad.json").string(), "{\"format\": \"something else\"}");
  std::string err;
  EXPECT_FALSE(Autosave::read((dir / "bad.json").string(), &err));
  EXPECT_NE(err.find("journal"), std::string::npos) << err;
  EXPECT_FALSE(Autosave::read((dir / "absent.json").string(), &err));
}

// Issue 27, item 1: valid JSON numbers that are no time (1e17, 1e300, -1e300) made the restore prompt
// crash (localtime returned null): the journal is read with its time unknown, and said so.
TEST_F(Journalling, AWrittenAtThatIsNoTimeIsReadAsUnknown) {
  doc.execute(add_entity(test::rect_region("r8", "office", 30, 30, 34, 34)));
  const std::string path = (dir / "journal.json").string();
  ASSERT_EQ(Autosave::write(path, doc, ""), "");
  std::string text = read_file(path);
  size_t at = text.find("\"written_at\"");
  ASSERT_NE(at, std::string::npos);
  size_t colon = text.find(':', at), end = text.find_first_of(",}\n", colon);
  for (const char* bad : {"1e17", "1e300", "-1e300", "-1", "0", "253402300800"}) {
    std::string t = text.substr(0, colon + 1) + " " + bad + text.substr(end);
    write_file_atomic(path, t);
    std::string err;
    auto j = Autosave::read(path, &err);
    ASSERT_TRUE(j) << bad << ": " << err;
    EXPECT_EQ(j->written_at, 0) << bad;
    EXPECT_EQ(journal_time(j->written_at), "at an unknown time") << bad;
    EXPECT_EQ(j->example.world, doc.world()) << "the work itself is kept";
  }
  EXPECT_EQ(journal_time(1766137273), journal_time(1766137273));
  EXPECT_EQ(journal_time(1766137273).size(), 19u) << journal_time(1766137273);  // YYYY-MM-DD HH:MM:SS
  EXPECT_EQ(journal_time(static_cast<long>(1e17)), "at an unknown time");
}
