// H2SL XML, both dialects, over every file of the shared corpora.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <iostream>

#include "../test_util.h"
#include "core/symbols.h"
#include "corpus/formats.h"

using namespace hdcg;
namespace fs = std::filesystem;

static std::vector<std::string> xml_files(const std::string& dir) {
  std::vector<std::string> out;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.path().extension() == ".xml" && e.path().filename().string().rfind("example_", 0) == 0)
      out.push_back(e.path().string());
  std::sort(out.begin(), out.end());
  return out;
}

static void expect_all_load(const std::string& dir, size_t expected) {
  auto files = xml_files(dir);
  EXPECT_EQ(files.size(), expected);
  const Schema& s = SchemaLibrary::builtin().get("h2sl");
  for (const auto& f : files) {
    Example ex;
    ASSERT_NO_THROW(ex = read_example(f)) << f;
    EXPECT_GT(ex.tree.phrase_count(), 0u) << f;
    auto problems = validate_example(ex, s);
    for (const auto& p : problems) ADD_FAILURE() << f << ":" << p.line << ": " << p.message;
  }
}

TEST(H2slMaster, EveryPaper32FileLoadsAndValidates) {
  HDCG_REQUIRE_CORPUS(dir, "paper-32");
  expect_all_load(dir, 32);
}

TEST(H2slAdcg, EveryExample34FileLoadsAndValidates) {
  HDCG_REQUIRE_CORPUS(dir, "example-34");
  expect_all_load(dir, 34);
}

// Navigation corpora: every container-free example loads; the others are
// skipped with a message naming the construct.
static void navigation(const std::string& dir, int want_loaded, int want_skipped) {
  Corpus c = load_corpus({dir});
  int skipped = 0;
  for (const auto& i : c.issues) {
    EXPECT_TRUE(i.skipped) << i.file << ":" << i.line << ": " << i.message;
    EXPECT_NE(i.message.find("container"), std::string::npos) << i.message;
    EXPECT_NE(i.message.find("<"), std::string::npos) << "names the construct: " << i.message;
    ++skipped;
  }
  EXPECT_EQ(static_cast<int>(c.examples.size()), want_loaded);
  EXPECT_EQ(skipped, want_skipped);
  std::cout << dir << ": " << c.examples.size() << " loaded, " << skipped << " skipped (containers)\n";
}

TEST(H2slAdcg, NavigationGroupsLoadsOrSkipsEachFile) {
  HDCG_REQUIRE_CORPUS(dir, "navigation-groups");
  navigation(dir, 0, 41);
}

TEST(H2slAdcg, NavigationObjectsInGroupsLoadsOrSkipsEachFile) {
  HDCG_REQUIRE_CORPUS(dir, "navigation-objects-in-groups");
  navigation(dir, 12, 61);
}

TEST(H2slMaster, ReadsTheSinkExampleFaithfully) {
  HDCG_REQUIRE_CORPUS(dir, "paper-32");
  Example ex = read_example(dir + "/example_0002.xml");
  EXPECT_EQ(ex.source_format, "h2sl-master");
  EXPECT_EQ(ex.instruction, "walk to the left of the sink");
  EXPECT_EQ(ex.tree.text(), "walk to the left of the sink");
  EXPECT_EQ(ex.tree.groundings, (std::vector<Constituent>{parse_constituent("constraint(inside,o0,o2,left)")}));
  const Phrase& left = ex.tree.children[0].children[0].children[0];
  EXPECT_EQ(left.text(), "the left");
  EXPECT_EQ(left.groundings, (std::vector<Constituent>{parse_constituent("spatial_relation(left)")}));
  const Phrase& sink = ex.tree.children[0].children[0].children[1];
  EXPECT_EQ(sink.groundings, (std::vector<Constituent>{parse_constituent("object(o2)")}));
  // The same instruction in the adcg dialect reads to the same annotations.
  HDCG_REQUIRE_CORPUS(dir2, "example-34");
  Example ad = read_example(dir2 + "/example_0002.xml");
  EXPECT_EQ(ad.source_format, "h2sl-adcg");
  EXPECT_EQ(ad.tree, ex.tree);
}

TEST(H2slAdcg, OrderAttributesGiveWordOrder) {
  HDCG_REQUIRE_CORPUS(dir, "navigation-objects-in-groups");
  Example ex = read_example(dir + "/example_0006.xml");
  EXPECT_EQ(ex.tree.text(), "the leftmost cone in front of the robot");
  const Schema& s = SchemaLibrary::builtin().get("h2sl");
  EXPECT_TRUE(validate_example(ex, s).empty());
  SymbolSpace sp = SymbolSpace::build(s, ex.world);
  EXPECT_GT(sp.size(), 200);
  for (const auto& g : ex.tree.children[0].groundings) EXPECT_GE(sp.find(g), 0) << g.str();
}

