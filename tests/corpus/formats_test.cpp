#include "corpus/formats.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sys/stat.h>
#include <set>

#include "../test_util.h"
#include "core/features.h"
#include "core/model.h"
#include "core/symbols.h"

using namespace hdcg;
namespace fs = std::filesystem;

static std::string asset(const std::string& p) { return test::source_dir() + "/assets/" + p; }

// Where the data is (issue 30): $HDCG_DATA_DIR (what --data-dir sets; $HDCG_ASSETS, the old name, after it),
// else beside the executable: a test binary runs from build*/bin/ in the source tree, so the source's assets/
// and docs/ (an installed prefix's share/hdcg is tests/install/install_test.sh's).
TEST(DataLocation, TheEnvironmentFirstThenTheBuildTreeBesideTheExecutable) {
  const std::string src = fs::path(test::source_dir()).lexically_normal().string();
  unsetenv("HDCG_DATA_DIR");
  unsetenv("HDCG_ASSETS");
  EXPECT_EQ(assets_dir(), src + "/assets");
  EXPECT_EQ(docs_dir(), src + "/docs");
  EXPECT_EQ(SchemaLibrary::default_dir(), src + "/assets/schemas");
  fs::path d = test::test_dir("hdcg_data_dir_");
  setenv("HDCG_ASSETS", "/old/name", 1);
  EXPECT_EQ(assets_dir(), "/old/name");
  setenv("HDCG_DATA_DIR", d.c_str(), 1);
  EXPECT_EQ(assets_dir(), d.string()) << "HDCG_DATA_DIR wins over the old name";
  EXPECT_EQ(docs_dir(), "") << "a data folder with no documentation beside it";
  SchemaLibrary lib;
  try {
    lib.load_dir(SchemaLibrary::default_dir());
    ADD_FAILURE() << "an empty data folder loaded";
  } catch (const ReadError& e) {
    EXPECT_NE(std::string(e.what()).find(d.string() + "/schemas"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("--data-dir"), std::string::npos) << e.what();
  }
  fs::create_directories(d / "share" / "hdcg" / "schemas");
  fs::create_directories(d / "share" / "doc" / "hdcg");
  std::ofstream(d / "share" / "doc" / "hdcg" / "annotation-guide.md") << "# guide\n";
  setenv("HDCG_DATA_DIR", (d / "share" / "hdcg").c_str(), 1);
  EXPECT_EQ(docs_dir(), (d / "share" / "doc" / "hdcg").string()) << "an installed prefix's documentation";
  unsetenv("HDCG_DATA_DIR");
  unsetenv("HDCG_ASSETS");
  EXPECT_EQ(assets_dir(), src + "/assets");
  EXPECT_EQ(shared_h2sl_corpus("paper-32").empty(), !fs::is_directory(src + "/../shared/h2sl-corpus/paper-32"));
  EXPECT_EQ(shared_h2sl_corpus("no-such-corpus"), "");
  fs::remove_all(d);
}

TEST(SchemaLibrary, LoadsTheTwoBuiltInSchemas) {
  const auto& lib = SchemaLibrary::builtin();
  ASSERT_NE(lib.find("navigation"), nullptr);
  ASSERT_NE(lib.find("h2sl"), nullptr);
  EXPECT_THROW(lib.get("nope"), std::runtime_error);
  // The data file and the in-code copy used by core's tests agree.
  const Schema& nav = lib.get("navigation");
  SymbolSpace a = SymbolSpace::build(nav, test::fig2_world());
  SymbolSpace b = SymbolSpace::build(test::navigation_schema(), test::fig2_world());
  ASSERT_EQ(a.size(), b.size());
  for (int i = 0; i < a.size(); ++i) EXPECT_EQ(a[i], b[i]);
}

TEST(SchemaFile, RoundTripsByteStable) {
  for (const char* name : {"navigation", "h2sl"}) {
    std::string text = read_file(asset(std::string("schemas/") + name + ".json"));
    Schema s = schema_from_json_text(name, text);
    std::string once = schema_to_json_text(s);
    EXPECT_EQ(schema_to_json_text(schema_from_json_text(name, once)), once);
  }
}

// Domain words (issue 13): read, kept through a round trip, and checked.
TEST(SchemaFile, DomainWordsAreReadKeptAndChecked) {
  std::string text = read_file(asset("schemas/navigation.json"));
  Schema s = schema_from_json_text("navigation.json", text);
  const Domain* rel = s.find_domain("spatial_relation");
  ASSERT_NE(rel, nullptr);
  ASSERT_TRUE(rel->words.count("near"));
  EXPECT_NE(std::find(rel->words.at("near").begin(), rel->words.at("near").end(), "beside"), rel->words.at("near").end());
  Schema back = schema_from_json_text("again.json", schema_to_json_text(s));
  EXPECT_EQ(back.find_domain("spatial_relation")->words, rel->words);
  auto refused = [&](const std::string& from, const std::string& to, const std::string& why) {
    std::string bad = text;
    size_t at = bad.find(from);
    ASSERT_NE(at, std::string::npos) << from;
    bad.replace(at, from.size(), to);
    try {
      schema_from_json_text("bad.json", bad);
      FAIL() << "accepted: " << to;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(why), std::string::npos) << e.what();
      EXPECT_GT(e.line, 0) << e.what();
    }
  };
  refused("\"near\": [\"by\"", "\"nowhere\": [\"by\"", "gives words for 'nowhere', which is not one of its values");
  refused("\"beside\"", "\"Beside\"", "must be one lower-case word");
  refused("\"back\": [\"behind\", \"beyond\", \"past\", \"after\", \"end\"]", "\"back\": \"behind\"", "must be an array of words");
  // Issue 27, item 13: values and names a constituent or a rule cannot carry are refused at their line.
  for (const char* v : {"a,b", "", " ", "c:d", "x+y", "r(1)"})
    refused("[\"kitchen\", ", std::string("[\"") + v + "\", ", "cannot be written in a constituent or a rule");
  refused("[\"kitchen\", \"hallway\"", "[\"kitchen\", \"kitchen\"", "value 'kitchen' is listed twice in domain");
  refused("\"name\": \"region\",", "\"name\": \"re(gion\",", "kind name 're(gion' cannot be written");
  // A word in the list names the value for the features, as the value's own name does.
  SymbolSpace sp = SymbolSpace::build(s, test::fig2_world());
  Vocab g;
  CompiledSpace cs = CompiledSpace::symbols(s, test::fig2_world(), sp, growing(g));
  ASSERT_EQ(cs.values_named_by("beside").size(), 1u);
  EXPECT_EQ(cs.value(cs.values_named_by("beside")[0]), "near");
  EXPECT_EQ(cs.value(cs.values_named_by("corridor")[0]), "hallway");
  // A domain with words is a set of word classes: a value's own name is of its class too.
  ASSERT_EQ(cs.values_named_by("kitchen").size(), 1u);
  EXPECT_EQ(cs.value(cs.values_named_by("kitchen")[0]), "kitchen");
  // Plurals of the words name the value too (Snowball stems): "corridors" as "corridor".
  Phrase p = parse_ptb("(NP (DT the) (NNS corridors))");
  Vocab lang;
  PhraseFeatures pf = phrase_features(p, growing(lang), cs);
  ASSERT_EQ(pf.words.word_values.size(), 1u);
  EXPECT_EQ(cs.value(pf.words.word_values[0]), "hallway");
  // A model trained before a change of the domain words is refused (the signature covers them).
  Schema other = s;
  other.domains[0].words["near"].push_back("adjacent");
  EXPECT_NE(schema_signature(other), schema_signature(s));
}

