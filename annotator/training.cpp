#include "annotator/training.h"

#include <algorithm>
#include <cctype>
#include <chrono>
#include <filesystem>

#include "core/train_options.h"
#include "corpus/formats.h"

namespace hdcg {

static bool matches(const CorpusEntry& e, const std::string& filter) {
  return filter.empty() || to_lower(e.example.instruction).find(to_lower(filter)) != std::string::npos;
}

std::vector<int> training_entries(const CorpusSnapshot& c, const TrainingSelection& sel) {
  std::vector<int> out;
  for (size_t i = 0; i < c.entries.size(); ++i) {
    bool held_out = sel.exclude_every > 0 && (i + 1) % static_cast<size_t>(sel.exclude_every) == 0;
    if (!held_out && matches(c.entries[i], sel.filter)) out.push_back(static_cast<int>(i));
  }
  return out;
}

std::vector<int> held_out_entries(const CorpusSnapshot& c, const TrainingSelection& sel) {
  std::vector<int> out;
  if (sel.exclude_every <= 0) return out;
  for (size_t i = 0; i < c.entries.size(); ++i)
    if ((i + 1) % static_cast<size_t>(sel.exclude_every) == 0 && matches(c.entries[i], sel.filter)) out.push_back(static_cast<int>(i));
  return out;
}

void TrainingCurve::add(const CurvePoint& p) {
  std::lock_guard<std::mutex> l(m_);
  points_.push_back(p);
}

std::vector<CurvePoint> TrainingCurve::points() const {
  std::lock_guard<std::mutex> l(m_);
  return points_;
}

size_t TrainingCurve::size() const {
  std::lock_guard<std::mutex> l(m_);
  return points_.size();
}

// The examples of `entries` and their one schema; "" or why they cannot be used together.
static std::string one_schema(const CorpusSnapshot& c, const std::vector<int>& entries, const Schema*& schema) {
  schema = nullptr;
  if (entries.empty()) return "no examples to use (open a corpus, or loosen the selection)";
  const std::string& name = c.entries[static_cast<size_t>(entries[0])].example.schema;
  for (int i : entries)
    if (c.entries[static_cast<size_t>(i)].example.schema != name)
      return c.entries[static_cast<size_t>(i)].example.source_path + " uses schema '" + c.entries[static_cast<size_t>(i)].example.schema +
             "', the others '" + name + "': one schema at a time";
  schema = SchemaLibrary::builtin().find(name);
  return schema ? "" : "unknown schema '" + name + "'";
}

std::string start_training(Session& s, const TrainOptions& opt, const TrainingSelection& sel, std::shared_ptr<TrainingCurve> curve,
                           std::function<void(Session&, std::shared_ptr<const TrainingOutcome>)> on_done) {
  auto refuse = [&](const std::string& why) {
    s.status.error("not trained: " + why);
    return "not trained: " + why;
  };
  if (s.task_running("training")) return refuse("training is already running");
  if (std::string why = options_problem(opt); !why.empty()) return refuse(why);
  auto corpus = s.corpus();
  std::vector<int> entries = training_entries(*corpus, sel);
  const Schema* schema = nullptr;
  if (std::string why = one_schema(*corpus, entries, schema); !why.empty()) return refuse(why);
  if (!curve) curve = std::make_shared<TrainingCurve>();
  s.status.info("training on " + std::to_string(entries.size()) + " examples");
  s.run<TrainingOutcome>(
      "training",
      [corpus, entries, schema, opt, curve](JobControl& c) {
        std::vector<const Example*> examples;
        for (int i : entries) examples.push_back(&corpus->entries[static_cast<size_t>(i)].example);
        auto t0 = std::chrono::steady_clock::now();
        const double phases = opt.train_rules ? 2 : 1;
        ProgressFn progress = [&](const TrainProgress& p) {
          int model = p.model[0] == 'r' ? 1 : 0;
          double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
          curve->add({model, p.iteration, p.objective, p.gradient_norm, secs, p.fraction});
          const float within = static_cast<float>(p.fraction);
          c.report(static_cast<float>((model + within) / phases),
                   std::string(p.model) + " model, iteration " + std::to_string(p.iteration));
          return !c.cancelled();
        };
        TrainingOutcome out;
        out.examples = static_cast<int>(examples.size());
        out.model = train(examples, *schema, opt, progress, &out.symbols, &out.rules);
        return out;
      },
      [on_done, entries](Session& ss, std::shared_ptr<const TrainingOutcome> r) {
        if (r->symbols.cancelled || r->rules.cancelled) {
          ss.status.warn("training cancelled: the model stays as it was");
          return;
        }
        std::string failure = !r->symbols.failure.empty() ? r->symbols.failure : r->rules.failure;
        ss.set_model(std::make_shared<const Model>(r->model), "trained on " + std::to_string(r->examples) + " examples (not saved)", false);
        ss.set_model_trained_on(entries);
        if (!failure.empty()) ss.status.warn("trained, but the optimiser stopped early: " + failure);
        if (on_done) on_done(ss, r);
      });
  return "";
}

std::string start_evaluation(Session& s, const EvaluationRequest& req,
                             std::function<void(Session&, std::shared_ptr<const EvaluationOutcome>)> on_done) {
  auto refuse = [&](const std::string& why) {
    s.status.error("not evaluated: " + why);
    return "not evaluated: " + why;
  };
  if (s.task_running("evaluation")) return refuse("an evaluation is already running");
  if (req.engines.empty()) return refuse("choose DCG, HDCG or both");
  auto corpus = s.corpus();
  std::vector<int> entries;
  if (req.folds >= 2) {
    entries = training_entries(*corpus, TrainingSelection{0, req.selection.filter});
  } else if (req.held_out_only) {
    entries = held_out_entries(*corpus, req.selection);
    if (entries.empty()) return refuse("no held-out part: set \"exclude every K-th\" in the training options");
  } else {
    for (size_t i = 0; i < corpus->entries.size(); ++i) entries.push_back(static_cast<int>(i));
  }
  const Schema* schema = nullptr;
  if (std::string why = one_schema(*corpus, entries, schema); !why.empty()) return refuse(why);
  std::shared_ptr<const Model> model = s.model();
  if (req.folds < 2) {
    if (!model) return refuse("no model: train one (Training) or open a model file");
    if (auto why = model->check_schema(*schema)) return refuse(*why);
    for (Engine e : req.engines)
      if (e == Engine::HDCG && !model->has_rule_model())
        return refuse("the model has no rule model (trained for DCG only): HDCG needs one");
  } else if (entries.size() < static_cast<size_t>(req.folds)) {
    return refuse(std::to_string(entries.size()) + " examples cannot be split into " + std::to_string(req.folds) + " folds");
  }
  long generation = req.folds >= 2 ? 0 : s.model_generation();
  int overlap = -1;  // evaluated examples the model saw in training
  if (req.folds >= 2) overlap = 0;
  else if (const std::vector<int>* trained = s.model_trained_on()) {
    overlap = 0;
    for (int e : entries) overlap += std::binary_search(trained->begin(), trained->end(), e);
  }
  std::string name = "evaluation";
  s.run<EvaluationOutcome>(
      name,
      [corpus, entries, schema, model, req, generation, overlap](JobControl& c) {
        std::vector<const Example*> examples;
        for (int i : entries) examples.push_back(&corpus->entries[static_cast<size_t>(i)].example);
        ExperimentProgress progress = [&](long done, long total, const std::string& what) {
          c.report(total ? static_cast<float>(done) / static_cast<float>(total) : 0, what);
          return !c.cancelled();
        };
        EvaluationOutcome out;
        out.entry = entries;
        out.engines = req.engines;
        out.folds = req.folds;
        out.model_generation = generation;
        out.corpus_dir = corpus->dir;
        out.trained_on_overlap = overlap;
        out.rows = req.folds >= 2 ? cross_validate(examples, *schema, req.train, req.folds, req.engines, req.engine, progress)
                                  : evaluate(*model, *schema, examples, req.engines, req.engine, progress);
        return out;
      },
      [on_done](Session& ss, std::shared_ptr<const EvaluationOutcome> r) {
        std::string what;
        for (Engine e : r->engines) {
          EvaluationTotals t = totals(r->rows, e);
          what += std::string(what.empty() ? "" : "; ") + to_string(e) + " root " + std::to_string(t.root_correct) + "/" +
                  std::to_string(t.examples);
        }
        ss.status.info((r->folds >= 2 ? std::to_string(r->folds) + "-fold cross-validation: " : "evaluated: ") + what);
        if (on_done) on_done(ss, r);
      });
  return "";
}

std::string save_model(Session& s, const std::string& path) {
  if (!s.model()) {
    s.status.error("no model to save: train one first");
    return "no model to save";
  }
  try {
    write_model(path, *s.model());
    s.model_written(path);
  } catch (const std::exception& e) {
    s.status.error(std::string("model not saved: ") + e.what());
    return e.what();
  }
  s.status.info("saved the model to " + path);
  return "";
}

std::string open_model(Session& s, const std::string& path) {
  std::error_code ec;
  if (std::filesystem::is_regular_file(path, ec) && std::filesystem::file_size(path, ec) == 0) {
    std::string e = path + ": the file is empty, not a model";
    s.status.error(e);
    return e;
  }
  try {
    Model m = read_model(path);
    s.set_model(std::make_shared<const Model>(std::move(m)), path);
    s.model_read(path);
  } catch (const std::exception& e) {
    s.status.error(e.what());
    return e.what();
  }
  return "";
}

}  // namespace hdcg
