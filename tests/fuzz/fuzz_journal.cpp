// The crash journal as the workbench's start-up reads it (app/workbench.cpp): Autosave::read, then
// journal_time() of what it gives back (the restore prompt's "journalled ..."), then the example's
// validation the restored document runs. A journal that crashes here crashes every start.
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "annotator/autosave.h"
#include "core/example.h"
#include "tests/fuzz/fuzz_common.h"

namespace hdcg::fuzz {

int fuzz_journal(const uint8_t* data, size_t size) {
  auto text = input_text(data, size);
  if (!text) return 0;
  static const std::string path =
      (std::filesystem::temp_directory_path() / ("hdcg_fuzz_journal_" + std::to_string(::getpid()) + ".json")).string();
  {  // a plain write (the atomic writer's fsync made this target 20x slower)
    std::ofstream f(path, std::ios::binary | std::ios::trunc);
    f << *text;
  }
  std::string error;
  std::optional<Journal> j = Autosave::read(path, &error);
  if (j) {
    std::string when = journal_time(j->written_at);
    if (when.empty()) fail_roundtrip("fuzz_journal", "journal_time gave nothing", std::to_string(j->written_at), "");
    if (const Schema* s = SchemaLibrary::builtin().find(j->example.schema)) validate_example(j->example, *s);
  } else if (error.empty()) {
    fail_roundtrip("fuzz_journal", "an existing journal was neither read nor refused", *text, "");
  }
  std::error_code ec;  // leave nothing behind in the temporary folder
  std::filesystem::remove(path, ec);
  return 0;
}

}  // namespace hdcg::fuzz
