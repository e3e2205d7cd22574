// Annotation queues (corpus/queue.h): the bytes as a queue file (read, write, read: byte-stable, the
// orders and the next pending entry) and as the text file `hdcg queue new` reads (one sentence a line).
#include "corpus/queue.h"

#include <stdexcept>

#include "tests/fuzz/fuzz_common.h"

namespace hdcg::fuzz {

int fuzz_queue(const uint8_t* data, size_t size) {
  auto text = input_text(data, size);
  if (!text) return 0;
  const std::string file = input_path("fuzz.queue.json");
  accepted([&] {
    Queue q = read_queue(file, *text);
    const std::string once = write_queue(q, file);
    if (write_queue(read_queue(file, once), file) != once) throw std::logic_error("round-trip mismatch: the queue changed");
    for (QueueOrder o : {QueueOrder::Score, QueueOrder::Arrival, QueueOrder::Random})
      if (queue_order(q, o).size() != q.entries.size()) throw std::logic_error("round-trip mismatch: an order lost entries");
    next_pending(q, QueueOrder::Score);
    progress_text(queue_progress(q));
  });
  accepted([&] {
    std::vector<std::string> warnings;
    Queue q = queue_from_text(input_path("fuzz.txt"), *text, input_path(""), input_path("worlds/fig2.json"), &warnings);
    if (q.entries.empty()) throw std::logic_error("round-trip mismatch: a text read as a queue of no sentence");
    read_queue(file, write_queue(q, file));
  });
  return 0;
}

}  // namespace hdcg::fuzz
