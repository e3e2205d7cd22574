// Acceptance 4: rules derived from groundings vs H2SL's rule_examples/.
#include "corpus/rules_compare.h"

#include <gtest/gtest.h>

#include <iostream>

#include "../test_util.h"

using namespace hdcg;

TEST(RulesCompare, NavigationObjectsInGroupsAgreesPerPhrase) {
  HDCG_REQUIRE_CORPUS(dir, "navigation-objects-in-groups");
  RuleAgreement a = compare_rule_examples(dir, DeriveOptions{false});
  std::cout << "navigation-objects-in-groups: " << a.agree << "/" << a.phrases << " phrases agree over " << a.examples
            << " loadable examples (" << a.skipped << " skipped)\n";
  for (const auto& d : a.differences) std::cout << "  " << d << "\n";
  EXPECT_EQ(a.examples, 72);  // 73 examples, 72 rule_examples
  EXPECT_EQ(a.skipped, 1);
  EXPECT_GE(a.rate(), 0.95);
}

TEST(RulesCompare, NavigationGroupsAgreesPerPhrase) {
  HDCG_REQUIRE_CORPUS(dir, "navigation-groups");
  RuleAgreement a = compare_rule_examples(dir, DeriveOptions{false});
  for (const auto& d : a.differences) std::cout << "  " << d << "\n";
  EXPECT_EQ(a.examples, 41);
  EXPECT_EQ(a.skipped, 0);
  EXPECT_GE(a.rate(), 0.95);
}
