#include "core/parser.h"

#include <gtest/gtest.h>

#include <cmath>
#include <set>

using namespace hdcg;

static std::vector<Phrase> training_trees() {
  return {parse_ptb("(VP (VB go) (PP (TO to) (NP (DT the) (NN kitchen))))"),
          parse_ptb("(VP (VB walk) (PP (TO to) (NP (NP (DT the) (NN office)) (PP (IN near) (NP (DT the) (NN lobby))))))"),
          parse_ptb("(VP (VB enter) (NP (NP (DT the) (NN lab)) (SBAR (WHNP (WDT that)) (S (VP (VBZ is) (PP (IN behind) "
                    "(NP (DT the) (NN hall))))))))"),
          parse_ptb("(VP (VB visit) (NP (NP (DT the) (NN office)) (CC and) (NP (DT the) (NN kitchen))))"),
          parse_ptb("(VP (VB head) (PRT (RP over)) (PP (TO to) (NP (DT the) (JJ big) (NN lobby))))")};
}

static Pcfg grammar() {
  static std::vector<Phrase> trees = training_trees();
  std::vector<const Phrase*> ptrs;
  for (const auto& t : trees) ptrs.push_back(&t);
  return Pcfg::estimate(ptrs);
}

TEST(Pcfg, ReparsesItsTrainingTrees) {
  Pcfg g = grammar();
  for (const auto& t : training_trees()) {
    std::vector<std::string> words;
    for (const Word* w : t.yield()) words.push_back(w->text);
    auto parses = g.parse(words, 1);
    ASSERT_FALSE(parses.empty()) << to_ptb(t);
    EXPECT_EQ(to_ptb(parses[0].tree), to_ptb(t));
    BracketScore s = score_brackets(parses[0].tree, t);
    EXPECT_DOUBLE_EQ(s.f1(), 1.0);
  }
}

TEST(Pcfg, GeneralisesToNewCombinations) {
  Pcfg g = grammar();
  auto p = g.parse(tokenize("go to the lab that is near the kitchen"), 1);
  ASSERT_FALSE(p.empty());
  EXPECT_EQ(to_ptb(p[0].tree),
            "(VP (VB go) (PP (TO to) (NP (NP (DT the) (NN lab)) (SBAR (WHNP (WDT that)) (S (VP (VBZ is) (PP (IN near) "
            "(NP (DT the) (NN kitchen)))))))))");
}

TEST(Pcfg, UnseenWordsStillParse) {
  Pcfg g = grammar();
  auto p = g.parse(tokenize("go to the gazebo"), 3);
  ASSERT_FALSE(p.empty());
  EXPECT_EQ(p[0].tree.text(), "go to the gazebo");
  EXPECT_EQ(Pcfg::signature("running"), "UNK-ing");
  EXPECT_EQ(Pcfg::signature("Boston"), "UNK-Cap");
  EXPECT_EQ(Pcfg::signature("42nd"), "UNK-num");
}

TEST(Pcfg, NBestIsSortedAndDistinct) {
  Pcfg g = grammar();
  auto p = g.parse(tokenize("visit the office near the lobby and the kitchen"), 5);
  ASSERT_GE(p.size(), 2u);
  for (size_t i = 1; i < p.size(); ++i) {
    EXPECT_GE(p[i - 1].log_prob, p[i].log_prob);
    EXPECT_NE(to_ptb(p[i - 1].tree), to_ptb(p[i].tree));
  }
}

TEST(Pcfg, NoParseIsAnEmptyList) {
  Pcfg g = grammar();
  EXPECT_TRUE(g.parse({}, 1).empty());
  EXPECT_TRUE(g.parse(tokenize("the the the"), 1).empty());
}

TEST(Brackets, CountMatches) {
  Phrase a = parse_ptb("(NP (NP (DT the) (NN box)) (PP (IN on) (NP (DT the) (NN table))))");
  Phrase b = parse_ptb("(NP (DT the) (NN box) (PP (IN on) (NP (DT the) (NN table))))");
  BracketScore s = score_brackets(b, a);
  EXPECT_EQ(s.gold, 4);
  EXPECT_EQ(s.predicted, 3);
  EXPECT_EQ(s.matched, 3);
}

