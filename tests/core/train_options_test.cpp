// The training options' table: every TrainOptions field once, ranges, defaults from TrainOptions{}.
#include "core/train_options.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

using namespace hdcg;

TEST(TrainOptions, TheTableCoversEveryFieldAndReadsAndWritesThem) {
  const auto& t = train_option_table();
  ASSERT_EQ(t.size(), 4u);
  TrainOptions o;
  EXPECT_DOUBLE_EQ(find_train_option("lambda")->get(o), o.lambda);
  EXPECT_DOUBLE_EQ(find_train_option("max_iterations")->get(o), o.max_iterations);
  EXPECT_DOUBLE_EQ(find_train_option("tolerance")->get(o), o.tolerance);
  EXPECT_DOUBLE_EQ(find_train_option("train_rules")->get(o), 1);
  find_train_option("lambda")->set(o, 0.5);
  find_train_option("max_iterations")->set(o, 17);
  find_train_option("train_rules")->set(o, 0);
  EXPECT_DOUBLE_EQ(o.lambda, 0.5);
  EXPECT_EQ(o.max_iterations, 17);
  EXPECT_FALSE(o.train_rules);
  EXPECT_EQ(find_train_option("train_rules")->format(o), "no");
  EXPECT_EQ(find_train_option("nope"), nullptr);
  for (const auto& s : t) {
    EXPECT_NE(std::string(s.help), "") << s.name;
    EXPECT_EQ(option_problem(s, s.get(TrainOptions{})), "") << "the default of " << s.name << " is accepted";
  }
}

TEST(TrainOptions, NonFiniteAndOutOfRangeValuesAreRefusedWithTheReason) {
  const TrainOptionSpec& lambda = *find_train_option("lambda");
  EXPECT_EQ(option_problem(lambda, std::nan("")), "lambda must be a finite number");
  EXPECT_EQ(option_problem(lambda, std::numeric_limits<double>::infinity()), "lambda must be a finite number");
  EXPECT_NE(option_problem(lambda, -1).find("between 0 and"), std::string::npos);
  EXPECT_NE(option_problem(*find_train_option("max_iterations"), 2.5).find("whole number"), std::string::npos);
  TrainOptions o;
  o.tolerance = 0;
  EXPECT_NE(options_problem(o).find("tolerance"), std::string::npos);
}
