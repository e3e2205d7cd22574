#include "core/wordnet.h"

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <memory>
#include <mutex>
#include <stdexcept>
#include <type_traits>
#include <unordered_map>

extern "C" {
#include <wn.h>
}

namespace hdcg {
namespace {

// The folder libwordnet reads: $WNSEARCHDIR, else $WNHOME/dict, else Debian's.
std::string folder() {
  if (const char* d = std::getenv("WNSEARCHDIR")) return d;
  if (const char* h = std::getenv("WNHOME")) return std::string(h) + "/dict";
  return "/usr/share/wordnet";
}

// libwordnet keeps its open files and buffers in globals: one lock for every call into it, and the
// answers kept, in one object made on first use.
struct Lexicon {
  std::mutex lock;
  bool opened = false, ok = false;
  std::string error, fingerprint;
  std::unordered_map<std::string, std::vector<RelatedNoun>> cache;

  static Lexicon& get() {
    static Lexicon lex;
    return lex;
  }

  static int quiet(char*) { return 0; }

  bool open() {  // under lock
    if (opened) return ok;
    opened = true;
    display_message = &Lexicon::quiet;  // the library would print to stderr; we say it ourselves
    ok = wninit() == 0;
    if (!ok) {
      error = "WordNet's database could not be opened from " + folder() +
              " (Debian: apt install wordnet-base; or set WNSEARCHDIR); the schema's \"wordnet\" domains need it";
      return ok;
    }
    std::error_code ec;
    auto bytes = std::filesystem::file_size(std::filesystem::path(folder()) / "index.noun", ec);
    fingerprint = std::string("WordNet ") + (wnrelease ? wnrelease : "?") + ", index.noun " +
                  (ec ? std::string("?") : std::to_string(bytes)) + " bytes";
    return ok;
  }
};

// lexnames(5WN): 06 noun.artifact, 15 noun.location, 17 noun.object.
bool physical(int lexfile) { return lexfile == 6 || lexfile == 15 || lexfile == 17; }

struct FreeSynset {
  void operator()(SynsetPtr p) const { free_synset(p); }
};
struct FreeIndex {
  void operator()(IndexPtr p) const { free_index(p); }
};

struct Synset {
  int lexfile = -1;
  std::vector<std::pair<std::string, int>> lemmas;  // (lemma, its sense number in WordNet)
  std::vector<long> hypernyms, hyponyms;
};

Synset read(long offset) {  // under lock
  char none[] = "";
  Synset out;
  std::unique_ptr<std::remove_pointer_t<SynsetPtr>, FreeSynset> held(read_synset(NOUN, offset, none));
  const SynsetPtr s = held.get();
  if (!s) return out;
  out.lexfile = s->fnum;
  for (int i = 0; i < s->wcount; ++i) {
    std::string w = s->words[i];
    if (w.find('_') != std::string::npos || w.find('-') != std::string::npos) continue;  // one word only
    for (char& c : w) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    out.lemmas.emplace_back(w, s->wnsns[i] > 0 ? s->wnsns[i] : 1000);  // 0: the library found no sense number
  }
  for (int j = 0; j < s->ptrcount; ++j) {
    if (s->ppos[j] != NOUN) continue;
    if (s->ptrtyp[j] == HYPERPTR) out.hypernyms.push_back(s->ptroff[j]);
    if (s->ptrtyp[j] == HYPOPTR) out.hyponyms.push_back(s->ptroff[j]);
  }
  return out;
}

std::vector<RelatedNoun> compute(const std::string& noun) {  // under lock
  // index.noun's keys are lower-case words joined by '_'. Anything else is no noun (and an empty key
  // would match the licence lines at the file's top).
  std::string key;
  for (char c : noun) {
    const unsigned char u = static_cast<unsigned char>(c);
    if (std::isalnum(u) || c == '-' || c == '\'' || c == '.') key += static_cast<char>(std::tolower(u));
    else if (c == ' ' || c == '_') key += '_';
    else return {};
  }
  if (key.empty() || !std::isalpha(static_cast<unsigned char>(key[0]))) return {};
  std::vector<long> senses;
  if (std::unique_ptr<std::remove_pointer_t<IndexPtr>, FreeIndex> ip{index_lookup(key.data(), NOUN)})
    for (int i = 0; i < ip->off_cnt && i < kUsualSenses; ++i) senses.push_back(static_cast<long>(ip->offset[i]));
  std::map<std::string, RelatedNoun> best;
  int via = 0;
  auto take = [&](const Synset& s, int d) {
    if (!physical(s.lexfile)) return false;
    for (const auto& [l, sense] : s.lemmas) {
      if (sense > kUsualSenses + 1) continue;  // not what the word usually means
      RelatedNoun r{l, d, sense, via};
      auto [it, fresh] = best.emplace(l, r);
      if (!fresh && r < it->second) it->second = r;
    }
    return true;
  };
  for (long off : senses) {
    ++via;
    const Synset s = read(off);
    if (!take(s, 0)) continue;
    for (long c : s.hyponyms) {  // kinds of it, and their kinds
      const Synset k = read(c);
      if (!take(k, 1)) continue;
      for (long g : k.hyponyms) take(read(g), 2);
    }
    for (long p : s.hypernyms) {  // the kind it is, and its sibling kinds under a small class
      const Synset up = read(p);
      if (!take(up, 1)) continue;
      if (up.hyponyms.size() > static_cast<size_t>(kMaxSiblingClass)) continue;
      for (long sib : up.hyponyms)
        if (sib != off) take(read(sib), 2);
    }
  }
  std::vector<RelatedNoun> out;
  for (const auto& [l, r] : best) out.push_back(r);
  std::stable_sort(out.begin(), out.end());
  return out;
}

}  // namespace

bool wordnet_available(std::string* why) {
  Lexicon& lex = Lexicon::get();
  std::lock_guard<std::mutex> g(lex.lock);
  bool ok = lex.open();
  if (!ok && why) *why = lex.error;
  return ok;
}

std::string wordnet_fingerprint() {
  Lexicon& lex = Lexicon::get();
  std::lock_guard<std::mutex> g(lex.lock);
  if (!lex.open()) throw WordNetMissing(lex.error);
  return lex.fingerprint;
}

const std::vector<RelatedNoun>& wordnet_neighbours(const std::string& noun) {
  Lexicon& lex = Lexicon::get();
  std::lock_guard<std::mutex> g(lex.lock);
  if (!lex.open()) throw WordNetMissing(lex.error);
  auto it = lex.cache.find(noun);
  if (it == lex.cache.end()) it = lex.cache.emplace(noun, compute(noun)).first;
  return it->second;  // unordered_map keeps references stable across inserts
}

}  // namespace hdcg
