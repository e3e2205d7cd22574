// fuzz_common.h — the fuzz targets' entry functions, shared by the libFuzzer
// mains (tests/fuzz/fuzz_main.cpp, HDCG_FUZZ=ON with clang) and the ordinary
// regression test (tests/fuzz/fuzz_regressions_test.cpp, any compiler).
//
// Contract
// - Each fuzz_X(data, size) feeds the bytes to one reader and returns 0.
//   The documented refusals (InputError and UnsupportedError, IoError,
//   json::ParseError, PtbError, std::invalid_argument) are the normal
//   "rejected" outcome and are caught; anything else escapes (a finding).
// - A round-trip mismatch calls abort() after printing both sides.
// - Inputs get what read_file() would let through: no empty input, no NUL.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/language.h"
#include "core/parser.h"
#include "corpus/formats.h"
#include "corpus/json.h"

namespace hdcg::fuzz {

using FuzzFn = int (*)(const uint8_t* data, size_t size);

int fuzz_h2sl_xml(const uint8_t* data, size_t size);  // H2SL examples, adcg and master dialects
int fuzz_h2sl_world(const uint8_t* data,
                    size_t size);  // H2SL <world> files (read_world_any's XML path)
int fuzz_h2sl_rules(
    const uint8_t* data,
    size_t size);  // rule_examples/rule_example_*.xml, compared as rules-compare does
int fuzz_h2sl_grammar(
    const uint8_t* data,
    size_t size);  // grammar.xml: classify, then what load_corpus does with the file
int fuzz_json(const uint8_t* data,
              size_t size);  // corpus/json.h: parse, write, parse again (byte-stable)
int fuzz_json_example(const uint8_t* data, size_t size);  // hdcg-example
int fuzz_json_world(const uint8_t* data, size_t size);    // hdcg-world
int fuzz_json_schema(const uint8_t* data, size_t size);   // hdcg-schema
int fuzz_json_model(const uint8_t* data, size_t size);    // hdcg-model
int fuzz_json_grammar(const uint8_t* data, size_t size);  // hdcg-grammar
int fuzz_ptb(const uint8_t* data, size_t size);           // Penn Treebank brackets
int fuzz_parse(const uint8_t* data, size_t size);         // raw sentences through the bundled PCFG
int fuzz_roundtrip_json(const uint8_t* data,
                        size_t size);  // hdcg-example: read, write, read, equal
int fuzz_roundtrip_h2sl(const uint8_t* data,
                        size_t size);  // H2SL XML example: read, write, read, equal
int fuzz_journal(const uint8_t* data, size_t size);      // the crash journal, as the workbench's start-up reads it
int fuzz_engine_ptb(const uint8_t* data, size_t size);   // PTB trees of any fan-out grounded under a memory budget
int fuzz_parse_nbest(const uint8_t* data, size_t size);  // long unknown-word sentences, n best up to 100
int fuzz_queue(const uint8_t* data, size_t size);        // annotation queues: the JSON file and the text of sentences
int fuzz_kinds(const uint8_t* data, size_t size);        // kind tables (eval --kinds): kind<TAB>file lines

struct Target {
  const char*
      name;  // "fuzz_h2sl_xml": the binary, tests/data/fuzz/<name>/, build-asan/corpus/<name>/
  FuzzFn fn;
};
const std::vector<Target>& targets();

// ---- Helpers for the targets ----------------------------------------------

// The bytes as text, or nullopt when read_file() would refuse them (empty, NUL, too large).
std::optional<std::string> input_text(const uint8_t* data, size_t size);
// A path for messages and relative world references: inside the bundled
// corpus folder, so that "worlds/nav_world_01.json" resolves.
std::string input_path(const std::string& file_name);
// Reads the bytes as an example of `format` (at input_path(file_name)) and validates it against its schema
// (its world alone when the schema is unknown). Refusals are the normal outcome.
void read_and_validate_example(const char* format, const std::string& file_name, const uint8_t* data, size_t size);
// The grammar `hdcg parse` uses by default: estimated from the bundled corpus (built once).
const Pcfg& bundled_grammar();
// Prints both sides and aborts.
[[noreturn]] void fail_roundtrip(const char* target, const std::string& what, const std::string& a,
                                 const std::string& b);

// Runs f; a documented refusal returns false, success true, anything else escapes.
template <class F>
bool accepted(F&& f) {
  try {
    f();
    return true;
  } catch (const InputError&) {  // and UnsupportedError
  } catch (const IoError&) {
  } catch (const json::ParseError&) {
  } catch (const PtbError&) {
  } catch (const std::invalid_argument&) {
  }
  return false;
}

}  // namespace hdcg::fuzz
