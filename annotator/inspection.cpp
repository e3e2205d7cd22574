#include "annotator/inspection.h"

#include <algorithm>

#include "annotator/annotation.h"

namespace hdcg {

namespace {

EngineRun run(const Grounder& g, const Phrase& tree, Engine e, EngineOptions opt) {
  EngineRun r;
  r.engine = e;
  opt.trace = true;
  if (opt.trace_factor_limit == 0) opt.trace_factor_limit = kInspectorFactorEvents;
  try {
    Workspace ws;
    EngineOptions quiet = opt;
    quiet.trace = false;  // timed without the trace, whose recording costs more than the search on large spaces
    r.untraced_cpu_seconds = g.infer(tree, e, quiet, ws).cpu_seconds;
    r.result = g.infer(tree, e, opt, ws);
  } catch (const EngineError& err) {
    r.error = err.what();
    return r;
  } catch (const BudgetExceeded& err) {
    r.error = err.what();
    return r;
  }
  const auto& ev = r.result->trace.events;
  for (size_t i = 0; i < ev.size(); ++i)
    if (const auto* b = std::get_if<TraceBeam>(&ev[i])) r.steps.push_back({b->pass, b->phrase, i});
    else if (std::holds_alternative<TraceFactor>(ev[i])) r.factors.push_back(i);
  return r;
}

}  // namespace

const TraceBeam* EngineRun::beam_after(size_t k, int phrase, int pass) const {
  if (!result) return nullptr;
  const TraceBeam* found = nullptr;
  for (size_t s = 0; s < k && s < steps.size(); ++s)
    if (steps[s].phrase == phrase && steps[s].pass == pass) found = &std::get<TraceBeam>(result->trace.events[steps[s].event]);
  return found;
}

size_t EngineRun::steps_before(size_t event) const {
  return static_cast<size_t>(std::lower_bound(steps.begin(), steps.end(), event, [](const Step& s, size_t e) { return s.event < e; }) -
                             steps.begin());
}

int EngineRun::pass_of_step(size_t k) const { return k == 0 || steps.empty() ? 0 : steps[std::min(k, steps.size()) - 1].pass; }

int Inspection::index_of(const PhrasePath& p) const {
  auto it = std::find(paths.begin(), paths.end(), p);
  return it == paths.end() ? -1 : static_cast<int>(it - paths.begin());
}

std::vector<int> Inspection::differences() const {
  std::vector<int> out;
  if (!dcg.result || !hdcg.result) return out;
  for (size_t j = 0; j < dcg.result->phrases.size() && j < hdcg.result->phrases.size(); ++j)
    if (dcg.result->phrases[j].chosen != hdcg.result->phrases[j].chosen) out.push_back(static_cast<int>(j));
  return out;
}

Inspection inspect(std::shared_ptr<const Model> m, const Schema& s, const World& w, const Phrase& tree, const EngineOptions& opt) {
  Inspection in;
  in.grounder = std::make_shared<const Grounder>(std::move(m), s, w);
  in.tree = tree;
  in.tree.visit_postorder_mut([](Phrase& p) { p.groundings.clear(), p.rules.clear(); });  // the engines read the structure only
  in.paths = phrase_paths_postorder(in.tree);
  in.children = postorder_children(in.tree);
  in.dcg = run(*in.grounder, in.tree, Engine::DCG, opt);
  in.hdcg = run(*in.grounder, in.tree, Engine::HDCG, opt);
  return in;
}

}  // namespace hdcg
