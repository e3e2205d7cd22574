// The annotation queue document (corpus/queue.h).
#include "corpus/queue.h"

#include <gtest/gtest.h>

#include <fstream>

#include "corpus/formats.h"

using namespace hdcg;
namespace fs = std::filesystem;

namespace {

struct TempDir {
  fs::path dir;
  TempDir() {
    dir = fs::temp_directory_path() / ("hdcg_queue_test_" + std::to_string(::getpid()) + "_" +
                                       ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir);
    fs::create_directories(dir / "worlds");
    std::ofstream(dir / "worlds" / "a.json") << "{}";
    std::ofstream(dir / "worlds" / "b.json") << "{}";
  }
  ~TempDir() { fs::remove_all(dir); }
  std::string world(const char* w) const { return (dir / "worlds" / w).string(); }
};

// The error a text gives, as "line: message" ("" when it reads).
std::string refusal(const std::string& text, const std::string& base, const std::string& world) {
  try {
    queue_from_text("s.txt", text, base, world, nullptr);
  } catch (const InputError& e) {
    return std::to_string(e.line) + ": " + e.message;
  }
  return "";
}

}  // namespace

TEST(Queue, TextGivesOneEntryPerSentenceInArrivalOrder) {
  TempDir t;
  std::vector<std::string> warnings;
  Queue q = queue_from_text("s.txt", "go to the kitchen\n\n# a comment\n  walk to the office  \r\nworlds/b.json\tgo to the lobby\n",
                            t.dir.string(), t.world("a.json"), &warnings);
  ASSERT_EQ(q.entries.size(), 3u);
  EXPECT_TRUE(warnings.empty());
  EXPECT_EQ(q.entries[0].id, 1);
  EXPECT_EQ(q.entries[0].line, 1);
  EXPECT_EQ(q.entries[0].sentence, "go to the kitchen");
  EXPECT_EQ(q.entries[0].world, t.world("a.json"));
  EXPECT_EQ(q.entries[1].sentence, "walk to the office");  // trimmed, \r dropped
  EXPECT_EQ(q.entries[1].line, 4);
  EXPECT_EQ(q.entries[2].world, t.world("b.json"));  // relative to the text's folder
  EXPECT_EQ(q.entries[2].line, 5);
  for (const auto& e : q.entries) EXPECT_EQ(e.state, QueueState::New);
}

TEST(Queue, ADuplicateOnTheSameWorldIsQueuedOnceWithAWarningNamingBothLines) {
  TempDir t;
  std::vector<std::string> warnings;
  Queue q = queue_from_text("s.txt", "go to the kitchen\nGo to the kitchen!\nworlds/b.json\tgo to the kitchen\n", t.dir.string(),
                            t.world("a.json"), &warnings);
  ASSERT_EQ(q.entries.size(), 2u);  // the same words on another world is another entry
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_EQ(warnings[0], "s.txt:2: the same sentence as line 1 on the same world: queued once");
}

TEST(Queue, OddLinesAreRefusedNamingTheLine) {
  TempDir t;
  const std::string base = t.dir.string(), a = t.world("a.json");
  EXPECT_EQ(refusal("go to the kitchen\nwalk \xff\xfe there\n", base, a),
            "2: not valid UTF-8 at byte 6 of the line (a text file of sentences, one a line)");
  std::string long_line;
  for (int i = 0; i < 61; ++i) long_line += "go ";
  EXPECT_EQ(refusal("ok\n" + long_line + "\n", base, a),
            "2: the sentence has 61 words; the limit is 60 (split it: one instruction a line)");
  EXPECT_EQ(refusal("...\n", base, a), "1: no words in \"...\"");
  EXPECT_EQ(refusal("go\x01 there\n", base, a), "1: a control character (0x01) in the line");
  EXPECT_EQ(refusal("a\tb\tc\n", base, a), "1: more than one tab: a line is `sentence` or `world<TAB>sentence`");
  EXPECT_EQ(refusal("\tgo there\n", base, ""), "1: no world before the tab");
  EXPECT_EQ(refusal("go there\n", base, ""),
            "1: no world for this sentence: give --world, or write the line as world<TAB>sentence");
  EXPECT_NE(refusal("worlds/nope.json\tgo there\n", base, "").find("1: the world worlds/nope.json does not exist"), std::string::npos);
  EXPECT_EQ(refusal("\n\n# only comments\n", base, a),
            "0: no sentences (one a line; blank lines and lines starting with # are skipped)");
  EXPECT_EQ(refusal("", base, a), "0: no sentences (one a line; blank lines and lines starting with # are skipped)");
}

