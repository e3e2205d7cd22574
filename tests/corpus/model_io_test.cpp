#include <gtest/gtest.h>

#include <filesystem>
#include <tuple>
#include <algorithm>

#include "../test_util.h"
#include "core/engine.h"
#include "core/train.h"
#include "core/version.h"
#include "corpus/formats.h"

using namespace hdcg;
namespace fs = std::filesystem;

TEST(ModelIo, SavesAndLoadsExactly) {
  Example ex = read_example(test::source_dir() + "/assets/corpus/navigation/paper_fig6.json");
  const Schema& s = SchemaLibrary::builtin().get("navigation");
  Model m = train({&ex}, s, TrainOptions{});
  std::string text = model_to_json_text(m);
  Model back = model_from_json_text("m.json", text);
  EXPECT_EQ(back.symbols.w, m.symbols.w);
  EXPECT_EQ(back.rules.w, m.rules.w);
  EXPECT_EQ(back.symbols.ground.strings(), m.symbols.ground.strings());
  EXPECT_EQ(model_to_json_text(back), text);
  Grounder a(m, s, ex.world), b(back, s, ex.world);
  Workspace ws;
  EXPECT_EQ(a.infer(ex.tree, Engine::HDCG, {}, ws).groundings, b.infer(ex.tree, Engine::HDCG, {}, ws).groundings);
}

TEST(ModelIo, MismatchedSchemaIsAClearError) {
  Example ex = read_example(test::source_dir() + "/assets/corpus/navigation/paper_fig6.json");
  const Schema& nav = SchemaLibrary::builtin().get("navigation");
  Model m = train({&ex}, nav, TrainOptions{});
  const Schema& h2sl = SchemaLibrary::builtin().get("h2sl");
  try {
    Grounder g(m, h2sl, ex.world);
    FAIL();
  } catch (const EngineError& e) {
    EXPECT_NE(std::string(e.what()).find("trained with schema 'navigation'"), std::string::npos);
  }
  Schema edited = nav;
  edited.kinds.pop_back();
  EXPECT_THROW(Grounder(m, edited, ex.world), EngineError);
}

TEST(ModelIo, BadModelFilesNameFileAndLine) {
  EXPECT_THROW(model_from_json_text("m.json", "{\"format\": \"hdcg-model\", \"version\": 2}"), InputError);
  EXPECT_THROW(model_from_json_text("m.json", "{\"format\": \"hdcg-example\", \"version\": 1}"), InputError);
  try {
    model_from_json_text("m.json", "{\n\"format\": \"hdcg-model\",\n\"version\": 1,\n\"schema\": 3}");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.file, "m.json");
    EXPECT_GE(e.line, 1);
  }
}

TEST(ModelIo, NonFiniteOrAbsurdWeightsAreRefusedOnLoadNamingTheLine) {
  Model m;
  m.schema = "navigation";
  m.symbols.lang.intern("bias");
  m.symbols.ground.intern("kind=region");
  m.symbols.resize_weights();
  m.symbols.w[0] = 0.5;
  std::string good = model_to_json_text(m);
  EXPECT_NO_THROW(model_from_json_text("m.json", good));
  std::string at = "0.5";
  size_t pos = good.find(at, good.find("\"weights\""));
  ASSERT_NE(pos, std::string::npos);
  for (const char* bad : {"1e308", "-1e308", "1e7"}) {
    std::string text = good;
    text.replace(pos, at.size(), bad);
    try {
      model_from_json_text("m.json", text);
      FAIL() << bad << " was accepted";
    } catch (const InputError& e) {
      EXPECT_GT(e.line, 1) << bad;
      EXPECT_NE(e.message.find("not a trained weight"), std::string::npos) << e.what();
    }
  }
}

