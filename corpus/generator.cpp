#include "corpus/generator.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <functional>
#include <optional>

#include "core/numerics.h"
#include "corpus/formats.h"

namespace hdcg {

namespace fs = std::filesystem;

namespace {

const std::vector<std::string> kTypes = {"kitchen", "hallway", "lobby",    "office", "stairs",
                                         "bathroom", "bedroom", "lab", "elevator", "closet"};

struct Say {
  std::string word, pos;
};
const std::vector<Say>& words_for(const std::string& type) {
  static const std::vector<std::pair<std::string, std::vector<Say>>> table = {
      {"kitchen", {{"kitchen", "NN"}, {"kitchenette", "NN"}}},
      {"hallway", {{"hallway", "NN"}, {"hall", "NN"}, {"corridor", "NN"}}},
      {"lobby", {{"lobby", "NN"}, {"entrance", "NN"}, {"foyer", "NN"}}},
      {"office", {{"office", "NN"}, {"study", "NN"}}},
      {"stairs", {{"stairs", "NNS"}, {"staircase", "NN"}, {"stairwell", "NN"}}},
      {"bathroom", {{"bathroom", "NN"}, {"restroom", "NN"}, {"washroom", "NN"}}},
      {"bedroom", {{"bedroom", "NN"}}},
      {"lab", {{"lab", "NN"}, {"laboratory", "NN"}}},
      {"elevator", {{"elevator", "NN"}, {"lift", "NN"}}},
      {"closet", {{"closet", "NN"}, {"storeroom", "NN"}}},
  };
  for (const auto& [t, w] : table)
    if (t == type) return w;
  static const std::vector<Say> none = {{"room", "NN"}};
  return none;
}

// A phrase whose items are given in order: words and phrases.
struct ItemB {
  std::optional<Say> word;
  std::optional<Phrase> phrase;
};
ItemB W(const std::string& w, const std::string& pos) { return {Say{w, pos}, std::nullopt}; }
ItemB P(Phrase p) { return {std::nullopt, std::move(p)}; }
Phrase make(const std::string& label, std::vector<ItemB> items, std::vector<Constituent> g = {}) {
  Phrase p;
  p.label = label;
  for (auto& it : items) {
    if (it.word) p.words.push_back({it.word->word, it.word->pos}), p.layout.push_back(true);
    else p.children.push_back(std::move(*it.phrase)), p.layout.push_back(false);
  }
  p.normalise_layout();
  p.groundings = std::move(g);
  return p;
}

Constituent C(const std::string& kind, std::vector<std::string> args) { return Constituent{kind, std::move(args)}; }

struct Gen {
  const World& w;
  Rng& rng;
  std::vector<int> regions;                          // entity indices of regions
  std::vector<std::vector<int>> by_type;             // per kTypes index
  Vec2 robot{0, 0};
  double yaw = 0;
  std::vector<Vec2> centre;
  std::vector<double> radius;
  std::vector<int> type_index;  // per entity: index into kTypes (-1 for others)

  Gen(const World& world, Rng& r) : w(world), rng(r) {
    by_type.resize(kTypes.size());
    for (const auto& e : w.entities) {
      centre.push_back(e.centre());
      radius.push_back(entity_radius(e));
      auto it = std::find(kTypes.begin(), kTypes.end(), e.type);
      type_index.push_back(it == kTypes.end() ? -1 : static_cast<int>(it - kTypes.begin()));
    }
    for (size_t e = 0; e < w.entities.size(); ++e) {
      if (w.entities[e].cls != EntityClass::Region) continue;
      auto it = std::find(kTypes.begin(), kTypes.end(), w.entities[e].type);
      if (it == kTypes.end()) continue;  // a type the generator has no words for: never spoken about
      regions.push_back(static_cast<int>(e));
      by_type[static_cast<size_t>(it - kTypes.begin())].push_back(static_cast<int>(e));
    }
    if (const Entity* rb = w.robot()) robot = {rb->position.x, rb->position.y}, yaw = yaw_of(rb->orientation);
  }

  const Entity& E(int e) const { return w.entities[static_cast<size_t>(e)]; }
  const std::vector<int>& same_type(int e) const { return by_type[static_cast<size_t>(type_index[static_cast<size_t>(e)])]; }
  double dist(int e) const {
    Vec2 c = centre[static_cast<size_t>(e)];
    return std::hypot(c.x - robot.x, c.y - robot.y);
  }
  bool holds(const std::string& rel, int a, int b) const {
    if (a == b) return false;
    return relation_holds(relation_code(rel), centre[static_cast<size_t>(a)], radius[static_cast<size_t>(a)],
                          centre[static_cast<size_t>(b)], radius[static_cast<size_t>(b)], robot, yaw);
  }