// Acceptance 3: XML -> JSON -> XML -> JSON gives equal examples, every file.
static void round_trip_dir(const std::string& dir, const std::string& dialect, int want) {
  const auto& lib = SchemaLibrary::builtin();
  int n = 0;
  for (const auto& f : xml_files(dir)) {
    Example a;
    try {
      a = read_example(f);
    } catch (const UnsupportedError&) {
      continue;
    }
    std::string j1 = example_to(a, "json");
    Example b = find_format("json")->read(f, j1, lib);
    std::string x = example_to(b, dialect);
    Example c = detect_format(f, x).read(f, x, lib);
    std::string j2 = example_to(c, "json");
    EXPECT_EQ(a, b) << f;
    EXPECT_EQ(b, c) << f;
    EXPECT_EQ(j1, j2) << f;
    // JSON -> JSON is byte-stable.
    EXPECT_EQ(example_to(find_format("json")->read(f, j2, lib), "json"), j2) << f;
    ++n;
  }
  EXPECT_EQ(n, want) << dir << ": examples round-tripped";
}

TEST(RoundTrip, Paper32ThroughMasterXml) {
  HDCG_REQUIRE_CORPUS(dir, "paper-32");
  round_trip_dir(dir, "h2sl-master", 32);
}
TEST(RoundTrip, Example34ThroughAdcgXml) {
  HDCG_REQUIRE_CORPUS(dir, "example-34");
  round_trip_dir(dir, "h2sl", 34);
}
TEST(RoundTrip, Paper32ThroughAdcgXml) {
  HDCG_REQUIRE_CORPUS(dir, "paper-32");
  round_trip_dir(dir, "h2sl", 32);
}
TEST(RoundTrip, NavigationCorporaThroughAdcgXml) {
  HDCG_REQUIRE_CORPUS(dir, "navigation-objects-in-groups");
  round_trip_dir(dir, "h2sl", 12);  // the container-free ones (issue 15 brings the other 61)
}

TEST(H2slWriter, RefusesWhatTheDialectCannotSay) {
  HDCG_REQUIRE_CORPUS(dir, "navigation-objects-in-groups");
  Example ex = read_example(dir + "/example_0006.xml");  // has index and object_property
  EXPECT_THROW(example_to(ex, "h2sl-master"), InputError);
  Example nav = read_example(test::source_dir() + "/assets/corpus/navigation/paper_fig6.json");
  EXPECT_THROW(example_to(nav, "h2sl"), InputError);
}

// Reliability (issue 14, items 4 and 15).
namespace {
std::string adcg(const std::string& instruction, const std::string& tree) {
  return "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<root>\n  <instruction text=\"" + instruction +
         "\"/>\n  <world time=\"0\">\n"
         "    <object id=\"o0\" object_type=\"robot\" object_color=\"na\" position=\"0,0,0\" orientation=\"0,0,0,1\"/>\n"
         "    <object id=\"o1\" object_type=\"box\" object_color=\"na\" position=\"1,0,0\" orientation=\"0,0,0,1\"/>\n"
         "    <object id=\"o2\" object_type=\"table\" object_color=\"na\" position=\"2,0,0\" orientation=\"0,0,0,1\"/>\n"
         "  </world>\n" +
         tree + "</root>\n";
}
}  // namespace

TEST(H2slXml, ExplicitRulesStayWithTheirPhraseWhenOrderAttributesReorderTheTree) {
  // The file lists "near the table" first; its order attributes put it last. Its rule is given.
  std::string text = adcg("walk to the box near the table",
                          "<VP><grounding_set/>\n"
                          "  <PP><grounding_set><rule_object_type object_type=\"table\"/></grounding_set>\n"
                          "    <IN text=\"near\" order=\"4\"/><NP><grounding_set/><DT text=\"the\" order=\"5\"/><NN text=\"table\" order=\"6\"/></NP></PP>\n"
                          "  <VB text=\"walk\" order=\"0\"/>\n"
                          "  <PP><grounding_set/><TO text=\"to\" order=\"1\"/>\n"
                          "    <NP><grounding_set/><DT text=\"the\" order=\"2\"/><NN text=\"box\" order=\"3\"/></NP></PP>\n"
                          "</VP>\n");
  Example ex = detect_format("reorder.xml", text).read("reorder.xml", text, SchemaLibrary::builtin());
  ASSERT_EQ(ex.tree.children.size(), 2u);
  EXPECT_EQ(ex.tree.text(), "walk to the box near the table");
  const Phrase& to = ex.tree.children[0];
  const Phrase& near = ex.tree.children[1];
  EXPECT_EQ(near.text(), "near the table");
  EXPECT_EQ(near.rules, (std::vector<Rule>{{"object_type", "table"}}));
  EXPECT_TRUE(to.rules.empty());  // derived from no groundings
  ex.tree.visit_postorder([](const Phrase& p) { EXPECT_FALSE(p.rules_override); });
}