TEST(ModelIo, GrammarsWithPositiveLogProbabilitiesOrUnarySelfLoopsAreRefusedNamingTheLine) {
  Phrase t = parse_ptb("(VP (VB go) (PP (TO to) (NP (DT the) (NN kitchen))))");
  Pcfg g = Pcfg::estimate({&t});
  std::string good = grammar_to_json_text(g);
  EXPECT_NO_THROW(grammar_from_json_text("g.json", good));
  ASSERT_FALSE(g.unary.empty() && g.binary.empty());
  // A unary rule X -> X with log p = 5: two reasons to refuse; each alone too.
  auto with_unary = [&](int parent, int child, const char* lp) {
    Pcfg h = g;
    h.unary.clear();
    std::string text = grammar_to_json_text(h);
    size_t at = text.find("\"unary\": [");
    EXPECT_NE(at, std::string::npos);
    text.replace(at, std::string("\"unary\": []").size(),
                 "\"unary\": [\n    [" + std::to_string(parent) + ", " + std::to_string(child) + ", " + lp + "]\n  ]");
    return text;
  };
  for (auto [parent, child, lp, why] : std::vector<std::tuple<int, int, const char*, const char*>>{
           {0, 0, "5", "log-probability must be a finite number <= 0"},
           {0, 0, "-0.5", "a self-loop"},
           {0, 1, "0.25", "log-probability must be a finite number <= 0"}}) {
    std::string text = with_unary(parent, child, lp);
    try {
      grammar_from_json_text("g.json", text);
      ADD_FAILURE() << "accepted: " << parent << " -> " << child << " " << lp;
    } catch (const InputError& e) {
      EXPECT_GT(e.line, 1) << e.what();
      EXPECT_NE(e.message.find(why), std::string::npos) << e.what();
    }
  }
}

TEST(ModelIo, AFeatureTableTooLargeToAllocateIsRefusedBeforeAllocating) {
  // 5,000 x 5,000 feature names: a 25 M weight table (200 MB) from a file of about 150 KB.
  std::string text = "{\"format\": \"hdcg-model\", \"version\": 1, \"schema\": \"navigation\", \"schema_signature\": \"\",\n";
  text += "\"feature_templates\": " + [] {
    Model m;
    std::string t = model_to_json_text(m);
    size_t a = t.find("\"feature_templates\": ") + std::string("\"feature_templates\": ").size();
    size_t b = t.find("\n  },", a) + 4;
    return t.substr(a, b - a);
  }() + ",\n\"symbols\": {\"language_features\": [";
  for (int i = 0; i < 5000; ++i) text += (i ? ",\"l" : "\"l") + std::to_string(i) + "\"";
  text += "],\n\"grounding_features\": [";
  for (int i = 0; i < 5000; ++i) text += (i ? ",\"g" : "\"g") + std::to_string(i) + "\"";
  text += "],\n\"weights\": []},\n\"rules\": {\"language_features\": [], \"grounding_features\": [], \"weights\": []}}\n";
  test::Bounded b = test::run_bounded(10, [&] {
    try {
      model_from_json_text("big.json", text);
      ADD_FAILURE() << "a 25 M weight table was accepted";
    } catch (const InputError& e) {
      EXPECT_EQ(e.file, "big.json");
      size_t at = text.find("\"grounding_features\": [\"g0");
      EXPECT_EQ(e.line, 1 + std::count(text.begin(), text.begin() + static_cast<long>(at), '\n')) << e.what();
      EXPECT_NE(e.message.find("5000 language x 5000 grounding features make a table of 25000000 weights"), std::string::npos)
          << e.what();
    }
  });
  EXPECT_TRUE(b.ok) << b.why;
  EXPECT_LT(b.peak_mb, 150);
}

// The values of open domains that a corpus used are part of the model: saved, read back, and the
// grounder's space holds them.
TEST(ModelIo, OpenDomainValuesTheCorpusUsedAreRecordedAndRestored) {
  Model m;
  m.schema = "h2sl";
  m.open_values["number"] = {"7", "12"};
  m.open_values["index"] = {"4"};
  Model back = model_from_json_text("m.json", model_to_json_text(m));
  EXPECT_EQ(back.open_values, m.open_values);
  const Schema& s = SchemaLibrary::builtin().get("h2sl");
  Schema x = back.schema_for(s);
  const Domain* d = x.find_domain("number");
  ASSERT_TRUE(d);
  EXPECT_EQ(d->open, Domain::Open::Integer);
  EXPECT_NE(std::find(d->values.begin(), d->values.end(), "12"), d->values.end());
  EXPECT_THROW(model_from_json_text("m.json", R"({"format": "hdcg-model", "version": 1, "open_values": [1]})"), InputError);
}

