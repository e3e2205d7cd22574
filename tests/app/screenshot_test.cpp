// Offscreen rendering of every panel, with no display (acceptance 2 of the workbench issue).
#include <stb/stb_image.h>
#include <sys/wait.h>

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <set>
#include <string>

#include "../test_util.h"

namespace fs = std::filesystem;

class Screenshot : public ::testing::TestWithParam<std::string> {};

TEST_P(Screenshot, RendersNonBlankAtTheRequestedSizeWithoutADisplay) {
  fs::path out = fs::temp_directory_path() / ("hdcg_shot_" + GetParam() + "_" + std::to_string(::getpid()) + ".png");
  fs::remove(out);
  fs::path cfg = fs::temp_directory_path() / ("hdcg_shot_cfg_" + std::to_string(::getpid()));
  std::string cmd = "env -u DISPLAY HDCG_CONFIG_DIR=" + cfg.string() + " " + HDCG_WORKBENCH + " --screenshot " +
                    GetParam() + " --out " + out.string() + " --size 900x600 " + hdcg::test::source_dir() +
                    "/assets/corpus/navigation > /dev/null 2>&1";
  int st = std::system(cmd.c_str());
  ASSERT_TRUE(WIFEXITED(st));
  ASSERT_EQ(WEXITSTATUS(st), 0) << cmd;
  int w = 0, h = 0, n = 0;
  unsigned char* px = stbi_load(out.c_str(), &w, &h, &n, 4);
  ASSERT_NE(px, nullptr);
  EXPECT_EQ(w, 900);
  EXPECT_EQ(h, 600);
  std::set<unsigned> colours;
  for (int i = 0; i < w * h; ++i) colours.insert(px[4 * i] << 16 | px[4 * i + 1] << 8 | px[4 * i + 2]);
  stbi_image_free(px);
  EXPECT_GT(colours.size(), 10u) << "an empty panel has 3-4 colours (background, frame, border)";
  fs::remove(out);
}

INSTANTIATE_TEST_SUITE_P(Panels, Screenshot, ::testing::Values("all", "corpus", "map", "inspector", "tree"));

TEST(ScreenshotArgs, BadArgumentsExitNonZero) {
  std::string bin = HDCG_WORKBENCH;
  EXPECT_NE(std::system(("env -u DISPLAY " + bin + " --screenshot nowhere --out /tmp/x.png > /dev/null 2>&1").c_str()), 0);
  EXPECT_NE(std::system(("env -u DISPLAY " + bin + " --screenshot map > /dev/null 2>&1").c_str()), 0);
  EXPECT_NE(std::system(("env -u DISPLAY " + bin + " --screenshot map --out /tmp/x.png --size 10 > /dev/null 2>&1").c_str()), 0);
  // Issue 27, item 13: usage errors exit 1, as the README's table says (they were 2).
  for (const char* args : {"--screenshot nowhere --out /tmp/x.png", "--screenshot map", "--screenshot map --out /tmp/x.png --size 10",
                                  "--bogus", "--font-scale 9 --screenshot map --out /tmp/x.png", "--size"}) {
    int st = std::system(("env -u DISPLAY " + bin + " " + std::string(args) + " > /dev/null 2>&1").c_str());
    ASSERT_TRUE(WIFEXITED(st)) << args;
    EXPECT_EQ(WEXITSTATUS(st), 1) << args;
  }
}

TEST(ScreenshotArgs, APathThatDoesNotExistExitsNonZeroWithTheReason) {
  // Bug 12: exited 0 and wrote an empty-corpus PNG.
  fs::path out = fs::temp_directory_path() / ("hdcg_shot_missing_" + std::to_string(::getpid()) + ".png");
  fs::remove(out);
  std::string cmd = "env -u DISPLAY HDCG_CONFIG_DIR=" + (fs::temp_directory_path() / ("hdcg_shot_cfg_" + std::to_string(::getpid()))).string() + " " +
                    HDCG_WORKBENCH + " --screenshot all --out " + out.string() + " /nonexistent/corpus 2>&1";
  FILE* p = popen(cmd.c_str(), "r");
  ASSERT_NE(p, nullptr);
  std::string said;
  char buf[512];
  size_t n;
  while ((n = fread(buf, 1, sizeof buf, p)) > 0) said.append(buf, n);
  int st = pclose(p);
  ASSERT_TRUE(WIFEXITED(st));
  EXPECT_NE(WEXITSTATUS(st), 0);
  EXPECT_NE(said.find("/nonexistent/corpus: no such file or folder"), std::string::npos) << said;
  EXPECT_FALSE(fs::exists(out));
}
