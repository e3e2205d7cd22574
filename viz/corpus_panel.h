// corpus_panel.h — the corpus's examples: filter (Ctrl+F), sort, open one.
// The corpus loads in the background (Session); a progress bar shows it.
//
// Contract
// - The highlighted row is the example the session shows, never merely the
//   last row clicked: a click asks the host to open it (after the
//   unsaved-changes prompt), and a cancelled prompt changes nothing.
// - Hovering a row shows the whole instruction, its file and its problems.
#pragma once

#include <imgui.h>

#include <vector>

#include "viz/panel.h"

namespace hdcg::viz {

struct CorpusPanel : Panel {
  char filter[128] = "";
  int sort_column = 0;
  bool sort_ascending = true;
  bool show_issues = false;          // the list of files that did not load
  ImVec2 filter_min{0, 0}, filter_max{0, 0};  // where the filter was drawn (tests)
  ImVec2 issues_min{0, 0}, issues_max{0, 0};  // the "N files not loaded" button
  std::vector<int> rows;             // entry indices shown, in display order (after filter and sort)
  long seen_dir_generation = -1;     // a new corpus folder clears the filter and closes the issue list
  std::string seen_dir;

  void draw(Session& s, PanelHost& host) override;
};

}  // namespace hdcg::viz
