// guide_panel.h — the annotation guide (docs/annotation-guide.md) read inside
// the workbench: Help > Annotation guide, and the "guide" link of each
// checker message in the Annotation panel.
//
// Contract
// - The guide is read once, from guide_path(); a missing or unreadable file is
//   said in the panel with its path, never an empty window.
// - parse_guide() keeps the Markdown's headings as sections (levels 2 and 3),
//   its paragraphs and list items as blocks, inline marks removed, pictures
//   as "picture: caption (path)" (the window does not load images).
// - guide_section_for() names the section of "The checker's messages" that
//   explains a problem's message ("" when none does); every message kind of
//   validate_example() has one.
// - go_to() opens a section and scrolls to it at the next draw.
#pragma once

#include <string>
#include <vector>

#include "viz/panel.h"

namespace hdcg::viz {

struct GuideSection {
  std::string title;                // heading text, marks removed
  int level = 2;                    // 2: "##", 3: "###"; the text before the first heading is level 1
  std::vector<std::string> blocks;  // paragraphs, list items ("• ..."), pictures
};

std::vector<GuideSection> parse_guide(const std::string& markdown);
std::string guide_path();                                       // docs_dir()/annotation-guide.md
std::string guide_section_for(const std::string& problem_message);  // "Stale rules", ... or ""

struct GuidePanel : Panel {
  void draw(Session& s, PanelHost& host) override;
  void go_to(const std::string& section) { target_ = section; }
  const std::vector<GuideSection>& sections() const { return sections_; }  // after the first draw
  const std::string& error() const { return error_; }                       // why the guide could not be read
  const std::string& scrolled_to() const { return scrolled_to_; }           // the last section go_to() reached
  float scroll_y() const { return scroll_y_; }                              // the text's scroll position (tests)

 private:
  bool loaded_ = false;
  std::vector<GuideSection> sections_;
  std::string error_, target_, scrolled_to_;
  float scroll_y_ = 0;
};

}  // namespace hdcg::viz