// Domain::wordnet: read from the h2sl schema's object types, kept, checked, and in the signature.
TEST(SchemaFile, WordNetFlagIsReadKeptAndChecked) {
  std::string text = read_file(asset("schemas/h2sl.json"));
  Schema s = schema_from_json_text("h2sl.json", text);
  ASSERT_NE(s.find_domain("object_type"), nullptr);
  EXPECT_TRUE(s.find_domain("object_type")->wordnet);
  EXPECT_FALSE(s.find_domain("spatial_relation")->wordnet);
  EXPECT_TRUE(schema_from_json_text("again.json", schema_to_json_text(s)).find_domain("object_type")->wordnet);
  std::string bad = text;
  bad.replace(bad.find("\"wordnet\": true"), 15, "\"wordnet\": \"yes\"");
  try {
    schema_from_json_text("bad.json", bad);
    FAIL() << "accepted \"wordnet\": \"yes\"";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("\"wordnet\" must be true or false"), std::string::npos) << e.what();
    EXPECT_EQ(e.line, 1 + std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(text.find("\"wordnet\": true")), '\n')) << e.what();
  }
  Schema off = s;
  for (auto& d : off.domains) d.wordnet = false;
  EXPECT_NE(schema_signature(off), schema_signature(s));
}

// Acceptance 1, on the shipped data files: fig2 world + navigation schema.
TEST(WorkedExample, ShippedFig2WorldGives70ConstituentsAnd13RulesAndNine) {
  World w = read_world(asset("corpus/navigation/worlds/fig2.json"));
  const Schema& s = SchemaLibrary::builtin().get("navigation");
  SymbolSpace sp = SymbolSpace::build(s, w);
  EXPECT_EQ(sp.size(), 70);
  EXPECT_EQ(sp.rules().size(), 13);
  auto ids = sp.admitted(std::vector<Rule>{{"region_type", "kitchen"}, {"region_type", "hallway"}, {"spatial_relation", "back"}});
  EXPECT_EQ(ids.size(), 9u);
}

