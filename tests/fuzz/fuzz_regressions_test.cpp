// Every file in tests/data/fuzz/<target>/ through its fuzz target's function,
// which must return normally (refusals are caught inside; a crash, another
// exception or a round-trip mismatch fails). The same functions run under
// libFuzzer with HDCG_FUZZ=ON (scripts/fuzz.sh, docs/fuzzing.md).
//
// tests/data/fuzz/<target>/open/ holds findings not fixed yet: they would
// abort this binary, so they are only listed (skipped). When one is fixed,
// move its file up a folder and it becomes a regression test.
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>

#include "tests/fuzz/fuzz_common.h"
#include "tests/test_util.h"

namespace fs = std::filesystem;

namespace hdcg::fuzz {

void PrintTo(const Target& t, std::ostream* os) { *os << t.name; }

namespace {

std::vector<fs::path> inputs(const std::string& target, const char* sub = "") {
  std::vector<fs::path> out;
  fs::path dir = fs::path(test::source_dir()) / "tests/data/fuzz" / target / sub;
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) return out;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.is_regular_file()) out.push_back(e.path());
  std::sort(out.begin(), out.end());
  return out;
}

class FuzzRegressions : public ::testing::TestWithParam<Target> {};

TEST_P(FuzzRegressions, EveryKeptInputReturnsNormally) {
  const Target& t = GetParam();
  for (const auto& p : inputs(t.name)) {
    SCOPED_TRACE(p.string());
    std::ifstream in(p, std::ios::binary);
    std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    EXPECT_EQ(t.fn(reinterpret_cast<const uint8_t*>(bytes.data()), bytes.size()), 0);
  }
}

TEST_P(FuzzRegressions, OpenFindingsAreListed) {
  auto open = inputs(GetParam().name, "open");
  if (open.empty()) return;
  std::string names;
  for (const auto& p : open) names += "\n  " + p.string();
  GTEST_SKIP() << open.size() << " open finding(s), not run:" << names;
}

TEST_P(FuzzRegressions, EmptyAndTinyInputsAreRejectedQuietly) {
  const Target& t = GetParam();
  const std::string tiny[] = {"", "x", "{", "<", "(", std::string("\0", 1)};
  for (const auto& s : tiny)
    EXPECT_EQ(t.fn(reinterpret_cast<const uint8_t*>(s.data()), s.size()), 0);
}

INSTANTIATE_TEST_SUITE_P(Targets, FuzzRegressions, ::testing::ValuesIn(targets()),
                         [](const ::testing::TestParamInfo<Target>& i) {
                           return std::string(i.param.name);
                         });

TEST(FuzzRegressions, EveryFolderNamesATarget) {
  fs::path dir = fs::path(test::source_dir()) / "tests/data/fuzz";
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) GTEST_SKIP() << "no kept inputs yet";
  for (const auto& e : fs::directory_iterator(dir)) {
    if (!e.is_directory()) continue;
    std::string name = e.path().filename().string();
    bool known = std::any_of(targets().begin(), targets().end(),
                             [&](const Target& t) { return name == t.name; });
    EXPECT_TRUE(known) << "tests/data/fuzz/" << name << " is not the name of a fuzz target";
  }
}

}  // namespace
}  // namespace hdcg::fuzz
