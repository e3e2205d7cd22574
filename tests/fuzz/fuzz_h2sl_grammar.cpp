// H2SL grammar.xml files. The project has no reader of H2SL grammars: a file
// is classified (FileKind::Grammar) and skipped by hdcg check and the corpus
// loader. The target runs what they run on such a file: classify, then the
// example or world reader when the text is classified as one.
#include "core/example.h"
#include "corpus/native_json_detail.h"
#include "corpus/queue.h"
#include "tests/fuzz/fuzz_common.h"

namespace hdcg::fuzz {

int fuzz_h2sl_grammar(const uint8_t* data, size_t size) {
  auto text = input_text(data, size);
  if (!text) return 0;
  const std::string path = input_path("grammar.xml");
  accepted([&] {
    switch (classify(path, *text)) {
      case FileKind::Grammar:  // skipped: not corpus data
      case FileKind::Schema:
      case FileKind::Unknown:
        return;
      case FileKind::World:
        if (text->find("\"hdcg-world\"") != std::string::npos)
          world_from_json_text(path, *text);
        else
          detail::world_from_h2sl_xml(path, *text);
        return;
      case FileKind::Example:
        detect_format(path, *text).read(path, *text, SchemaLibrary::builtin());
        return;
      case FileKind::Queue:  // hdcg validate reads it whole
        read_queue(path, *text);
        return;
    }
  });
  return 0;
}

}  // namespace hdcg::fuzz