TEST(WorkedExample, BundledPaperExampleLoadsValidatesAndDerivesTheThreeRules) {
  Example ex = read_example(asset("corpus/navigation/paper_fig6.json"));
  EXPECT_EQ(ex.world_ref, "worlds/fig2.json");
  EXPECT_EQ(ex.world.entities.size(), 8u);
  const Schema& s = SchemaLibrary::builtin().get("navigation");
  EXPECT_TRUE(validate_example(ex, s).empty());
  std::set<std::string> root;
  for (const auto& r : ex.tree.rules) root.insert(r.str());
  EXPECT_EQ(root, (std::set<std::string>{"region_type:kitchen", "region_type:hallway", "spatial_relation:back"}));
  SymbolSpace sp = SymbolSpace::build(s, ex.world);
  EXPECT_EQ(sp.admitted(ex.tree.rules).size(), 9u);
  Phrase derived = ex.tree;
  derive_rules(s, ex.world, derived);
  EXPECT_EQ(derived, ex.tree) << "stored rules are the derived ones";
}

TEST(NativeJson, ExampleRoundTripIsByteStable) {
  std::string path = asset("corpus/navigation/paper_fig6.json");
  std::string text = read_file(path);
  Example ex = read_example(path);
  EXPECT_EQ(example_to(ex, "json"), text);
}

TEST(NativeJson, WorldRoundTripIsByteStable) {
  std::string text = read_file(asset("corpus/navigation/worlds/fig2.json"));
  World w = world_from_json_text("fig2.json", text);
  EXPECT_EQ(world_to_json_text(w), text);
}

TEST(Registry, DetectsEachFormat) {
  EXPECT_EQ(detect_format("x.json", "{\"format\": \"hdcg-example\"}").name, "json");
  EXPECT_EQ(detect_format("x.xml", "<root><world><object id=\"o\"/></world></root>").name, "h2sl");
  EXPECT_EQ(detect_format("x.xml", "<root><NP><grounding><grounding_set/></grounding></NP></root>").name, "h2sl-master");
  EXPECT_THROW(detect_format("x.txt", "hello"), InputError);
  EXPECT_EQ(formats().size(), 3u);
}

TEST(Files, AtomicWriteReplacesOrLeavesTheOldFile) {
  fs::path dir = test::test_dir("hdcg_atomic_test_");
  fs::create_directories(dir);
  std::string f = (dir / "w.json").string();
  write_file_atomic(f, "one");
  write_file_atomic(f, "two");
  EXPECT_EQ(read_file(f), "two");
  // A target inside a missing folder fails and leaves nothing behind.
  EXPECT_THROW(write_file_atomic((dir / "missing" / "w.json").string(), "x"), IoError);
  EXPECT_EQ(read_file(f), "two");
  for (const auto& e : fs::directory_iterator(dir)) EXPECT_EQ(e.path().filename(), "w.json");
  fs::remove_all(dir);
}

// Reliability (issue 14, item 17): a world reference names a regular file inside the example's folder;
// nothing else is opened, and nothing of another file is echoed.
namespace {
std::string with_world_ref(const std::string& ref) {
  std::string t = read_file(test::source_dir() + "/tests/data/good_example.json");
  size_t a = t.find("\"world\": {");
  size_t b = t.find("\n  },", a) + 4;
  return t.substr(0, a) + "\"world\": \"" + ref + "\"" + t.substr(b);
}
}  // namespace

