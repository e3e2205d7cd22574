// hdcg experiment scaling|learning-curve: the paper's Figs. 9-11, headless.
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <ostream>
#include <sstream>

#include "app/cli_commands.h"
#include "app/cli_util.h"
#include "core/experiment.h"
#include "core/train.h"
#include "corpus/formats.h"
#include "corpus/generator.h"
#include "viz/svg_plot.h"

namespace hdcg::cli {

namespace fs = std::filesystem;

namespace {

const char* kColor[] = {"#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#ff7f0e"};

ExperimentProgress progress_bar(std::ostream& err) {
  bool tty = isatty(STDERR_FILENO);
  return [&err, tty](long done, long total, const std::string& what) {
    if (!tty) return true;
    int width = 30, filled = total ? static_cast<int>(width * done / total) : width;
    char buf[256];
    std::snprintf(buf, sizeof buf, "\r[%s%s] %3ld%%  %-40s", std::string(static_cast<size_t>(filled), '#').c_str(),
                  std::string(static_cast<size_t>(width - filled), ' ').c_str(), total ? 100 * done / total : 100,
                  what.c_str());
    err << buf << (done >= total ? "\n" : "") << std::flush;
    return true;
  };
}

// paper-32 from ../shared beside the source tree when the binary runs from a build folder in it; else the
// bundled navigation corpus, and the caller says so.
std::string default_corpus() {
  const std::string p = shared_h2sl_corpus("paper-32");
  return p.empty() ? (fs::path(assets_dir()) / "corpus" / "navigation").string() : p;
}

struct Group {
  std::vector<double> x, evals, cpu;
};

std::string fmt(const char* f, double a) {
  char b[64];
  std::snprintf(b, sizeof b, f, a);
  return b;
}

}  // namespace

int experiment(const ExperimentArgs& a, std::ostream& out, std::ostream& err) {
  std::string corpus_dir = a.corpus.empty() ? default_corpus() : a.corpus;
  if (a.corpus.empty() && shared_h2sl_corpus("paper-32").empty())
    err << "note: the paper's corpus (paper-32) was not found beside the source tree: running on the bundled corpus "
        << corpus_dir << "; name a corpus to run on it (hdcg experiment " << a.which << " PATH/h2sl-corpus/paper-32)\n";
  std::error_code ec;
  fs::create_directories(a.out_dir, ec);
  if (!fs::is_directory(a.out_dir)) {
    err << "error: cannot create output folder '" << a.out_dir << "'\n";
    return kUnwritable;
  }
  int failed = 0;
  Corpus c = load_corpus({corpus_dir});
  for (const auto& i : c.issues) {
    if (!i.skipped) ++failed;
    err << to_string(i) << "\n";
  }
  if (failed || c.examples.empty()) {
    err << "error: no usable corpus at '" << corpus_dir << "'\n";
    return failed ? load_failure(c) : kBadInput;
  }
  const Schema& s = SchemaLibrary::builtin().get(c.examples[0]);
  std::vector<const Example*> all;
  for (const auto& e : c.examples) all.push_back(&e);
  auto bar = progress_bar(err);
  std::ostringstream summary;
  // Each claim once, machine-readable in <which>-claims.csv: holds, does not hold, or undetermined when the
  // fits cannot carry it (`why_not`): for comparisons of fitted values, a difference within two standard
  // errors; for G3's growth, a semi-log fit with r2 below kMinR2.
  constexpr double kMinR2 = 0.7;
  std::ostringstream claims;
  claims << "claim,outcome,detail\n";
  auto claim = [&](const std::string& what, bool holds, const std::string& detail, const std::string& why_not) {
    std::string outcome = why_not.empty() ? (holds ? "holds" : "does not hold") : "undetermined";
    std::string why = detail + (why_not.empty() ? "" : "; " + why_not + ": the fits cannot carry the claim");
    summary << "  claim: " << what << ": " << outcome << " (" << why << ")\n";
    claims << "\"" << what << "\"," << outcome << ",\"" << why << "\"\n";
  };
  // Two fitted values differ when their difference exceeds twice its standard error.
  auto within_noise = [&](double x, double se_x, double y, double se_y) {
    double se = std::sqrt(se_x * se_x + se_y * se_y);
    if (!std::isfinite(se)) return std::string("fewer than 3 points");
    if (std::fabs(x - y) > 2 * se) return std::string();
    return "difference " + fmt("%.3f", std::fabs(x - y)) + " within 2 standard errors (" + fmt("%.3f", 2 * se) + ")";
  };
  summary << "corpus: " << corpus_dir << " (" << c.examples.size() << " examples)\n";

  if (a.which == "scaling") {
    Model m = train(all, s, TrainOptions{});
    ScalingOptions so;
    so.seed = a.seed;
    so.repeats = a.repeats > 0 ? a.repeats : (a.quick ? 2 : 5);
    so.subset_sizes = a.quick ? std::vector<int>{1, 2, 4} : std::vector<int>{1, 2, 4, 8, 16, 32};
    so.g3_max_groundings = a.quick ? 10 : 14;
    so.rule_threshold = a.rule_threshold;
    so.allow_empty_root = a.allow_empty_root;
    std::vector<ScalingRow> rows = run_scaling(c.examples, s, m, so, bar);
    // Generated worlds, with a model trained on the bundled navigation corpus.
    Corpus nav = load_corpus({(fs::path(assets_dir()) / "corpus" / "navigation").string()});
    std::vector<const Example*> nav_all;
    for (const auto& e : nav.examples) nav_all.push_back(&e);
    const Schema& ns = SchemaLibrary::builtin().get("navigation");
    if (!nav_all.empty()) {
      Model nm = train(nav_all, ns, TrainOptions{});
      std::vector<int> sizes = a.quick ? std::vector<int>{10, 30} : std::vector<int>{10, 30, 100, 300, 1000, 3000, 10000};
      std::vector<std::pair<int, std::vector<Example>>> worlds;
      for (int n : sizes) {
        GeneratorOptions go;
        go.regions = n;
        go.seed = a.seed + static_cast<uint64_t>(n);
        go.examples = a.quick ? 2 : 4;
        go.prefix = "scale" + std::to_string(n);
        worlds.push_back({n, generate_corpus(go, ns).examples});
      }
      auto gen = run_scaling_generated(worlds, ns, nm, so, bar);
      rows.insert(rows.end(), gen.begin(), gen.end());
    }
    // CSV.
    std::ostringstream csv;
    csv << "source,engine,subset_size,repeat,example,groundings,phrases,factor_evaluations,cpu_seconds,"
           "factor_evaluations_per_phrase,cpu_seconds_per_phrase,root_correct\n";
    for (const auto& r : rows) {
      csv << r.source << "," << r.engine << "," << r.subset_size << "," << r.repeat << "," << r.example << ","
          << r.groundings << "," << r.phrases << "," << r.factor_evaluations << "," << fmt("%.9g", r.cpu_seconds) << ","
          << fmt("%.9g", static_cast<double>(r.factor_evaluations) / r.phrases) << ","
          << fmt("%.9g", r.cpu_seconds / r.phrases) << "," << r.root_correct << "\n";
    }
    // The cost with the accuracy it was obtained at: per source and engine, and HDCG's factor evaluations
    // against DCG's per generated world size.
    summary << "HDCG rule threshold " << fmt("%g", so.rule_threshold) << (so.rule_threshold == 0 ? " (the paper's method)" : " (an addition to the paper's method; 0 is the paper's)")
            << "\n"
            << (so.allow_empty_root ? "an empty root when it is the most probable (the paper's method)\n"
                                    : "a root that grounds to something when the search kept one and no training root is empty (an addition to the paper's "
                                      "method; --allow-empty-root is the paper's)\n");
    for (const std::string& src : {std::string("corpus"), std::string("generated")}) {
      std::map<std::string, std::pair<int, int>> acc;  // engine -> (correct, scored)
      std::map<int, std::array<double, 4>> by_size;    // size -> DCG evals, HDCG evals, DCG correct, HDCG correct
      std::map<int, int> n_at;
      for (const auto& r : rows) {
        if (r.source != src || r.root_correct < 0) continue;
        acc[r.engine].first += r.root_correct, ++acc[r.engine].second;
        if (src == "generated") {
          bool h = r.engine == "hdcg";
          by_size[r.subset_size][h ? 1 : 0] += static_cast<double>(r.factor_evaluations);
          by_size[r.subset_size][h ? 3 : 2] += r.root_correct;
          if (!h) ++n_at[r.subset_size];
        }
      }
      if (acc.empty()) continue;
      summary << src << " root accuracy";
      summary << (src == "corpus" ? " (a model trained on the whole corpus: train = test)" : " (a model trained on the bundled corpus: worlds it never saw)")
              << ":";
      for (const auto& [e, v] : acc) summary << " " << e << " " << v.first << "/" << v.second;
      summary << "\n";
      for (const auto& [n, v] : by_size)
        summary << "  " << n << " regions: HDCG/DCG factor evaluations " << fmt("%.3f", v[0] > 0 ? v[1] / v[0] : 0) << " (1/"
                << fmt("%.0f", v[1] > 0 ? v[0] / v[1] : 0) << ") at root accuracy DCG " << fmt("%.0f", v[2]) << "/" << n_at[n]
                << ", HDCG " << fmt("%.0f", v[3]) << "/" << n_at[n] << "\n";
    }
    write_file_atomic((fs::path(a.out_dir) / "scaling.csv").string(), csv.str());
    // Groups: DCG/HDCG by (source, subset size); G3 by its number of groundings.
    std::map<std::tuple<std::string, std::string, int>, Group> groups;
    std::map<std::string, std::pair<std::vector<double>, std::vector<double>>> fit_pts, fit_cpu;
    for (const auto& r : rows) {
      int key = r.engine == "g3" ? r.groundings : r.subset_size;
      Group& g = groups[{r.source, r.engine, key}];
      double e = static_cast<double>(r.factor_evaluations) / r.phrases, t = r.cpu_seconds / r.phrases;
      g.x.push_back(r.groundings);
      g.evals.push_back(e);
      g.cpu.push_back(t);
      std::string fk = r.source + "/" + r.engine;
      if (r.groundings > 0 && e > 0) {
        fit_pts[fk].first.push_back(r.engine == "g3" ? r.groundings : std::log10(r.groundings));
        fit_pts[fk].second.push_back(std::log10(e));
      }
      if (r.groundings > 0 && t > 0) {
        fit_cpu[fk].first.push_back(r.engine == "g3" ? r.groundings : std::log10(r.groundings));
        fit_cpu[fk].second.push_back(std::log10(t));
      }
    }
    auto series = [&](const std::string& source, const std::string& engine, bool cpu, const std::string& name, int color,
                      bool dashed) {
      viz::Series se;
      se.name = name;
      se.color = kColor[color];
      se.dashed = dashed;
      std::vector<std::tuple<double, double, double>> pts;
      for (const auto& [k, g] : groups) {
        if (std::get<0>(k) != source || std::get<1>(k) != engine) continue;
        const auto& ys = cpu ? g.cpu : g.evals;
        pts.push_back({mean(g.x), mean(ys), standard_error(ys)});
      }
      std::sort(pts.begin(), pts.end());
      for (auto& [x, y, e] : pts) se.x.push_back(x), se.y.push_back(y), se.error.push_back(e);
      return se;
    };
    // Fits and claims.
    auto fit_of = [&](const std::string& k, bool cpu) { auto& p = (cpu ? fit_cpu : fit_pts)[k]; return fit_line(p.first, p.second); };
    for (const std::string& src : {std::string("corpus"), std::string("generated")}) {
      LineFit d = fit_of(src + "/dcg", false), h = fit_of(src + "/hdcg", false);
      if (d.points < 2 || h.points < 2) continue;
      summary << src << " spaces, factor evaluations per phrase, log10 y = a + b log10 x:\n";
      summary << "  DCG  slope " << fmt("%.3f", d.slope) << "  intercept " << fmt("%.3f", d.intercept) << "  r2 "
              << fmt("%.3f", d.r2) << "\n";
      summary << "  HDCG slope " << fmt("%.3f", h.slope) << "  intercept " << fmt("%.3f", h.intercept) << "  r2 "
              << fmt("%.3f", h.r2) << "\n";
      if (d.slope != h.slope) {
        double xc = std::pow(10.0, (h.intercept - d.intercept) / (d.slope - h.slope));
        summary << "  crossover (fitted lines meet): " << fmt("%.0f", xc) << " groundings\n";
      }
      LineFit dc = fit_of(src + "/dcg", true), hc = fit_of(src + "/hdcg", true);
      summary << "  CPU per phrase: DCG slope " << fmt("%.3f", dc.slope) << " intercept " << fmt("%.3f", dc.intercept)
              << "; HDCG slope " << fmt("%.3f", hc.slope) << " intercept " << fmt("%.3f", hc.intercept) << "\n";
      std::string r2s = "DCG r2 " + fmt("%.3f", d.r2) + ", HDCG r2 " + fmt("%.3f", h.r2);
      claim(src + ": HDCG slope below DCG's", h.slope < d.slope,
            "slopes " + fmt("%.3f", h.slope) + " ± " + fmt("%.3f", h.slope_se) + " vs " + fmt("%.3f", d.slope) + " ± " +
                fmt("%.3f", d.slope_se) + "; " + r2s,
            within_noise(h.slope, h.slope_se, d.slope, d.slope_se));
      claim(src + ": HDCG intercept above DCG's", h.intercept > d.intercept,
            "intercepts " + fmt("%.3f", h.intercept) + " ± " + fmt("%.3f", h.intercept_se) + " vs " + fmt("%.3f", d.intercept) +
                " ± " + fmt("%.3f", d.intercept_se) + "; " + r2s,
            within_noise(h.intercept, h.intercept_se, d.intercept, d.intercept_se));
    }
    {
      auto& p = fit_pts["corpus/g3"];
      if (p.first.size() >= 2) {
        LineFit semi = fit_line(p.first, p.second);
        std::vector<double> lx;
        for (double x : p.first) lx.push_back(std::log10(x));
        LineFit loglog = fit_line(lx, p.second);
        summary << "G3, factor evaluations per phrase: log10 y = " << fmt("%.3f", semi.intercept) << " + "
                << fmt("%.3f", semi.slope) << " x (x groundings; ×" << fmt("%.2f", std::pow(10.0, semi.slope))
                << " per grounding), r2 " << fmt("%.3f", semi.r2) << " (log-log r2 " << fmt("%.3f", loglog.r2) << ")\n";
        claim("G3 exponential", semi.slope > 0.2 && semi.r2 >= loglog.r2,
              "semi-log slope " + fmt("%.3f", semi.slope) + " > 0.2, r2 " + fmt("%.3f", semi.r2) + " vs log-log " + fmt("%.3f", loglog.r2),
              semi.r2 < kMinR2 ? "the semi-log fit has r2 " + fmt("%.3f", semi.r2) + " < " + fmt("%.1f", kMinR2) : "");
      }
    }
    // Plots (SVG).
    for (bool cpu : {true, false}) {
      viz::PlotSpec p;
      p.title = cpu ? "Fig. 9: runtime per phrase" : "Fig. 10: factor evaluations per phrase";
      p.x_label = "individual groundings";
      p.y_label = cpu ? "CPU seconds per phrase" : "factor evaluations per phrase";
      p.log_x = p.log_y = true;
      p.width = 820;
      p.series.push_back(series("corpus", "g3", cpu, "G3", 2, false));
      p.series.push_back(series("corpus", "dcg", cpu, "DCG", 0, false));
      p.series.push_back(series("corpus", "hdcg", cpu, "HDCG", 1, false));
      p.series.push_back(series("generated", "dcg", cpu, "DCG, generated", 0, true));
      p.series.push_back(series("generated", "hdcg", cpu, "HDCG, generated", 1, true));
      p.series.erase(std::remove_if(p.series.begin(), p.series.end(), [](const viz::Series& x) { return x.x.empty(); }),
                     p.series.end());
      p.notes = {"error bars: standard error", fs::path(corpus_dir).filename().string() + ", beam 4"};
      write_file_atomic((fs::path(a.out_dir) / (cpu ? "fig9-runtime.svg" : "fig10-factor-evaluations.svg")).string(),
                        viz::render_svg(p));
    }
    summary << "wrote scaling.csv, fig9-runtime.svg, fig10-factor-evaluations.svg to " << a.out_dir << "\n";
  } else if (a.which == "learning-curve") {
    LearningOptions lo;
    lo.seed = a.seed;
    lo.repeats = a.repeats > 0 ? a.repeats : (a.quick ? 1 : 3);
    if (a.quick) lo.percents = {0, 50, 100};
    auto rows = run_learning_curve(c.examples, s, lo, bar);
    std::ostringstream csv;
    csv << "percent,repeat,engine,train_examples,correct,tested,accuracy\n";
    std::map<std::pair<std::string, int>, std::vector<double>> acc;
    for (const auto& r : rows) {
      double v = r.tested ? static_cast<double>(r.correct) / r.tested : 0;
      csv << r.percent << "," << r.repeat << "," << r.engine << "," << r.train_examples << "," << r.correct << ","
          << r.tested << "," << fmt("%.6f", v) << "\n";
      acc[{r.engine, r.percent}].push_back(100 * v);
    }
    write_file_atomic((fs::path(a.out_dir) / "learning-curve.csv").string(), csv.str());
    viz::PlotSpec p;
    p.title = "Fig. 11: accuracy vs training data";
    p.x_label = "% of the corpus used for training";
    p.y_label = "% of examples inferred correctly";
    int ci = 0;
    double diff = 0, maxdiff = 0;
    int points = 0;
    for (const char* e : {"dcg", "hdcg"}) {
      viz::Series se;
      se.name = std::string(e) == "dcg" ? "DCG" : "HDCG";
      se.color = kColor[ci++];
      for (const auto& [k, v] : acc)
        if (k.first == e) se.x.push_back(k.second), se.y.push_back(mean(v)), se.error.push_back(standard_error(v));
      p.series.push_back(se);
    }
    summary << "accuracy (mean ± standard error over repeats), tested on the whole corpus:\n";
    for (size_t i = 0; i < p.series[0].x.size() && i < p.series[1].x.size(); ++i) {
      summary << "  " << fmt("%3.0f", p.series[0].x[i]) << "%: DCG " << fmt("%5.1f", p.series[0].y[i]) << " ± "
              << fmt("%.1f", p.series[0].error[i]) << "   HDCG " << fmt("%5.1f", p.series[1].y[i]) << " ± "
              << fmt("%.1f", p.series[1].error[i]) << "\n";
      double d = p.series[1].y[i] - p.series[0].y[i];
      diff += d, maxdiff = std::max(maxdiff, std::fabs(d)), ++points;
    }
    if (points) {
      summary << "  mean HDCG − DCG: " << fmt("%.1f", diff / points) << " points; largest gap " << fmt("%.1f", maxdiff)
              << " points\n";
      claim("HDCG accuracy within 5 points of DCG on average", std::fabs(diff / points) <= 5,
            "mean difference " + fmt("%.1f", diff / points) + " points over " + std::to_string(points) + " training sizes", "");
    }
    p.notes = {"error bars: standard error", fs::path(corpus_dir).filename().string()};
    write_file_atomic((fs::path(a.out_dir) / "fig11-learning-curve.svg").string(), viz::render_svg(p));
    summary << "wrote learning-curve.csv, fig11-learning-curve.svg to " << a.out_dir << "\n";
  } else {
    err << "error: unknown experiment '" << a.which << "' (scaling or learning-curve)\n";
    return kBadInput;
  }
  write_file_atomic((fs::path(a.out_dir) / (a.which + "-summary.txt")).string(), summary.str());
  write_file_atomic((fs::path(a.out_dir) / (a.which + "-claims.csv")).string(), claims.str());
  out << summary.str();
  return 0;
}

}  // namespace hdcg::cli