// Reliability (issue 14): long sentences are refused at once naming the limit; A -> A is never a rule.
#include "../test_util.h"

TEST(Pcfg, ASentenceOverTheLengthLimitIsRefusedAtOnceNamingIt) {
  Pcfg g = grammar();
  std::vector<std::string> words;
  for (int i = 0; i < 2000; ++i) words.push_back(i % 2 ? "kitchen" : "the");
  test::Bounded b = test::run_bounded(10, [&] {
    try {
      g.parse(words, 1);
      ADD_FAILURE() << "2,000 words should be refused";
    } catch (const std::length_error& e) {
      EXPECT_NE(std::string(e.what()).find("2000 words; the parser takes at most 100"), std::string::npos) << e.what();
    }
  });
  EXPECT_TRUE(b.ok) << b.why;
  EXPECT_LT(b.peak_mb, 256);
  words.resize(Pcfg::kMaxWords);
  EXPECT_NO_THROW(g.parse(words, 1));
  EXPECT_EQ(Pcfg::length_problem(100), "");
}

TEST(Pcfg, APhraseOverOneOfItsOwnLabelIsNotASelfLoop) {
  Phrase t = parse_ptb("(VP (VB go) (PP (TO to) (NP (NP (DT the) (NN kitchen)))))");
  Pcfg g = Pcfg::estimate({&t});
  for (const auto& u : g.unary) EXPECT_NE(u.parent, u.child) << g.symbols[static_cast<size_t>(u.parent)];
  EXPECT_FALSE(g.parse({"go", "to", "the", "kitchen"}, 3).empty());
}

// parse_robust() (issue 13): never dead-ends, says how it found a tree, and changes nothing the grammar parses.
static std::vector<std::string> yield_of(const Phrase& t) {
  std::vector<std::string> out;
  for (const Word* w : t.yield()) out.push_back(w->text);
  return out;
}

TEST(PcfgRobust, AnExactParseIsReturnedUnchanged) {
  Pcfg g = grammar();
  for (const char* s : {"go to the kitchen", "go to the lab that is near the kitchen", "visit the office near the lobby and the kitchen"}) {
    auto exact = g.parse(tokenize(s), 3);
    auto robust = g.parse_robust(tokenize(s), 3);
    ASSERT_FALSE(exact.empty()) << s;
    ASSERT_EQ(robust.size(), exact.size()) << s;
    for (size_t i = 0; i < exact.size(); ++i) {
      EXPECT_EQ(to_ptb(robust[i].tree), to_ptb(exact[i].tree)) << s;
      EXPECT_EQ(robust[i].log_prob, exact[i].log_prob) << s;
      EXPECT_EQ(robust[i].fallback, "") << s;
    }
  }
}

TEST(PcfgRobust, FillerWordsAreSetAsideAndPutBackWhereTheyWere) {
  Pcfg g = grammar();
  ASSERT_TRUE(g.parse(tokenize("please go to the kitchen"), 1).empty());  // the trees never had "please"
  auto p = g.parse_robust(tokenize("please go to the kitchen"), 1);
  ASSERT_EQ(p.size(), 1u);
  EXPECT_EQ(p[0].fallback, "filler words set aside");
  EXPECT_EQ(to_ptb(p[0].tree), "(VP (UH please) (VB go) (PP (TO to) (NP (DT the) (NN kitchen))))");
  // A request opening, and a filler inside a phrase: put into the shallowest phrase at its position.
  p = g.parse_robust(tokenize("could you visit the office and then the kitchen now"), 1);
  ASSERT_EQ(p.size(), 1u);
  EXPECT_EQ(p[0].fallback, "filler words set aside");
  EXPECT_EQ(to_ptb(p[0].tree),
            "(VP (MD could) (PRP you) (VB visit) (NP (NP (DT the) (NN office)) (CC and) (RB then) (NP (DT the) (NN kitchen))) (RB now))");
}

