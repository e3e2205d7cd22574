#include "core/language.h"

#include <gtest/gtest.h>

using namespace hdcg;

static const char* kPaper =
    "(VP (VB go) (PP (TO to) (NP (NP (DT the) (NN kitchen)) (SBAR (WHNP (WDT that)) (S (VP (VBZ is) (PP (IN down) "
    "(NP (DT the) (NN hall)))))))))";

TEST(Ptb, ParsesThePapersTreeAndWritesItBack) {
  Phrase p = parse_ptb(kPaper);
  EXPECT_EQ(p.label, "VP");
  EXPECT_EQ(p.text(), "go to the kitchen that is down the hall");
  EXPECT_EQ(p.phrase_count(), 10u);
  EXPECT_EQ(p.word_count(), 9u);
  EXPECT_EQ(to_ptb(p), kPaper);
}

TEST(Ptb, KeepsWordOrderWhenWordsFollowPhrases) {
  Phrase p = parse_ptb("(NP (NP (DT the) (NN box)) (RB here))");
  EXPECT_EQ(p.text(), "the box here");
  EXPECT_EQ(p.layout, (std::vector<bool>{false, true}));
  EXPECT_EQ(to_ptb(p), "(NP (NP (DT the) (NN box)) (RB here))");
}

TEST(Ptb, RejectsMalformedTrees) {
  EXPECT_THROW(parse_ptb(""), PtbError);
  EXPECT_THROW(parse_ptb("(NP (DT the)"), PtbError);
  EXPECT_THROW(parse_ptb("(NP (DT the)))"), PtbError);
  EXPECT_THROW(parse_ptb("(NP)"), PtbError);
  EXPECT_THROW(parse_ptb("(DT the)"), PtbError);
  std::string deep;
  for (int i = 0; i < 5000; ++i) deep += "(NP ";
  EXPECT_THROW(parse_ptb(deep), PtbError);
}

TEST(Constituent, StringFormRoundTrips) {
  Constituent c = parse_constituent("spatial_relation(back,r5)");
  EXPECT_EQ(c.kind, "spatial_relation");
  EXPECT_EQ(c.args, (std::vector<std::string>{"back", "r5"}));
  EXPECT_EQ(c.str(), "spatial_relation(back,r5)");
  EXPECT_THROW(parse_constituent("region"), std::invalid_argument);
  EXPECT_THROW(parse_constituent("region(a,,b)"), std::invalid_argument);
  EXPECT_EQ(parse_rule("region_type:kitchen"), (Rule{"region_type", "kitchen"}));
  EXPECT_THROW(parse_rule("kitchen"), std::invalid_argument);
}

TEST(Tokenize, LowercasesAndDropsPunctuation) {
  EXPECT_EQ(tokenize("Go to the Kitchen, please."), (std::vector<std::string>{"go", "to", "the", "kitchen", "please"}));
}

TEST(FitLayout, RecoversInterleavingFromTheInstruction) {
  // H2SL stores "the chair and the crate" as NP -> CC NP NP (words first).
  Phrase p = parse_ptb("(NP (CC and) (NP (DT the) (NN chair)) (NP (DT the) (NN crate)))");
  EXPECT_EQ(p.text(), "and the chair the crate");
  ASSERT_TRUE(fit_layout(p, tokenize("the chair and the crate")));
  EXPECT_EQ(p.text(), "the chair and the crate");
  EXPECT_EQ(to_ptb(p), "(NP (NP (DT the) (NN chair)) (CC and) (NP (DT the) (NN crate)))");
  // No arrangement reads "crate the": the tree is left alone.
  Phrase q = p;
  EXPECT_FALSE(fit_layout(q, tokenize("crate the chair and the")));
  EXPECT_EQ(q, p);
}

TEST(Ptb, TheIndentedTextPutsAPhrasePerLineAndReadsBack) {
  Phrase t = parse_ptb("(VP (VB go) (PP (TO to) (NP (DT the) (NN kitchen))))");
  EXPECT_EQ(to_ptb_indented(t), "(VP (VB go)\n  (PP (TO to)\n    (NP (DT the) (NN kitchen))))");
  EXPECT_EQ(parse_ptb(to_ptb_indented(t)), t);
}

// Reliability (issue 14, item 4): recovering the interleaving is polynomial. 30 words "the" and 30
// children "(NP (DT the))" read "the" x 60 in C(60, 30) = 1.2e17 ways; a last token that none has
// makes every one fail. Before: every way was tried.
#include "../test_util.h"

TEST(FitLayout, AnUnfittableSentenceIsRejectedInPolynomialTime) {
  Phrase p;
  p.label = "NP";
  for (int i = 0; i < 30; ++i) {
    p.words.push_back({"the", "DT", 0});
    p.children.push_back(parse_ptb("(NP (DT the))"));
  }
  p.normalise_layout();
  std::string text;
  for (int i = 0; i < 60; ++i) text += "the ";
  test::Bounded b = test::run_bounded(10, [&] {
    Phrase q = p;
    EXPECT_FALSE(fit_layout(q, tokenize(text + "crate")));
    EXPECT_EQ(q, p);  // left as it was
    EXPECT_TRUE(fit_layout(q, tokenize(text)));
    EXPECT_EQ(q.yield().size(), 60u);
  });
  EXPECT_TRUE(b.ok) << b.why;
}

// Issue 27, items 7 and 8: UTF-8 is checked at the boundary, to the byte.
TEST(Text, Utf8ErrorsAreFoundAtTheirByte) {
  EXPECT_EQ(utf8_error_offset("go to the caf\xc3\xa9 \xe2\x82\xac \xf0\x9f\x98\x80"), std::string::npos);
  EXPECT_EQ(utf8_error_offset(""), std::string::npos);
  EXPECT_EQ(utf8_error_offset("go\xff"), 2u);
  EXPECT_EQ(utf8_error_offset("ab\xc3"), 2u) << "cut short";
  EXPECT_EQ(utf8_error_offset("\xc0\xaf"), 0u) << "overlong";
  EXPECT_EQ(utf8_error_offset("x\xe0\x80\xaf"), 1u) << "overlong";
  EXPECT_EQ(utf8_error_offset("\xed\xa0\x80"), 0u) << "a surrogate";
  EXPECT_EQ(utf8_error_offset("\xf4\x90\x80\x80"), 0u) << "past U+10FFFF";
  EXPECT_EQ(utf8_error_offset("a\xe2\x28\xa1"), 1u);
  EXPECT_EQ(control_char_offset("go\tto"), std::string::npos);
  EXPECT_EQ(control_char_offset("go\tto", false), 2u);
  EXPECT_EQ(control_char_offset("go\x01"), 2u);
  EXPECT_EQ(control_char_offset("go\x7f"), 2u);
}