TEST(Queue, WritesAndReadsBackWithPathsRelativeToTheQueue) {
  TempDir t;
  Queue q = queue_from_text("s.txt", "go to the kitchen\nwalk to the office\ngo to the lobby\n", t.dir.string(), t.world("a.json"), nullptr);
  q.seed = 7;
  q.scored_with = "m.json";
  q.entries[0].state = QueueState::Annotated;
  q.entries[0].example = (t.dir / "corpus" / "go_to_the_kitchen.json").string();
  q.entries[1].state = QueueState::Skipped;
  q.entries[1].skip_reason = "not an instruction";
  Uncertainty u;
  u.found = true, u.score = 0.75, u.parse_doubt = 0.5, u.margin_doubt = 0.5, u.answer = "goal(r4)";
  q.entries[2].score = u;
  const std::string file = (t.dir / "q.json").string();
  std::string bytes = write_queue(q, file);
  EXPECT_NE(bytes.find("\"world\": \"worlds/a.json\""), std::string::npos) << bytes;
  EXPECT_NE(bytes.find("\"example\": \"corpus/go_to_the_kitchen.json\""), std::string::npos);
  Queue r = read_queue(file, bytes);
  EXPECT_EQ(write_queue(r, file), bytes);  // byte-stable
  ASSERT_EQ(r.entries.size(), 3u);
  EXPECT_EQ(r.seed, 7u);
  EXPECT_EQ(r.scored_with, "m.json");
  EXPECT_EQ(r.entries[0].example, q.entries[0].example);
  EXPECT_EQ(r.entries[0].world, t.world("a.json"));
  EXPECT_EQ(r.entries[1].skip_reason, "not an instruction");
  ASSERT_TRUE(r.entries[2].score);
  EXPECT_DOUBLE_EQ(r.entries[2].score->score, 0.75);
  EXPECT_EQ(r.entries[2].score->answer, "goal(r4)");
  EXPECT_FALSE(r.entries[1].score);
  // Moved with its files, it still finds them.
  fs::rename(t.dir, t.dir.string() + "_moved");
  Queue moved = read_queue(t.dir.string() + "_moved/q.json", bytes);
  EXPECT_EQ(moved.entries[0].world, t.dir.string() + "_moved/worlds/a.json");
  fs::rename(t.dir.string() + "_moved", t.dir);
}

TEST(Queue, ReadingRefusesABrokenDocumentNamingTheLine) {
  auto why = [](const std::string& text) {
    try {
      read_queue("q.json", text);
    } catch (const InputError& e) {
      return std::to_string(e.line) + ": " + e.message;
    }
    return std::string();
  };
  EXPECT_EQ(why("{\"entries\": []}"), "1: not an annotation queue (no \"hdcg_queue\": make one with hdcg queue new)");
  EXPECT_EQ(why("{\"hdcg_queue\": 2, \"entries\": []}"), "1: queue version 2; this program reads version 1");
  const std::string head = "{\"hdcg_queue\": 1, \"entries\": [\n";
  EXPECT_EQ(why(head + "{\"id\": 1, \"state\": \"done\", \"world\": \"w.json\", \"sentence\": \"go\"}]}"),
            "2: unknown state \"done\" (new, suggested, annotated, reviewed or skipped)");
  EXPECT_EQ(why(head + "{\"id\": 1, \"state\": \"new\", \"world\": \"w.json\", \"sentence\": \"go\"},\n"
                       "{\"id\": 1, \"state\": \"new\", \"world\": \"w.json\", \"sentence\": \"go\"}]}"),
            "3: entry id 1 is used twice");
  EXPECT_EQ(why(head + "{\"id\": 1, \"state\": \"annotated\", \"world\": \"w.json\", \"sentence\": \"go\"}]}"),
            "2: entry 1 is annotated but names no example file");
  EXPECT_EQ(why(head + "{\"id\": 1, \"state\": \"new\", \"world\": \"w.json\"}]}"), "2: missing \"sentence\"");
  EXPECT_EQ(why(head + "{\"id\": 1, \"state\": \"new\", \"world\": \"w.json\", \"sentence\": \"go\",\n"
                       " \"uncertainty\": {\"score\": 2, \"parse_doubt\": 0, \"margin_doubt\": 0, \"disagreement\": 0, \"empty_root\": 0}}]}"),
            "3: \"score\" must be from 0 to 1");
  EXPECT_EQ(why(head + "{\"id\": 1, \"state\": \"new\""), "2: syntax error while parsing object - unexpected end of input; expected '}'");
}

