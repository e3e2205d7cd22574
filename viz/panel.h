// panel.h — what every workbench panel is, and the one table that lists them.
//
// Contract
// - A panel is a small type holding only its own UI state (scroll, filter,
//   tool, drags); everything it shows or changes lives in the Session, and
//   documents change only through commands.
// - draw() fills the current ImGui window's remaining content region.
// - Actions that would replace the open document (open an example, ...) go
//   through PanelHost::guard(), which runs them at once or after the
//   unsaved-changes prompt.
// - keys() answers the keys a panel takes wherever the focus is (the
//   annotation keys act on the selected phrase whichever panel selected it):
//   the shell calls it for every panel once a frame, after drawing, shown or
//   not, unless a text field is active or a popup is open. A panel's other
//   keys are read in draw(), while it has the focus.
// - panel_table() drives the View menu, the layout, `--screenshot PANEL`,
//   the settings and the usage text: a new panel is one new file and one row.
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "annotator/session.h"

namespace hdcg::viz {

struct PanelHost {
  virtual ~PanelHost() = default;
  virtual void guard(std::function<void()> action) = 0;  // runs now, or after the unsaved-changes prompt
  virtual std::string focused_panel() const { return ""; }  // the id of the panel that has the keyboard focus ("" none)
  virtual void open_guide(const std::string& /*section*/) {}  // shows the annotation guide at a section (the shell; headless: nothing)
};

// Runs actions at once (tests, screenshots).
struct ImmediateHost : PanelHost {
  void guard(std::function<void()> action) override { action(); }
};

struct Panel {
  virtual ~Panel() = default;
  virtual void draw(Session& s, PanelHost& host) = 0;
  virtual void keys(Session&, PanelHost&) {}  // keys taken wherever the focus is (see the contract)
  virtual bool animating() const { return false; }  // true while it moves by itself (playback): the window keeps drawing
};

enum class Area { Left, Centre, Bottom, Right };  // the shell's layout: panels sharing an area are tabs

struct PanelSpec {
  const char* id;       // "map": settings key, --screenshot name
  const char* title;    // "World map": View menu, tab label
  Area area;
  bool visible;         // by default
  const char* help;     // one line for the View menu's tooltip and the usage text
  std::unique_ptr<Panel> (*make)();
};

const std::vector<PanelSpec>& panel_table();
const PanelSpec* find_panel(const std::string& id);  // null when unknown
std::string panel_ids();                             // "corpus, map, tree, inspector"

}  // namespace hdcg::viz
