// corpus_browser.h — the corpus's examples: filter, sort, pick one; loads in
// the background with a progress bar.
#pragma once

#include <imgui.h>

#include <atomic>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "corpus/formats.h"

namespace hdcg::viz {

// Reads a corpus folder on a worker thread; the UI polls it each frame.
class CorpusLoader {
 public:
  ~CorpusLoader();
  void start(const std::string& dir);  // cancels a running load first
  void wait();                         // blocks until done (screenshots, tests)
  bool done() const { return done_.load(); }
  float progress() const;              // 0..1
  std::string dir() const;
  // The examples with their validation problems; published when loading ends.
  struct Entry {
    Example example;
    std::vector<Problem> problems;
    bool annotated = false;
  };
  std::shared_ptr<const std::vector<Entry>> entries() const;
  std::vector<LoadIssue> issues() const;
  size_t count() const;

 private:
  std::thread worker_;
  std::atomic<bool> done_{true}, cancel_{false};
  std::atomic<size_t> read_{0}, total_{0};
  mutable std::mutex m_;
  std::shared_ptr<const std::vector<Entry>> entries_ = std::make_shared<std::vector<Entry>>();
  std::vector<LoadIssue> issues_;
  std::string dir_;
};

struct CorpusBrowser {
  char filter[128] = "";
  int selected = -1;      // index into the loader's entries
  int sort_column = 0;
  bool sort_ascending = true;
  // Draws the table; returns true when the user picked another example.
  bool draw(const CorpusLoader& loader, ImVec2 size);
};

}  // namespace hdcg::viz
