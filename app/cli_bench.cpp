// hdcg bench: fixed workloads, figures printed (never asserted by unit tests).
#include <sys/resource.h>
#include <time.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <ostream>
#include <sstream>

#include "app/cli_commands.h"
#include "app/cli_util.h"
#include "core/engine.h"
#include "core/train.h"
#include "corpus/formats.h"
#include "corpus/generator.h"
#include "corpus/json.h"

namespace hdcg::cli {

namespace fs = std::filesystem;

namespace {

double wall() {
  timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

double peak_mib() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return static_cast<double>(u.ru_maxrss) / 1024.0;  // kilobytes on Linux
}

// The example's world with more objects of each type that forms sets, placed in rows far from the rest,
// until the set-valued kinds hold at least `target` constituents (or the space would pass its limit).
World grown_world(const Schema& s, const World& w, double target) {
  World out = w;
  std::vector<std::string> types;
  for (const auto& e : w.entities)
    if (e.cls == EntityClass::Object && e.type != "robot" && e.type != "ground" &&
        std::find(types.begin(), types.end(), e.type) == types.end())
      types.push_back(e.type);
  auto set_constituents = [&](const World& x) {
    double n = 0;
    const auto sizes = SymbolSpace::size_per_kind(s, x);
    for (size_t k = 0; k < s.kinds.size(); ++k)
      if (s.kinds[k].has_entity_set()) n += sizes[k];
    return n;
  };
  for (int round = 0; round < 64 && set_constituents(out) < target; ++round)
    for (size_t t = 0; t < types.size(); ++t) {
      World next = out;
      Entity e;
      e.id = "grown_" + types[t] + std::to_string(round);
      e.cls = EntityClass::Object;
      e.type = types[t];
      e.position = {40.0 + 2.0 * round, 10.0 * static_cast<double>(t), 0};
      next.entities.push_back(e);
      if (!SymbolSpace::size_problem(s, next).empty()) return out;
      out = std::move(next);
      if (set_constituents(out) >= target) break;
    }
  return out;
}

double quantile(std::vector<double> v, double q) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  double pos = q * static_cast<double>(v.size() - 1);
  size_t i = static_cast<size_t>(pos);
  double f = pos - static_cast<double>(i);
  return i + 1 < v.size() ? v[i] * (1 - f) + v[i + 1] * f : v[i];
}

}  // namespace