TEST(PcfgRobust, TheSmoothedGrammarParsesNewOrdersAndTheStemFindsTheTag) {
  Pcfg g = grammar();
  // VP -> VB PRT NP was never seen (only VB PRT PP); "walking" is unknown, its stem "walk" known as VB.
  ASSERT_TRUE(g.parse(tokenize("head over the kitchen"), 1).empty());
  auto p = g.parse_robust(tokenize("head over the kitchen"), 1);
  ASSERT_EQ(p.size(), 1u);
  EXPECT_EQ(p[0].fallback, "smoothed grammar");
  EXPECT_EQ(p[0].tree.label, "VP");
  EXPECT_EQ(yield_of(p[0].tree), tokenize("head over the kitchen"));
  auto w = g.parse_robust(tokenize("walking to the kitchen"), 1);
  ASSERT_EQ(w.size(), 1u);
  EXPECT_EQ(w[0].tree.words.at(0).pos, "VB") << to_ptb(w[0].tree);  // the stem's tag, not the signature's NN
}

TEST(PcfgRobust, EverySentenceGetsATreeOverItsWordsInOrder) {
  Pcfg g = grammar();
  // Word salad from the lexicon, unknown words and fillers: each gets a VP over exactly its words.
  const std::vector<std::string> vocab = {"go", "to", "the", "kitchen", "near", "and", "that", "is", "please", "zorb",
                                          "quickly", "lobby", "over", "the", "behind", "frobnicated", "42", "Boston"};
  unsigned seed = 12345;
  for (int n = 0; n < 300; ++n) {
    std::vector<std::string> words;
    size_t len = 1 + n % 14;
    for (size_t k = 0; k < len; ++k) {
      seed = seed * 1103515245u + 12345u;
      words.push_back(vocab[(seed >> 16) % vocab.size()]);
    }
    auto p = g.parse_robust(words, 5);
    ASSERT_FALSE(p.empty()) << ::testing::PrintToString(words);
    std::set<std::string> distinct;
    for (const auto& x : p) distinct.insert(to_ptb(x.tree));
    EXPECT_EQ(distinct.size(), p.size()) << "the n best are distinct trees";
    if (!p[0].fallback.empty() && p[0].fallback != "filler words set aside") {
      EXPECT_LE(p.size(), static_cast<size_t>(Pcfg::kBackoffBest));
    }
    for (const auto& x : p) {
      EXPECT_EQ(x.tree.label, "VP");
      EXPECT_EQ(yield_of(x.tree), words);
      EXPECT_TRUE(std::isfinite(x.log_prob));
    }
  }
  auto only = g.parse_robust({"please"}, 1);
  ASSERT_EQ(only.size(), 1u);
  EXPECT_EQ(yield_of(only[0].tree), std::vector<std::string>{"please"});
  EXPECT_TRUE(g.parse_robust({}, 1).empty());
  EXPECT_THROW(g.parse_robust(std::vector<std::string>(Pcfg::kMaxWords + 1, "go"), 1), std::length_error);
}

// Issue 27, item 13: a grammar with a unary 2-cycle (S -> VP, VP -> S) does not fill the n-best list
// with one tree padded by S/VP chains: no chain of single-child phrases repeats a label.
static bool unary_chain_repeats(const Phrase& p) {
  std::set<std::string> seen{p.label};
  const Phrase* at = &p;
  while (at->words.empty() && at->children.size() == 1) {
    at = &at->children[0];
    if (!seen.insert(at->label).second) return true;
  }
  for (const auto& c : p.children)
    if (unary_chain_repeats(c)) return true;
  return false;
}

