// panels.cpp — the panel table: one row per panel.
#include "viz/annotation_panel.h"
#include "viz/corpus_panel.h"
#include "viz/evaluation_panel.h"
#include "viz/guide_panel.h"
#include "viz/inference_panel.h"
#include "viz/map_canvas.h"
#include "viz/panel.h"
#include "viz/queue_panel.h"
#include "viz/training_panel.h"
#include "viz/tree_panel.h"
#include "viz/world_inspector.h"

namespace hdcg::viz {

template <class P>
static std::unique_ptr<Panel> make() {
  return std::make_unique<P>();
}

const std::vector<PanelSpec>& panel_table() {
  static const std::vector<PanelSpec> table = {
      {"corpus", "Corpus", Area::Left, true, "the corpus's examples: filter, sort, open one", make<CorpusPanel>},
      {"queue", "Queue", Area::Left, true, "the annotation queue: sentences ranked by the model's doubt, next (Ctrl+Enter), skip, progress", make<QueuePanel>},
      {"map", "World map", Area::Centre, true, "the world: add, select, move, resize, rotate", make<MapCanvas>},
      {"inference", "Inference", Area::Centre, true, "DCG and HDCG side by side on the open tree: factor graphs, beams, rule sets, stepping", make<InferencePanel>},
      {"tree", "Parse tree", Area::Bottom, true, "type the instruction, pick a parse, correct the tree (retag, relabel, group, dissolve, PTB text)", make<TreePanel>},
      {"training", "Training", Area::Bottom, true, "train the model in the background: options, live objective, cancel, model files", make<TrainingPanel>},
      {"evaluation", "Evaluation", Area::Bottom, true, "the model's accuracy per example, or cross-validation; click a row to open it", make<EvaluationPanel>},
      {"annotation", "Annotation", Area::Right, true, "the selected phrase's constituents (tick φ = true), the model's suggestions, rules, problems", make<AnnotationPanel>},
      {"inspector", "Inspector", Area::Right, true, "the selected entity, the world's problems and symbol space", make<WorldInspector>},
      {"guide", "Annotation guide", Area::Right, false, "the annotation conventions and what each checker message means (docs/annotation-guide.md)", make<GuidePanel>},
  };
  return table;
}

const PanelSpec* find_panel(const std::string& id) {
  for (const auto& p : panel_table())
    if (id == p.id) return &p;
  return nullptr;
}

std::string panel_ids() {
  std::string out;
  for (const auto& p : panel_table()) out += (out.empty() ? "" : ", ") + std::string(p.id);
  return out;
}

}  // namespace hdcg::viz
