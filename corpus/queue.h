// queue.h — the annotation queue document: raw sentences waiting to be
// annotated, each with its world, its state and its uncertainty score
// (issue 29; docs/annotation-queue.md).
//
// [SECTION] The document
// [SECTION] Reading and writing
// [SECTION] Orders and progress
//
// Contract
// - Entries keep their order of arrival (id 1, 2, ... = the line order of the text they came from); states
//   move new → suggested (opened with the model's suggestions) → annotated (its example saved) or
//   reviewed (saved with every phrase reviewed), or skipped (with a reason); a skipped entry can be
//   restored to new.
// - queue_from_text() reads one sentence a line, or `world<TAB>sentence`; blank lines and lines starting
//   with # are skipped; a sentence already queued on the same world (the same words) is dropped with a
//   warning naming both lines. Refused, as InputError naming the file and the line: bytes that are not
//   UTF-8, control characters, a sentence of no words or over kMaxQueueWords words, more than one tab, a
//   line without a world when no default world is given, a world file that does not exist, more than
//   kMaxQueueEntries sentences, and a text with no sentence at all. Nothing is half-read: a refusal
//   returns nothing.
// - World and example paths are absolute (lexically normal) in memory and relative to the queue file's
//   folder on disk, so a queue moves with its files.
// - read_queue() refuses, naming the line, a document that is not a queue of this version, an entry
//   without a sentence or a world, duplicate ids, an unknown state, an annotated entry without its
//   example, a score outside [0, 1]. write_queue() gives deterministic JSON; callers write it with
//   write_file_atomic (formats.h), so a crash leaves the old file or the new one, never half of one.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/uncertainty.h"

namespace hdcg {

// [SECTION] The document
constexpr int kQueueVersion = 1;
constexpr size_t kMaxQueueWords = 60;        // as the workbench parses (Session::parse_instruction)
constexpr size_t kMaxQueueEntries = 100000;  // sentences in one queue

enum class QueueState { New, Suggested, Annotated, Reviewed, Skipped };
const char* to_string(QueueState s);                            // "new", "suggested", ...
std::optional<QueueState> parse_queue_state(const std::string& s);
inline bool is_pending(QueueState s) { return s == QueueState::New || s == QueueState::Suggested; }
inline bool is_done(QueueState s) { return s == QueueState::Annotated || s == QueueState::Reviewed; }

struct QueueEntry {
  int id = 0;                   // 1-based order of arrival
  int line = 0;                 // its line in the text it came from
  std::string world;            // the world file (absolute in memory)
  std::string sentence;
  QueueState state = QueueState::New;
  std::string example;          // the saved example file, once annotated (absolute in memory)
  std::string skip_reason;
  std::optional<Uncertainty> score;  // with the model named by Queue::scored_with; nullopt: not scored
};

// The words of a sentence as the queue compares sentences (lower case, punctuation dropped): "go to the office "
std::string sentence_key(const std::string& sentence);

struct Queue {
  std::string source;           // the text file it was made from (as given)
  uint64_t seed = 1;            // of the random order
  std::string scored_with;      // the model the scores are from ("" when none are)
  std::vector<QueueEntry> entries;
  QueueEntry* find(int id);
  const QueueEntry* find(int id) const;
};

// [SECTION] Reading and writing
// `file` names the text in messages; relative worlds are taken from `base_dir` (the text file's folder);
// `default_world` (absolute or relative to the working folder; "" for none) serves lines without a tab.
Queue queue_from_text(const std::string& file, const std::string& text, const std::string& base_dir,
                      const std::string& default_world, std::vector<std::string>* warnings);
Queue read_queue(const std::string& file, const std::string& text);        // throws InputError
std::string write_queue(const Queue& q, const std::string& file);          // paths made relative to file's folder

// [SECTION] Orders and progress
enum class QueueOrder { Score, Arrival, Random };
const char* to_string(QueueOrder o);
// Every entry's index in that order: by score (highest first; unscored after scored; ties in the random
// order: equal doubt says nothing, and arrival order would favour whoever wrote the first lines), by
// arrival, or a random permutation fixed by Queue::seed (the same every time it is asked).
std::vector<int> queue_order(const Queue& q, QueueOrder o);
// The first pending entry (new or suggested) in that order, other than `skip_id`; -1 when none is left.
int next_pending(const Queue& q, QueueOrder o, int skip_id = 0);

struct QueueProgress {
  int total = 0, fresh = 0, suggested = 0, annotated = 0, reviewed = 0, skipped = 0, scored = 0;
  int done() const { return annotated + reviewed; }
};
QueueProgress queue_progress(const Queue& q);
// "37 of 500 annotated (30 reviewed), 4 skipped"
std::string progress_text(const QueueProgress& p);

}  // namespace hdcg
