// guide_panel.cpp — the annotation guide inside the workbench (see guide_panel.h).
#include "viz/guide_panel.h"

#include <imgui.h>

#include <cctype>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "corpus/formats.h"

namespace hdcg::viz {

namespace {

constexpr std::uintmax_t kMaxGuideBytes = 1 << 20;  // the guide is a few pages; anything bigger is not it

// Inline Markdown removed: **bold**, *emphasis*, `code`, [text](link).
std::string plain(const std::string& s) {
  std::string out;
  for (size_t i = 0; i < s.size(); ++i) {
    char c = s[i];
    if (c == '*' || c == '`') continue;
    if (c == '[') {
      size_t close = s.find("](", i);
      size_t end = close == std::string::npos ? close : s.find(')', close);
      if (end != std::string::npos) {
        out += s.substr(i + 1, close - i - 1);
        i = end;
        continue;
      }
    }
    out += c;
  }
  return out;
}

}  // namespace

std::vector<GuideSection> parse_guide(const std::string& markdown) {
  std::vector<GuideSection> out(1);
  out[0].level = 1;
  std::string para;
  auto flush = [&] {
    if (!para.empty()) out.back().blocks.push_back(plain(para));
    para.clear();
  };
  std::istringstream in(markdown);
  std::string line;
  while (std::getline(in, line)) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.rfind("#", 0) == 0) {
      flush();
      size_t n = line.find_first_not_of('#');
      if (n == std::string::npos) continue;
      GuideSection sec;
      sec.level = static_cast<int>(n);
      sec.title = plain(line.substr(line.find_first_not_of(' ', n) == std::string::npos ? n : line.find_first_not_of(' ', n)));
      if (sec.level == 1) {  // the document's title: it names the window, not a section
        out[0].title = sec.title;
        continue;
      }
      out.push_back(std::move(sec));
    } else if (line.empty()) {
      flush();
    } else if (line.rfind("![", 0) == 0) {
      flush();
      size_t close = line.find("](");
      size_t end = close == std::string::npos ? close : line.find(')', close);
      if (end != std::string::npos)
        out.back().blocks.push_back("picture: " + line.substr(2, close - 2) + " (docs/" + line.substr(close + 2, end - close - 2) + ")");
    } else if (line.rfind("- ", 0) == 0 || line.rfind("1. ", 0) == 0 || (line.size() > 3 && std::isdigit(static_cast<unsigned char>(line[0])) && line[1] == '.')) {
      flush();
      para = line.rfind("- ", 0) == 0 ? "• " + line.substr(2) : line;
    } else if (line.rfind("|", 0) == 0) {
      flush();
      if (line.find("---") == std::string::npos) out.back().blocks.push_back(plain(line));
    } else {
      size_t b = line.find_first_not_of(' ');
      para += (para.empty() ? "" : " ") + line.substr(b);
    }
  }
  flush();
  return out;
}

std::string guide_path() {
  const std::string d = docs_dir();
  return d.empty() ? (std::filesystem::path(assets_dir()) / ".." / "docs" / "annotation-guide.md").lexically_normal().string()
                   : d + "/annotation-guide.md";
}

std::string guide_section_for(const std::string& m) {
  auto has = [&](const char* s) { return m.find(s) != std::string::npos; };
  if (has("stale rules")) return "Stale rules";
  if (has("rules set by hand do not admit")) return "Rules set by hand that do not admit a grounding";
  if (has("is not a value of")) return "A rule value not in the schema";
  if (has("nothing is annotated")) return "Nothing is annotated";
  if (has("the root grounds to nothing")) return "The root grounds to nothing";
  if (has("word order broken")) return "Word order broken";
  if (has("is not in the world")) return "A grounding naming an entity not in the world";
  return "";
}

void GuidePanel::draw(Session&, PanelHost&) {
  if (!loaded_) {
    loaded_ = true;
    std::string path = guide_path();
    std::error_code ec;
    auto size = std::filesystem::file_size(path, ec);
    std::ifstream f(path, std::ios::binary);
    if (ec || !f) error_ = path + ": the annotation guide cannot be read (" + (ec ? ec.message() : "not found") + ")";
    else if (size > kMaxGuideBytes) error_ = path + ": larger than 1 MiB, not an annotation guide";
    else {
      std::ostringstream ss;
      ss << f.rdbuf();
      sections_ = parse_guide(ss.str());
    }
  }
  if (!error_.empty()) {
    ImGui::PushTextWrapPos(0);
    ImGui::TextColored(ImVec4(1, 0.45f, 0.4f, 1), "%s", error_.c_str());
    ImGui::PopTextWrapPos();
    return;
  }
  ImGui::BeginChild("guide_text");
  ImGui::PushTextWrapPos(0);
  auto blocks = [](const GuideSection& sec) {
    for (const auto& b : sec.blocks) {
      if (b.rfind("picture: ", 0) == 0) ImGui::TextDisabled("%s", b.c_str());
      else ImGui::TextUnformatted(b.c_str());
      ImGui::Spacing();
    }
  };
  bool open2 = true;
  for (size_t i = 0; i < sections_.size(); ++i) {
    const GuideSection& sec = sections_[i];
    ImGui::PushID(static_cast<int>(i));
    if (sec.level == 1) {
      blocks(sec);
    } else if (sec.level == 2) {
      bool wanted = !target_.empty() && sec.title == target_;
      for (size_t j = i + 1; j < sections_.size() && sections_[j].level > 2 && !wanted; ++j) wanted = sections_[j].title == target_;
      if (wanted) ImGui::SetNextItemOpen(true);
      open2 = ImGui::CollapsingHeader(sec.title.c_str());
      if (sec.title == target_) ImGui::SetScrollHereY(0), scrolled_to_ = target_, target_.clear();
      if (open2) blocks(sec);
    } else if (open2) {
      if (sec.title == target_) ImGui::SetNextItemOpen(true);
      bool open3 = ImGui::TreeNodeEx(sec.title.c_str(), ImGuiTreeNodeFlags_NoTreePushOnOpen);
      if (sec.title == target_) ImGui::SetScrollHereY(0), scrolled_to_ = target_, target_.clear();
      if (open3) ImGui::Indent(), blocks(sec), ImGui::Unindent();
    }
    ImGui::PopID();
  }
  ImGui::PopTextWrapPos();
  scroll_y_ = ImGui::GetScrollY();
  ImGui::EndChild();
}

}  // namespace hdcg::viz
