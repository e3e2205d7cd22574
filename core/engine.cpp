#include "core/engine.h"

#include "core/numerics.h"
#include "core/wordnet.h"

#include <time.h>

#include <algorithm>
#include <climits>
#include <cstdio>
#include <cmath>
#include <map>
#include <iterator>
#include <limits>
#include <queue>
#include <set>

namespace hdcg {

const char* to_string(Engine e) {
  switch (e) {
    case Engine::DCG: return "dcg";
    case Engine::HDCG: return "hdcg";
    case Engine::G3: return "g3";
  }
  return "?";
}

Engine engine_from(const std::string& s) {
  if (s == "dcg") return Engine::DCG;
  if (s == "hdcg") return Engine::HDCG;
  if (s == "g3") return Engine::G3;
  throw std::invalid_argument("unknown engine '" + s + "' (expected dcg, hdcg or g3)");
}

std::string options_problem(const EngineOptions& o) {
  auto bad = [](const char* what, long long v, long long lo, long long hi) {
    return std::string(what) + " " + std::to_string(v) + " is out of range: " + std::to_string(lo) + " to " + std::to_string(hi);
  };
  if (o.beam < 1 || o.beam > EngineOptions::kMaxBeam) return bad("beam", o.beam, 1, EngineOptions::kMaxBeam);
  if (o.rule_beam < 1 || o.rule_beam > EngineOptions::kMaxBeam) return bad("rule beam", o.rule_beam, 1, EngineOptions::kMaxBeam);
  if (!(o.rule_threshold >= 0 && o.rule_threshold <= 1)) return "rule threshold must be a number from 0 to 1";
  if (o.max_contexts < 1) return bad("max_contexts", o.max_contexts, 1, LLONG_MAX);
  if (o.max_candidates < 1) return bad("max_candidates", o.max_candidates, 1, LLONG_MAX);
  if (o.max_total_candidates < 1) return bad("max_total_candidates", o.max_total_candidates, 1, LLONG_MAX);
  if (o.memory_budget < kMinMemoryBudget)
    return "the memory budget is " + std::to_string(o.memory_budget) + " bytes; it must be at least " + mib(kMinMemoryBudget);
  return "";
}

namespace {

double cpu_now() { return thread_cpu_seconds(); }

double log_add(double a, double b) {
  if (a < b) std::swap(a, b);
  if (b == -INFINITY) return a;
  return a + std::log1p(std::exp(b - a));
}

struct Node {
  const Phrase* phrase;
  std::vector<int> children;  // node indices
  int depth;
};

void flatten(const Phrase& p, int depth, std::vector<Node>& out) {
  std::vector<int> kids;
  for (const auto& c : p.children) {
    flatten(c, depth + 1, out);
    kids.push_back(static_cast<int>(out.size()) - 1);
  }
  out.push_back({&p, kids, depth});
}

// The K smallest subset sums of non-negative, ascending costs: each result is
// (total, indices). Exact, in nondecreasing order; the empty set first.
std::vector<std::pair<double, std::vector<int>>> k_best_flips(const std::vector<double>& cost, size_t k) {
  std::vector<std::pair<double, std::vector<int>>> out;
  if (k == 0) return out;
  out.push_back({0.0, {}});
  if (cost.empty()) return out;
  struct S {
    double sum;
    std::vector<int> idx;
    bool operator>(const S& o) const { return sum > o.sum; }
  };
  std::priority_queue<S, std::vector<S>, std::greater<S>> heap;
  heap.push({cost[0], {0}});
  while (out.size() < k && !heap.empty()) {
    S s = heap.top();
    heap.pop();
    int last = s.idx.back();
    if (last + 1 < static_cast<int>(cost.size())) {
      S add = s;
      add.idx.push_back(last + 1);
      add.sum += cost[last + 1];
      S rep = s;
      rep.idx.back() = last + 1;
      rep.sum += cost[last + 1] - cost[last];
      heap.push(std::move(add));
      heap.push(std::move(rep));
    }
    out.push_back({s.sum, std::move(s.idx)});
  }
  return out;
}

// The bytes a beam entry holds, as the memory meter and the trace count them.
size_t beam_entry_bytes(const BeamEntry& x) { return sizeof(BeamEntry) + (x.on.size() + x.child.size()) * sizeof(int); }

// "VP \"go to the kitchen\"", the text cut after 60 characters: messages stay one line.
std::string phrase_name(const Phrase& p) {
  std::string t = p.text();
  if (t.size() > 60) {
    size_t cut = 57;
    while (cut > 0 && (static_cast<unsigned char>(t[cut]) & 0xC0) == 0x80) --cut;  // not inside a UTF-8 sequence
    t = t.substr(0, cut) + "...";
  }
  return p.label + " \"" + t + "\"";
}

void warn_once(std::vector<std::string>& warnings, std::string w) {
  if (std::find(warnings.begin(), warnings.end(), w) == warnings.end()) warnings.push_back(std::move(w));
}

// The combinations of the children's beam entries a phrase is searched in (each: one entry index per child).
// When their number is within the limit: all of them, in odometer order (the last child fastest), exact.
// Over it: the most probable first (children's log-probabilities summed; each child's beam is sorted best
// first), as many as the limit allows, with a warning naming it. Every tuple is reached once: from its
// parent by incrementing a position at or after the parent's last incremented one.
// Memory: the contexts (m ints each) and, over the limit, a heap of 16-byte states (a state is its
// parent context and the position it increments, never a copy of the tuple) are counted in `meter`
// (released by the caller with context_bytes()).
size_t context_bytes(size_t contexts, size_t m) { return contexts * (sizeof(std::vector<int>) + m * sizeof(int)); }

std::vector<std::vector<int>> child_contexts(const Node& node, const std::vector<std::vector<BeamEntry>>& beams,
                                             size_t width, const EngineOptions& limits, std::vector<std::string>& warnings,
                                             int pass_no, MemoryMeter& meter) {
  const size_t m = node.children.size();
  std::vector<std::vector<int>> out;
  double total = 1;
  for (int c : node.children) total *= static_cast<double>(beams[c].size());
  if (total == 0) return out;
  const long long by_candidates = std::max<long long>(1, limits.max_candidates / static_cast<long long>(width));
  const long long cap = std::max<long long>(1, std::min(limits.max_contexts, by_candidates));
  const size_t count = total <= static_cast<double>(cap) ? static_cast<size_t>(total) : static_cast<size_t>(cap);
  auto what = [&] {
    return std::string(pass_no == 1 ? "rule pass: " : "") + "phrase " + phrase_name(*node.phrase) + ": " +
           std::to_string(count) + " contexts of its " + std::to_string(m) + " children";
  };
  meter.need(context_bytes(count, m), what);
  if (total <= static_cast<double>(cap)) {
    std::vector<int> odo(m, 0);
    for (;;) {
      out.push_back(odo);
      int c = static_cast<int>(m) - 1;
      while (c >= 0 && ++odo[c] == static_cast<int>(beams[node.children[c]].size())) odo[c--] = 0;
      if (c < 0) break;
    }
    return out;
  }
  // A state: the context `parent` (an index into out; -1 for the first) with position `q` incremented.
  struct S {
    double lp;
    int32_t parent;
    uint32_t q;
    bool operator<(const S& o) const { return lp < o.lp; }
  };
  auto lp_of = [&](size_t c, int entry) { return beams[node.children[c]][static_cast<size_t>(entry)].log_prob; };
  double first_lp = 0;
  for (size_t c = 0; c < m; ++c) first_lp += lp_of(c, 0);
  std::priority_queue<S> heap;
  size_t heap_counted = 0;
  heap.push({first_lp, -1, 0});
  while (!heap.empty() && out.size() < count) {
    S s = heap.top();
    heap.pop();
    std::vector<int> idx = s.parent < 0 ? std::vector<int>(m, 0) : out[static_cast<size_t>(s.parent)];
    if (s.parent >= 0) ++idx[s.q];
    for (size_t q = s.q; q < m; ++q) {
      if (static_cast<size_t>(idx[q]) + 1 >= beams[node.children[q]].size()) continue;
      heap.push({s.lp - lp_of(q, idx[q]) + lp_of(q, idx[q] + 1), static_cast<int32_t>(out.size()), static_cast<uint32_t>(q)});
    }
    if (heap.size() > heap_counted) {  // counted in chunks of 4096 states
      size_t more = heap.size() - heap_counted + 4096;
      meter.need(more * sizeof(S), [&] { return what() + " (best first: " + std::to_string(heap.size()) + " states)"; });
      heap_counted += more;
    }
    out.push_back(std::move(idx));
  }
  meter.release(heap_counted * sizeof(S) + context_bytes(count - out.size(), m));
  char buf[64];
  if (std::isfinite(total)) {
    std::snprintf(buf, sizeof buf, "%.3g", total);
  } else {  // more than a double holds (4^600): said as a power of ten
    double log10_total = 0;
    for (int c : node.children) log10_total += std::log10(static_cast<double>(beams[c].size()));
    std::snprintf(buf, sizeof buf, "10^%.0f", std::floor(log10_total));
  }
  warn_once(warnings, std::string(pass_no == 1 ? "rule pass: " : "") + "phrase " + phrase_name(*node.phrase) + ": its " + std::to_string(m) + " children's beams combine into " + buf +
                          " contexts; the " + std::to_string(out.size()) +
                          " most probable were searched (the limit: EngineOptions::max_contexts " +
                          std::to_string(limits.max_contexts) + ", max_candidates " + std::to_string(limits.max_candidates) +
                          " / beam " + std::to_string(width) + ")");
  return out;
}

struct PassResult {
  std::vector<std::vector<BeamEntry>> beams;  // per node
  std::vector<long long> evals;
  std::vector<double> cpu;
  long long total_evals = 0;
};

enum class Search { Independent, PowerSet };

// One DCG (or G3) pass over `ids` (a subset of cs's items, or all when null).
PassResult run_pass(const FactorModel& m, const CompiledSpace& cs, const std::vector<int>* ids,
                    const std::vector<Node>& nodes, const std::vector<PhraseFeatures>& pfs, int beam, Search search,
                    const EngineOptions& limits, std::vector<std::string>& warnings, Workspace& ws, Trace* trace, int pass_no,
                    MemoryMeter& meter, long long& generated, const std::vector<std::vector<double>>* cached_u = nullptr) {
  PassResult r;
  r.beams.resize(nodes.size());
  r.evals.assign(nodes.size(), 0);
  r.cpu.assign(nodes.size(), 0);
  std::vector<int> all;
  if (!ids) {
    all.resize(cs.size());
    for (int i = 0; i < cs.size(); ++i) all[i] = i;
    ids = &all;
  }
  const size_t n = ids->size();
  const size_t K = static_cast<size_t>(std::max(beam, 1));
  std::vector<double> lt(n), lf(n);
  std::vector<std::pair<double, int>> loss;
  std::vector<const std::vector<int>*> child_sets;
  std::vector<BeamEntry> cand;
  for (size_t j = 0; j < nodes.size(); ++j) {
    double t0 = cpu_now();
    const Node& node = nodes[j];
    if (trace) trace->add(TracePhrase{pass_no, static_cast<int>(j)});
    if (search == Search::PowerSet && n >= 62)
      throw EngineError("G3: phrase " + node.phrase->label + " \"" + node.phrase->text() + "\" has " +
                        std::to_string(n) + " candidate groundings: 2^" + std::to_string(n) +
                        " sets, over the limit of " + std::to_string(limits.max_g3_sets) + "; use dcg or hdcg");
    if (search == Search::PowerSet && (1LL << n) > limits.max_g3_sets)
      throw EngineError("G3: phrase " + node.phrase->label + " \"" + node.phrase->text() + "\" has " +
                        std::to_string(n) + " candidate groundings: " + std::to_string(1LL << n) +
                        " sets, over the limit of " + std::to_string(limits.max_g3_sets) + "; use dcg or hdcg");
    if (cached_u) begin_phrase((*cached_u)[j], cs, pfs[j], ws);
    else begin_phrase(m, cs, pfs[j], ws);
    cand.clear();
    const std::vector<std::vector<int>> contexts = child_contexts(node, r.beams, K, limits, warnings, pass_no, meter);
    // Candidates: this context's, and the K best so far (pruned whenever they pass 2K), counted in the meter.
    size_t cand_bytes = 0;
    auto counted = [&](size_t from) {
      size_t b = 0;
      for (size_t q = from; q < cand.size(); ++q) b += beam_entry_bytes(cand[q]);
      meter.need(b, [&] {
        return std::string(pass_no == 1 ? "rule pass: " : "") + "phrase " + phrase_name(*node.phrase) +
               ": " + std::to_string(cand.size()) + " candidate assignments of " + std::to_string(n) + " constituents (beam " +
               std::to_string(K) + ", " + std::to_string(contexts.size()) + " contexts)";
      });
      cand_bytes += b;
    };
    auto prune = [&] {
      size_t keep = std::min(K, cand.size());
      std::partial_sort(cand.begin(), cand.begin() + static_cast<long>(keep), cand.end(),
                        [](const BeamEntry& a, const BeamEntry& b) { return a.log_prob > b.log_prob; });
      cand.resize(keep);
      size_t b = 0;
      for (const auto& x : cand) b += beam_entry_bytes(x);
      meter.release(cand_bytes - b);
      cand_bytes = b;
    };
    if (search == Search::PowerSet && static_cast<double>(contexts.size()) * std::ldexp(1.0, static_cast<int>(n)) >
                                          static_cast<double>(limits.max_g3_evaluations))
      throw EngineError("G3: phrase " + node.phrase->label + " \"" + node.phrase->text() + "\" needs " +
                        std::to_string(contexts.size()) + " child contexts x 2^" + std::to_string(n) +
                        " sets of set-factor evaluations, over the limit of " + std::to_string(limits.max_g3_evaluations) +
                        " (EngineOptions::max_g3_evaluations); use a smaller beam, or dcg or hdcg");
    for (const std::vector<int>& odo : contexts) {
      const size_t cand_before = cand.size();
      child_sets.clear();
      double child_lp = 0;
      for (size_t c = 0; c < node.children.size(); ++c) {
        const BeamEntry& e = r.beams[node.children[c]][static_cast<size_t>(odo[c])];
        child_sets.push_back(&e.on);
        child_lp += e.log_prob;
      }
      begin_context(cs, child_sets, ws);
      if (trace) {
        TraceContext ev{pass_no, static_cast<int>(j), {}};
        ev.child_entries = odo;
        trace->add(std::move(ev));
      }
      double base = child_lp;
      for (size_t k = 0; k < n; ++k) {
        double s = item_score(cs, (*ids)[k], ws);
        lt[k] = log_sigmoid(s);
        lf[k] = log_sigmoid(-s);
        if (trace && trace->takes_factor()) trace->add(TraceFactor{pass_no, static_cast<int>(j), (*ids)[k], std::exp(lt[k])});
      }
      if (search == Search::Independent) {
        r.evals[j] += static_cast<long long>(n);
        loss.clear();
        for (size_t k = 0; k < n; ++k) {
          base += std::max(lt[k], lf[k]);
          loss.emplace_back(std::fabs(lt[k] - lf[k]), static_cast<int>(k));
        }
        size_t m2 = std::min(K, loss.size());
        if (m2 < loss.size()) std::nth_element(loss.begin(), loss.begin() + static_cast<long>(m2), loss.end());
        std::sort(loss.begin(), loss.begin() + static_cast<long>(m2));
        // Flipping any item beyond the K cheapest never enters the K best.
        std::vector<double> costs;
        for (size_t q = 0; q < m2; ++q) costs.push_back(loss[q].first);
        // Unbounded beams need every item: all subsets.
        if (K >= n) {
          costs.clear();
          std::sort(loss.begin(), loss.end());
          for (const auto& l : loss) costs.push_back(l.first);
        }
        // The best assignment once; each of the K best differs from it by a few flips.
        std::vector<int> best_on;
        for (size_t k = 0; k < n; ++k)
          if (lt[k] > lf[k]) best_on.push_back((*ids)[k]);
        std::sort(best_on.begin(), best_on.end());
        for (auto& [cost, flips] : k_best_flips(costs, K)) {
          BeamEntry e;
          e.log_prob = base - cost;
          e.on = best_on;
          for (int q : flips) {
            size_t k = static_cast<size_t>(loss[static_cast<size_t>(q)].second);
            int id = (*ids)[k];
            auto at = std::lower_bound(e.on.begin(), e.on.end(), id);
            if (lt[k] > lf[k]) e.on.erase(at);  // on in the best: flipping turns it off
            else e.on.insert(at, id);
          }
          e.child = odo;
          cand.push_back(std::move(e));
        }
      } else {
        // G3: one set factor per subset, evaluated from its members.
        const long long sets = 1LL << n;
        std::vector<std::pair<double, long long>> best;
        for (long long mask = 0; mask < sets; ++mask) {
          double s = 0;
          for (size_t k = 0; k < n; ++k) s += (mask >> k) & 1 ? lt[k] : lf[k];
          ++r.evals[j];
          if (best.size() < K) {
            best.emplace_back(s, mask);
            std::push_heap(best.begin(), best.end(), std::greater<>());
          } else if (s > best.front().first) {
            std::pop_heap(best.begin(), best.end(), std::greater<>());
            best.back() = {s, mask};
            std::push_heap(best.begin(), best.end(), std::greater<>());
          }
        }
        for (const auto& [s, mask] : best) {
          BeamEntry e;
          e.log_prob = child_lp + s;
          for (size_t k = 0; k < n; ++k)
            if ((mask >> k) & 1) e.on.push_back((*ids)[k]);
          std::sort(e.on.begin(), e.on.end());
          e.child = odo;
          cand.push_back(std::move(e));
        }
      }
      counted(cand_before);
      generated += static_cast<long long>(cand.size() - cand_before);
      if (generated > limits.max_total_candidates)
        throw EngineError("the search made more than " + std::to_string(limits.max_total_candidates) +
                          " candidate assignments (EngineOptions::max_total_candidates) by " +
                          (pass_no == 0 ? std::string("its pass") : pass_no == 1 ? std::string("the rule pass") : "rule set " + std::to_string(pass_no - 1)) +
                          ", phrase " + phrase_name(*node.phrase) + ", with a beam of " + std::to_string(K) +
                          (pass_no >= 1 ? " and a rule beam of " + std::to_string(limits.rule_beam) : std::string()) +
                          ": use smaller beams, or a rule threshold above 0");
      if (cand.size() > 2 * K) prune();
    }
    prune();  // the K best; their bytes stay counted while the pass's beams are held
    meter.release(context_bytes(contexts.size(), node.children.size()));
    r.beams[j] = std::move(cand);
    cand = {};
    if (trace) trace->add(TraceBeam{pass_no, static_cast<int>(j), r.beams[j], r.evals[j]});
    r.total_evals += r.evals[j];
    r.cpu[j] = cpu_now() - t0;
  }
  return r;
}

// Follows back-pointers from the root's entry `e`: each node's chosen entry.
std::vector<int> backtrack(const std::vector<Node>& nodes, const PassResult& r, int root_entry) {
  std::vector<int> chosen(nodes.size(), -1);
  chosen.back() = root_entry;
  for (int j = static_cast<int>(nodes.size()) - 1; j >= 0; --j) {
    if (chosen[j] < 0) continue;
    const BeamEntry& e = r.beams[j][chosen[j]];
    for (size_t c = 0; c < nodes[j].children.size(); ++c) chosen[nodes[j].children[c]] = e.child[c];
  }
  return chosen;
}

}  // namespace

namespace {
size_t event_bytes(const TraceEvent& e) {
  size_t b = sizeof(TraceEvent);
  if (const auto* c = std::get_if<TraceContext>(&e)) b += c->child_entries.size() * sizeof(int);
  if (const auto* t = std::get_if<TraceBeam>(&e))
    for (const auto& x : t->entries) b += beam_entry_bytes(x);
  if (const auto* r = std::get_if<TraceRuleSet>(&e)) b += (r->rules.size() + r->space.size()) * sizeof(int);
  return b;
}
}  // namespace

bool Trace::add(TraceEvent e) {
  if (truncated) return false;
  const bool factor = std::holds_alternative<TraceFactor>(e);
  if (factor && factor_limit && factors >= factor_limit) {
    factors_truncated = true;
    return false;
  }
  size_t b = event_bytes(e);
  if ((limit && events.size() >= limit) || (byte_limit && bytes + b > byte_limit)) {
    truncated = true;
    return false;
  }
  bytes += b;
  factors += factor;
  events.push_back(std::move(e));
  return true;
}

std::string Trace::message() const {
  if (truncated) {
    bool by_bytes = !(limit && events.size() >= limit);
    return "the trace stopped at " + std::to_string(events.size()) + " events (" + mib(bytes) + "; the limit, " +
           (by_bytes ? "half the memory budget of " + mib(2 * byte_limit) + ", --memory" : std::string("EngineOptions::trace_limit / --trace-limit")) +
           "); inference ran to the end, the later steps are not recorded";
  }
  if (factors_truncated)
    return "the trace holds the first " + std::to_string(factors) + " factor evaluations (the limit, EngineOptions::trace_factor_limit); every phrase's "
           "contexts and beams are recorded to the root";
  return "";
}

Grounder::Grounder(std::shared_ptr<const Model> m, const Schema& s, const World& w, const Schema* lexicon)
    : model_(std::move(m)) {
  if (!model_) throw EngineError("no model");
  require_wordnet(s);
  if (lexicon) require_wordnet(*lexicon);
  if (auto why = model_->check_schema(s)) throw EngineError(*why);
  if (lexicon)
    if (auto why = model_->check_schema(*lexicon)) throw EngineError("the lexicon: " + *why);
  // A cut-down schema (the experiments') is the caller's choice of values: only its lexicon is extended.
  schema_ = lexicon ? s : model_->schema_for(s);
  if (lexicon) lexicon_ = model_->schema_for(*lexicon);
  const Schema* lex = lexicon_ ? &*lexicon_ : nullptr;
  space_ = SymbolSpace::build(schema_, w);
  symbols_ = CompiledSpace::symbols(schema_, w, space_, lookup(model_->symbols.ground), lex);
  rules_ = CompiledSpace::rules(schema_, w, space_.rules(), lookup(model_->rules.ground), lex);
  types_ = EntityTypeIndex::of(w);
}

EntityTypeIndex EntityTypeIndex::of(const World& w) {
  EntityTypeIndex t;
  for (const auto& e : w.entities) {
    std::string key = std::string(e.cls == EntityClass::Region ? "region " : "object ") + e.type;
    ++t.count[key];
    t.type_of.emplace(e.id, std::move(key));
  }
  return t;
}

namespace {

// The outermost NP that is narrowed: a PP or relative clause after its head, or a superlative word
// in it; nullptr when none.
const Phrase* narrowed_np(const Phrase& p) {
  if (p.label == "NP") {
    for (const Word& w : p.words)
      if (w.pos == "JJS" || w.pos == "RBS") return &p;
    bool head_seen = !p.words.empty();
    for (const Phrase& c : p.children) {
      if (head_seen && (c.label == "PP" || c.label == "SBAR")) return &p;
      if (c.label == "NP") head_seen = true;
    }
  }
  for (const Phrase& c : p.children)
    if (const Phrase* n = narrowed_np(c)) return n;
  return nullptr;
}

}  // namespace

std::string whole_type_doubt(const Phrase& tree, const std::vector<Constituent>& root, const EntityTypeIndex& types,
                             const Schema& s) {
  if (root.size() < 2) return "";
  std::string type;
  std::set<std::string> named;
  for (const Constituent& c : root) {
    const Kind* k = s.find_kind(c.kind);
    if (!k || k->args.size() != 1 || k->args[0].type != ArgSpec::Type::Entity || c.args.size() != 1) return "";
    auto it = types.type_of.find(c.args[0]);
    if (it == types.type_of.end() || (!type.empty() && it->second != type)) return "";
    type = it->second;
    named.insert(c.args[0]);
  }
  auto n = types.count.find(type);
  if (n == types.count.end() || static_cast<int>(named.size()) != n->second) return "";
  const Phrase* by = narrowed_np(tree);
  if (!by) return "";
  const std::string what = type.substr(type.find(' ') + 1);
  return "the answer is every " + what + " of the world (" + std::to_string(n->second) + "): the relation or superlative in \"" +
         by->text() + "\" did not narrow it (the model may not know this phrasing: check the parse, or annotate such examples)";
}

std::string destination_type_doubt(const Phrase& tree, const std::vector<Constituent>& root, const EntityTypeIndex& types,
                                   const Schema& s, const std::function<std::vector<std::string>(const Word&)>& words) {
  if (root.empty()) return "";
  std::set<std::string> answered;  // the root's types, without the class
  for (const Constituent& c : root) {
    const Kind* k = s.find_kind(c.kind);
    if (!k || k->args.size() != 1 || k->args[0].type != ArgSpec::Type::Entity || c.args.size() != 1) return "";
    auto it = types.type_of.find(c.args[0]);
    if (it == types.type_of.end()) return "";
    answered.insert(it->second.substr(it->second.find(' ') + 1));
  }
  const Phrase* dest = nullptr;
  for (const Phrase& c : tree.children) {
    if (c.label != "PP" || c.words.empty()) continue;
    std::string p = c.words.front().text;
    for (char& ch : p) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
    if (p == "to" || p == "into" || p == "towards" || p == "toward" || p == "onto") {
      for (const Phrase& g : c.children)
        if (g.label == "NP") {
          dest = &g;
          break;
        }
      break;
    }
  }
  if (!dest) return "";
  while (!dest->children.empty() && dest->children.front().label == "NP") dest = &dest->children.front();
  const Word* head = nullptr;
  for (const Word& w : dest->words)
    if (w.pos.rfind("NN", 0) == 0) head = &w;
  if (!head) return "";
  std::set<std::string> world_types;
  for (const auto& [key, n] : types.count) world_types.insert(key.substr(key.find(' ') + 1));
  std::vector<std::string> named;
  for (const std::string& v : words(*head))
    if (world_types.count(v)) named.push_back(v);
  if (named.empty()) return "";
  for (const std::string& v : named)
    if (answered.count(v)) return "";
  std::string got;
  for (const std::string& t : answered) got += (got.empty() ? "" : ", ") + t;
  return "the answer is of another type (" + got + ") than the destination \"" + dest->text() + "\" names (" + named.front() +
         "): the model may have grounded a reference instead (check the parse, or annotate such examples)";
}

// Borrowed: an aliasing shared_ptr that owns nothing.
Grounder::Grounder(const Model& m, const Schema& s, const World& w, const Schema* lexicon)
    : Grounder(std::shared_ptr<const Model>(std::shared_ptr<const Model>(), &m), s, w, lexicon) {}

InferenceResult Grounder::infer(const Phrase& tree, Engine engine, const EngineOptions& opt, Workspace& ws) const {
  if (engine == Engine::HDCG && !model_->has_rule_model())
    throw EngineError("this model has no rule model (trained for DCG only): HDCG needs one; use DCG, or retrain with the rule model");
  if (std::string why = options_problem(opt); !why.empty()) throw EngineError(why);
  double t0 = cpu_now();
  std::vector<Node> nodes;
  flatten(tree, 0, nodes);
  InferenceResult res;
  res.engine = engine;
  res.space_size = opt.candidates ? static_cast<int>(opt.candidates->size()) : space_.size();
  Trace* trace = opt.trace ? &res.trace : nullptr;
  res.trace.limit = opt.trace_limit;
  res.trace.factor_limit = opt.trace_factor_limit;
  res.trace.byte_limit = opt.memory_budget / 2;
  MemoryMeter meter(opt.memory_budget);
  const bool need_nonempty = !opt.allow_empty_root && model_->roots_never_empty();  // see the contract
  long long generated = 0;  // candidate assignments made, against max_total_candidates
  std::vector<PhraseFeatures> sym_pf;
  for (const auto& nd : nodes) sym_pf.push_back(phrase_features(*nd.phrase, lookup(model_->symbols.lang), symbols_));
  res.phrases.resize(nodes.size());
  for (size_t j = 0; j < nodes.size(); ++j) {
    res.phrases[j].label = nodes[j].phrase->label;
    res.phrases[j].text = nodes[j].phrase->text();
    res.phrases[j].depth = nodes[j].depth;
  }
  auto fill_from = [&](const PassResult& pr, const std::vector<int>& chosen) {
    for (size_t j = 0; j < nodes.size(); ++j) {
      res.phrases[j].beam = pr.beams[j];
      res.phrases[j].chosen = chosen[j] >= 0 ? pr.beams[j][chosen[j]].on : std::vector<int>{};
    }
  };
  if (engine == Engine::DCG || engine == Engine::G3) {
    PassResult pr = run_pass(model_->symbols, symbols_, opt.candidates, nodes, sym_pf, opt.beam,
                             engine == Engine::G3 ? Search::PowerSet : Search::Independent, opt, res.warnings, ws, trace, 0, meter, generated);
    const auto& rb = pr.beams.back();
    // The best, or the best whose root grounds to something when there is one (see the contract).
    const auto first_nonempty = std::find_if(rb.begin(), rb.end(), [](const BeamEntry& e) { return !e.on.empty(); });
    const int root_entry = need_nonempty && first_nonempty != rb.end() ? static_cast<int>(first_nonempty - rb.begin()) : 0;
    fill_from(pr, backtrack(nodes, pr, root_entry));
    for (size_t j = 0; j < nodes.size(); ++j) {
      res.phrases[j].factor_evaluations = pr.evals[j];
      res.phrases[j].cpu_seconds = pr.cpu[j];
    }
    res.factor_evaluations = pr.total_evals;
    res.log_prob = rb.empty() ? 0 : rb[static_cast<size_t>(root_entry)].log_prob;
    if (root_entry > 0 && rb[0].log_prob > res.log_prob) res.empty_root_passed_over = rb[0].log_prob;
    for (const auto& e : rb) res.solutions.push_back({e.on, e.log_prob, {}});
  } else {
    // 1. The rule pass.
    std::vector<PhraseFeatures> rule_pf;
    for (const auto& nd : nodes) rule_pf.push_back(phrase_features(*nd.phrase, lookup(model_->rules.lang), rules_));
    PassResult rp = run_pass(model_->rules, rules_, nullptr, nodes, rule_pf, std::max(opt.beam, opt.rule_beam),
                             Search::Independent, opt, res.warnings, ws, trace, 1, meter, generated);
    for (size_t j = 0; j < nodes.size(); ++j) {
      res.phrases[j].factor_evaluations = rp.evals[j];
      res.phrases[j].rule_evaluations = rp.evals[j];
      res.phrases[j].cpu_seconds = rp.cpu[j];
    }
    res.factor_evaluations = rp.total_evals;
    // 2. Group the K_ρ best root assignments by the rule set P they express.
    struct Group {
      std::vector<int> rules;
      double log_p = -INFINITY;
      int best_entry = -1;
      double best_entry_lp = -INFINITY;
    };
    std::vector<Group> groups;
    const auto& root_beam = rp.beams.back();
    for (size_t e = 0; e < root_beam.size() && static_cast<int>(e) < opt.rule_beam; ++e) {
      auto it = std::find_if(groups.begin(), groups.end(), [&](const Group& g) { return g.rules == root_beam[e].on; });
      if (it == groups.end()) groups.push_back({root_beam[e].on}), it = groups.end() - 1;
      it->log_p = log_add(it->log_p, root_beam[e].log_prob);
      if (root_beam[e].log_prob > it->best_entry_lp) it->best_entry_lp = root_beam[e].log_prob, it->best_entry = static_cast<int>(e);
    }
    // Drop rule sets whose probability is negligible next to the best one's (the trace keeps them, skipped).
    double all = -INFINITY;  // Σ p over every set considered, for the trace's p(P)
    for (const auto& g : groups) all = log_add(all, g.log_p);
    if (!groups.empty()) {
      double best_lp = -INFINITY;
      for (const auto& g : groups) best_lp = std::max(best_lp, g.log_p);
      double cut = opt.rule_threshold > 0 ? best_lp + std::log(opt.rule_threshold) : -INFINITY;
      if (trace)
        for (const auto& g : groups)
          if (g.log_p < cut) trace->add(TraceRuleSet{g.rules, g.log_p - all, false, -1, {}});
      groups.erase(std::remove_if(groups.begin(), groups.end(), [&](const Group& g) { return g.log_p < cut; }), groups.end());
    }
    // Normalise p(P) over the groups kept.
    double z = -INFINITY;
    for (const auto& g : groups) z = log_add(z, g.log_p);
    // 3. The DCG over each Γ(P); identical solutions summed.
    struct Solution {
      double log_p = -INFINITY;
      double best_single = -INFINITY;
      int group = -1;
      int entry = -1;  // root entry of that group's pass
      std::vector<int> from;  // every group whose pass found it
    };
    std::vector<PassResult> passes;
    std::map<std::vector<std::vector<int>>, Solution> solutions;
    // Every Γ(P) pass sees the same phrases: their u[g] once, shared.
    std::vector<std::vector<double>> sym_u;
    for (const auto& pf : sym_pf) sym_u.push_back(phrase_weights(model_->symbols, pf));
    for (size_t gi = 0; gi < groups.size(); ++gi) {
      const Group& g = groups[gi];
      std::vector<int> subset = space_.admitted(g.rules);
      if (opt.candidates) {
        std::vector<int> both;
        std::set_intersection(subset.begin(), subset.end(), opt.candidates->begin(), opt.candidates->end(),
                              std::back_inserter(both));
        subset = std::move(both);
      }
      double lpP = g.log_p - z;
      if (trace) trace->add(TraceRuleSet{g.rules, g.log_p - all, true, 2 + static_cast<int>(gi), subset});
      PassResult sp = run_pass(model_->symbols, symbols_, &subset, nodes, sym_pf, opt.beam, Search::Independent, opt, res.warnings,
                               ws, trace, 2 + static_cast<int>(gi), meter, generated, &sym_u);
      for (size_t j = 0; j < nodes.size(); ++j) {
        res.phrases[j].factor_evaluations += sp.evals[j];
        res.phrases[j].cpu_seconds += sp.cpu[j];
      }
      res.factor_evaluations += sp.total_evals;
      ReducedSpace red;
      for (int r : g.rules) red.rules.push_back(space_.rules()[r]);
      red.log_p_rules = lpP;
      red.size = static_cast<int>(subset.size());
      red.factor_evaluations = sp.total_evals;
      const auto& rb = sp.beams.back();
      for (size_t e = 0; e < rb.size(); ++e) {
        std::vector<int> chosen = backtrack(nodes, sp, static_cast<int>(e));
        std::vector<std::vector<int>> key;
        for (size_t j = 0; j < nodes.size(); ++j) key.push_back(sp.beams[j][chosen[j]].on);
        double score = rb[e].log_prob + lpP;
        auto found = solutions.find(key);
        if (found == solutions.end()) {
          size_t b = sizeof(Solution) + 64;  // the map node
          for (const auto& on : key) b += sizeof(on) + on.size() * sizeof(int);
          meter.need(b, [&] {
            return "HDCG: " + std::to_string(solutions.size()) + " distinct solutions of " + std::to_string(gi + 1) + " rule sets (rule beam " +
                   std::to_string(opt.rule_beam) + ", beam " + std::to_string(opt.beam) + ")";
          });
        }
        Solution& s = found != solutions.end() ? found->second : solutions.emplace(std::move(key), Solution{}).first->second;
        s.log_p = log_add(s.log_p, score);
        if (std::find(s.from.begin(), s.from.end(), static_cast<int>(gi)) == s.from.end()) s.from.push_back(static_cast<int>(gi));
        if (score > s.best_single) {
          s.best_single = score;
          s.group = static_cast<int>(gi);
          s.entry = static_cast<int>(e);
        }
      }
      if (!rb.empty()) red.best_log_prob = rb[0].log_prob, red.root = rb[0].on;
      res.reduced.push_back(std::move(red));
      passes.push_back(std::move(sp));
    }
    const Solution* best = nullptr;
    const bool nonempty = need_nonempty && std::any_of(solutions.begin(), solutions.end(), [](const auto& ks) { return !ks.first.back().empty(); });
    for (const auto& [k, s] : solutions) {
      res.solutions.push_back({k.back(), s.log_p, s.from});
      if (nonempty && k.back().empty()) {
        if (std::isfinite(s.log_p) && (!res.empty_root_passed_over || s.log_p > *res.empty_root_passed_over)) res.empty_root_passed_over = s.log_p;
        continue;
      }
      if (!best || s.log_p > best->log_p) best = &s;
    }
    // Said only when an empty root more probable than the answer returned was passed over.
    if (res.empty_root_passed_over && (!best || best->group < 0 || best->entry < 0 || !(*res.empty_root_passed_over > best->log_p)))
      res.empty_root_passed_over.reset();
    std::stable_sort(res.solutions.begin(), res.solutions.end(),
                     [](const InferenceResult::Solution& a, const InferenceResult::Solution& b) { return a.log_prob > b.log_prob; });
    if (best && best->group >= 0 && best->entry >= 0) {  // never index with an unset best (NaN scores compare false)
      const PassResult& bp = passes[best->group];
      fill_from(bp, backtrack(nodes, bp, best->entry));
      res.log_prob = best->log_p;
      res.best_reduced = best->group;
      std::vector<int> rc = backtrack(nodes, rp, groups[best->group].best_entry);
      for (size_t j = 0; j < nodes.size(); ++j)
        if (rc[j] >= 0)
          for (int r : rp.beams[j][rc[j]].on) res.phrases[j].rules.push_back(space_.rules()[r]);
    }
  }
  if (res.empty_root_passed_over) {
    char why[320];
    std::snprintf(why, sizeof why,
                  "the most probable answer grounds the root to nothing (p %.3g); no training root of the model does, so the "
                  "answer is the most probable that grounds to something (p %.3g): doubtful (allow_empty_root, --allow-empty-root, "
                  "gives nothing)",
                  std::exp(*res.empty_root_passed_over), std::exp(res.log_prob));
    warn_once(res.warnings, why);
  }
  if (trace) trace->add(TraceSolution{res.log_prob});
  for (int id : res.phrases.back().chosen) res.groundings.push_back(space_[id]);
  if (std::string doubt = whole_type_doubt(tree, res.groundings, types_, schema_); !doubt.empty()) warn_once(res.warnings, doubt);
  auto type_words = [&](const Word& w) {
    std::string lw = w.text;
    for (char& ch : lw) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
    std::vector<std::string> out;
    if (symbols_.value_id(lw) >= 0) out.push_back(lw);
    for (int v : symbols_.values_of_word(lw, w.pos)) out.push_back(symbols_.value(v));
    return out;
  };
  if (std::string doubt = destination_type_doubt(tree, res.groundings, types_, schema_, type_words); !doubt.empty())
    warn_once(res.warnings, doubt);
  if (res.groundings.empty() && !tree.children.empty()) {
    bool below = false;  // some phrase under the root grounds to something
    for (size_t j = 0; j + 1 < res.phrases.size() && !below; ++j) below = !res.phrases[j].chosen.empty();
    warn_once(res.warnings,
              "the root \"" + res.phrases.back().text + "\" grounds to nothing" +
                  (below ? std::string(" although its phrases name something: no answer the model believes (check the parse, the "
                                       "world and whether the model was trained on such phrasing)")
                         : std::string(", and so does every phrase in it: nothing the model knows in this world (is it an "
                                       "instruction? check the words, the world and whether the model was trained on such phrasing)")));
  }
  res.cpu_seconds = cpu_now() - t0;
  return res;
}

Grounder::Explanation Grounder::explain(const Phrase& tree, int phrase, const std::vector<std::vector<int>>& child_sets, int item,
                                        bool rules, Workspace& ws) const {
  std::vector<Node> nodes;
  flatten(tree, 0, nodes);
  if (phrase < 0 || static_cast<size_t>(phrase) >= nodes.size()) throw EngineError("explain: no phrase " + std::to_string(phrase));
  const FactorModel& m = rules ? model_->rules : model_->symbols;
  const CompiledSpace& cs = rules ? rules_ : symbols_;
  if (item < 0 || item >= cs.size()) throw EngineError("explain: no item " + std::to_string(item));
  if (child_sets.size() != nodes[static_cast<size_t>(phrase)].children.size())
    throw EngineError("explain: the phrase has " + std::to_string(nodes[static_cast<size_t>(phrase)].children.size()) + " children, not " +
                      std::to_string(child_sets.size()));
  PhraseFeatures pf = phrase_features(*nodes[static_cast<size_t>(phrase)].phrase, lookup(m.lang), cs);
  begin_phrase(m, cs, pf, ws);
  std::vector<const std::vector<int>*> ptrs;
  for (const auto& c : child_sets) ptrs.push_back(&c);
  begin_context(cs, ptrs, ws);
  Explanation e;
  e.logit = item_score(cs, item, ws);
  e.p_true = 1 / (1 + std::exp(-e.logit));
  for (const auto& c : hdcg::explain(m, cs, pf, item, ws)) e.terms.push_back({m.lang[c.lang], m.ground[c.ground], c.weight});
  return e;
}

Correctness score(const InferenceResult& r, const SymbolSpace& space, const Phrase& gold) {
  std::vector<const Phrase*> post;
  gold.visit_postorder([&](const Phrase& p) { post.push_back(&p); });
  auto same = [&](const std::vector<int>& chosen, const Phrase& p) {
    std::vector<int> want;
    for (const auto& g : p.groundings) {
      int id = space.find(g);
      if (id < 0) return false;
      want.push_back(id);
    }
    std::sort(want.begin(), want.end());
    want.erase(std::unique(want.begin(), want.end()), want.end());
    return want == chosen;  // chosen sets are sorted and distinct
  };
  Correctness c;
  if (post.size() != r.phrases.size() || post.empty()) return c;
  c.root = same(r.phrases.back().chosen, *post.back());
  c.complete = c.root;
  for (size_t j = 0; j + 1 < post.size() && c.complete; ++j) c.complete = same(r.phrases[j].chosen, *post[j]);
  return c;
}

double answer_confidence(const InferenceResult& r) {
  if (r.solutions.empty() || r.phrases.empty()) return 0;
  double best = -std::numeric_limits<double>::infinity();
  for (const auto& s : r.solutions) best = std::max(best, s.log_prob);
  if (!std::isfinite(best)) return 0;
  std::vector<int> chosen = r.phrases.back().chosen;
  std::sort(chosen.begin(), chosen.end());
  double total = 0, same = 0;
  for (const auto& s : r.solutions) {
    double p = std::exp(s.log_prob - best);
    total += p;
    std::vector<int> root = s.root;
    std::sort(root.begin(), root.end());
    if (root == chosen) same += p;
  }
  return total > 0 ? same / total : 0;
}

void require_wordnet(const Schema& s) {
  if (std::string why; s.uses_wordnet() && !wordnet_available(&why)) throw WordNetMissing(why);
}

std::optional<std::string> Model::check_schema(const Schema& s) const {
  if (s.name != schema) return "the model was trained with schema '" + schema + "', not '" + s.name + "'";
  if (std::string why; s.uses_wordnet() && !wordnet_available(&why)) return why;  // not "the schema changed"
  if (hdcg::schema_signature(s) != schema_signature)
    return "schema '" + s.name + "' has changed since the model was trained (its kinds, arguments or domain words, or the feature set, differ); retrain";
  return std::nullopt;
}

std::string schema_signature(const Schema& s) {
  std::string sig;
  for (const auto& k : s.kinds) {
    sig += k.name + "(";
    for (size_t a = 0; a < k.args.size(); ++a) {
      const ArgSpec& spec = k.args[a];
      sig += (a ? "," : "") + spec.name + ":" +
             (spec.type == ArgSpec::Type::Entity      ? std::string(to_string(spec.entity_class))
              : spec.type == ArgSpec::Type::EntitySet ? "set of " + std::string(to_string(spec.entity_class)) + " min " +
                                                            std::to_string(spec.min_members) + " same " + spec.same
                                                      : "enum " + spec.domain);
    }
    sig += ");";
  }
  if (s.world_frame) sig += "frame:world;";
  // The feature set's version, and the domain words (they change which features fire): a model trained
  // with other features or words is refused, never silently weaker.
  sig += "features:" + std::to_string(kFeatureSetVersion) + ";";
  for (const auto& d : s.domains) {
    if (d.wordnet) {  // which database, and the rule's constants: another gives other classes
      std::string why;
      sig += "wordnet " + d.name + " (" + (wordnet_available(&why) ? wordnet_fingerprint() : std::string("unavailable")) +
             ", usual senses " + std::to_string(kUsualSenses) + ", sibling class " + std::to_string(kMaxSiblingClass) + ");";
    }
    for (const auto& [value, words] : d.words) {
      sig += "words " + d.name + "." + value + "=";
      for (const auto& w : words) sig += w + ",";
      sig += ";";
    }
  }
  return sig;
}

}  // namespace hdcg