  // "the kitchen": every region of the type (the paper's ambiguous reading).
  Phrase bare_np(int e, bool adjective) {
    const Say& s = rng.pick(words_for(E(e).type));
    std::vector<ItemB> items = {W(rng.chance(0.9) ? "the" : "that", "DT")};
    if (adjective && rng.chance(0.3)) items.push_back(W(rng.pick(std::vector<std::string>{"big", "small", "main", "other"}), "JJ"));
    items.push_back(W(s.word, s.pos));
    std::vector<Constituent> g;
    for (int x : same_type(e)) g.push_back(C("region", {E(x).id}));
    return make("NP", std::move(items), std::move(g));
  }

  // A relation phrase "near the lobby" over a described reference.
  Phrase relation(const std::string& rel, Phrase ref, int r) {
    Constituent sr = C("spatial_relation", {rel, E(r).id});
    Constituent reg = C("region", {E(r).id});
    if (rel == "near") return make("PP", {W(rng.pick(std::vector<std::string>{"near", "by", "beside"}), "IN"), P(std::move(ref))}, {sr});
    if (rel == "far") return make("ADVP", {W("far", "RB"), P(make("PP", {W("from", "IN"), P(std::move(ref))}, {reg}))}, {sr});
    if (rel == "back") {
      std::vector<std::string> ws = {"behind", "beyond", "past"};
      if (E(r).type == "hallway") ws = {"down", "down", "beyond", "past"};
      return make("PP", {W(rng.pick(ws), "IN"), P(std::move(ref))}, {sr});
    }
    if (rel == "front")
      return make("PP", {W("in", "IN"), P(make("NP", {P(make("NP", {W("front", "NN")})),
                                                       P(make("PP", {W("of", "IN"), P(std::move(ref))}, {reg}))},
                                              {sr}))},
                  {sr});
    if (rel == "left" || rel == "right")
      return make("PP", {W("to", "TO"), P(make("NP", {P(make("NP", {W("the", "DT"), W(rel, "NN")})),
                                                       P(make("PP", {W("of", "IN"), P(std::move(ref))}, {reg}))},
                                              {sr}))},
                  {sr});
    if (rel == "above") return make("PP", {W("above", "IN"), P(std::move(ref))}, {sr});
    return make("PP", {W(rng.chance(0.5) ? "below" : "under", "IN"), P(std::move(ref))}, {sr});
  }

  // An NP that picks out region e alone; nullopt when none is found.
  std::optional<Phrase> describe(int e, int depth) {
    const auto& same = same_type(e);
    if (same.size() == 1) {
      Phrase np = bare_np(e, true);
      return np;
    }
    // Superlatives.
    int nearest = *std::min_element(same.begin(), same.end(), [&](int a, int b) { return dist(a) < dist(b); });
    int farthest = *std::max_element(same.begin(), same.end(), [&](int a, int b) { return dist(a) < dist(b); });
    bool super_ok = (e == nearest || e == farthest) && (depth == 0 || rng.chance(0.5));
    // Relations to a describable reference of another type.
    if (depth > 0 && (!super_ok || rng.chance(0.6))) {
      static const std::vector<std::string> rels = {"near", "far", "back", "front", "left", "right", "above", "below"};
      for (int attempt = 0; attempt < 40; ++attempt) {
        int r = regions[static_cast<size_t>(rng.below(static_cast<int>(regions.size())))];
        if (E(r).type == E(e).type) continue;
        // Hallways are mostly spoken of as "down the hall": their back.
        std::string rel = E(r).type == "hallway" && rng.chance(0.6) ? std::string("back") : rng.pick(rels);
        if (!holds(rel, e, r)) continue;
        bool unique = true;
        for (int o : same)
          if (o != e && holds(rel, o, r)) unique = false;
        if (!unique) continue;
        std::optional<Phrase> ref = describe(r, depth - 1);
        if (!ref) continue;
        Phrase head = bare_np(e, false);
        Phrase mod = relation(rel, std::move(*ref), r);
        Constituent sr = mod.groundings[0];
        if (rng.chance(0.45)) {
          // Relative clause: "the kitchen that is down the hall".
          Phrase vp = make("VP", {W("is", "VBZ"), P(std::move(mod))}, {sr});
          Phrase s = make("S", {P(std::move(vp))}, {sr});
          Phrase wh = make("WHNP", {W(rng.chance(0.6) ? "that" : "which", "WDT")});
          mod = make("SBAR", {P(std::move(wh)), P(std::move(s))}, {sr});
        }
        return make("NP", {P(std::move(head)), P(std::move(mod))}, {C("region", {E(e).id})});
      }
    }
    if (super_ok) {
      std::vector<std::string> ws = e == nearest ? std::vector<std::string>{"nearest", "closest"} : std::vector<std::string>{"farthest", "furthest"};
      const Say& s = rng.pick(words_for(E(e).type));
      return make("NP", {W("the", "DT"), W(rng.pick(ws), "JJS"), W(s.word, s.pos)}, {C("region", {E(e).id})});
    }
    return std::nullopt;
  }