TEST(Pcfg, AUnaryCycleDoesNotPadTheNBestList) {
  std::vector<Phrase> trees = {parse_ptb("(S (VP (VB go) (NN home)))"), parse_ptb("(VP (S (VB go) (NN home)))"),
                               parse_ptb("(S (VB stop) (NN now))")};
  std::vector<const Phrase*> ptrs;
  for (const auto& t : trees) ptrs.push_back(&t);
  Pcfg g = Pcfg::estimate(ptrs);
  auto parses = g.parse({"go", "home"}, 10);
  ASSERT_FALSE(parses.empty());
  std::set<std::string> distinct;
  for (const auto& p : parses) {
    EXPECT_FALSE(unary_chain_repeats(p.tree)) << to_ptb(p.tree);
    EXPECT_TRUE(distinct.insert(to_ptb(p.tree)).second) << "twice: " << to_ptb(p.tree);
  }
  EXPECT_LE(parses.size(), 4u) << "S, VP, S over VP and VP over S: nothing more to list";
}

// Issue 27, item 12: 100 unknown words with 100 parses took 25 s (20 words 1.5 s): the k-best lists
// are combined best first and stop where nothing more can enter. A hang guard, not a speed target
// (bench parse measures that).
TEST(Pcfg, AHundredBestParsesOfAHundredUnknownWordsFinish) {
  Pcfg g = grammar();
  std::vector<std::string> words;
  for (int i = 0; i < 100; ++i) words.push_back("zork" + std::to_string(i));
  test::Bounded b = test::run_bounded(60, [&] {
    auto parses = g.parse(words, 100);
    for (size_t i = 1; i < parses.size(); ++i) EXPECT_GE(parses[i - 1].log_prob, parses[i].log_prob);
  });
  EXPECT_TRUE(b.ok) << b.why;
}

// A PP led by "to" is a category of its own in the grammar (a verb takes one: the goal; a superlative's
// complement stays in its NP), and parses give it its label back. Trained on both shapes, "go to the
// nearest stairs to the lab" keeps the second to-PP in the NP, where one PP label for all would put it
// on the verb as the path-then-goal trees do.
TEST(Pcfg, APrepositionalPhraseLedByToIsACategoryOfItsOwn) {
  std::vector<Phrase> trees = {
      parse_ptb("(VP (VB go) (PP (IN down) (NP (DT the) (NN hall))) (PP (TO to) (NP (DT the) (NN kitchen))))"),
      parse_ptb("(VP (VB go) (PP (IN down) (NP (DT the) (NN hall))) (PP (TO to) (NP (DT the) (NN lab))))"),
      parse_ptb("(VP (VB go) (PP (IN along) (NP (DT the) (NN hall))) (PP (TO to) (NP (DT the) (NNS stairs))))"),
      parse_ptb("(VP (VB go) (PP (TO to) (NP (DT the) (JJS nearest) (NNS stairs) (PP (TO to) (NP (DT the) (NN office))))))"),
      parse_ptb("(VP (VB go) (PP (TO to) (NP (DT the) (JJS nearest) (NN kitchen))))"),
  };
  std::vector<const Phrase*> ptrs;
  for (const auto& t : trees) ptrs.push_back(&t);
  Pcfg g = Pcfg::estimate(ptrs);
  auto best = g.parse({"go", "to", "the", "nearest", "stairs", "to", "the", "lab"}, 1);
  ASSERT_FALSE(best.empty());
  EXPECT_EQ(to_ptb(best[0].tree), "(VP (VB go) (PP (TO to) (NP (DT the) (JJS nearest) (NNS stairs) (PP (TO to) (NP (DT the) (NN lab))))))");
  auto path = g.parse({"go", "down", "the", "hall", "to", "the", "lab"}, 1);
  ASSERT_FALSE(path.empty());
  EXPECT_EQ(to_ptb(path[0].tree), "(VP (VB go) (PP (IN down) (NP (DT the) (NN hall))) (PP (TO to) (NP (DT the) (NN lab))))");
  EXPECT_EQ(to_ptb(path[0].tree).find('|'), std::string::npos);
}
