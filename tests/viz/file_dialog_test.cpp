// The file dialog driven headless, as a person uses it: clicks, double clicks, keys, typing,
// each test in its own temporary folder.
#include "viz/file_dialog.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <string>
#include <vector>

#include "ui_driver.h"

using namespace hdcg;
namespace fs = std::filesystem;
using Mode = viz::FileDialog::Mode;
using Names = std::vector<std::string>;

namespace {

fs::path test_folder() {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  return fs::temp_directory_path() / (std::string("hdcg_fd_") + info->name());
}

// Runs the enclosed code as an unprivileged user when the tests run as root, so that
// permissions apply (root reads every folder).
struct AsUnprivileged {
  bool switched = false;
  AsUnprivileged() {
    if (geteuid() == 0) switched = seteuid(65534) == 0;
  }
  ~AsUnprivileged() {
    if (switched && seteuid(0) != 0) std::abort();
  }
};

}  // namespace

struct FileDialogTest : ::testing::Test {
  test::UiDriver ui;
  viz::FileDialog fd;
  fs::path root = test_folder();
  int confirms = 0;
  std::function<void()> body = [this] {
    if (fd.draw()) ++confirms;
  };

  void SetUp() override {
    std::error_code ec;
    fs::remove_all(root, ec);
    fs::create_directories(root);
  }
  void TearDown() override {
    std::error_code ec;
    fs::permissions(root / "locked", fs::perms::owner_all, ec);
    fs::remove_all(root, ec);
  }
  void touch(const fs::path& rel, const std::string& text = "x") {
    fs::create_directories((root / rel).parent_path());
    std::ofstream(root / rel) << text;
  }
  void folder(const fs::path& rel) { fs::create_directories(root / rel); }
  void frames(int n = 3) {
    for (int i = 0; i < n; ++i) ui.frame(body);
  }
  void open(Mode mode, std::vector<std::string> exts, bool allow_folders = false,
            std::string default_name = "") {
    fd.open(mode, mode == Mode::Open ? "Open world" : "Save world as", root.string(), exts,
            allow_folders, default_name);
    frames();
  }
  Names names() const {  // the list as shown
    Names out;
    for (const auto& r : fd.rows()) out.push_back(r.folder ? r.name + "/" : r.name);
    return out;
  }
  ImVec2 row(const std::string& shown) const {
    Names n = names();
    for (size_t i = 0; i < n.size(); ++i)
      if (n[i] == shown) return fd.row_box(static_cast<int>(i)).centre();
    ADD_FAILURE() << shown << " is not listed";
    return ImVec2(-1, -1);
  }
  void click_row(const std::string& shown) { ui.click(row(shown), body); }
  // Lets the double-click time pass, so that the next two clicks make a new double click
  // (ImGui 1.86 counts quick successive clicks: a third and fourth are not a double click).
  void pause() {
    ImGui::GetIO().DeltaTime = 1.0f;
    ui.frame(body);
    ImGui::GetIO().DeltaTime = 1.0f / 60;
  }
  void double_click_row(const std::string& shown) {
    pause();
    ImVec2 p = row(shown);
    ui.click(p, body);
    ui.click(p, body);
  }
  void click(const std::string& label) {
    viz::FileDialog::Box b = fd.where(label);
    ASSERT_FALSE(b.empty()) << label << " was not drawn";
    ui.click(b.centre(), body);
  }
  // Clicks a text field, selects all it holds and types over it.
  void type_into(const std::string& label, const std::string& text) {
    click(label);
    ui.key(ImGuiKey_A, body, /*ctrl=*/true);
    ui.type(text.c_str(), body);
  }
  void enter() { ui.key(ImGuiKey_Enter, body); }
  bool any_popup_open() {
    bool open = true;
    ui.frame([&] {
      body();
      open = ImGui::IsPopupOpen("", ImGuiPopupFlags_AnyPopupId | ImGuiPopupFlags_AnyPopupLevel);
    });
    return open;
  }
};

TEST_F(FileDialogTest, ListsFoldersFirstThenMatchingFilesSortedCaseInsensitively) {
  touch("b.json"), touch("A.xml"), touch("c.txt"), touch("d.JSON"), touch(".hidden.json");
  folder("zeta"), folder("Alpha"), folder(".git");
  open(Mode::Open, {".json", ".xml"});
  ASSERT_TRUE(fd.is_open());
  EXPECT_EQ(fd.dir(), root.string());
  EXPECT_EQ(names(), (Names{"Alpha/", "zeta/", "A.xml", "b.json", "d.JSON"}));
  EXPECT_EQ(fd.selected(), -1);

  click("all files");
  EXPECT_TRUE(fd.show_all);
  EXPECT_EQ(names(), (Names{"Alpha/", "zeta/", "A.xml", "b.json", "c.txt", "d.JSON"}));
  click("hidden files");
  EXPECT_EQ(names(), (Names{".git/", "Alpha/", "zeta/", ".hidden.json", "A.xml", "b.json", "c.txt",
                            "d.JSON"}));
  click("all files");
  EXPECT_EQ(names(),
            (Names{".git/", "Alpha/", "zeta/", ".hidden.json", "A.xml", "b.json", "d.JSON"}));

  // A click selects without choosing.
  click_row("b.json");
  EXPECT_EQ(fd.rows()[fd.selected()].name, "b.json");
  frames(10);
  EXPECT_EQ(confirms, 0);
  EXPECT_TRUE(fd.is_open());
}

