#include "core/wordnet.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <string>

using namespace hdcg;

namespace {
// The distance at which `lemma` is a neighbour of `noun`; -1 when it is not one.
int distance(const std::string& noun, const std::string& lemma) {
  for (const RelatedNoun& r : wordnet_neighbours(noun))
    if (r.lemma == lemma) return r.distance;
  return -1;
}
}  // namespace

TEST(WordNet, RelatesNounsOfPhysicalThingsWithinTwoSteps) {
  ASSERT_TRUE(wordnet_available()) << "scripts/deps.sh installs wordnet-base";
  EXPECT_EQ(distance("couch", "sofa"), 0);          // a synonym
  EXPECT_EQ(distance("table", "desk"), 1);          // a kind of table
  EXPECT_EQ(distance("table", "counter"), 1);
  EXPECT_EQ(distance("fridge", "refrigerator"), 1); // the kind a fridge is
  EXPECT_EQ(distance("chair", "seat"), 1);
  EXPECT_EQ(distance("chair", "stool"), 2);         // a sibling kind: both are seats
  EXPECT_EQ(distance("hammer", "mallet"), 1);       // "mallet, beetle" is a kind of hammer
  EXPECT_EQ(distance("chair", "chair"), 0);
}

TEST(WordNet, LeavesOutUnusualSensesAndOtherThings) {
  ASSERT_TRUE(wordnet_available());
  // "table" of data is not furniture (noun.communication), nor are its kinds.
  EXPECT_EQ(distance("table", "timetable"), -1);
  // A box's sense as a seat in a coach is not among its usual senses: a seat is not a box.
  EXPECT_EQ(distance("box", "seat"), -1);
  // "furnishing" is two steps up from table: too general.
  EXPECT_EQ(distance("table", "furnishing"), -1);
  // Under a large class (every container) the siblings are left out.
  EXPECT_EQ(distance("box", "bag"), -1);
  // Not a noun of a physical thing, or not a noun at all.
  EXPECT_TRUE(wordnet_neighbours("quickly").empty());
  EXPECT_TRUE(wordnet_neighbours("happiness").empty());
  EXPECT_TRUE(wordnet_neighbours("").empty());
  EXPECT_TRUE(wordnet_neighbours(" ").empty());
  EXPECT_TRUE(wordnet_neighbours("table?").empty());
  EXPECT_TRUE(wordnet_neighbours("2006").empty());  // the licence lines' keys are no nouns either
  EXPECT_EQ(distance("Table", "desk"), 1);          // a name is looked up in lower case
  // Multi-word lemmas are left out: every neighbour is one lower-case word.
  for (const RelatedNoun& r : wordnet_neighbours("fridge")) {
    EXPECT_EQ(r.lemma.find_first_of("_- ABCDEFGHIJKLMNOPQRSTUVWXYZ"), std::string::npos) << r.lemma;
  }
}

TEST(WordNet, NearestFirstAndTheSameAnswerEveryTime) {
  ASSERT_TRUE(wordnet_available());
  const auto& a = wordnet_neighbours("chair");
  ASSERT_FALSE(a.empty());
  EXPECT_EQ(a.front().lemma, "chair");
  for (size_t i = 1; i < a.size(); ++i) EXPECT_FALSE(a[i] < a[i - 1]) << a[i].lemma;
  EXPECT_EQ(&wordnet_neighbours("chair"), &a);  // kept, not recomputed
}

// The database missing: a message naming the folder, never an empty answer taken for "no neighbours".
// Run in a fresh process (the lexicon opens once per process).
TEST(WordNetDeathTest, AMissingDatabaseIsNamed) {
  GTEST_FLAG_SET(death_test_style, "threadsafe");
  EXPECT_EXIT(
      {
        setenv("WNSEARCHDIR", "/nonexistent/wordnet", 1);
        std::string why;
        if (wordnet_available(&why)) std::exit(3);
        if (why.find("/nonexistent/wordnet") == std::string::npos) std::exit(4);
        try {
          wordnet_neighbours("table");
        } catch (const WordNetMissing& e) {
          std::exit(std::string(e.what()) == why ? 0 : 5);
        }
        std::exit(6);
      },
      ::testing::ExitedWithCode(0), "");
}