// How many training roots grounded to nothing (the engines' nonempty answer, core/engine.h): written, read
// back; a file from before has none recorded (-1: no constraint); a count that is no whole number, or more
// than the training examples, is refused.
TEST(ModelIo, TheEmptyTrainingRootsAreRecordedAndRestored) {
  Model m;
  m.schema = "h2sl";
  m.training_examples = 5;
  m.empty_roots = 0;
  Model back = model_from_json_text("m.json", model_to_json_text(m));
  EXPECT_EQ(back.empty_roots, 0);
  EXPECT_TRUE(back.roots_never_empty());
  m.empty_roots = 2;
  EXPECT_FALSE(model_from_json_text("m.json", model_to_json_text(m)).roots_never_empty());
  m.empty_roots = -1;
  const std::string before = model_to_json_text(m);
  EXPECT_EQ(before.find("empty_roots"), std::string::npos);
  EXPECT_EQ(model_from_json_text("m.json", before).empty_roots, -1);
  EXPECT_FALSE(model_from_json_text("m.json", before).roots_never_empty());
  m.empty_roots = 0;
  const std::string good = model_to_json_text(m);
  const size_t at = good.find("\"empty_roots\": 0");
  ASSERT_NE(at, std::string::npos);
  const int line = 1 + static_cast<int>(std::count(good.begin(), good.begin() + static_cast<long>(at), '\n'));
  for (const char* bad : {"-1", "1.5", "\"0\"", "6"}) {  // 6: more than its 5 training examples
    try {
      model_from_json_text("m.json", good.substr(0, at) + "\"empty_roots\": " + bad + good.substr(at + 16));
      ADD_FAILURE() << bad;
    } catch (const InputError& e) {
      EXPECT_EQ(e.line, line) << bad;
      EXPECT_NE(std::string(e.what()).find("empty_roots"), std::string::npos) << e.what();
    }
  }
}

// A model file records the build that wrote it (issue 30): the program, the version and the git
// revision of core/version.h; the reader does not need it, and a file without it still loads.
TEST(ModelIo, RecordsTheVersionAndRevisionThatWroteIt) {
  Example ex = read_example(test::source_dir() + "/assets/corpus/navigation/paper_fig6.json");
  const Schema& s = SchemaLibrary::builtin().get("navigation");
  std::string text = model_to_json_text(train({&ex}, s, TrainOptions{}));
  EXPECT_NE(text.find("\"written_by\""), std::string::npos);
  EXPECT_NE(text.find(std::string("\"revision\": \"") + hdcg::revision() + "\""), std::string::npos) << text.substr(0, 400);
  EXPECT_NE(text.find(std::string("\"version\": \"") + hdcg::version() + "\""), std::string::npos) << text.substr(0, 400);
  size_t a = text.find("\"written_by\"");
  size_t b = text.find('}', a);
  std::string without = text.substr(0, a) + text.substr(text.find_first_not_of(" \n,", b + 1));
  EXPECT_EQ(model_to_json_text(model_from_json_text("old.json", without)), text);
}

// The feature templates a model names must be ones this build computes, in any order: a model written
// before the feature families (20 of today's templates, in their old order) loads; an unknown one is refused.
TEST(ModelIo, AModelsFeatureTemplatesMustBeOnesThisBuildComputes) {
  Model m;
  const std::string text = model_to_json_text(m);
  const size_t a = text.find("\"grounding\": [");
  ASSERT_NE(a, std::string::npos);
  const size_t b = text.find(']', a);
  auto with_grounding = [&](const std::string& list) { return text.substr(0, a) + "\"grounding\": [" + list + text.substr(b); };
  const std::string before_families =
      "\"kind\", \"arg_value\", \"arg_type\", \"arg_color\", \"nearest_robot\", \"child_expressed\", \"children_empty\", "
      "\"referenced\", \"refmask\", \"child_kind\", \"rank\", \"superlative\", \"word_is\", \"any_word_is\", \"yield_is\", "
      "\"yield_other\", \"in_child_relation\", \"ordinal\", \"ref_superlative\", \"counted_member\"";
  EXPECT_NO_THROW(model_from_json_text("old.json", with_grounding(before_families)));
  try {
    model_from_json_text("odd.json", with_grounding(before_families + ", \"telepathy\""));
    ADD_FAILURE() << "an unknown feature template was accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file, "odd.json");
    EXPECT_NE(e.message.find("'telepathy' is not one this build computes"), std::string::npos) << e.what();
  }
}