TEST_F(FileDialogTest, DoubleClickEntersAFolderAndBackspaceAndUpGoBack) {
  touch("sub/inner.json"), touch("top.json");
  open(Mode::Open, {".json"});
  double_click_row("sub/");
  EXPECT_EQ(fd.dir(), (root / "sub").string());
  EXPECT_EQ(names(), (Names{"inner.json"}));
  EXPECT_EQ(confirms, 0);

  ui.key(ImGuiKey_Backspace, body);
  EXPECT_EQ(fd.dir(), root.string());
  ASSERT_GE(fd.selected(), 0);
  EXPECT_EQ(fd.rows()[fd.selected()].name, "sub");  // the folder we came from

  ui.key(ImGuiKey_Enter, body);  // Enter on a selected folder enters it
  EXPECT_EQ(fd.dir(), (root / "sub").string());
  click("Up");
  EXPECT_EQ(fd.dir(), root.string());

  // Keyboard: Down moves to the file, Enter chooses it.
  ui.key(ImGuiKey_DownArrow, body);
  EXPECT_EQ(names()[fd.selected()], "top.json");
  EXPECT_EQ(confirms, 0);
  enter();
  EXPECT_EQ(confirms, 1);
  EXPECT_EQ(fd.chosen(), (root / "top.json").string());
  EXPECT_FALSE(fd.is_open());
}

TEST_F(FileDialogTest, DoubleClickOnAFileChoosesItOnce) {
  touch("sub/inner.json");
  open(Mode::Open, {".json"});
  double_click_row("sub/");
  double_click_row("inner.json");
  EXPECT_EQ(confirms, 1);
  EXPECT_EQ(fd.chosen(), (root / "sub" / "inner.json").string());
  EXPECT_FALSE(fd.is_open());
  frames(5);
  EXPECT_EQ(confirms, 1);
  EXPECT_FALSE(any_popup_open());
}

TEST_F(FileDialogTest, TypedPathsNavigateIntoFoldersAndChooseFiles) {
  touch("a/b/deep.xml");
  open(Mode::Open, {".xml"});
  type_into("path", (root / "a" / "b").string());
  enter();
  EXPECT_EQ(fd.dir(), (root / "a" / "b").string());
  EXPECT_EQ(names(), (Names{"deep.xml"}));
  EXPECT_TRUE(fd.error.empty());
  EXPECT_EQ(confirms, 0);

  type_into("path", "deep.xml");  // relative to the listed folder
  enter();
  EXPECT_EQ(confirms, 1);
  EXPECT_EQ(fd.chosen(), (root / "a" / "b" / "deep.xml").string());
}

TEST_F(FileDialogTest, SaveAppendsTheFirstExtensionToATypedName) {
  open(Mode::Save, {".json", ".xml"});
  ui.type("world", body);  // the name field has the keyboard when the dialog opens
  EXPECT_EQ(fd.name(), "world");
  enter();
  EXPECT_EQ(confirms, 1);
  EXPECT_EQ(fd.chosen(), (root / "world.json").string());
  EXPECT_FALSE(fd.is_open());
  EXPECT_FALSE(fs::exists(root / "world.json"));  // choosing writes nothing
}

TEST_F(FileDialogTest, SaveKeepsAnExtensionAndAClickedFileFillsTheName) {
  touch("old.json"), folder("worlds");
  open(Mode::Save, {".json", ".xml"}, false, "untitled.json");
  EXPECT_EQ(fd.name(), "untitled.json");
  click_row("old.json");
  EXPECT_EQ(fd.name(), "old.json");
  double_click_row("worlds/");
  EXPECT_EQ(fd.dir(), (root / "worlds").string());
  EXPECT_EQ(fd.name(), "old.json");  // the name survives a change of folder
  type_into("name", "kitchen.xml");
  click("Save");
  EXPECT_EQ(confirms, 1);
  EXPECT_EQ(fd.chosen(), (root / "worlds" / "kitchen.xml").string());
}

