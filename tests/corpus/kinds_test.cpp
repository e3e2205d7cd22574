#include "corpus/kinds.h"

#include <gtest/gtest.h>

#include "corpus/formats.h"

using namespace hdcg;

TEST(KindTable, NamesExamplesByPathOrFileName) {
  KindTable t = kind_table_from_text("# kind<TAB>file\nR\thw_fig2_0037.json\n\nS\tworlds/a/hw_ring_0045.json\r\nR\thw_wing_0001.json", "k.tsv");
  EXPECT_EQ(t.size(), 3u);
  EXPECT_EQ(t.kinds(), (std::vector<std::string>{"R", "S"}));
  EXPECT_EQ(t.kind_of("assets/corpus/handwritten/hw_fig2_0037.json"), "R");
  EXPECT_EQ(t.kind_of("hw_fig2_0037.json"), "R");
  EXPECT_EQ(t.kind_of("/x/worlds/a/hw_ring_0045.json"), "S");
  EXPECT_EQ(t.kind_of("/x/hw_ring_0045.json"), "");      // the entry names a folder the path lacks
  EXPECT_EQ(t.kind_of("/x/xhw_fig2_0037.json"), "");     // a name ends at a '/'
  EXPECT_EQ(t.kind_of("assets/hw_fig2_0001.json"), "");  // not listed
  EXPECT_EQ(t.unmatched({"a/hw_fig2_0037.json", "b/worlds/a/hw_ring_0045.json"}), std::vector<std::string>{"hw_wing_0001.json"});
}

TEST(KindTable, RefusesOddLinesNamingThem) {
  auto refusal = [](const std::string& text) {
    try {
      kind_table_from_text(text, "k.tsv");
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_EQ(refusal("R\ta.json\nno tab here\n"), "k.tsv:2: expected 'kind<TAB>file' (one tab), got 'no tab here'");
  EXPECT_EQ(refusal("R\ta.json\tb.json\n"), "k.tsv:1: expected 'kind<TAB>file' (one tab), got 'R\ta.json\tb.json'");
  EXPECT_EQ(refusal("\ta.json\n"), "k.tsv:1: the kind is empty");
  EXPECT_EQ(refusal("R\t\n"), "k.tsv:1: the file is empty");
  EXPECT_EQ(refusal("R\ta.json\nS\ta.json\n"), "k.tsv:2: 'a.json' is listed twice (first at line 1)");
  EXPECT_EQ(refusal("# nothing\n\n"), "k.tsv: no 'kind<TAB>file' line");
  EXPECT_NE(refusal("(unlisted)\ta.json\n").find("k.tsv:1: '(unlisted)' is the row"), std::string::npos);
}
