// autosave.h — journals the open document to a side file, so that a crash
// loses at most the last couple of seconds of work.
//
// Contract
// - The journal is a side file (never the user's file): the example with its
//   world inline, plus where it came from (its paths, the corpus folder).
// - tick() once a frame: a change of the document is journalled once it is
//   `delay` seconds old (at most delay + one frame after every change), or
//   at once when `flush` (the window lost focus). The write is atomic.
// - A clean document (just saved or opened) needs no journal: tick()
//   removes it. discard() removes it too (a clean quit, "don't restore").
// - read() gives back what a previous run journalled; the shell offers to
//   restore it on the next start.
#pragma once

#include <optional>
#include <string>

#include "annotator/example_document.h"

namespace hdcg {

struct Journal {
  Example example;  // world inline; world_ref as the document had it
  std::string path, world_path, corpus_dir;
  std::string queue_path;  // the annotation queue the document is an entry of ("" none)
  int queue_entry = 0;     // that entry's id
  long written_at = 0;  // seconds since the epoch; 0: unknown (absent, or not a time of years 1970-9999)
};

// "2026-12-19 09:41:13" (local time), or "at an unknown time" when t is 0 or cannot be shown.
std::string journal_time(long t);

class Autosave {
 public:
  explicit Autosave(std::string journal_path, double delay = 1.0);
  static std::string default_path();  // $XDG_STATE_HOME/hdcg-workbench/journal.json (~/.local/state/...)

  // Returns "" or why the journal could not be written (the caller logs it once).
  std::string tick(const ExampleDocument& doc, const std::string& corpus_dir, double now, bool flush = false);
  bool pending() const { return pending_; }     // a change waits: the loop must wake up by due()
  double due() const { return changed_at_ + delay_; }
  void discard();                               // removes the journal
  // The annotation queue entry the open document is (journalled with it; "" / 0: none).
  void set_queue(std::string queue_path, int entry) { queue_path_ = std::move(queue_path), queue_entry_ = entry; }
  const std::string& path() const { return path_; }

  static std::optional<Journal> read(const std::string& journal_path, std::string* error);  // nullopt: none (or unreadable: *error)
  static std::string write(const std::string& journal_path, const ExampleDocument& doc, const std::string& corpus_dir,
                           const std::string& queue_path = "", int queue_entry = 0);

 private:
  std::string path_;
  double delay_;
  long seen_revision_ = -1;
  bool pending_ = false;
  double changed_at_ = 0;
  bool on_disk_ = false;
  std::string queue_path_;
  int queue_entry_ = 0;
};

}  // namespace hdcg