TEST_F(FileDialogTest, SavingOverAnExistingFileAsksFirstAndCancelDoesNotConfirm) {
  touch("a.json", "keep me");
  open(Mode::Save, {".json"});
  ui.type("a", body);
  enter();
  EXPECT_EQ(confirms, 0);
  EXPECT_TRUE(fd.asking_to_replace());
  frames(5);  // the question stays up; the Enter that asked it does not answer it
  EXPECT_EQ(confirms, 0);
  ASSERT_FALSE(fd.where("Replace").empty());
  EXPECT_TRUE(fd.is_open());

  click("Cancel");  // the question's Cancel, not the dialog's
  EXPECT_FALSE(fd.asking_to_replace());
  EXPECT_TRUE(fd.is_open());
  frames(5);
  EXPECT_EQ(confirms, 0);
  EXPECT_TRUE(fd.where("Replace").empty());

  click("Save");
  EXPECT_TRUE(fd.asking_to_replace());
  ui.key(ImGuiKey_Escape, body);  // Escape answers the question, the dialog stays
  EXPECT_FALSE(fd.asking_to_replace());
  EXPECT_TRUE(fd.is_open());
  EXPECT_EQ(confirms, 0);

  click("Save");
  frames(2);
  click("Replace");
  EXPECT_EQ(confirms, 1);
  EXPECT_EQ(fd.chosen(), (root / "a.json").string());
  EXPECT_FALSE(fd.is_open());
  EXPECT_FALSE(any_popup_open());
  std::ifstream in(root / "a.json");
  std::string text;
  std::getline(in, text);
  EXPECT_EQ(text, "keep me");
}

TEST_F(FileDialogTest, AMissingOrUnreadableFolderShowsTheReasonAndKeepsTheListing) {
  touch("a.json"), folder("locked");
  fs::permissions(root / "locked", fs::perms::none);
  open(Mode::Open, {".json"});
  const Names before = names();
  ASSERT_EQ(before, (Names{"locked/", "a.json"}));

  type_into("path", (root / "nope").string());
  enter();
  EXPECT_EQ(fd.error, "cannot open " + (root / "nope").string() + ": no such file or directory");
  EXPECT_EQ(fd.dir(), root.string());
  EXPECT_EQ(names(), before);
  EXPECT_TRUE(fd.is_open());

  type_into("path", "nope/");
  enter();
  EXPECT_EQ(fd.error, "cannot read " + (root / "nope").string() + ": no such file or directory");
  EXPECT_EQ(names(), before);

  {
    AsUnprivileged guard;
    if (geteuid() == 0) GTEST_SKIP() << "cannot drop root to test permissions";
    type_into("path", (root / "locked").string());
    enter();
    EXPECT_EQ(fd.error, "cannot read " + (root / "locked").string() + ": permission denied");
    EXPECT_EQ(fd.dir(), root.string());
    EXPECT_EQ(names(), before);
    fd.error.clear();
    double_click_row("locked/");
    EXPECT_EQ(fd.error, "cannot read " + (root / "locked").string() + ": permission denied");
    EXPECT_EQ(fd.dir(), root.string());
    EXPECT_EQ(names(), before);
  }
  EXPECT_EQ(confirms, 0);
  // The next good folder clears the message.
  fs::permissions(root / "locked", fs::perms::owner_all);
  double_click_row("locked/");
  EXPECT_EQ(fd.dir(), (root / "locked").string());
  EXPECT_TRUE(fd.error.empty());
}

TEST_F(FileDialogTest, EscapeCancels) {
  touch("a.json");
  open(Mode::Open, {".json"});
  click_row("a.json");
  ui.key(ImGuiKey_Escape, body);
  EXPECT_FALSE(fd.is_open());
  frames(5);
  EXPECT_EQ(confirms, 0);
  EXPECT_FALSE(any_popup_open());

  // Also while typing a name.
  open(Mode::Save, {".json"});
  ui.type("half-typed", body);
  ui.key(ImGuiKey_Escape, body);
  EXPECT_FALSE(fd.is_open());
  frames(5);
  EXPECT_EQ(confirms, 0);
  EXPECT_FALSE(any_popup_open());

  // And the Cancel button.
  open(Mode::Open, {".json"});
  click("Cancel");
  EXPECT_FALSE(fd.is_open());
  EXPECT_EQ(confirms, 0);
}

TEST_F(FileDialogTest, OpenFolderChoosesTheSelectedFolderOrTheCurrentOne) {
  folder("corpus/ex1");
  open(Mode::Open, {".json"}, /*allow_folders=*/true);
  click_row("corpus/");
  click("Open folder");
  EXPECT_EQ(confirms, 1);
  EXPECT_EQ(fd.chosen(), (root / "corpus").string());

  open(Mode::Open, {".json"}, true);
  double_click_row("corpus/");
  click("Open folder");
  EXPECT_EQ(confirms, 2);
  EXPECT_EQ(fd.chosen(), (root / "corpus").string());

  open(Mode::Open, {".json"}, false);
  EXPECT_TRUE(fd.where("Open folder").empty());
}