  // A whole instruction with goal(s) at the root.
  std::optional<Phrase> instruction() {
    std::vector<int> targets;
    std::vector<Phrase> nps;
    int n_targets = rng.chance(0.15) ? 2 : 1;
    for (int attempt = 0; attempt < 60 && static_cast<int>(targets.size()) < n_targets; ++attempt) {
      int t = regions[static_cast<size_t>(rng.below(static_cast<int>(regions.size())))];
      if (E(t).type == "hallway" && rng.chance(0.5)) continue;
      if (std::find(targets.begin(), targets.end(), t) != targets.end()) continue;
      if (dist(t) < 1e-9) continue;  // never "go to" the region the robot stands in
      auto np = describe(t, rng.chance(0.25) ? 2 : 1);
      if (!np) continue;
      targets.push_back(t);
      nps.push_back(std::move(*np));
    }
    if (static_cast<int>(targets.size()) < n_targets) return std::nullopt;
    std::vector<Constituent> regs, goals;
    for (int t : targets) regs.push_back(C("region", {E(t).id})), goals.push_back(C("goal", {E(t).id}));
    Phrase obj = nps.size() == 1 ? std::move(nps[0])
                                 : make("NP", {P(std::move(nps[0])), W("and", "CC"), P(std::move(nps[1]))}, regs);
    static const std::vector<std::string> to_verbs = {"go",     "walk",   "drive", "head",     "move",  "proceed",
                                                      "navigate", "travel", "run",   "hurry",    "return", "come",
                                                      "get",    "roll",   "continue", "advance"};
    static const std::vector<std::string> np_verbs = {"enter", "visit", "approach", "reach", "find"};
    int frame = rng.below(10);
    Phrase root;
    if (frame <= 4) {
      root = make("VP", {W(rng.pick(to_verbs), "VB"), P(make("PP", {W("to", "TO"), P(std::move(obj))}, regs))}, goals);
    } else if (frame <= 6) {
      root = make("VP", {W(rng.pick(np_verbs), "VB"), P(std::move(obj))}, goals);
    } else if (frame == 7) {
      static const std::vector<std::pair<std::string, std::string>> vprt = {{"head", "over"}, {"go", "back"}, {"come", "back"}, {"go", "over"}};
      auto vp = rng.pick(vprt);
      root = make("VP", {W(vp.first, "VB"), P(make("PRT", {W(vp.second, "RP")})),
                         P(make("PP", {W("to", "TO"), P(std::move(obj))}, regs))},
                  goals);
    } else if (frame == 8) {
      root = make("VP", {W(rng.chance(0.5) ? "take" : "bring", "VB"), P(make("NP", {W("me", "PRP")})),
                         P(make("PP", {W("to", "TO"), P(std::move(obj))}, regs))},
                  goals);
    } else {
      static const std::vector<std::pair<std::string, std::string>> vin = {{"stop", "at"}, {"wait", "in"}, {"park", "in"}, {"stop", "in"}};
      auto vp = rng.pick(vin);
      root = make("VP", {W(vp.first, "VB"), P(make("PP", {W(vp.second, "IN"), P(std::move(obj))}, regs))}, goals);
    }
    if (rng.chance(0.1)) {
      // "please go to ...": the politeness marker inside the VP.
      std::vector<bool> l = root.effective_layout();
      l.insert(l.begin(), true);
      root.words.insert(root.words.begin(), Word{"please", "UH"});
      root.layout = l;
      root.normalise_layout();
    }
    return root;
  }
};

}  // namespace

World generate_world(int n, uint64_t seed, const std::string& name) {
  Rng rng{seed * 0x2545F4914F6CDD1DULL + 17};
  World w;
  w.name = name;
  int cols = std::max(1, static_cast<int>(std::ceil(std::sqrt(static_cast<double>(n)))));
  const double cell = 8.0;
  std::vector<std::string> types;
  for (int i = 0; i < n; ++i) types.push_back(i < static_cast<int>(kTypes.size()) ? kTypes[static_cast<size_t>(i)] : rng.pick(kTypes));
  // Shuffle (Fisher-Yates with our RNG), keeping a lobby first for the robot.
  for (int i = n - 1; i > 0; --i) std::swap(types[static_cast<size_t>(i)], types[static_cast<size_t>(rng.below(i + 1))]);
  auto lobby = std::find(types.begin(), types.end(), "lobby");
  if (lobby != types.end()) std::iter_swap(types.begin(), lobby);
  std::vector<int> counter(kTypes.size(), 0);
  for (int i = 0; i < n; ++i) {
    Entity e;
    e.cls = EntityClass::Region;
    e.type = types[static_cast<size_t>(i)];
    e.id = "r" + std::to_string(i + 1);
    e.shape = Shape::Rect;
    double x0 = (i % cols) * cell, y0 = (i / cols) * cell;
    double wd, ht;
    if (e.type == "hallway") {
      bool horizontal = rng.chance(0.5);
      wd = horizontal ? 7.0 : 2.0, ht = horizontal ? 2.0 : 7.0;
    } else {
      wd = 3.0 + std::round(rng.unit() * 30) / 10, ht = 3.0 + std::round(rng.unit() * 30) / 10;
    }
    double ox = std::round(rng.unit() * (cell - 0.5 - wd) * 10) / 10, oy = std::round(rng.unit() * (cell - 0.5 - ht) * 10) / 10;
    e.rect[0] = x0 + ox, e.rect[1] = y0 + oy, e.rect[2] = x0 + ox + wd, e.rect[3] = y0 + oy + ht;
    w.entities.push_back(e);
  }
  Entity robot;
  robot.id = "robot";
  robot.type = "robot";
  Vec2 c = w.entities.empty() ? Vec2{0, 0} : w.entities[0].centre();
  robot.position = {c.x, c.y, 0};
  w.entities.push_back(robot);
  return w;
}

GeneratedCorpus generate_corpus(const GeneratorOptions& opt, const Schema& nav) {
  GeneratedCorpus out;
  int nw = opt.given_worlds.empty() ? std::max(1, opt.worlds) : static_cast<int>(opt.given_worlds.size());
  out.worlds = opt.given_worlds;
  for (int i = 0; i < nw && opt.given_worlds.empty(); ++i) {
    char name[64];
    std::snprintf(name, sizeof name, "%s_world_%02d", opt.prefix.c_str(), i + 1);
    out.worlds.push_back(generate_world(opt.regions, opt.seed * 1000 + static_cast<uint64_t>(i), name));
  }
  Rng rng{opt.seed};
  // A world must have a region the generator can name: refused with the reason, never a crash.
  for (const auto& w : out.worlds) {
    Gen probe(w, rng);
    if (probe.regions.empty()) {
      std::string known;
      for (const auto& t : kTypes) known += (known.empty() ? "" : ", ") + std::string(t);
      throw std::invalid_argument("world '" + w.name + "' has no region of a type the generator has words for (" + known + ")");
    }
  }
  rng = Rng{opt.seed};
  for (int k = 0; k < opt.examples; ++k) {
    const World& w = out.worlds[static_cast<size_t>(k % nw)];
    Gen g(w, rng);
    std::optional<Phrase> tree;
    for (int attempt = 0; attempt < 50 && !tree; ++attempt) tree = g.instruction();
    if (!tree) continue;
    Example ex;
    char id[64];
    std::snprintf(id, sizeof id, "%s_%04d", opt.prefix.c_str(), k + 1);
    ex.id = id;
    ex.schema = nav.name;
    ex.world = w;
    ex.world_ref = "worlds/" + w.name + ".json";
    ex.tree = std::move(*tree);
    ex.instruction = ex.tree.text();
    derive_rules(nav, ex.world, ex.tree);
    out.examples.push_back(std::move(ex));
  }
  return out;
}

void write_generated(const GeneratedCorpus& c, const std::string& dir) {
  fs::create_directories(fs::path(dir) / "worlds");
  for (const auto& w : c.worlds) write_file_atomic((fs::path(dir) / "worlds" / (w.name + ".json")).string(), world_to_json_text(w));
  for (const auto& ex : c.examples)
    write_file_atomic((fs::path(dir) / (ex.id + ".json")).string(), example_to(ex, "json"));
}

}  // namespace hdcg
