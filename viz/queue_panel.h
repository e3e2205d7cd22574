// queue_panel.h — the open annotation queue (annotator/annotation_queue.h):
// progress, the ranking's progress, the sentences in the chosen order with
// their scores and states; next (Ctrl+Enter), skip with a reason, restore.
//
// Contract
// - Rows are the queue's entries in the queue's order (by uncertainty, arrival or at random); the
//   highlighted row is the entry whose document is open. A click asks the host (unsaved-changes
//   prompt) to open that entry: a pending one as a new example with the model's suggestions, a done
//   one as its saved example file.
// - Hovering a row shows the sentence, its world, the four signals of its score and the model's
//   answer, or why it was skipped.
// - Without a queue the panel says how to open or make one.
#pragma once

#include <imgui.h>

#include <vector>

#include "viz/panel.h"

namespace hdcg::viz {

struct QueuePanel : Panel {
  char reason[128] = "";
  int retrain_every = 0;
  std::vector<int> rows;             // entry indices shown, in display order
  ImVec2 next_min{0, 0}, next_max{0, 0};  // the Next button (tests)
  ImVec2 skip_min{0, 0}, skip_max{0, 0};  // the Skip button (tests)
  ImVec2 table_min{0, 0};                 // the first row's top left (tests)

  void draw(Session& s, PanelHost& host) override;
};

}  // namespace hdcg::viz