TEST(Queue, OrdersAreDeterministicAndNextPendingSkipsWhatIsDone) {
  TempDir t;
  Queue q = queue_from_text("s.txt", "one\ntwo\nthree\nfour\nfive\n", t.dir.string(), t.world("a.json"), nullptr);
  auto scored = [](double s) {
    Uncertainty u;
    u.found = true, u.score = s;
    return u;
  };
  q.entries[0].score = scored(0.2), q.entries[1].score = scored(0.9), q.entries[2].score = scored(0.5);
  q.entries[4].score = scored(0.9);  // entry 4 is not scored
  EXPECT_EQ(queue_order(q, QueueOrder::Arrival), (std::vector<int>{0, 1, 2, 3, 4}));
  std::vector<int> r = queue_order(q, QueueOrder::Random);
  // By score: highest first, unscored last, and the two at 0.9 in the random order's sequence.
  std::vector<int> by_score = queue_order(q, QueueOrder::Score);
  auto pos = [&](int i) { return std::find(r.begin(), r.end(), i) - r.begin(); };
  EXPECT_EQ(by_score.size(), 5u);
  EXPECT_EQ(std::vector<int>(by_score.begin() + 2, by_score.end()), (std::vector<int>{2, 0, 3}));
  EXPECT_EQ(by_score[0], pos(1) < pos(4) ? 1 : 4);
  EXPECT_EQ(by_score[1], pos(1) < pos(4) ? 4 : 1);
  for (uint64_t seed : {2, 3, 4, 5}) {  // some seed puts the later arrival first: ties do not follow arrival
    Queue other_seed = q;
    other_seed.seed = seed;
    if (queue_order(other_seed, QueueOrder::Score)[0] == 4) break;
    ASSERT_NE(seed, 5u) << "no seed of 2-5 breaks the tie the other way";
  }
  EXPECT_EQ(r, queue_order(q, QueueOrder::Random));  // the same every time
  std::vector<int> sorted = r;
  std::sort(sorted.begin(), sorted.end());
  EXPECT_EQ(sorted, (std::vector<int>{0, 1, 2, 3, 4}));
  Queue other = q;
  other.seed = 2;
  EXPECT_NE(queue_order(other, QueueOrder::Random), r);
  EXPECT_EQ(next_pending(q, QueueOrder::Score), 1);
  q.entries[1].state = QueueState::Annotated, q.entries[1].example = "x.json";
  q.entries[4].state = QueueState::Skipped;
  EXPECT_EQ(next_pending(q, QueueOrder::Score), 2);
  EXPECT_EQ(next_pending(q, QueueOrder::Score, 3), 0);  // the one open is passed over
  q.entries[2].state = QueueState::Reviewed, q.entries[2].example = "y.json";
  QueueProgress p = queue_progress(q);
  EXPECT_EQ(p.total, 5);
  EXPECT_EQ(p.done(), 2);
  EXPECT_EQ(progress_text(p), "2 of 5 annotated (1 reviewed), 1 skipped");
  for (auto& e : q.entries) e.state = QueueState::Skipped;
  EXPECT_EQ(next_pending(q, QueueOrder::Arrival), -1);
}
