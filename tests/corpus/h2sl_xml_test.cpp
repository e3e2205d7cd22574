// H2SL XML, both dialects, over every file of the shared corpora.
#include <gtest/gtest.h>
#include <libxml/parser.h>
#include <libxml/tree.h>

#include <memory>
#include <set>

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

// Navigation corpora (issue 15): every example loads, containers included, and every grounding is a
// constituent of its world's symbol space. The only problems validation reports are the corpus's own:
// five instructions whose text differs from their trees' words ("robot's" read as "robot" 's, "fives").
static void navigation(const std::string& dir, int want, const std::set<std::string>& word_order_broken) {
  Corpus c = load_corpus({dir});
  for (const auto& i : c.issues) ADD_FAILURE() << i.file << ":" << i.line << ": " << i.message;
  const Schema& s = SchemaLibrary::builtin().get("h2sl");
  int containers = 0;
  for (const auto& ex : c.examples) {
    std::set<std::string> kinds;
    for (const auto& p : validate_example(ex, s)) {
      const std::string name = std::filesystem::path(ex.source_path).filename().string();
      if (word_order_broken.count(name) && p.message.find("word order broken") != std::string::npos) continue;
      ADD_FAILURE() << ex.source_path << ":" << p.line << ": " << p.message;
    }
    SymbolSpace sp = SymbolSpace::build(s, ex.world);
    ex.tree.visit_postorder([&](const Phrase& p) {
      for (const auto& g : p.groundings) {
        EXPECT_GE(sp.find(g), 0) << ex.source_path << ": " << g.str();
        containers += g.kind.find("container") != std::string::npos;
      }
    });
  }
  EXPECT_EQ(static_cast<int>(c.examples.size()), want);
  EXPECT_GT(containers, want) << "the corpus's containers are read as containers";
}

TEST(H2slAdcg, EveryNavigationGroupsFileLoads) {
  HDCG_REQUIRE_CORPUS(dir, "navigation-groups");
  navigation(dir, 41, {"example_0012.xml", "example_0021.xml"});
}

TEST(H2slAdcg, EveryNavigationObjectsInGroupsFileLoads) {
  HDCG_REQUIRE_CORPUS(dir, "navigation-objects-in-groups");
  navigation(dir, 73, {"example_0047.xml", "example_0049.xml", "example_0059.xml"});
}

TEST(H2slAdcg, ContainersReadAsSetsOfObjects) {
  HDCG_REQUIRE_CORPUS(dir, "navigation-objects-in-groups");
  Example ex = read_example(dir + "/example_0027.xml");  // "the barrel in the middle of the row of barrels ..."
  const Phrase& pp = ex.tree.children[1];
  EXPECT_EQ(pp.groundings.front(), parse_constituent("region_container(center,row,barrel0+barrel1+barrel2)"));
  const Phrase& row = pp.children[0].children[1];
  EXPECT_EQ(row.groundings.front(), parse_constituent("container(row,barrel0+barrel1+barrel2)"));
  EXPECT_EQ(row.children[0].children[0].groundings, (std::vector<Constituent>{parse_constituent("container_type(row)")}));
  // The rules a container requires: its type, and its members' type and colour.
  const Schema& s = SchemaLibrary::builtin().get("h2sl");
  EXPECT_EQ(required_rules(s, ex.world, row.groundings.front()),
            (std::vector<Rule>{{"container_type", "row"}, {"object_type", "barrel"}, {"object_color", "red"}}));
  // Written back as H2SL writes it: object_ids comma-separated, the container inside region_container.
  const std::string xml = example_to(ex, "h2sl");
  EXPECT_NE(xml.find("<container container_type=\"row\" object_ids=\"barrel0,barrel1,barrel2\"/>"), std::string::npos);
  EXPECT_NE(xml.find("<region_container spatial_relation_type=\"center\">"), std::string::npos);
  // Members listed out of world order read as the same set; a member listed twice is refused with its line.
  std::string shuffled = read_file(dir + "/example_0027.xml");
  const std::string ids = "object_ids=\"barrel0,barrel1,barrel2\"";
  shuffled.replace(shuffled.find(ids), ids.size(), "object_ids=\"barrel2,barrel0,barrel1\"");
  Example again = detect_format(dir + "/x.xml", shuffled).read(dir + "/x.xml", shuffled, SchemaLibrary::builtin());
  EXPECT_EQ(again.tree, ex.tree);
  std::string twice = read_file(dir + "/example_0027.xml");
  twice.replace(twice.find(ids), ids.size(), "object_ids=\"barrel0,barrel0\"");
  try {
    detect_format(dir + "/x.xml", twice).read(dir + "/x.xml", twice, SchemaLibrary::builtin());
    ADD_FAILURE() << "accepted a member listed twice";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("twice"), std::string::npos) << e.what();
    EXPECT_GT(e.line, 0);
  }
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
  round_trip_dir(dir, "h2sl", 73);
  HDCG_REQUIRE_CORPUS(dir2, "navigation-groups");
  round_trip_dir(dir2, "h2sl", 41);
}

