// file_dialog.cpp — the modal file browser; see file_dialog.h for the contract.
#include "viz/file_dialog.h"
#include "viz/layout.h"

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <filesystem>
#include <system_error>

namespace hdcg::viz {

namespace fs = std::filesystem;

namespace {

char lower_char(char c) { return static_cast<char>(std::tolower(static_cast<unsigned char>(c))); }

std::string lower(std::string_view s) {
  std::string out(s);
  for (char& c : out) c = lower_char(c);
  return out;
}

// Case-insensitive order; names equal but for case keep a stable byte order.
bool less_ci(const std::string& a, const std::string& b) {
  size_t n = std::min(a.size(), b.size());
  for (size_t i = 0; i < n; ++i) {
    char x = lower_char(a[i]), y = lower_char(b[i]);
    if (x != y) return x < y;
  }
  if (a.size() != b.size()) return a.size() < b.size();
  return a < b;
}

// "Permission denied" -> "permission denied", to read well after a colon.
std::string describe(const std::error_code& ec) {
  std::string m = ec.message();
  if (!m.empty()) m[0] = lower_char(m[0]);
  return m;
}

// Absolute, lexically normal, without a trailing separator (except the root).
fs::path normal(const fs::path& p) {
  std::error_code ec;
  fs::path a = p.empty() ? fs::current_path(ec) : fs::absolute(p, ec);
  if (ec) a = p;
  a = a.lexically_normal();
  while (a.has_relative_path() && a.filename().empty()) a = a.parent_path();
  return a;
}

bool has_ext(const std::string& name, const std::vector<std::string>& exts) {
  for (const std::string& e : exts)
    if (name.size() > e.size() && lower(std::string_view(name).substr(name.size() - e.size())) == e)
      return true;
  return false;
}

void copy(char* buf, size_t size, const std::string& s) {
  std::snprintf(buf, size, "%s", s.c_str());
}

}  // namespace

void FileDialog::open(Mode mode, std::string title, std::string start_dir,
                      std::vector<std::string> exts, bool allow_folders, std::string default_name) {
  mode_ = mode;
  title_ = title.empty() ? (mode == Mode::Open ? "Open" : "Save") : std::move(title);
  exts_.clear();
  for (std::string& e : exts)
    if (!e.empty()) exts_.push_back(lower(e[0] == '.' ? e : "." + e));
  allow_folders_ = allow_folders && mode == Mode::Open;
  open_ = want_popup_ = true;
  closing_ = false;
  focus_name_ = mode == Mode::Save;
  done_ = typing_ = replace_shown_ = want_replace_popup_ = false;
  replace_.clear();
  chosen_.clear();
  error.clear();
  copy(name_buf_, sizeof name_buf_, default_name);
  dir_.clear();
  entries_.clear();
  rows_.clear();
  selected_ = -1;

  // The nearest existing folder of start_dir; a file there is selected.
  std::error_code ec;
  const fs::path start = normal(start_dir);
  std::string pick;
  fs::path p = start;
  for (;;) {
    std::error_code e;
    fs::file_status st = fs::status(p, e);
    if (fs::is_directory(st)) break;
    if (p == start && fs::exists(st)) pick = p.filename().string();
    fs::path up = p.parent_path();
    if (up.empty() || up == p) {
      p.clear();
      break;
    }
    p = up;
  }
  if (p.empty() || !navigate(p.string())) {
    std::string why = error;
    if (!navigate(normal(fs::current_path(ec)).string())) navigate("/");
    if (error.empty()) error = why;
  }
  if (!pick.empty()) {
    for (size_t i = 0; i < rows_.size(); ++i)
      if (rows_[i].name == pick && !rows_[i].folder) select(static_cast<int>(i));
    if (mode_ == Mode::Save && default_name.empty()) copy(name_buf_, sizeof name_buf_, pick);
  }
}

void FileDialog::close() {
  closing_ = open_ && !want_popup_;  // the next draw() closes the ImGui popup
  open_ = want_popup_ = false;
  replace_.clear();
}

FileDialog::Box FileDialog::where(std::string_view label) const {
  for (auto it = placed_.rbegin(); it != placed_.rend(); ++it)
    if (it->label == label) return it->box;
  return {};
}

FileDialog::Box FileDialog::row_box(int row) const {
  float top = rows_top_ + row * row_step_;
  return {ImVec2(rows_x0_, top), ImVec2(rows_x1_, top + row_height_)};
}

bool FileDialog::navigate(const std::string& target) {
  const fs::path p = normal(target);
  std::vector<Entry> got;
  std::error_code ec;
  fs::directory_iterator it(p, ec);
  for (; !ec && it != fs::directory_iterator(); it.increment(ec)) {
    std::error_code e;
    bool folder = it->is_directory(e);  // follows links; a broken one lists as a file
    got.push_back({it->path().filename().string(), folder && !e});
  }
  if (ec) {
    error = "cannot read " + p.string() + ": " + describe(ec);
    return false;
  }
  std::sort(got.begin(), got.end(), [](const Entry& a, const Entry& b) {
    if (a.folder != b.folder) return a.folder;
    return less_ci(a.name, b.name);
  });
  // Going up selects the folder we came from.
  std::string came_from;
  if (!dir_.empty() && fs::path(dir_).parent_path() == p)
    came_from = fs::path(dir_).filename().string();
  dir_ = p.string();
  entries_ = std::move(got);
  error.clear();
  selected_ = -1;
  refilter(came_from);
  new_listing_ = true;
  scroll_to_selected_ = selected_ >= 0;
  show_dir_in_path();
  return true;
}

void FileDialog::refilter(const std::string& keep_selected) {
  rows_.clear();
  selected_ = -1;
  for (const Entry& e : entries_) {
    if (!show_hidden && !e.name.empty() && e.name[0] == '.') continue;
    if (!e.folder && !show_all && !exts_.empty() && !has_ext(e.name, exts_)) continue;
    if (!keep_selected.empty() && e.name == keep_selected)
      selected_ = static_cast<int>(rows_.size());
    rows_.push_back({e.name, e.folder});
  }
  show_all_drawn_ = show_all;
  show_hidden_drawn_ = show_hidden;
}

void FileDialog::show_dir_in_path() {
  copy(path_buf_, sizeof path_buf_, dir_.empty() || dir_.back() == '/' ? dir_ : dir_ + "/");
}

void FileDialog::place(std::string label) {
  placed_.push_back({std::move(label), {ImGui::GetItemRectMin(), ImGui::GetItemRectMax()}});
}

void FileDialog::select(int row) {
  if (row < 0 || row >= static_cast<int>(rows_.size())) return;
  selected_ = row;
  scroll_to_selected_ = true;
  if (mode_ == Mode::Save && !rows_[row].folder) copy(name_buf_, sizeof name_buf_, rows_[row].name);
}

void FileDialog::activate(int row) {
  if (row < 0 || row >= static_cast<int>(rows_.size())) return;
  const Row r = rows_[row];  // a copy: navigate() rebuilds rows_
  const fs::path p = fs::path(dir_) / r.name;
  if (r.folder) {
    navigate(p.string());
  } else if (mode_ == Mode::Open) {
    finish(normal(p).string());
  } else {
    copy(name_buf_, sizeof name_buf_, r.name);
    confirm_target(p.string(), false);
  }
}

void FileDialog::submit_path() {
  const std::string typed = path_buf_;
  if (typed.empty()) return show_dir_in_path();
  const bool want_folder = typed.back() == '/';
  const fs::path p = normal(fs::path(dir_) / typed);  // relative to the listed folder
  std::error_code ec;
  const fs::file_status st = fs::status(p, ec);
  if (fs::is_directory(st)) {
    navigate(p.string());  // on failure the typed text stays, to be corrected
    return;
  }
  if (fs::exists(st) && !want_folder) {
    if (mode_ == Mode::Open) return finish(p.string());
    copy(name_buf_, sizeof name_buf_, p.filename().string());
    return confirm_target(p.string(), false);
  }
  if (st.type() == fs::file_type::not_found && !want_folder && mode_ == Mode::Save) {
    copy(name_buf_, sizeof name_buf_, p.filename().string());
    return confirm_target(p.string(), true);
  }
  if (!ec) ec = std::make_error_code(std::errc::not_a_directory);
  error = (want_folder ? "cannot read " : "cannot open ") + p.string() + ": " + describe(ec);
}

void FileDialog::submit_save() {
  const std::string name = name_buf_;
  if (name.empty()) {
    error = "type a file name";
    return;
  }
  const fs::path p = fs::path(dir_) / name;  // an absolute name replaces dir_
  std::error_code ec;
  if (name.back() == '/' || fs::is_directory(p, ec)) {
    if (navigate(p.string())) name_buf_[0] = '\0';
    return;
  }
  confirm_target(p.string(), true);
}

void FileDialog::confirm_target(const std::string& path, bool add_ext) {
  fs::path p = normal(path);
  if (add_ext && !exts_.empty() && p.extension().empty()) p += exts_[0];
  std::error_code ec;
  const fs::path parent = p.parent_path();
  if (!fs::is_directory(parent, ec)) {
    error = "cannot save in " + parent.string() + ": no such folder";
    return;
  }
  const fs::file_status st = fs::status(p, ec);
  if (fs::is_directory(st)) {
    navigate(p.string());
  } else if (fs::exists(st)) {
    replace_ = p.string();
    want_replace_popup_ = true;
  } else if (st.type() == fs::file_type::not_found) {
    finish(p.string());
  } else {
    error = "cannot save " + p.string() + ": " + describe(ec);
  }
}

void FileDialog::finish(std::string path) {
  chosen_ = std::move(path);
  done_ = true;
}

void FileDialog::draw_list() {
  const ImGuiStyle& style = ImGui::GetStyle();
  row_height_ = ImGui::GetTextLineHeight();
  row_step_ = ImGui::GetTextLineHeightWithSpacing();
  const int n = static_cast<int>(rows_.size());
  if (new_listing_) ImGui::SetScrollY(0), new_listing_ = false;
  if (scroll_to_selected_ && selected_ >= 0) {  // scroll just enough to show it whole
    const float top = selected_ * row_step_, y = ImGui::GetScrollY();
    const float lowest = top + row_step_ + 2 * style.WindowPadding.y - ImGui::GetWindowHeight();
    if (y > top) ImGui::SetScrollY(top);
    if (y < lowest) ImGui::SetScrollY(lowest);
  }
  scroll_to_selected_ = false;
  const ImVec2 origin = ImGui::GetCursorScreenPos();
  rows_top_ = origin.y;
  rows_x0_ = origin.x;
  rows_x1_ = ImGui::GetWindowPos().x + ImGui::GetWindowContentRegionMax().x;
  int clicked = -1, doubled = -1;
  ImDrawList* dl = ImGui::GetWindowDrawList();
  const ImU32 text = ImGui::GetColorU32(ImGuiCol_Text);
  ImGuiListClipper clipper;
  clipper.Begin(n, row_step_);
  while (clipper.Step()) {
    for (int i = clipper.DisplayStart; i < clipper.DisplayEnd; ++i) {
      const Row& r = rows_[i];
      ImGui::PushID(i);  // names may hold "##": never use them as labels
      const ImVec2 pos = ImGui::GetCursorScreenPos();
      if (ImGui::Selectable("##row", i == selected_, ImGuiSelectableFlags_AllowDoubleClick,
                            ImVec2(0, row_height_))) {
        clicked = i;
        if (ImGui::IsMouseDoubleClicked(ImGuiMouseButton_Left)) doubled = i;
      }
      const std::string label = r.folder ? r.name + "/" : r.name;
      dl->AddText(pos, text, label.c_str(), label.c_str() + label.size());
      ImGui::PopID();
    }
  }
  if (n == 0) ImGui::TextDisabled(entries_.empty() ? "(empty folder)" : "(no matching files)");
  if (clicked >= 0) select(clicked);
  if (doubled >= 0) activate(doubled);
}

void FileDialog::draw_replace_question() {
  const char* id = "Replace file?";
  if (want_replace_popup_) {
    ImGui::OpenPopup(id);
    want_replace_popup_ = false;
    replace_shown_ = false;
  }
  const ImVec2 display = ImGui::GetIO().DisplaySize;
  ImGui::SetNextWindowPos(ImVec2(display.x / 2, display.y / 2), ImGuiCond_Appearing,
                          ImVec2(0.5f, 0.5f));
  if (!ImGui::BeginPopupModal(
          id, nullptr, ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoSavedSettings)) {
    replace_.clear();  // closed from outside
    replace_shown_ = false;
    return;
  }
  const bool keys = replace_shown_;  // not the Enter that asked the question
  replace_shown_ = true;
  const fs::path p(replace_);
  const std::string question = p.filename().string() + " exists. Replace it?";
  ImGui::TextUnformatted(question.c_str());
  ImGui::TextDisabled("in %s", p.parent_path().string().c_str());
  bool yes = ImGui::Button("Replace");
  place("Replace");
  ImGui::SameLine();
  bool no = ImGui::Button("Cancel");
  place("Cancel");
  if (keys && (pressed(ImGuiKey_Enter) || pressed(ImGuiKey_KeyPadEnter))) yes = true;
  if (pressed(ImGuiKey_Escape)) no = true;
  if (yes) finish(replace_);
  if (yes || no) {
    replace_.clear();
    replace_shown_ = false;
    ImGui::CloseCurrentPopup();
  }
  ImGui::EndPopup();
}

bool FileDialog::draw() {
  done_ = false;
  if (!open_) {
    if (closing_ && ImGui::BeginPopupModal(title_.c_str()))
      ImGui::CloseCurrentPopup(), ImGui::EndPopup();
    closing_ = false;
    return false;
  }
  placed_.clear();
  if (want_popup_) ImGui::OpenPopup(title_.c_str()), want_popup_ = false;
  const ImVec2 display = ImGui::GetIO().DisplaySize;
  const float margin = 16;
  const ImVec2 size(std::max(std::min(720.0f, display.x - 2 * margin), 240.0f),
                    std::max(std::min(480.0f, display.y - 2 * margin), 200.0f));
  ImGui::SetNextWindowSize(size, ImGuiCond_Appearing);
  ImGui::SetNextWindowPos(ImVec2(display.x / 2, display.y / 2), ImGuiCond_Appearing,
                          ImVec2(0.5f, 0.5f));
  bool keep = true;
  if (!ImGui::BeginPopupModal(title_.c_str(), &keep,
                              ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_NoScrollbar |
                                  ImGuiWindowFlags_NoScrollWithMouse)) {
    open_ = false;  // closed from outside: the title bar's close button, or another popup
    replace_.clear();
    return false;
  }
  const bool typing = typing_;  // a text field had the keyboard last frame
  typing_ = false;
  const bool asking = !replace_.empty();
  if (show_all != show_all_drawn_ || show_hidden != show_hidden_drawn_)
    refilter(selected_ >= 0 ? rows_[selected_].name : "");
  const ImGuiStyle& style = ImGui::GetStyle();

  // Up, and the path field.
  const fs::path here(dir_);
  const bool at_root = here.parent_path() == here || dir_.empty();
  ImGui::BeginDisabled(at_root);
  bool go_up = ImGui::Button("Up");
  ImGui::EndDisabled();
  place("Up");
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("Parent folder (Backspace)");
  ImGui::SameLine();
  ImGui::SetNextItemWidth(-FLT_MIN);
  if (ImGui::InputText("##path", path_buf_, sizeof path_buf_, ImGuiInputTextFlags_EnterReturnsTrue))
    submit_path();
  typing_ |= ImGui::IsItemActive();
  place("path");

  // The list, as tall as the window leaves after the rows below it.
  const int below = 3 + (mode_ == Mode::Save ? 1 : 0);  // filters, [name], error, buttons
  const float list_h =
      std::max(ImGui::GetContentRegionAvail().y - below * ImGui::GetFrameHeightWithSpacing(),
               3 * ImGui::GetTextLineHeightWithSpacing() + 2 * style.WindowPadding.y);
  ImGui::BeginChild("##list", ImVec2(0, list_h), true);
  draw_list();
  ImGui::EndChild();
  place("list");

  // Filters.
  if (!exts_.empty()) {
    if (ImGui::Checkbox("all files", &show_all))
      refilter(selected_ >= 0 ? rows_[selected_].name : "");
    place("all files");
    if (!show_all) {
      std::string shown;
      for (const std::string& e : exts_) shown += (shown.empty() ? "*" : ", *") + e;
      ImGui::SameLine();
      ImGui::TextDisabled("(%s)", shown.c_str());
    }
    ImGui::SameLine();
  }
  if (ImGui::Checkbox("hidden files", &show_hidden))
    refilter(selected_ >= 0 ? rows_[selected_].name : "");
  place("hidden files");

  // The name field.
  if (mode_ == Mode::Save) {
    ImGui::AlignTextToFramePadding();
    ImGui::TextUnformatted("Name");
    ImGui::SameLine();
    ImGui::SetNextItemWidth(-FLT_MIN);
    if (focus_name_) ImGui::SetKeyboardFocusHere(), focus_name_ = false;
    if (ImGui::InputText("##name", name_buf_, sizeof name_buf_,
                         ImGuiInputTextFlags_EnterReturnsTrue | ImGuiInputTextFlags_AutoSelectAll))
      submit_save();
    typing_ |= ImGui::IsItemActive();
    place("name");
  }

  // The last problem, on a line of its own so nothing moves when it appears.
  ImGui::AlignTextToFramePadding();
  if (error.empty())
    ImGui::TextUnformatted("");
  else
    ImGui::TextColored(ImVec4(1.0f, 0.45f, 0.4f, 1.0f), "%s", error.c_str());

  // Buttons, right-aligned.
  std::vector<const char*> labels;
  if (allow_folders_) labels.push_back("Open folder");
  labels.push_back(mode_ == Mode::Open ? "Open" : "Save");
  labels.push_back("Cancel");
  float width = 0;
  for (const char* l : labels) width += ImGui::CalcTextSize(l).x + 2 * style.FramePadding.x;
  width += style.ItemSpacing.x * (labels.size() - 1);
  ImGui::SetCursorPosX(
      std::max(ImGui::GetCursorPosX(), ImGui::GetWindowContentRegionMax().x - width));
  bool cancel = false, open_folder = false, confirm = false;
  for (const char* l : labels) {
    if (l != labels.front()) ImGui::SameLine();
    const std::string_view s(l);
    const bool disabled = (s == "Open" && selected_ < 0) || (s == "Save" && name_buf_[0] == '\0');
    ImGui::BeginDisabled(disabled);
    const bool hit = ImGui::Button(l);
    ImGui::EndDisabled();
    place(l);
    if (s == "Open folder" && ImGui::IsItemHovered())
      ImGui::SetTooltip("Choose the selected folder, or this one if none is selected");
    if (hit && s == "Cancel") cancel = true;
    if (hit && s == "Open folder") open_folder = true;
    if (hit && (s == "Open" || s == "Save")) confirm = true;
  }

  // Keys: the list's own unless a text field has them or the overwrite question is up.
  if (!asking && !typing) {
    const int n = static_cast<int>(rows_.size());
    if (pressed(ImGuiKey_Enter) || pressed(ImGuiKey_KeyPadEnter)) {
      if (mode_ == Mode::Open || (selected_ >= 0 && rows_[selected_].folder))
        activate(selected_);
      else
        submit_save();
    } else if (pressed(ImGuiKey_Backspace)) {
      go_up = !at_root;
    } else if (n > 0 && pressed(ImGuiKey_DownArrow, true)) {
      select(std::min(selected_ + 1, n - 1));
    } else if (n > 0 && pressed(ImGuiKey_UpArrow, true)) {
      select(selected_ < 0 ? n - 1 : std::max(selected_ - 1, 0));
    } else if (n > 0 && pressed(ImGuiKey_Home)) {
      select(0);
    } else if (n > 0 && pressed(ImGuiKey_End)) {
      select(n - 1);
    }
  }
  if (!asking && pressed(ImGuiKey_Escape)) cancel = true;

  if (go_up && !at_root) navigate(here.parent_path().string());
  if (confirm) {
    if (mode_ == Mode::Open)
      activate(selected_);
    else
      submit_save();
  }
  if (open_folder) {
    const bool folder = selected_ >= 0 && rows_[selected_].folder;
    finish(folder ? normal(here / rows_[selected_].name).string() : dir_);
  }

  if (!done_ && !cancel && (asking || want_replace_popup_)) draw_replace_question();

  if (done_ || cancel) {
    ImGui::CloseCurrentPopup();  // and the overwrite question with it
    open_ = false;
    replace_.clear();
  }
  ImGui::EndPopup();
  return done_;
}

}  // namespace hdcg::viz
