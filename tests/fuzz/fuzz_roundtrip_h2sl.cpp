// H2SL XML examples: read, write in the dialect read, read; the two examples are equal.
// A write refused with InputError (something the dialect cannot express) is a rejection, except the
// writer's own last guard ("would not read back"), which is a finding.
// Fixed finding: an empty phrase (no words) moved after its siblings when the file had distinct order
// attributes (tests/data/fuzz/fuzz_roundtrip_h2sl/).
#include "tests/fuzz/fuzz_common.h"

namespace hdcg::fuzz {

int fuzz_roundtrip_h2sl(const uint8_t* data, size_t size) {
  auto text = input_text(data, size);
  if (!text) return 0;
  const SchemaLibrary& lib = SchemaLibrary::builtin();
  const std::string path = input_path("example_0001.xml");
  Example a;
  if (!accepted([&] { a = find_format("h2sl")->read(path, *text, lib); })) return 0;
  const Format& out = *find_format(a.source_format == "h2sl-master" ? "h2sl-master" : "h2sl");
  std::string once;
  if (!accepted([&] {
        try {
          once = out.write(a, lib);
        } catch (const InputError& e) {
          if (e.message.find("would not read back") != std::string::npos)
            fail_roundtrip("fuzz_roundtrip_h2sl", "the writer's read-back guard refused its own output: " + e.message, *text, "");
          throw;
        }
      }))
    return 0;
  Example b;
  if (!accepted([&] { b = find_format("h2sl")->read(path, once, lib); }))
    fail_roundtrip("fuzz_roundtrip_h2sl", "the written example is refused", *text, once);
  if (!(a == b)) {
    std::string twice;
    accepted([&] { twice = out.write(b, lib); });
    fail_roundtrip(
        "fuzz_roundtrip_h2sl",
        "the example read back differs (" + to_ptb(a.tree) + " vs " + to_ptb(b.tree) + ")", once,
        twice);
  }
  return 0;
}

}  // namespace hdcg::fuzz