// H2SL -> JSON -> H2SL gives the file's XML back, up to attribute order, for every navigation example but
// the ones whose order attributes H2SL numbered otherwise (from 1, with gaps, or a word after a later
// phrase): there the words come back numbered 0, 1, ... in reading order, the same tree.
static std::string canonical_xml(const xmlNode* n, bool renumber) {
  std::string name = reinterpret_cast<const char*>(n->name), out = "<" + name;
  std::vector<std::string> attrs;
  for (const xmlAttr* a = n->properties; a; a = a->next) {
    std::string k = reinterpret_cast<const char*>(a->name);
    if (renumber && k == "order") continue;
    xmlChar* v = xmlGetProp(n, a->name);
    attrs.push_back(k + "=" + reinterpret_cast<const char*>(v));
    xmlFree(v);
  }
  std::sort(attrs.begin(), attrs.end());
  for (const auto& a : attrs) out += " " + a;
  std::vector<std::string> kids;
  for (const xmlNode* c = n->children; c; c = c->next)
    if (c->type == XML_ELEMENT_NODE) kids.push_back(canonical_xml(c, renumber));
  if (renumber) std::sort(kids.begin(), kids.end());
  for (const auto& k : kids) out += k;
  return out + ">";
}

static std::string canonical_file(const std::string& text, bool renumber) {
  std::unique_ptr<xmlDoc, void (*)(xmlDoc*)> doc(xmlReadMemory(text.data(), static_cast<int>(text.size()), "x.xml", nullptr, XML_PARSE_NONET),
                                                 xmlFreeDoc);
  return doc ? canonical_xml(xmlDocGetRootElement(doc.get()), renumber) : "";
}

