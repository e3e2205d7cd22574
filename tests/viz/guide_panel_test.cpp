// The annotation guide: read from docs/, every checker message kind has its
// section there, and go_to opens it.
#include "viz/guide_panel.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "../test_util.h"
#include "core/example.h"
#include "ui_driver.h"

using namespace hdcg;

namespace {

Example paper_example() {
  Example ex;
  ex.schema = "navigation";
  ex.instruction = "go to the kitchen down the hall";
  ex.world = test::fig2_world();
  ex.tree = parse_ptb("(VP (VB go) (PP (TO to) (NP (NP (DT the) (NN kitchen)) (PP (IN down) (NP (DT the) (NN hall))))))");
  ex.tree.groundings = {parse_constituent("goal(r2)")};
  derive_rules(test::navigation_schema(), ex.world, ex.tree);
  return ex;
}

std::vector<std::string> titles(const std::vector<viz::GuideSection>& ss) {
  std::vector<std::string> out;
  for (const auto& s : ss) out.push_back(s.title);
  return out;
}

}  // namespace

TEST(Guide, ParsesHeadingsParagraphsListsAndPictures) {
  auto ss = viz::parse_guide(
      "# Title\n\nIntro *with* `code` and [a link](#x).\n\n## One\n\nA para\nover two lines.\n\n- item **one**\n- item two\n"
      "\n![A picture](screenshots/p.png)\n\n### One.a\n\n1. first\n   continued\n");
  ASSERT_EQ(ss.size(), 3u);
  EXPECT_EQ(ss[0].title, "Title");
  ASSERT_EQ(ss[0].blocks.size(), 1u);
  EXPECT_EQ(ss[0].blocks[0], "Intro with code and a link.");
  EXPECT_EQ(ss[1].title, "One");
  EXPECT_EQ(ss[1].level, 2);
  ASSERT_EQ(ss[1].blocks.size(), 4u);
  EXPECT_EQ(ss[1].blocks[0], "A para over two lines.");
  EXPECT_EQ(ss[1].blocks[1], "• item one");
  EXPECT_EQ(ss[1].blocks[2], "• item two");
  EXPECT_EQ(ss[1].blocks[3], "picture: A picture (docs/screenshots/p.png)");
  EXPECT_EQ(ss[2].level, 3);
  ASSERT_EQ(ss[2].blocks.size(), 1u);
  EXPECT_EQ(ss[2].blocks[0], "1. first continued");
}

TEST(Guide, EveryKindOfCheckerMessageHasItsSectionInTheGuide) {
  test::UiDriver ui;
  Session s;
  viz::ImmediateHost host;
  viz::GuidePanel g;
  ui.frame([&] { g.draw(s, host); });
  ASSERT_EQ(g.error(), "") << "the guide is read from " << viz::guide_path();
  auto have = titles(g.sections());
  // One example of each kind, as validate_example words it.
  Schema nav = test::navigation_schema();
  std::vector<std::vector<Problem>> found;
  Example ex = paper_example();
  ex.tree.rules.clear();
  found.push_back(validate_example(ex, nav));  // stale rules
  ex = paper_example();
  ex.tree.rules = {{"region_type", "office"}}, ex.tree.rules_override = true;
  found.push_back(validate_example(ex, nav));  // an override that does not admit goal(r2)
  ex = paper_example();
  ex.tree.rules.push_back({"region_type", "bogus"});
  found.push_back(validate_example(ex, nav));  // not a value
  ex = paper_example();
  ex.tree.visit_postorder_mut([](Phrase& q) { q.groundings.clear(), q.rules.clear(); });
  found.push_back(validate_example(ex, nav));  // nothing annotated
  ex = paper_example();
  ex.tree.children[0].groundings = {parse_constituent("region(r2)")};
  derive_rules(nav, ex.world, ex.tree);
  ex.tree.groundings.clear();
  ex.tree.rules.clear();
  found.push_back(validate_example(ex, nav));  // the root grounds to nothing
  ex = paper_example();
  ex.instruction = "go to the hall down the kitchen";
  found.push_back(validate_example(ex, nav));  // word order
  ex = paper_example();
  ex.tree.groundings = {parse_constituent("goal(r9)")};
  found.push_back(validate_example(ex, nav));  // not in the world
  std::vector<std::string> sections;
  for (const auto& ps : found) {
    ASSERT_FALSE(ps.empty());
    for (const auto& p : ps) {
      std::string sec = viz::guide_section_for(p.message);
      EXPECT_NE(sec, "") << "no guide section explains: " << p.message;
      EXPECT_NE(std::find(have.begin(), have.end(), sec), have.end()) << "the guide has no section '" << sec << "'";
      sections.push_back(sec);
    }
  }
  std::sort(sections.begin(), sections.end());
  sections.erase(std::unique(sections.begin(), sections.end()), sections.end());
  EXPECT_EQ(sections.size(), 7u) << "the seven kinds land in seven sections";
}

TEST(Guide, GoToOpensTheSectionAndScrollsToIt) {
  test::UiDriver ui(ImVec2(500, 400));
  Session s;
  viz::ImmediateHost host;
  viz::GuidePanel g;
  auto body = [&] { g.draw(s, host); };
  ui.frame(body);
  ui.frame(body);
  EXPECT_EQ(g.scrolled_to(), "");
  g.go_to("Stale rules");
  ui.frame(body);
  EXPECT_EQ(g.scrolled_to(), "Stale rules");
  ui.frame(body);
  ui.frame(body);
  // The section's text is on screen: the window scrolled down to it (it is near the end of the guide).
  EXPECT_GT(g.scroll_y(), 100.0f);
}
