// hdcg queue new|rank|status|simulate: the annotation queue, headless.
// Printing only: the queue is corpus/queue.h, its ranking annotator/annotation_queue.h, the
// simulation core/experiment.h.
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <ostream>
#include <sstream>

#include "annotator/annotation_queue.h"
#include "app/cli_commands.h"
#include "app/cli_util.h"
#include "core/experiment.h"
#include "corpus/formats.h"
#include "corpus/json.h"
#include "viz/svg_plot.h"

namespace hdcg::cli {

namespace fs = std::filesystem;

namespace {

std::string qfmt(const char* f, double a) {
  char b[64];
  std::snprintf(b, sizeof b, f, a);
  return b;
}

json::Value uncertainty_json(const Uncertainty& u) {
  json::Value v = json::Value::object();
  v.set("score", u.score);
  v.set("parse_doubt", u.parse_doubt);
  v.set("margin_doubt", u.margin_doubt);
  v.set("disagreement", u.disagreement);
  v.set("empty_root", u.empty_root);
  v.set("answer", u.answer);
  if (!u.found) v.set("problem", u.problem);
  return v;
}

int queue_new(const QueueArgs& a, std::ostream& out, std::ostream& err) {
  if (a.from.empty() || a.out.empty()) {
    err << "error: queue new needs --from FILE.txt and --out Q.json\n";
    return kBadInput;
  }
  if (std::error_code ec; !a.force && fs::exists(a.out, ec)) {
    err << "error: refusing to write " << a.out << ": the file exists (give --force to replace it)\n";
    return kBadInput;
  }
  if (std::error_code ec; fs::exists(a.out, ec) && fs::exists(a.from, ec) && fs::equivalent(a.out, a.from, ec)) {
    err << "error: refusing to write " << a.out << ": it is the sentences the queue is made from (--from); choose another --out\n";
    return kBadInput;
  }
  if (std::string why = overwrite_problem(a.out, {a.world}, a.force); !why.empty()) {
    err << "error: " << why << "\n";
    return kBadInput;
  }
  if (std::error_code ec; !a.world.empty() && !fs::exists(a.world, ec)) {
    err << "error: --world " << a.world << ": no such file\n";
    return kUnreadable;
  }
  std::vector<std::string> warnings;
  Queue q = queue_from_text(a.from, read_file(a.from), fs::path(a.from).parent_path().string(), a.world, &warnings);
  q.seed = a.seed;
  for (const auto& w : warnings) err << "warning: " << w << "\n";
  if (fs::path parent = fs::path(a.out).parent_path(); !parent.empty()) fs::create_directories(parent);
  write_file_atomic(a.out, write_queue(q, a.out));
  std::map<std::string, int> worlds;
  for (const auto& e : q.entries) ++worlds[e.world];
  out << "wrote " << a.out << ": " << q.entries.size() << " sentence(s) on " << worlds.size() << " world(s)";
  if (!warnings.empty()) out << "; " << warnings.size() << " duplicate(s) queued once";
  out << "\n";
  return 0;
}

int queue_rank(const QueueArgs& a, std::ostream& out, std::ostream& err) {
  Queue q = read_queue(a.queue, read_file(a.queue));
  Model m;
  Engine engine;
  if (int code = load_model(a.model, a.engine, m, engine, err)) return code;
  Pcfg grammar = load_grammar(a.grammar, a.corpora);
  InterruptFlag interrupted;
  QueueRanking r = rank_pending(q, m, grammar, engine, EngineOptions{}, [&](int, int) { return !interrupted.raised(); });
  if (r.stopped) {
    err << "interrupted: " << r.scores.size() << " sentence(s) scored; nothing written\n";
    return kInterrupted;
  }
  apply_ranking(q, r, a.model);
  if (a.save) write_file_atomic(a.queue, write_queue(q, a.queue));
  std::vector<int> order;
  for (int i : queue_order(q, QueueOrder::Score))
    if (is_pending(q.entries[static_cast<size_t>(i)].state)) order.push_back(i);
  if (a.json) {
    json::Value v = json::Value::object();
    v.set("queue", a.queue);
    v.set("model", a.model);
    v.set("engine", to_string(engine));
    v.set("pending", static_cast<int>(order.size()));
    v.set("seconds", std::round(r.seconds * 1000) / 1000);
    json::Value rows = json::Value::array();
    for (int i : order) {
      const QueueEntry& e = q.entries[static_cast<size_t>(i)];
      json::Value row = json::Value::object();
      row.set("id", e.id);
      row.set("sentence", e.sentence);
      row.set("world", e.world);
      row.set("uncertainty", uncertainty_json(*e.score));
      rows.push(std::move(row));
    }
    v.set("order", std::move(rows));
    out << json::write_json(v);
  } else {
    out << "rank     id  score  parse margin  engines empty  answer / sentence\n";
    int k = 0;
    for (int i : order) {
      const QueueEntry& e = q.entries[static_cast<size_t>(i)];
      const Uncertainty& u = *e.score;
      char line[128];
      std::snprintf(line, sizeof line, "%4d %6d  %.3f  %.3f  %.3f  %-7s %-5s  ", ++k, e.id, u.score, u.parse_doubt, u.margin_doubt,
                    u.disagreement > 0 ? "differ" : "agree", u.empty_root > 0 ? "yes" : "no");
      out << line << (u.found ? (u.answer.empty() ? "(nothing)" : u.answer) : "(" + u.problem + ")") << "\n"
          << std::string(48, ' ') << "\"" << e.sentence << "\"\n";
    }
    out << order.size() << " pending sentence(s) ranked by uncertainty in " << qfmt("%.1f", r.seconds) << " s with "
        << to_string(engine) << (a.save ? "; scores written to " + a.queue : std::string("; --save writes the scores into the queue"))
        << "\n";
  }
  if (r.unreadable) err << "warning: " << r.unreadable << " sentence(s) on a world that cannot be used: scored 1, with the reason\n";
  return 0;
}

int queue_status(const QueueArgs& a, std::ostream& out, std::ostream& err) {
  Queue q = read_queue(a.queue, read_file(a.queue));
  QueueProgress p = queue_progress(q);
  int missing = 0;
  for (const auto& e : q.entries) {
    std::error_code ec;
    if (is_done(e.state) && !fs::exists(e.example, ec)) {
      ++missing;
      err << "warning: " << a.queue << ": entry " << e.id << " is " << to_string(e.state) << " but its example " << e.example
          << " is missing\n";
    }
  }
  if (a.json) {
    json::Value v = json::Value::object();
    v.set("queue", a.queue);
    v.set("total", p.total);
    v.set("new", p.fresh);
    v.set("suggested", p.suggested);
    v.set("annotated", p.annotated);
    v.set("reviewed", p.reviewed);
    v.set("skipped", p.skipped);
    v.set("scored", p.scored);
    v.set("scored_with", q.scored_with);
    v.set("missing_examples", missing);
    v.set("progress", progress_text(p));
    out << json::write_json(v);
  } else {
    out << a.queue << ": " << progress_text(p) << "\n"
        << "  new " << p.fresh << ", suggested " << p.suggested << ", annotated " << p.annotated << ", reviewed " << p.reviewed
        << ", skipped " << p.skipped << "\n"
        << "  scored " << p.scored << (q.scored_with.empty() ? std::string() : " (with " + q.scored_with + ")") << "\n";
    int next = next_pending(q, QueueOrder::Score);
    if (next >= 0) out << "  next by score: " << q.entries[static_cast<size_t>(next)].id << " \"" << q.entries[static_cast<size_t>(next)].sentence << "\"\n";
  }
  return missing ? kBadInput : 0;
}

int queue_simulate(const QueueArgs& a, std::ostream& out, std::ostream& err) {
  if (a.corpora.empty()) {
    err << "error: queue simulate needs a corpus folder\n";
    return kBadInput;
  }
  Corpus c = load_corpus(a.corpora);
  int failed = 0;
  for (const auto& i : c.issues) {
    if (!i.skipped) ++failed;
    err << to_string(i) << "\n";
  }
  if (failed || c.examples.empty()) {
    err << "error: no usable corpus in the folders given\n";
    return failed ? load_failure(c) : kBadInput;
  }
  const Schema& s = SchemaLibrary::builtin().get(c.examples[0]);
  QueueSimulationOptions o;
  o.seeds.clear();
  for (int i = 0; i < a.seeds; ++i) o.seeds.push_back(a.seed + static_cast<uint64_t>(i));
  o.batch = a.batch, o.start = a.start, o.test_share = a.test_share;
  fs::create_directories(a.out_dir);
  InterruptFlag interrupted;
  const bool tty = isatty(STDERR_FILENO);
  auto rows = run_queue_simulation(c.examples, s, o, [&](long done, long total, const std::string& what) {
    if (tty) err << "\r[" << done << "/" << total << "] " << what << "          " << std::flush;
    return !interrupted.raised();
  });
  if (tty) err << "\n";
  std::ostringstream csv;
  csv << "strategy,seed,annotated,tested,dcg_correct,hdcg_correct,hdcg_accuracy,train_seconds,rank_seconds\n";
  std::map<std::string, std::map<int, std::vector<double>>> acc;  // strategy -> annotated -> HDCG accuracies
  for (const auto& r : rows) {
    double v = r.tested ? 100.0 * r.hdcg_correct / r.tested : 0;
    csv << r.strategy << "," << r.seed << "," << r.annotated << "," << r.tested << "," << r.dcg_correct << "," << r.hdcg_correct
        << "," << qfmt("%.4f", v) << "," << qfmt("%.3f", r.train_seconds) << "," << qfmt("%.3f", r.rank_seconds) << "\n";
    acc[r.strategy][r.annotated].push_back(v);
  }
  write_file_atomic((fs::path(a.out_dir) / "queue-simulation.csv").string(), csv.str());
  viz::PlotSpec p;
  std::string name;
  for (const auto& d : a.corpora) name += (name.empty() ? "" : " + ") + fs::path(d).lexically_normal().filename().string();
  p.title = "Annotation queue simulation: " + name;
  p.x_label = "examples annotated (trained on)";
  p.y_label = "% of held-out examples, root correct";
  p.width = 820;
  const char* colors[] = {"#d62728", "#1f77b4", "#2ca02c"};
  int ci = 0;
  std::ostringstream summary;
  summary << name << ": " << c.examples.size() << " examples; " << a.seeds << " seed(s) from " << a.seed << "; "
          << qfmt("%.0f", 100 * a.test_share) << " % held out per seed; start " << a.start << ", batch " << a.batch << "\n";
  std::map<std::string, std::vector<std::pair<int, double>>> mean_curve;
  for (const auto& st : o.strategies) {
    viz::Series se;
    se.name = st;
    se.color = colors[ci++ % 3];
    se.dashed = st == "order";
    for (const auto& [n, v] : acc[st]) {
      se.x.push_back(n), se.y.push_back(mean(v)), se.error.push_back(standard_error(v));
      mean_curve[st].push_back({n, mean(v)});
    }
    p.series.push_back(se);
    summary << "  " << st << ":";
    for (size_t i = 0; i < se.x.size(); ++i) summary << " " << se.x[i] << "→" << qfmt("%.1f", se.y[i]);
    summary << "\n";
  }
  const auto& rnd = mean_curve["random"];
  const auto& unc = mean_curve["uncertainty"];
  if (!rnd.empty() && !unc.empty()) {
    const double target = rnd.back().second;
    const int all = rnd.back().first;
    int needed = -1;
    for (const auto& [n, v] : unc)
      if (v >= target - 1e-9) {
        needed = n;
        break;
      }
    if (needed >= 0)
      summary << "  uncertainty reaches random order's accuracy with every pool example (" << qfmt("%.1f", target) << " % at " << all
              << ") with " << needed << " annotated (" << qfmt("%.0f", 100.0 * needed / all) << " %)\n";
    else
      summary << "  uncertainty never reaches random order's final accuracy (" << qfmt("%.1f", target) << " % at " << all << ")\n";
    // The area under each curve (mean accuracy over the points): one number per strategy.
    for (const auto& [st, curve] : mean_curve) {
      double sum = 0;
      for (const auto& pt : curve) sum += pt.second;
      summary << "  mean accuracy over the curve, " << st << ": " << qfmt("%.1f", sum / static_cast<double>(curve.size())) << " %\n";
    }
  }
  p.notes = {"mean ± standard error over seeds", "HDCG, gold trees, fixed λ"};
  write_file_atomic((fs::path(a.out_dir) / "queue-simulation.svg").string(), viz::render_svg(p));
  write_file_atomic((fs::path(a.out_dir) / "queue-simulation-summary.txt").string(), summary.str());
  out << summary.str() << "wrote queue-simulation.csv, queue-simulation.svg, queue-simulation-summary.txt to " << a.out_dir << "\n";
  return interrupted.raised() ? kInterrupted : 0;
}

}  // namespace

int queue(const QueueArgs& a, std::ostream& out, std::ostream& err) {
  return reporting(err, [&]() -> int {
    if (a.which == "new") return queue_new(a, out, err);
    if (a.which == "rank") return queue_rank(a, out, err);
    if (a.which == "status") return queue_status(a, out, err);
    if (a.which == "simulate") return queue_simulate(a, out, err);
    err << "error: unknown queue command '" << a.which << "' (new, rank, status or simulate)\n";
    return kBadInput;
  });
}

}  // namespace hdcg::cli