TEST(Formats, WorldReferencesStayInsideTheExamplesFolder) {
  fs::path dir = test::test_dir("hdcg_world_ref_");
  fs::create_directories(dir / "worlds");
  auto read_with = [&](const std::string& ref) -> std::string {
    std::string p = (dir / "ex.json").string();
    write_file_atomic(p, with_world_ref(ref));
    try {
      read_example(p);
      return "";
    } catch (const InputError& e) {
      EXPECT_EQ(e.file, p);
      EXPECT_GT(e.line, 1);
      return e.message;
    }
  };
  EXPECT_NE(read_with("/etc/passwd").find("must be a path relative to the example's folder"), std::string::npos);
  EXPECT_EQ(read_with("/etc/passwd").find("root"), std::string::npos);
  EXPECT_NE(read_with("../../../../etc/passwd").find("leads out of the example's folder"), std::string::npos);
  EXPECT_NE(read_with("worlds/../../x.json").find("leads out of the example's folder"), std::string::npos);
  // Issue 27, item 13: a NUL (written \u0000 in JSON) no longer cuts the path short.
  write_file_atomic((dir / "worlds" / "w.json").string(), read_file(test::source_dir() + "/assets/corpus/navigation/worlds/fig2.json"));
  EXPECT_EQ(read_with("worlds/w.json"), "");
  EXPECT_NE(read_with("worlds/w.json\\u0000.txt").find("world reference holds a control character (U+0000)"), std::string::npos)
      << read_with("worlds/w.json\\u0000.txt");
  // A link inside the folder that points out of it.
  fs::create_symlink("/etc/passwd", dir / "worlds" / "link.json");
  EXPECT_NE(read_with("worlds/link.json").find("a link that leads out"), std::string::npos);
  // A FIFO never blocks the reader.
  ASSERT_EQ(mkfifo((dir / "worlds" / "fifo.json").c_str(), 0600), 0);
  test::Bounded b = test::run_bounded(10, [&] {
    EXPECT_NE(read_with("worlds/fifo.json").find("not a regular file"), std::string::npos);
  });
  EXPECT_TRUE(b.ok) << b.why;
  fs::remove_all(dir);
}

TEST(Formats, ReadFileReadsToTheEndWhateverTheReportedSize) {
  // procfs reports a size of 0: the content is read anyway, and the size is never misreported.
  std::string s = read_file("/proc/self/status");
  EXPECT_NE(s.find("Name:"), std::string::npos);
  try {
    read_file("/dev/null");
    FAIL() << "/dev/null is a device";
  } catch (const IoError& e) {
    EXPECT_NE(std::string(e.what()).find("not a regular file"), std::string::npos) << e.what();
  }
}

// Reliability (issue 14, item 13): labels, tags, keys and text are checked on read, naming the line.
TEST(Formats, NativeJsonRefusesLabelsTagsKeysAndTextNoFormatCanCarry) {
  std::string good = read_file(test::source_dir() + "/tests/data/good_example.json");
  auto refusal = [&](const std::string& from, const std::string& to) -> std::string {
    std::string t = good;
    size_t at = t.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    t.replace(at, from.size(), to);
    try {
      detect_format("x.json", t).read("x.json", t, SchemaLibrary::builtin());
      return "";
    } catch (const InputError& e) {
      EXPECT_GT(e.line, 1) << e.what();
      return e.message;
    }
  };
  EXPECT_NE(refusal("\"label\": \"VP\"", "\"label\": \"PP><evil/\"").find("is not a label"), std::string::npos);
  EXPECT_NE(refusal("\"pos\": \"VB\"", "\"pos\": \"VB foo=\\\"1\\\"\"").find("is not a tag"), std::string::npos);
  EXPECT_NE(refusal("\"instruction\": \"go to the kitchen\"", "\"instruction\": \"go\\u0001 to the kitchen\"").find("control character (U+0001)"),
            std::string::npos);
  EXPECT_NE(refusal("\"type\": \"kitchen\",", "\"type\": \"kitchen\", \"extra\": {\"bad key\": \"1\"},").find("is not a name"),
            std::string::npos);
  EXPECT_EQ(refusal("\"pos\": \"VB\"", "\"pos\": \"PRP$\""), "");
}

TEST(Formats, UnknownWorldKeysAreReportedNamingTheLine) {
  std::string t = read_file(test::source_dir() + "/tests/data/good_example.json");
  size_t at = t.find("\"name\": \"tiny\",");
  ASSERT_NE(at, std::string::npos);
  t.replace(at, std::string("\"name\": \"tiny\",").size(), "\"name\": \"tiny\",\n    \"entites\": [],");
  try {
    detect_format("x.json", t).read("x.json", t, SchemaLibrary::builtin());
    FAIL() << "a misspelt world key was accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.message, "unknown world key \"entites\"");
    EXPECT_EQ(e.line, 1 + static_cast<int>(std::count(t.begin(), t.begin() + static_cast<long>(t.find("\"entites\"")), '\n')));
  }
}
