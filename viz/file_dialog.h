// file_dialog.h — a modal file browser (Dear ImGui) for Open and Save.
//
// Contract
// - open() arms the dialog; the next draw() opens the modal (ImGui::OpenPopup
//   then BeginPopupModal with the title, in draw()'s ID scope). Call draw()
//   every frame, from the same place; it returns true on the one frame the
//   user confirmed, and chosen() is then an absolute, lexically normal path.
// - The list shows folders first ("name/"), then files whose name ends with
//   one of the filter extensions (case-insensitive), each group sorted
//   case-insensitively. "all files" shows every file, "hidden files" the ones
//   whose name starts with a dot.
// - Mouse: a click selects a row (in Save mode a file's name fills the name
//   field); a double click enters a folder or chooses a file.
// - Keys: Enter confirms (in the path field: goes to a typed folder or chooses
//   a typed file), Escape cancels (or, in the overwrite question, keeps the
//   file), Backspace goes to the parent folder and Up/Down move the selection
//   when no text field is being edited.
// - Save mode appends the first filter extension to a name without one and
//   asks "x.json exists. Replace it?" (Replace / Cancel) before confirming.
// - A folder that cannot be listed leaves the last good listing in place and
//   says why in `error`. Nothing in draw() throws; std::filesystem is used
//   only through its error_code overloads.
// - Sized min(display - margin, 720x480) when it appears; the list is a child
//   whose height depends on the window, not on the folder, and draws only the
//   visible rows (ImGuiListClipper).
#pragma once

#include <imgui.h>

#include <string>
#include <string_view>
#include <vector>

namespace hdcg::viz {

struct FileDialog {
  enum class Mode { Open, Save };
  // Opens the dialog (shown from the next draw()). `exts` filters files (e.g. {".json", ".xml"}),
  // empty = all files. allow_folders: in Open mode a folder can be chosen too ("Open folder"
  // button). start_dir may name a file (its folder is listed and the file selected); one that
  // does not exist falls back to its nearest existing parent, then the current directory.
  void open(Mode mode, std::string title, std::string start_dir, std::vector<std::string> exts,
            bool allow_folders = false, std::string default_name = "");
  void close();  // cancels without confirming (the next draw() takes the popup down)
  bool is_open() const { return open_; }  // from open() until confirmed or cancelled
  bool draw();  // call every frame; true on the one frame the user confirmed
  const std::string& chosen() const { return chosen_; }  // the absolute path confirmed last
  // The last problem, shown inside the dialog ("cannot read /x: permission denied"); cleared by
  // the next folder listed.
  std::string error;
  bool show_all = false;     // "all files": ignore the extension filter
  bool show_hidden = false;  // "hidden files": list names starting with a dot

  // What the dialog shows (tests and callers read these).
  struct Row {
    std::string name;  // file name, no trailing "/"
    bool folder = false;
  };
  const std::string& dir() const { return dir_; }         // the folder listed, absolute
  const std::vector<Row>& rows() const { return rows_; }  // listed order, after filters
  int selected() const { return selected_; }              // index into rows(), -1 if none
  bool asking_to_replace() const { return !replace_.empty(); }
  std::string name() const { return name_buf_; }  // the Save name field

  // Where the last draw() put things, in screen pixels (tests click them).
  struct Box {
    ImVec2 min{0, 0}, max{0, 0};
    ImVec2 centre() const { return ImVec2((min.x + max.x) / 2, (min.y + max.y) / 2); }
    bool empty() const { return max.x <= min.x || max.y <= min.y; }
  };
  // A widget by its label: "path", "name", "list", "Up", "all files", "hidden files", "Open",
  // "Open folder", "Save", "Cancel", "Replace". The topmost (last drawn) wins, so "Cancel"
  // during the overwrite question is that question's. Empty if not drawn.
  Box where(std::string_view label) const;
  Box row_box(int row) const;  // row `row` of rows() as laid out (may lie outside the list)

 private:
  struct Entry {
    std::string name;
    bool folder = false;
  };
  struct Placed {
    std::string label;
    Box box;
  };
  Mode mode_ = Mode::Open;
  std::string title_, dir_, chosen_, replace_;  // replace_: target awaiting the overwrite answer
  std::vector<std::string> exts_;
  bool allow_folders_ = false;
  bool open_ = false, want_popup_ = false, closing_ = false, focus_name_ = false;
  bool done_ = false;           // confirmed this frame
  bool typing_ = false;         // a text field was active at the end of the last draw()
  bool replace_shown_ = false;  // the overwrite question was drawn last frame
  bool want_replace_popup_ = false, scroll_to_selected_ = false, new_listing_ = false;
  bool show_all_drawn_ = false, show_hidden_drawn_ = false;  // filters rows_ was built with
  std::vector<Entry> entries_;                               // the folder's contents, sorted
  std::vector<Row> rows_;
  int selected_ = -1;
  char path_buf_[4096] = "";
  char name_buf_[1024] = "";
  std::vector<Placed> placed_;
  float rows_top_ = 0, row_step_ = 0, row_height_ = 0, rows_x0_ = 0, rows_x1_ = 0;

  bool navigate(const std::string& dir);  // lists `dir`; on failure keeps the old listing
  void refilter(const std::string& keep_selected);
  void show_dir_in_path();
  void place(std::string label);                               // records the last item's rectangle
  void activate(int row);                                      // double click / Enter on a row
  void submit_path();                                          // Enter in the path field
  void submit_save();                                          // Save button / Enter in Save mode
  void confirm_target(const std::string& path, bool add_ext);  // Save: asks first if it exists
  void select(int row);  // selects a row (Save: a file's name fills the name field)
  void finish(std::string path);
  void draw_list();
  void draw_replace_question();
};

}  // namespace hdcg::viz