TEST_F(FileDialogTest, AMissingStartFolderFallsBackToItsNearestParent) {
  touch("w.json");
  fd.open(Mode::Open, "Open world", (root / "gone" / "deeper").string(), {".json"});
  frames();
  EXPECT_EQ(fd.dir(), root.string());
  EXPECT_TRUE(fd.error.empty());

  fd.open(Mode::Save, "Save world as", (root / "w.json").string(), {".json"});  // a file
  frames();
  EXPECT_EQ(fd.dir(), root.string());
  ASSERT_GE(fd.selected(), 0);
  EXPECT_EQ(fd.rows()[fd.selected()].name, "w.json");
  EXPECT_EQ(fd.name(), "w.json");
}

TEST_F(FileDialogTest, AFolderOfTenThousandFilesDrawsOnlyTheVisibleRows) {
  for (int i = 0; i < 10000; ++i) std::ofstream(root / ("f" + std::to_string(10000 + i) + ".json"));
  open(Mode::Open, {".json"});
  ASSERT_EQ(fd.rows().size(), 10000u);
  EXPECT_LT(ImGui::GetDrawData()->TotalVtxCount, 40000);  // all rows would be ~400k vertices
  const viz::FileDialog::Box list = fd.where("list");
  ui.key(ImGuiKey_End, body);
  frames(2);
  EXPECT_EQ(fd.selected(), 9999);
  const viz::FileDialog::Box last = fd.row_box(9999);
  EXPECT_GE(last.min.y, list.min.y);
  EXPECT_LE(last.max.y, list.max.y);
  EXPECT_EQ(fd.where("list").max.y, list.max.y);  // the list does not change size
  ui.click(last.centre(), body);
  EXPECT_EQ(fd.selected(), 9999);
  EXPECT_EQ(fd.row_box(9999).min.y, last.min.y);  // a click on a shown row does not scroll
  ui.click(last.centre(), body);
  EXPECT_EQ(confirms, 1);
  EXPECT_EQ(fd.chosen(), (root / "f19999.json").string());
}

TEST_F(FileDialogTest, CloseTakesThePopupDown) {
  open(Mode::Open, {});
  fd.close();
  EXPECT_FALSE(fd.is_open());
  EXPECT_FALSE(any_popup_open());
  EXPECT_EQ(confirms, 0);
}

TEST(FileDialogLayout, FitsSmallDisplaysAndKeepsItsLayoutFromFolderToFolder) {
  struct Folder {
    fs::path path = test_folder();
    Folder() { fs::remove_all(path), fs::create_directories(path / "many"); }
    ~Folder() { fs::remove_all(path); }
  } folder;
  const fs::path& root = folder.path;
  for (int i = 0; i < 50; ++i) std::ofstream(root / "many" / ("w" + std::to_string(i) + ".json"));
  for (ImVec2 display : {ImVec2(1024, 640), ImVec2(800, 500)}) {
    test::UiDriver ui(display);
    viz::FileDialog fd;
    auto body = [&] { fd.draw(); };
    fd.open(viz::FileDialog::Mode::Save, "Save", root.string(), {".json"});
    for (int i = 0; i < 3; ++i) ui.frame(body);
    ASSERT_EQ(fd.rows().size(), 1u);
    const viz::FileDialog::Box list = fd.where("list"), save = fd.where("Save");
    EXPECT_GT(list.max.y - list.min.y, 8 * ImGui::GetTextLineHeightWithSpacing());
    for (const char* w :
         {"Up", "path", "list", "all files", "hidden files", "name", "Save", "Cancel"}) {
      viz::FileDialog::Box b = fd.where(w);
      ASSERT_FALSE(b.empty()) << w;
      EXPECT_GE(b.min.x, 0) << w;
      EXPECT_GE(b.min.y, 0) << w;
      EXPECT_LE(b.max.x, display.x) << w;
      EXPECT_LE(b.max.y, display.y) << w;
    }
    // Into a folder of 50 files: nothing moves.
    ImVec2 p = fd.row_box(0).centre();
    ui.click(p, body);
    ui.click(p, body);
    ui.frame(body);
    ASSERT_EQ(fd.rows().size(), 50u);
    EXPECT_EQ(fd.where("list").min.y, list.min.y);
    EXPECT_EQ(fd.where("list").max.y, list.max.y);
    EXPECT_EQ(fd.where("Save").min.y, save.min.y);
  }
}