TEST(H2slXml, OrderZeroFilesThatDoNotMatchTheirInstructionLoadInBoundedTime) {
  // 24 words "the" and 24 phrases (NP (DT the)) with order="0", the instruction one word longer: no
  // arrangement fits, and there are C(48, 24) = 3.2e13 to try without remembering failures.
  std::string tree = "<NP><grounding_set/>\n";
  std::string instruction;
  for (int i = 0; i < 24; ++i) {
    tree += "  <DT text=\"the\" order=\"0\"/>\n";
    instruction += "the the ";
  }
  for (int i = 0; i < 24; ++i) tree += "  <NP><grounding_set/><DT text=\"the\" order=\"0\"/></NP>\n";
  tree += "</NP>\n";
  std::string text = adcg(instruction + "box", tree);
  test::Bounded b = test::run_bounded(10, [&] {
    Example ex = detect_format("order0.xml", text).read("order0.xml", text, SchemaLibrary::builtin());
    std::vector<Problem> problems = validate_example(ex, SchemaLibrary::builtin().get(ex.schema));
    bool said = false;
    for (const auto& p : problems) said |= p.message.find("word order broken") != std::string::npos;
    EXPECT_TRUE(said) << "the stored order is kept and reported";
  });
  EXPECT_TRUE(b.ok) << b.why;
}

// Reliability (issue 14, item 13): what cannot be XML is refused, what can is escaped by libxml2's
// writer, and every written file reads back.
TEST(H2slXml, TheWriterRefusesWhatIsNotXmlAndEscapesTheRest) {
  std::string text = adcg("walk to the box",
                          "<VP><grounding_set/><VB text=\"walk\" order=\"0\"/>\n"
                          "  <PP><grounding_set/><TO text=\"to\" order=\"1\"/>\n"
                          "    <NP><grounding_set><object id=\"o1\"/></grounding_set><DT text=\"the\" order=\"2\"/><NN text=\"box\" order=\"3\"/></NP></PP>\n"
                          "</VP>\n");
  const SchemaLibrary& lib = SchemaLibrary::builtin();
  Example good = detect_format("w.xml", text).read("w.xml", text, lib);
  auto refusal = [&](const Example& ex) -> std::string {
    try {
      example_to(ex, "h2sl", lib);
      return "";
    } catch (const InputError& e) {
      return e.message;
    }
  };
  Example ex = good;
  ex.tree.children[0].label = "PP><evil/";
  EXPECT_NE(refusal(ex).find("phrase label 'PP><evil/' has no H2SL XML form"), std::string::npos) << refusal(ex);
  ex = good;
  ex.tree.words[0].pos = "VB foo=\"1\"";
  EXPECT_NE(refusal(ex).find("has no H2SL XML form"), std::string::npos) << refusal(ex);
  ex = good;
  ex.world.entities[1].extra["bad key"] = "1";
  EXPECT_NE(refusal(ex).find("'bad key' is not a valid attribute name"), std::string::npos) << refusal(ex);
  ex = good;
  ex.instruction = "walk\x01 to the box";
  EXPECT_NE(refusal(ex).find("holds a control character (U+0001)"), std::string::npos) << refusal(ex);
  ex = good;
  ex.tree.words[0].text = "w\xff";
  EXPECT_NE(refusal(ex).find("is not valid UTF-8"), std::string::npos) << refusal(ex);
  // Markup characters and non-ASCII text are escaped and read back equal.
  ex = good;
  ex.instruction = "walk to the \"box\" & <caf\xc3\xa9>";
  ex.world.entities[1].extra["note"] = "a<b>&\"c\"\n";
  std::string xml = example_to(ex, "h2sl", lib);
  Example back = detect_format("back.xml", xml).read("back.xml", xml, lib);
  EXPECT_EQ(back.instruction, ex.instruction);
  EXPECT_EQ(back.world.entities[1].extra.at("note"), "a<b>&\"c\"\n");
  EXPECT_EQ(back.tree.text(), good.tree.text());
}

// Reliability (issue 14, item 16): lines past 65,535 are reported as they are.
TEST(H2slXml, LinesPastSixtyFiveThousandAreReportedExactly) {
  std::string text = adcg("walk", std::string(70000, '\n') + "<VP><grounding_set/><bogus/></VP>\n");
  int line = 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<long>(text.find("<bogus")), '\n'));
  ASSERT_GT(line, 70000);
  try {
    detect_format("long.xml", text).read("long.xml", text, SchemaLibrary::builtin());
    FAIL() << "an unknown tag was accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.line, line) << e.what();
  }
}
