// Tests of core/features/classes.h: word classes
#include "core/features/classes.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>
#include <vector>

#include "../../test_util.h"
#include "core/features.h"
#include "core/model.h"
#include "probe.h"

using namespace hdcg;
using test::FeatureProbe;
using test::SetProbe;

// Word classes (issue 13): the words of a domain's value stand as that value, so paraphrases share what
// is learnt of each; an argument whose domain the subtree names otherwise is told so (yield_other).
TEST(ClassFeatures, WordsOfAClassStandAsTheirValue) {
  Schema s = test::navigation_schema();
  s.domains[0].words = {{"near", {"by", "beside"}}, {"back", {"behind"}}};
  World w = test::fig2_world();
  SymbolSpace sp = SymbolSpace::build(s, w);
  Vocab lang, ground;
  CompiledSpace cs = CompiledSpace::symbols(s, w, sp, growing(ground));
  auto strings = [&](const char* ptb) { return language_feature_strings(parse_ptb(ptb), &cs); };
  auto by = strings("(PP (IN by) (NP (DT the) (NN kitchen)))");
  auto beside = strings("(PP (IN beside) (NP (DT the) (NN kitchen)))");
  EXPECT_EQ(by, beside);
  EXPECT_TRUE(std::count(by.begin(), by.end(), "names=near"));
  EXPECT_TRUE(std::count(by.begin(), by.end(), "names_pos=near/IN"));
  EXPECT_FALSE(std::count(by.begin(), by.end(), "word=by"));
  // "near" itself is of the class; a word of no class keeps its own features.
  auto near = strings("(PP (IN near) (NP (DT the) (NN kitchen)))");
  EXPECT_EQ(near, by);
  auto to = strings("(PP (TO to) (NP (DT the) (NN kitchen)))");
  EXPECT_TRUE(std::count(to.begin(), to.end(), "word=to"));
  // Without a space there are no classes (the word stands as itself).
  auto plain = language_feature_strings(parse_ptb("(PP (IN by) (NP (DT the) (NN kitchen)))"));
  EXPECT_TRUE(std::count(plain.begin(), plain.end(), "word=by"));

  FeatureProbe feats_of{sp, cs, lang, ground, {}, {}};
  const char* behind = "(PP (IN behind) (NP (DT the) (NN kitchen)))";
  auto named = feats_of(behind, "spatial_relation(back,r3)");
  EXPECT_TRUE(named.count("spatial_relation.0:word_is"));
  EXPECT_TRUE(named.count("any.value:word_is"));  // the same feature whatever the kind
  EXPECT_FALSE(named.count("spatial_relation.0:yield_other"));
  auto other = feats_of(behind, "spatial_relation(near,r3)");
  EXPECT_TRUE(other.count("spatial_relation.0:yield_other"));
  EXPECT_FALSE(other.count("any.value:word_is"));
  // The kitchen's type is named by an own word of the NP: any.entity:word_is.
  EXPECT_TRUE(feats_of("(NP (DT the) (NN kitchen))", "region(r3)").count("any.entity:word_is"));
  // No relation word in the subtree: no yield_other.
  EXPECT_FALSE(feats_of("(NP (DT the) (NN kitchen))", "spatial_relation(near,r3)").count("spatial_relation.0:yield_other"));
}