int bench(const BenchArgs& a, std::ostream& json_out, std::ostream& err) {
  // Human-readable lines go to stdout, or nowhere when --json asks for JSON only.
  std::ostringstream discard;
  std::ostream& out = a.json ? static_cast<std::ostream&>(discard) : json_out;
  std::vector<std::string> corpora = a.corpora;
  if (corpora.empty()) {
    std::string missing;
    for (const char* sub : {"example-34", "paper-32", "manipulation"}) {
      const std::string p = shared_h2sl_corpus(sub);  // ../shared beside the source tree, from a build folder in it
      if (!p.empty()) corpora.push_back(p);
      else missing += (missing.empty() ? "" : ", ") + std::string(sub);
    }
    if (!missing.empty())
      err << "note: H2SL's " << missing << " not found beside the source tree: benchmarking without them; name the "
          << "corpus folders to include them (hdcg bench PATH/h2sl-corpus/example-34 ...)\n";
    corpora.push_back((fs::path(assets_dir()) / "corpus" / "navigation").string());
  }
  json::Value workloads = json::Value::array();
  for (const auto& dir : corpora)
    if (!fs::is_directory(dir)) {
      err << "error: " << dir << ": no such folder\n";
      return kUnreadable;  // README "Exit codes"
    }
  std::vector<std::vector<std::string>> groups;
  if (a.together) groups.push_back(corpora);
  else
    for (const auto& dir : corpora) groups.push_back({dir});
  for (const auto& group : groups) {
    std::string dir;  // the workload's name: its folders' names
    for (const auto& d : group) dir += (dir.empty() ? "" : "+") + fs::path(d).lexically_normal().filename().string();
    Corpus c = load_corpus(group);
    std::vector<const Example*> ex;
    for (const auto& e : c.examples) ex.push_back(&e);
    if (ex.empty()) {
      err << dir << ": no examples, skipped\n";
      continue;
    }
    const Schema& s = SchemaLibrary::builtin().get(*ex[0]);
    // Training (wall time, median of repeats).
    std::vector<double> train_t;
    Model m;
    for (int r = 0; r < std::max(1, a.repeats / 2); ++r) {
      double t0 = wall();
      m = train(ex, s, TrainOptions{});
      train_t.push_back(wall() - t0);
    }
    json::Value wl = json::Value::object();
    wl.set("workload", dir);
    json::Value paths = json::Value::array();
    for (const auto& d : group) paths.push(d);
    wl.set("paths", paths);
    wl.set("examples", static_cast<int>(ex.size()));
    wl.set("training_seconds", quantile(train_t, 0.5));
    wl.set("peak_resident_mib", peak_mib());
    char line[320];
    std::snprintf(line, sizeof line, "%s: %zu examples; training %.3f s (median of %zu); peak resident memory so far %.0f MiB",
                  dir.c_str(), ex.size(), quantile(train_t, 0.5), train_t.size(), peak_mib());
    out << line << "\n";
    Workspace ws;
    EngineOptions opt;
    opt.beam = a.beam;
    for (Engine e : {Engine::DCG, Engine::HDCG}) {
      std::vector<double> per_ex;   // median over repeats, per example (CPU seconds)
      std::vector<double> evals;
      long long total_evals = 0;
      double total_cpu = 0;
      json::Value list = json::Value::array();
      for (const Example* x : ex) {
        Grounder g(m, s, x->world);
        std::vector<double> times;
        InferenceResult r;
        for (int rep = 0; rep < a.repeats; ++rep) {
          r = g.infer(x->tree, e, opt, ws);
          times.push_back(r.cpu_seconds);
        }
        double t = quantile(times, 0.5);
        per_ex.push_back(t);
        evals.push_back(static_cast<double>(r.factor_evaluations));
        total_evals += r.factor_evaluations;
        total_cpu += t;
        json::Value pe = json::Value::object();
        pe.set("file", fs::path(x->source_path).filename().string());
        pe.set("space_size", r.space_size);
        pe.set("factor_evaluations", static_cast<double>(r.factor_evaluations));
        pe.set("cpu_seconds", t);
        list.push(pe);
        if (a.per_example && !a.json) {
          std::snprintf(line, sizeof line, "    %-5s %-22s %7d constituents %9lld evaluations %9.1f us", to_string(e),
                        fs::path(x->source_path).filename().c_str(), r.space_size, r.factor_evaluations, t * 1e6);
          out << line << "\n";
        }
      }
      double ns_per_eval = total_evals ? 1e9 * total_cpu / static_cast<double>(total_evals) : 0;
      json::Value ev = json::Value::object();
      ev.set("median_seconds_per_example", quantile(per_ex, 0.5));
      ev.set("p10_seconds_per_example", quantile(per_ex, 0.1));
      ev.set("p90_seconds_per_example", quantile(per_ex, 0.9));
      ev.set("max_seconds_per_example", quantile(per_ex, 1.0));
      ev.set("median_factor_evaluations", quantile(evals, 0.5));
      ev.set("factor_evaluations", static_cast<double>(total_evals));
      ev.set("ns_per_factor_evaluation", ns_per_eval);
      ev.set("factor_evaluations_per_second", total_cpu > 0 ? static_cast<double>(total_evals) / total_cpu : 0.0);
      if (a.per_example) ev.set("per_example", list);
      wl.set(to_string(e), ev);
      std::snprintf(line, sizeof line,
                    "  %-5s median %8.1f us/example (p10 %.1f, p90 %.1f, max %.1f); median %.0f evaluations; %.1f ns "
                    "per factor evaluation (all in; %.2e evaluations/s, one core)",
                    to_string(e), quantile(per_ex, 0.5) * 1e6, quantile(per_ex, 0.1) * 1e6, quantile(per_ex, 0.9) * 1e6,
                    quantile(per_ex, 1.0) * 1e6, quantile(evals, 0.5), ns_per_eval,
                    total_cpu > 0 ? static_cast<double>(total_evals) / total_cpu : 0.0);
      out << line << "\n";
    }
    // Containers at scale: one example's world grown until its set-valued kinds hold 10^4 and 10^5
    // constituents; the factors over sets are precomputed per world, so a factor costs what a plain one does.
    const bool has_sets = std::any_of(s.kinds.begin(), s.kinds.end(), [](const Kind& k) { return k.has_entity_set(); });
    if (a.together && has_sets) {
      json::Value grown = json::Value::array();
      for (double target : {1e4, 1e5}) {
        World w = grown_world(s, ex[0]->world, target);
        double t0 = wall();
        Grounder g(m, s, w);
        const double build_s = wall() - t0;
        int sets = 0;
        for (int i = 0; i < g.space().size(); ++i) sets += s.kinds[static_cast<size_t>(g.space().kind_of(i))].has_entity_set();
        json::Value gv = json::Value::object();
        gv.set("objects", static_cast<int>(w.entities.size()));
        gv.set("constituents", g.space().size());
        gv.set("container_constituents", sets);
        gv.set("space_seconds", build_s);
        std::snprintf(line, sizeof line, "  %s grown to %zu objects: %d constituents, %d of them over sets; space and features built in %.2f s",
                      fs::path(ex[0]->source_path).filename().c_str(), w.entities.size(), g.space().size(), sets, build_s);
        out << line << "\n";
        for (Engine e : {Engine::DCG, Engine::HDCG}) {
          std::vector<double> times;
          InferenceResult r;
          for (int rep = 0; rep < std::min(3, a.repeats); ++rep) {
            r = g.infer(ex[0]->tree, e, opt, ws);
            times.push_back(r.cpu_seconds);
          }
          json::Value v = json::Value::object();
          v.set("seconds", quantile(times, 0.5));
          v.set("factor_evaluations", static_cast<double>(r.factor_evaluations));
          v.set("ns_per_factor_evaluation", r.factor_evaluations ? 1e9 * quantile(times, 0.5) / static_cast<double>(r.factor_evaluations) : 0.0);
          gv.set(to_string(e), v);
          std::snprintf(line, sizeof line, "    %-5s %9.2f ms, %lld factor evaluations (%.1f ns each)", to_string(e), quantile(times, 0.5) * 1e3,
                        r.factor_evaluations, r.factor_evaluations ? 1e9 * quantile(times, 0.5) / static_cast<double>(r.factor_evaluations) : 0.0);
          out << line << "\n";
        }
        grown.push(gv);
      }
      wl.set("grown_worlds", grown);
    }
    workloads.push(wl);
  }
  // Generated worlds of 1,000 / 10,000 / 100,000 constituents, a model trained on the bundled corpus.
  if (a.generated) {
    char line[320];
    Corpus nav = load_corpus({(fs::path(assets_dir()) / "corpus" / "navigation").string()});
    std::vector<const Example*> nav_all;
    for (const auto& e : nav.examples) nav_all.push_back(&e);
    const Schema& ns = SchemaLibrary::builtin().get("navigation");
    Model m = train(nav_all, ns, TrainOptions{});
    for (int regions : {100, 1000, 10000}) {
      GeneratorOptions go;
      go.regions = regions;
      go.seed = 42;
      go.examples = 5;
      GeneratedCorpus gc = generate_corpus(go, ns);
      if (gc.examples.empty()) continue;
      Grounder g(m, ns, gc.worlds[0]);
      Workspace ws;
      EngineOptions opt;
      opt.beam = a.beam;
      json::Value wl = json::Value::object();
      wl.set("workload", "generated-" + std::to_string(10 * regions));
      wl.set("constituents", g.space().size());
      wl.set("examples", static_cast<int>(gc.examples.size()));
      long long ev[2] = {0, 0};
      int ei = 0;
      for (Engine e : {Engine::DCG, Engine::HDCG}) {
        std::vector<double> per_ex;
        for (const auto& x : gc.examples) {
          std::vector<double> times;
          InferenceResult r;
          for (int rep = 0; rep < std::min(3, a.repeats); ++rep) {
            r = g.infer(x.tree, e, opt, ws);
            times.push_back(r.cpu_seconds);
          }
          per_ex.push_back(quantile(times, 0.5));
          ev[ei] += r.factor_evaluations;
        }
        json::Value v = json::Value::object();
        v.set("median_seconds_per_example", quantile(per_ex, 0.5));
        v.set("max_seconds_per_example", quantile(per_ex, 1.0));
        v.set("factor_evaluations", static_cast<double>(ev[ei]));
        wl.set(to_string(e), v);
        std::snprintf(line, sizeof line, "  %-5s median %10.2f ms/example (max %.2f); %lld factor evaluations",
                      to_string(e), quantile(per_ex, 0.5) * 1e3, quantile(per_ex, 1.0) * 1e3, ev[ei]);
        if (ei == 0) out << "generated world of " << g.space().size() << " constituents (" << regions << " regions), "
                         << gc.examples.size() << " examples:\n";
        out << line << "\n";
        ++ei;
      }
      double ratio = ev[0] ? static_cast<double>(ev[1]) / static_cast<double>(ev[0]) : 0;
      wl.set("hdcg_over_dcg_factor_evaluations", ratio);
      std::snprintf(line, sizeof line, "  HDCG needs %.4f of DCG's factor evaluations (1/%.0f)", ratio, ratio > 0 ? 1 / ratio : 0);
      out << line << "\n";
      // The factor evaluation alone: scores of every constituent in one context, repeated.
      {
        const CompiledSpace& cs = g.compiled_symbols();
        PhraseFeatures pf = phrase_features(gc.examples[0].tree, lookup(m.symbols.lang), cs);
        begin_phrase(m.symbols, cs, pf, ws);
        std::vector<int> child = {0};
        begin_context(cs, {&child}, ws);
        double sink = 0, t0 = wall();
        const int reps = 20;
        for (int rep = 0; rep < reps; ++rep)
          for (int i = 0; i < cs.size(); ++i) sink += item_score(cs, i, ws);
        double ns_each = 1e9 * (wall() - t0) / (static_cast<double>(reps) * cs.size());
        wl.set("ns_per_factor_evaluation_alone", ns_each);
        std::snprintf(line, sizeof line, "  one factor evaluation alone: %.1f ns (checksum %.3g)", ns_each, sink);
        out << line << "\n";
      }
      workloads.push(wl);
    }
  }
  if (a.json) {
    json::Value v = json::Value::object();
    v.set("beam", a.beam);
    v.set("repeats", a.repeats);
    v.set("workloads", workloads);
    json_out << json::write_json(v);
  }
  return 0;
}

}  // namespace hdcg::cli