TEST(RoundTrip, NavigationXmlComesBackUpToAttributeOrder) {
  HDCG_REQUIRE_CORPUS(dir, "navigation-objects-in-groups");
  HDCG_REQUIRE_CORPUS(dir2, "navigation-groups");
  const auto& lib = SchemaLibrary::builtin();
  int exact = 0, renumbered = 0;
  for (const std::string& d : {dir, dir2})
    for (const auto& f : xml_files(d)) {
      const std::string original = read_file(f);
      Example a = read_example(f);
      Example b = find_format("json")->read(f, example_to(a, "json"), lib);
      const std::string back = example_to(b, "h2sl");
      if (canonical_file(back, false) == canonical_file(original, false)) {
        ++exact;
        continue;
      }
      // The same elements and attributes, but for the words' numbering and place among their siblings.
      std::string o = canonical_file(original, true), w = canonical_file(back, true);
      // One file spells <object_color object_color="na"/>, H2SL's writer object_color_type=; both read the same.
      for (std::string* t : {&o, &w})
        for (size_t at; (at = t->find("<object_color object_color=")) != std::string::npos;) t->replace(at, 27, "<object_color object_color_type=");
      EXPECT_EQ(w, o) << f;
      ++renumbered;
    }
  std::cout << exact << " files come back equal up to attribute order, " << renumbered << " with their words renumbered\n";
  EXPECT_EQ(exact + renumbered, 114);
  EXPECT_GE(exact, 99);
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

// Reliability round two (issue 27, item 2): libxml2's duplicate-attribute check is quadratic (100,000
// attributes took > 20 s); a start tag with more than 256 attributes is refused at its line first.
TEST(H2slXml, AnElementWithTooManyAttributesIsRefusedAtItsLineInBoundedTime) {
  std::string attrs;
  for (int i = 0; i < 100000; ++i) attrs += " a" + std::to_string(i) + "=\"1\"";
  std::string text = adcg("walk", "<!-- a=1 b=2 -->\n<VP" + attrs + "><grounding_set/><VB text=\"walk\" order=\"0\"/></VP>\n");
  int line = 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<long>(text.find("<VP")), '\n'));
  test::Bounded b = test::run_bounded(5, [&] {
    try {
      detect_format("wide.xml", text).read("wide.xml", text, SchemaLibrary::builtin());
      ADD_FAILURE() << "100,000 attributes were accepted";
    } catch (const InputError& e) {
      EXPECT_EQ(e.line, line) << e.what();
      EXPECT_NE(e.message.find("more than 256 attributes"), std::string::npos) << e.what();
    }
    fs::path dir = test::test_dir("wide_world");
    write_file_atomic((dir / "w.xml").string(), "<world>\n<object name=\"o1\"" + attrs + "/>\n</world>\n");
    try {
      read_world_any((dir / "w.xml").string());
      ADD_FAILURE() << "a world object with 100,000 attributes was accepted";
    } catch (const InputError& e) {
      EXPECT_EQ(e.line, 2) << e.what();
    }
  });
  EXPECT_TRUE(b.ok) << b.why;
  // Quoted '=' and '>' inside values, comments and CDATA are not counted.
  std::string fine = adcg("walk", "<VP note=\"a=b>c=d\"><grounding_set/><VB text=\"walk\" order=\"0\"/></VP>\n");
  EXPECT_NO_THROW(detect_format("fine.xml", fine).read("fine.xml", fine, SchemaLibrary::builtin()));
}

// Reliability round two (issue 27, item 6): one depth cap, 200 phrases, held by every reader and
// writer: `convert` wrote 128-201-deep trees as JSON its reader refused, and XML took 201.
TEST(H2slXml, TreesUpTo200PhrasesDeepRoundTripThroughEveryFormatAndDeeperOnesAreRefused) {
  auto chain = [](int depth) {
    std::string tree;
    for (int i = 0; i < depth; ++i) tree += "<NP><grounding_set/>";
    tree += "<NN text=\"box\" order=\"0\"/>";
    for (int i = 0; i < depth; ++i) tree += "</NP>";
    return tree + "\n";
  };
  const SchemaLibrary& lib = SchemaLibrary::builtin();
  std::string text = adcg("box", chain(kMaxTreeDepth));
  Example ex = detect_format("deep.xml", text).read("deep.xml", text, lib);
  EXPECT_EQ(ex.tree.depth(), 200u);
  for (const char* format : {"json", "h2sl", "h2sl-master"}) {
    std::string out = example_to(ex, format, lib);
    std::string name = std::string("deep.") + (std::string(format) == "json" ? "json" : "xml");
    Example back;
    ASSERT_NO_THROW(back = detect_format(name, out).read(name, out, lib)) << format;
    EXPECT_EQ(back.tree.depth(), 200u) << format;
  }
  std::string ptb = to_ptb(ex.tree);
  EXPECT_EQ(parse_ptb(ptb).depth(), 200u);

  std::string deeper = adcg("box", chain(kMaxTreeDepth + 1));
  try {
    detect_format("deeper.xml", deeper).read("deeper.xml", deeper, lib);
    ADD_FAILURE() << "a 201-deep XML tree was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(e.message.find("nested deeper than 200 phrases"), std::string::npos) << e.what();
  }
  try {
    parse_ptb("(NP " + ptb + ")");
    ADD_FAILURE() << "a 201-deep bracketed tree was accepted";
  } catch (const PtbError& e) {
    EXPECT_NE(std::string(e.what()).find("nested deeper than 200 phrases"), std::string::npos) << e.what();
  }
  Example built = ex;
  Phrase top;
  top.label = "NP";
  top.children.push_back(built.tree);
  built.tree = top;
  try {
    example_to(built, "json", lib);
    ADD_FAILURE() << "a 201-deep tree was written";
  } catch (const InputError& e) {
    EXPECT_NE(e.message.find("201 phrases deep"), std::string::npos) << e.what();
  }
}