// Domain::wordnet: a noun WordNet relates to a value names it, as the value's own name does; a domain word
// always wins; a tie names every value at the least distance; only nouns.
TEST(ClassFeatures, WordNetNounsNameTheValueTheyAreNearest) {
  Schema s;
  s.name = "objects";
  Domain types{"object_type", {"table", "chair", "couch"}, EntityClass::Object, "type", {}, true};
  types.words = {{"chair", {"stool"}}};  // a domain word wins over WordNet (where a stool is as near a couch)
  s.domains.push_back(types);
  s.domains.push_back({"spatial_relation", {"near", "back"}, EntityClass::Object, "", {{"back", {"behind"}}}});
  ArgSpec object{"object", ArgSpec::Type::Entity, EntityClass::Object, ""};
  s.kinds.push_back({"object", "", {object}, {{"object_type", 0, "type"}}, false});
  World w;
  for (const char* t : {"robot", "table", "chair"}) {
    Entity e;
    e.id = t, e.type = t;
    w.entities.push_back(e);
  }
  SymbolSpace sp = SymbolSpace::build(s, w);
  Vocab ground;
  CompiledSpace cs = CompiledSpace::symbols(s, w, sp, growing(ground));
  auto names = [&](const char* word, const char* pos) {
    std::vector<std::string> out;
    for (int v : cs.values_of_word(word, pos)) out.push_back(cs.value(v));
    std::sort(out.begin(), out.end());
    return out;
  };
  using V = std::vector<std::string>;
  EXPECT_EQ(names("desk", "NN"), V{"table"});
  EXPECT_EQ(names("desks", "NNS"), V{"table"});  // by its Snowball stem
  EXPECT_EQ(names("seat", "NN"), (V{"chair", "couch"}));   // one step up from both
  EXPECT_EQ(names("ottoman", "NN"), (V{"chair", "couch"}));  // a sibling of both
  EXPECT_EQ(names("sofa", "NN"), V{"couch"});
  EXPECT_EQ(names("stool", "NN"), V{"chair"});  // the schema's word
  EXPECT_EQ(names("chair", "NN"), V{"chair"});  // the value itself, now a class
  EXPECT_TRUE(names("desk", "VB").empty());     // WordNet's nouns only for a noun
  EXPECT_TRUE(names("kitchen", "NN").empty());  // related to no value
  EXPECT_EQ(names("behind", "IN"), V{"back"});
  // Issue 27, item 15: stems take off inflections, not derivations.
  EXPECT_EQ(names("tables", "NNS"), V{"table"});
  EXPECT_EQ(names("chairs", "NNS"), V{"chair"});
  EXPECT_TRUE(names("nearly", "RB").empty()) << "'nearly' is not near (Snowball stems it to 'near')";
  EXPECT_EQ(names("near", "IN"), V{"near"});
  EXPECT_TRUE(names("tabled", "VBD").empty()) << "Snowball stems it to 'tabl'";

  auto strings = [&](const char* ptb) { return language_feature_strings(parse_ptb(ptb), &cs); };
  auto desk = strings("(NP (DT the) (NN desk))");
  EXPECT_EQ(desk, strings("(NP (DT the) (NN table))"));  // what is learnt of one is known of the other
  EXPECT_TRUE(std::count(desk.begin(), desk.end(), "names=table"));
  EXPECT_FALSE(std::count(desk.begin(), desk.end(), "word=desk"));
  // The grounding side: the phrase's own word names the object's type.
  Vocab lang;
  FeatureProbe feats_of{sp, cs, lang, ground, {}, {}};
  EXPECT_TRUE(feats_of("(NP (DT the) (NN desk))", "object(table)").count("any.entity:word_is"));
  EXPECT_FALSE(feats_of("(NP (DT the) (NN desk))", "object(chair)").count("any.entity:word_is"));

  // Nothing of it depends on the world: objects of unlisted types "desk" and "stool" in it change no
  // phrase's language features (a world type's own name still names it on the grounding side).
  {
    World more = w;
    for (const char* t : {"desk", "stool"}) {
      Entity e;
      e.id = std::string(t) + "1", e.type = t;
      more.entities.push_back(e);
    }
    SymbolSpace spm = SymbolSpace::build(s, more);
    CompiledSpace csm = CompiledSpace::symbols(s, more, spm, growing(ground));
    for (const char* ptb : {"(NP (DT the) (NN desk))", "(NP (DT the) (NN seat))", "(NP (DT the) (NN ottoman))"}) {
      EXPECT_EQ(language_feature_strings(parse_ptb(ptb), &csm), strings(ptb)) << ptb;
    }
    Vocab l2;
    PhraseFeatures pf = phrase_features(parse_ptb("(NP (DT the) (NN desk))"), growing(l2), csm);
    std::vector<std::string> named;
    for (int v : pf.words.word_values) named.push_back(csm.value(v));
    std::sort(named.begin(), named.end());
    EXPECT_EQ(named, (V{"desk", "table"}));
  }

  // A space cut down to some symbols (the experiments' subsets: table dropped from the domain) keeps the
  // whole schema's classes when given it as the lexicon: a phrase's features do not depend on the cut.
  {
    Schema cut = s;
    cut.domains[0].values = {"chair"};
    cut.domains[0].world_attribute.clear();
    World wc = w;
    wc.entities.erase(wc.entities.begin() + 1);  // the table
    SymbolSpace spc = SymbolSpace::build(cut, wc);
    CompiledSpace kept = CompiledSpace::symbols(cut, wc, spc, growing(ground), &s);
    CompiledSpace lost = CompiledSpace::symbols(cut, wc, spc, growing(ground));
    for (const char* ptb : {"(NP (DT the) (NN desk))", "(NP (DT the) (NN seat))", "(NP (DT the) (NN couch))"}) {
      EXPECT_EQ(language_feature_strings(parse_ptb(ptb), &kept), strings(ptb)) << ptb;
    }
    EXPECT_NE(language_feature_strings(parse_ptb("(NP (DT the) (NN couch))"), &lost), strings("(NP (DT the) (NN couch))"));
  }

  // Without the flag the same words are only themselves.
  s.domains[0].wordnet = false;
  s.domains[0].words.clear();
  CompiledSpace plain = CompiledSpace::symbols(s, w, sp, growing(ground));
  EXPECT_TRUE(plain.values_of_word("desk", "NN").empty());
  // And a model trained with one is refused by the other.
  Schema with = s;
  with.domains[0].wordnet = true;
  EXPECT_NE(schema_signature(s), schema_signature(with));
  // The signature names the database and the rule's constants: another WordNet gives other classes.
  EXPECT_NE(schema_signature(with).find("wordnet object_type (WordNet 3.0, index.noun "), std::string::npos) << schema_signature(with);
  EXPECT_NE(schema_signature(with).find("usual senses 2, sibling class 40"), std::string::npos);
}

// A noun WordNet relates equally to more than two values names none of them: "room" is as near a
// bathroom as a bedroom, a kitchen and a lobby (a word for what they share), where "stool" (two) is kept.
TEST(ClassFeatures, ANounAsNearToMoreThanTwoValuesNamesNone) {
  Schema s;
  s.name = "rooms";
  s.domains.push_back({"region_type", {"bathroom", "bedroom", "kitchen", "lobby", "chair", "couch"}, EntityClass::Region, "type", {}, true});
  ArgSpec region{"region", ArgSpec::Type::Entity, EntityClass::Region, ""};
  s.kinds.push_back({"region", "", {region}, {{"region_type", 0, "type"}}, false});
  World w = test::fig2_world();
  SymbolSpace sp = SymbolSpace::build(s, w);
  Vocab ground;
  CompiledSpace cs = CompiledSpace::symbols(s, w, sp, growing(ground));
  EXPECT_TRUE(cs.values_of_word("room", "NN").empty());
  EXPECT_EQ(cs.values_of_word("stool", "NN").size(), 2u);  // chair and couch
  EXPECT_EQ(cs.values_of_word("kitchenette", "NN").size(), 1u);
}
