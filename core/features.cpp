#include "core/features.h"

#include "core/wordnet.h"

#include <cstring>
#include <algorithm>
#include <cctype>
#include <cmath>
#include <map>
#include <tuple>
#include <unordered_set>

namespace hdcg {

const std::vector<FeatureTemplate>& language_templates() {
  static const std::vector<FeatureTemplate> t = {
      {"bias", "always on: lets every grounding feature carry a weight of its own"},
      {"label", "the phrase's label (NP, PP, VP, ...)"},
      {"word", "a word of the phrase, lower-cased"},
      {"stem", "a word with a plural -s removed"},
      {"word_pos", "a word with its POS tag"},
      {"pos", "a POS tag of the phrase's words"},
      {"nwords", "the number of the phrase's own words (0, 1, 2, 3+)"},
      {"nchildren", "the number of child phrases (0, 1, 2+)"},
      {"child_label", "the label of a child phrase"},
      {"label_children", "the phrase's label with its children's labels (NP>NP+PP)"},
      {"names", "a word of the phrase names a schema value through the domain's words (names=outside for leave, exit) "
                "or, in a \"wordnet\" domain, through WordNet (names=table for desk)"},
  };
  return t;
}

const std::vector<FeatureTemplate>& grounding_templates() {
  static const std::vector<FeatureTemplate> t = {
      {"kind", "the constituent's kind (or the rule's category)"},
      {"arg_value", "an enumerated argument's value: spatial_relation.relation=back"},
      {"arg_type", "an entity argument's type: region.region.type=kitchen"},
      {"arg_color", "an entity argument's colour, when it has one"},
      {"nearest_robot", "an entity argument is the entity of its class nearest the robot"},
      {"child_expressed", "a child phrase expressed this very constituent"},
      {"children_empty", "the phrase has children and none expressed anything"},
      {"referenced", "an argument (entity or value) appears in a constituent a child expressed"},
      {"refmask", "which arguments appear in the children's constituents, as one pattern"},
      {"child_kind", "a kind of constituent the children expressed"},
      {"rank", "an entity argument's rank among entities of its type: nearest/farthest to the robot, leftmost/rightmost"},
      {"superlative", "the phrase's own words say a superlative (nearest, closest, farthest, furthest, leftmost, rightmost): "
                      "the entity is the extreme it names among its type (or the n-th with an ordinal: \"the second nearest\"), "
                      "or another of its type"},
      {"word_is", "one of the phrase's own words names the argument's value or type"},
      {"any_word_is", "the same, whatever the kind: any.value:word_is (a value), any.entity:word_is (an entity's type)"},
      {"yield_is", "a word of the phrase's subtree names the argument's value or type"},
      {"yield_other", "the subtree's words name a value of an argument's domain, but not the argument's value (\"behind\": not na)"},
      {"in_child_relation", "an entity argument stands in a spatial relation a child expressed (geometry)"},
      {"ordinal", "an index value against the phrase's own ordinal word: named (\"fourth\": 4) or another"},
      {"ref_superlative", "nearest/closest or farthest/furthest measured from a reference (a near/far relation a child expressed, or the "
                          "superlative's to/from complement): the entity is the n-th of its type from it, or another (\"the office closest "
                          "to the lab\")"},
      {"counted_member", "an entity is a member of a closed row, column or group of as many of its type as a child's number says, in the "
                         "direction a child's container type names (\"the column of four blocks\"), or is not"},
  };
  return t;
}

FeatureIdFn growing(Vocab& v) {
  return [&v](const std::string& s) { return v.intern(s); };
}
FeatureIdFn lookup(const Vocab& v) {
  return [&v](const std::string& s) { return v.find(s); };
}

int Vocab::intern(const std::string& s) {
  auto it = index_.find(s);
  if (it != index_.end()) return it->second;
  int id = static_cast<int>(strings_.size());
  strings_.push_back(s);
  index_.emplace(s, id);
  return id;
}

int Vocab::find(const std::string& s) const {
  auto it = index_.find(s);
  return it == index_.end() ? -1 : it->second;
}

namespace {

// The centre of `members`' centres and the unit vector of their principal axis (the direction of most spread).
std::pair<Vec2, Vec2> principal_axis(const std::vector<Vec2>& centres, const std::vector<int>& members) {
  Vec2 c{0, 0};
  const double n = static_cast<double>(members.size());
  for (int m : members) c.x += centres[static_cast<size_t>(m)].x / n, c.y += centres[static_cast<size_t>(m)].y / n;
  double sxx = 0, syy = 0, sxy = 0;
  for (int m : members) {
    const double dx = centres[static_cast<size_t>(m)].x - c.x, dy = centres[static_cast<size_t>(m)].y - c.y;
    sxx += dx * dx, syy += dy * dy, sxy += dx * dy;
  }
  const double angle = 0.5 * std::atan2(2 * sxy, sxx - syy);
  return {c, Vec2{std::cos(angle), std::sin(angle)}};
}

std::string lower(const std::string& s) {
  std::string o = s;
  for (char& c : o) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return o;
}

// Snowball's stem, kept only where it takes off an inflection of the word's own ("offices", "office"
// -> "offic"; "lobbies", "lobby" -> "lobbi"), not a derivation ("officer" is not an office, "nearly"
// is not near: Snowball stems both to their base). Else the word itself, less a plural -s.
std::string stem(const std::string& w) {
  const std::string s = snowball_stem(w);
  if (s == w) return s;
  auto ends = [](const std::string& a, const char* b) {
    size_t n = std::strlen(b);
    return a.size() >= n && a.compare(a.size() - n, n, b) == 0;
  };
  if (w.compare(0, s.size(), s) == 0) {
    const std::string rest = w.substr(s.size());
    if (rest == "s" || rest == "e" || rest == "es") return s;
  }
  if (!s.empty() && s.back() == 'i' && w.size() >= s.size()) {  // y -> i: "lobby", "lobbies" -> "lobbi"
    const std::string base = s.substr(0, s.size() - 1);
    if (w == base + "y" || w == base + "ies" || w == base + "ys") return s;
  }
  if (ends(w, "s") && !ends(w, "ss") && w.size() > 3) return stem(w.substr(0, w.size() - 1));
  return w;
}

}  // namespace

int CompiledSpace::intern_value(const std::string& v) {
  auto [it, fresh] = value_index_.try_emplace(v, static_cast<int>(values_.size()));
  if (fresh) {
    stem_index_.try_emplace(stem(v), it->second);  // the first value of a stem keeps it
    values_.push_back(v);
    value_domains_.push_back(0);
    relation_code_.push_back(static_cast<int8_t>(relation_code(v)));
    int n = 0;
    bool digits = !v.empty() && v.size() < 9;
    for (char ch : v) digits &= ch >= '0' && ch <= '9';
    if (digits) n = std::stoi(v);
    value_int_.push_back(n);
    uint8_t axis = 0;
    if (v == "front" || v == "near") axis = 1;
    else if (v == "back" || v == "far") axis = 2;
    else if (v == "left") axis = 4;
    else if (v == "right") axis = 8;
    else if (v == "center" || v == "middle") axis = 16;
    relation_axis_.push_back(axis);
    // The direction a container type names: a row runs across the robot's view, a column along it.
    line_dir_.push_back(v == "row" ? 1 : v == "column" ? 2 : v == "group" ? 4 : 0);
  }
  return it->second;
}

int CompiledSpace::value_of_stem(const std::string& s) const {
  auto it = stem_index_.find(s);
  return it == stem_index_.end() ? -1 : it->second;
}

int CompiledSpace::value_id(const std::string& v) const {
  auto it = value_index_.find(v);
  return it == value_index_.end() ? -1 : it->second;
}

const std::vector<int>& CompiledSpace::values_named_by(const std::string& w) const {
  static const std::vector<int> none;
  auto it = named_by_.find(w);
  return it == named_by_.end() ? none : it->second;
}

const std::vector<int>& CompiledSpace::values_related_to(const std::string& w) const {
  static const std::vector<int> none;
  auto it = related_.find(w);
  return it == related_.end() ? none : it->second;
}

std::vector<int> CompiledSpace::values_of_word(const std::string& lw, const std::string& pos) const {
  std::vector<int> out;
  auto put = [&](const std::vector<int>& ids) {
    for (int v : ids)
      if (std::find(out.begin(), out.end(), v) == out.end()) out.push_back(v);
  };
  const std::string st = stem(lw);
  put(values_named_by(lw));
  put(values_named_by(st));
  if (out.empty() && pos.rfind("NN", 0) == 0) {
    put(values_related_to(lw));
    if (out.empty()) put(values_related_to(st));
  }
  return out;
}

void CompiledSpace::add_domain_words(const Schema& s, const World& world, const Schema& lexicon) {
  // `word` (and its Snowball stem: "corridors" as "corridor") names `value`.
  auto name = [&](const std::string& word, const std::string& value) {
    int v = value_id(value);
    if (v < 0) return;
    for (const std::string& key : {word, stem(word)}) {
      auto& ids = named_by_[key];
      if (std::find(ids.begin(), ids.end(), v) == ids.end()) ids.push_back(v);
    }
  };
  for (const auto& d : lexicon.domains) {
    if (d.words.empty() && !d.wordnet) continue;
    // The lexicon's values are values of this space too (a cut-down space's dropped values have no items,
    // but the words that name them still name them), each in the space's domain of its name.
    unsigned bit = 0;
    for (size_t k = 0; k < s.domains.size() && k < 32; ++k)
      if (s.domains[k].name == d.name) bit = 1u << k;
    for (const auto& value : lexicon.domain_values(d, world)) value_domains_[static_cast<size_t>(intern_value(value))] |= bit;
    // A domain with words is a set of word classes; each value's own name belongs to its class.
    for (const auto& value : d.values) name(value, value);
    for (const auto& [value, list] : d.words)
      for (const auto& word : list) name(word, value);
  }
  // An open domain of whole numbers names its values by their English words as well ("seven" names 7,
  // "twelve" 12), so the values its corpus brought need no word list. (Ordinals name no value: "second"
  // would name number 2 as well, the values being shared; ordinal_of gives their rank.)
  for (const auto& d : lexicon.domains) {
    if (d.open != Domain::Open::Integer) continue;
    unsigned bit = 0;
    for (size_t k = 0; k < s.domains.size() && k < 32; ++k)
      if (s.domains[k].name == d.name) bit = 1u << k;
    for (const auto& value : lexicon.domain_values(d, world)) {
      const int v = intern_value(value);
      value_domains_[static_cast<size_t>(v)] |= bit;
      if (std::string w = cardinal_word(value_int(v)); !w.empty()) name(w, value);  // value_int: 0 unless a number
    }
  }
  // WordNet's nouns of each listed value's own name (not of its domain words: "toilet" for bathroom would
  // bring the pot and the throne), for the words no list names and that are no listed value: each keeps
  // the values it is nearest to, by (distance, the lemma's sense, the value's sense); a tie of two keeps both
  // ("stool" is as near a chair as a couch), a tie of more than two none. Nothing here depends on the world.
  std::unordered_set<std::string> listed;
  for (const auto& d : lexicon.domains)
    for (const auto& value : d.values) listed.insert(value), listed.insert(stem(value));
  std::unordered_map<std::string, std::pair<std::tuple<int, int, int>, std::vector<int>>> best;
  for (const auto& d : lexicon.domains) {
    if (!d.wordnet) continue;
    for (const auto& value : d.values) {
      int v = value_id(value);
      if (v < 0) continue;
      for (const RelatedNoun& r : wordnet_neighbours(value))
        for (const std::string& key : {r.lemma, stem(r.lemma)}) {
          if (named_by_.count(key) || listed.count(key)) continue;
          auto [it, fresh] = best.try_emplace(key, r.key(), std::vector<int>{});
          auto& [least, ids] = it->second;
          if (r.key() < least) least = r.key(), ids.clear();
          if (r.key() == least && std::find(ids.begin(), ids.end(), v) == ids.end()) ids.push_back(v);
        }
    }
  }
  // A noun WordNet relates equally to more than two values is a word for what they have in common
  // ("room": bathroom, bedroom, kitchen, lobby), not for one of them: it names none.
  for (auto& [key, entry] : best)
    if (entry.second.size() <= 2) related_[key] = std::move(entry.second);
}

void CompiledSpace::set_world(const World& w, bool world_frame) {
  centres_.clear();
  radius_.clear();
  entity_type_.clear();
  for (const auto& e : w.entities) {
    centres_.push_back(e.centre());
    radius_.push_back(entity_radius(e));
    entity_type_.push_back(intern_value(e.type));
    intern_value(e.color);
  }
  robot_type_ = -1;
  if (const Entity* rb = w.robot()) {
    robot_type_ = intern_value(rb->type);
    robot_ = {rb->position.x, rb->position.y};
    robot_yaw_ = world_frame ? 0.0 : yaw_of(rb->orientation);
    // A robot given as parts (H2SL's Baxter: a left and a right hand, in the frame of its base) stands at
    // the frame's origin, facing +x: "the nearest block" is nearest the base, not the first hand listed.
    int parts = 0;
    for (const auto& e : w.entities) parts += e.cls == EntityClass::Object && e.type == rb->type;
    if (world_frame && parts >= 2) robot_ = {0, 0};
  }
  axis_rank_.assign(w.entities.size(), {0, 0, 0, 0});
  member_counts_.assign(w.entities.size(), {0, 0, 0});
  peers_.assign(w.entities.size(), 0);
  central_.assign(w.entities.size(), 0);
  real_entities_ = static_cast<int>(w.entities.size());
  // Each entity's bit in its (class, type) group, for sets' member masks; none in a group over 64.
  entity_bit_.assign(w.entities.size(), 0);
  std::map<std::pair<int, std::string>, std::vector<int>> groups;
  for (size_t e = 0; e < w.entities.size(); ++e) groups[{static_cast<int>(w.entities[e].cls), w.entities[e].type}].push_back(static_cast<int>(e));
  for (const auto& kv : groups)
    if (kv.second.size() <= 64)
      for (size_t k = 0; k < kv.second.size(); ++k) entity_bit_[static_cast<size_t>(kv.second[k])] = uint64_t{1} << k;
}

int CompiledSpace::set_entity(const World& w, const std::string& value, const std::unordered_map<std::string, int>& entity_index,
                              std::vector<std::string>& out) {
  out.clear();
  auto [found, fresh] = set_index_.try_emplace(value, static_cast<int>(centres_.size()));
  const int self = found->second;
  if (!fresh) {
    out = set_strings_[static_cast<size_t>(self - real_entities_)];
    return self;
  }
  SetInfo si;
  for (const auto& id : split_members(value)) si.members.push_back(entity_index.at(id));
  const size_t n = si.members.size();
  // Geometry: the centre, the spread about it, the principal axis, and the spacing along it.
  const auto [c, axis] = principal_axis(centres_, si.members);
  const double ax = axis.x, ay = axis.y;
  double reach = 0;
  for (int m : si.members)
    reach = std::max(reach, std::hypot(centres_[static_cast<size_t>(m)].x - c.x, centres_[static_cast<size_t>(m)].y - c.y) + radius_[static_cast<size_t>(m)]);
  std::vector<double> along, across;
  for (int m : si.members) {
    const double dx = centres_[static_cast<size_t>(m)].x - c.x, dy = centres_[static_cast<size_t>(m)].y - c.y;
    along.push_back(dx * ax + dy * ay), across.push_back(-dx * ay + dy * ax);
  }
  std::vector<double> sorted = along;
  std::sort(sorted.begin(), sorted.end());
  const double span = sorted.back() - sorted.front();
  double thick = 0;
  for (double v : across) thick = std::max(thick, std::fabs(v));
  double mean_gap = n > 1 ? span / static_cast<double>(n - 1) : 0, var_gap = 0;
  for (size_t k = 1; k < n; ++k) var_gap += std::pow(sorted[k] - sorted[k - 1] - mean_gap, 2) / static_cast<double>(n - 1);
  // A line: members spread along one axis (each within a fifth of the span of it) at regular spacing
  // (gaps within 35% of their mean). Two members are a pair, always in line.
  std::string shape = n == 2 ? "pair" : (span > 0 && thick <= 0.2 * span && std::sqrt(var_gap) <= 0.35 * mean_gap) ? "line" : "spread";
  const double hx = std::cos(robot_yaw_), hy = std::sin(robot_yaw_);
  const bool lateral = std::fabs(ax * hx + ay * hy) < 0.5;  // across the robot's line of sight: a row as it sees it
  // Closed: no other object of the type lies nearer the set than 1.5 times the widest gap between members.
  const Entity& first = w.entities[static_cast<size_t>(si.members.front())];
  double widest = 0;
  for (int a : si.members) {
    double nearest = 1e300;
    for (int b : si.members)
      if (a != b) nearest = std::min(nearest, std::hypot(centres_[static_cast<size_t>(a)].x - centres_[static_cast<size_t>(b)].x, centres_[static_cast<size_t>(a)].y - centres_[static_cast<size_t>(b)].y));
    widest = std::max(widest, nearest);
  }
  bool closed = true, all = true, one_color = true;
  for (size_t e = 0; e < w.entities.size(); ++e) {
    const Entity& o = w.entities[e];
    if (o.cls != first.cls || o.type != first.type) continue;
    if (std::find(si.members.begin(), si.members.end(), static_cast<int>(e)) != si.members.end()) {
      one_color &= o.color == first.color;
      continue;
    }
    all = false;
    for (int m : si.members)
      if (std::hypot(centres_[e].x - centres_[static_cast<size_t>(m)].x, centres_[e].y - centres_[static_cast<size_t>(m)].y) <= 1.5 * widest) closed = false;
  }
  bool one_type = true;
  for (int m : si.members) one_type &= w.entities[static_cast<size_t>(m)].type == first.type;
  // Bits are numbered within a type's group: a set of mixed types has no mask (its member features stay off).
  if (one_type)
    for (int m : si.members) si.mask |= entity_bit_[static_cast<size_t>(m)];
  else
    closed = all = false;
  si.group_value = intern_value(first.type);
  si.count_value = intern_value(std::to_string(n));
  // Each member of a closed set of one type records its size, by shape: a line across the robot's view
  // (a row), along it (a column), or any (a group): "the column of four blocks" names its members too.
  if (one_type && closed)
    for (int m : si.members) {
      auto& mc = member_counts_[static_cast<size_t>(m)];
      const uint64_t bit = uint64_t{1} << std::min<size_t>(n, 63);
      if (shape == "line") mc[lateral ? 0 : 1] |= bit;
      mc[2] |= bit;
    }
  // Each member's rank in the set: by distance to the robot, by lateral position as the robot faces, and
  // the middle of the set along its own axis.
  si.member_rank.assign(n, {0, 0, 0, 0, 0});
  auto rank = [&](int slot, auto key_of) {
    std::vector<size_t> order(n);
    for (size_t k = 0; k < n; ++k) order[k] = k;
    std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) { return key_of(a) < key_of(b); });
    for (size_t r = 0; r < n; ++r) {
      si.member_rank[order[r]][static_cast<size_t>(slot)] = static_cast<uint8_t>(std::min<size_t>(r + 1, 255));
      si.member_rank[order[r]][static_cast<size_t>(slot + 1)] = static_cast<uint8_t>(std::min<size_t>(n - r, 255));
    }
    return order;
  };
  auto dist = [&](size_t k) { const Vec2& p = centres_[static_cast<size_t>(si.members[k])]; return std::hypot(p.x - robot_.x, p.y - robot_.y); };
  auto lat = [&](size_t k) { const Vec2& p = centres_[static_cast<size_t>(si.members[k])]; return -((p.y - robot_.y) * hx - (p.x - robot_.x) * hy); };
  rank(0, dist);
  rank(2, lat);
  {
    std::vector<size_t> order(n);
    for (size_t k = 0; k < n; ++k) order[k] = k;
    std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) { return along[a] < along[b]; });
    si.member_rank[order[(n - 1) / 2]][4] = 1;
    if (n % 2 == 0) si.member_rank[order[n / 2]][4] = 1;
  }
  out.push_back("count=" + std::to_string(std::min<size_t>(n, 6)) + (n >= 6 ? "+" : ""));
  out.push_back("shape=" + shape);
  if (shape != "spread") out.push_back(std::string("line=") + (lateral ? "lateral" : "depth"));
  if (all) out.push_back("all_of_type");
  if (closed) out.push_back("closed");
  if (one_color && first.color != "na") out.push_back("color=" + first.color);
  centres_.push_back(c);
  radius_.push_back(std::max(reach, 0.5));
  entity_type_.push_back(si.group_value);
  peers_.push_back(0);
  central_.push_back(0);
  axis_rank_.push_back({0, 0, 0, 0});
  sets_.push_back(std::move(si));
  set_strings_.push_back(out);
  return self;
}

unsigned CompiledSpace::axes_at_rank(int e, int n) const {
  unsigned bits = 0;
  for (int a = 0; a < 4; ++a)
    if (axis_rank_[e][a] == n) bits |= 1u << a;
  return bits;
}

unsigned CompiledSpace::extreme_axes(int e) const { return axes_at_rank(e, 1); }

bool CompiledSpace::is_robot(int e) const {
  if (robot_type_ < 0) return false;
  if (e < real_entities_) return entity_type_[static_cast<size_t>(e)] == robot_type_;
  const SetInfo& si = set_info(e);
  for (int m : si.members)
    if (entity_type_[static_cast<size_t>(m)] != robot_type_) return false;
  return !si.members.empty();
}

std::array<uint8_t, 2> CompiledSpace::reference_rank(int a, int b) const {
  if (a >= ref_n_ || b >= ref_n_ || a == b || peer_group_[static_cast<size_t>(a)] < 0) return {0, 0};
  const size_t n = static_cast<size_t>(ref_n_);
  if (!ref_rank_.empty()) return ref_rank_[static_cast<size_t>(a) * n + static_cast<size_t>(b)];
  // Beyond the table: a's place among its peers (b left out), ties broken by index as the table's stable sort does.
  const auto& members = peer_members_[static_cast<size_t>(peer_group_[static_cast<size_t>(a)])];
  auto d = [&](int x) { return std::hypot(centres_[static_cast<size_t>(x)].x - centres_[static_cast<size_t>(b)].x, centres_[static_cast<size_t>(x)].y - centres_[static_cast<size_t>(b)].y); };
  const double da = d(a);
  size_t before = 0, k = 0;
  for (int x : members) {
    if (x == b) continue;
    ++k;
    if (x == a) continue;
    const double dx = d(x);
    before += dx < da || (dx == da && x < a);
  }
  if (k < 2) return {0, 0};
  return {static_cast<uint8_t>(std::min<size_t>(before + 1, 255)), static_cast<uint8_t>(std::min<size_t>(k - before, 255))};
}

bool CompiledSpace::distance_relation(int v) const {
  return v >= 0 && v < static_cast<int>(relation_code_.size()) && (relation_code_[static_cast<size_t>(v)] == 4 || relation_code_[static_cast<size_t>(v)] == 5);
}

bool CompiledSpace::relation_holds(int rel, int a, int b) const {
  if (rel < 0 || rel >= static_cast<int>(relation_code_.size()) || a == b) return false;
  return hdcg::relation_holds(relation_code_[rel], centres_[a], radius_[a], centres_[b], radius_[b], robot_, robot_yaw_);
}

void CompiledSpace::finish_values(const Schema& s, const World& w) {
  cooccurring_.assign(values_.size(), {});
  for (const auto& e : w.entities) {
    const int t = value_id(e.type), c = value_id(e.color);
    if (t < 0 || c < 0 || e.color == "na") continue;
    auto add = [&](int a, int b) {
      auto& v = cooccurring_[static_cast<size_t>(a)];
      if (std::find(v.begin(), v.end(), b) == v.end()) v.push_back(b);
    };
    add(t, c), add(c, t);
  }
  index_domains_ = 0;
  for (size_t d = 0; d < s.domains.size() && d < 32; ++d)
    if (s.domains[d].name == "index") index_domains_ |= 1u << d;
  axis_values_.clear();
  for (size_t v = 0; v < values_.size(); ++v)
    if (relation_axis_[v]) axis_values_.emplace_back(static_cast<int>(v), relation_axis_[v]);
}

void CompiledSpace::finish_kinds(const std::vector<std::string>& names, const std::vector<int>& nargs, const std::vector<unsigned>& set_args,
                                 const std::vector<unsigned>& entity_args, const FeatureIdFn& g) {
  value_word_is_ = g("any.value:word_is");
  entity_word_is_ = g("any.entity:word_is");
  kind_feats_.assign(names.size(), {});
  for (size_t k = 0; k < names.size(); ++k) {
    KindFeatures& f = kind_feats_[k];
    const std::string& n = names[k];
    f.child_expressed = g(n + ":child_expressed");
    f.children_empty = g(n + ":children_empty");
    int na = std::min(nargs[k], kMaxKindArgs);
    for (int mask = 0; mask < (1 << na); ++mask) {
      std::string bits;
      for (int a = 0; a < na; ++a) bits += (mask >> a) & 1 ? '1' : '0';
      f.refmask.push_back(g(n + ":refmask=" + bits));
    }
    for (size_t k2 = 0; k2 < names.size(); ++k2) f.child_kind.push_back(g(n + ":child_kind=" + names[k2]));
    for (int a = 0; a < nargs[k] && a < kMaxKindArgs; ++a) {
      std::string an = n + "." + std::to_string(a);
      f.referenced[a] = g(an + ":referenced");
      f.word_is[a] = g(an + ":word_is");
      f.superlative_named[a] = g(an + ":superlative_named");
      f.superlative_other[a] = g(an + ":superlative_other");
      f.yield_is[a] = g(an + ":yield_is");
      f.yield_other[a] = g(an + ":yield_other");
      f.in_child_relation[a] = g(an + ":in_child_relation");
      if (!(set_args[k] & (1u << a)) && !(entity_args[k] & (1u << a))) {
        f.cooccurs[a] = g(an + ":cooccurs");
        f.ordinal_named[a] = g(an + ":ordinal_named");
        f.ordinal_other[a] = g(an + ":ordinal_other");
      }
      if (set_args[k] & (1u << a)) {
        f.members_expressed[a] = g(an + ":members_expressed");
        f.within_child_set[a] = g(an + ":within_child_set");
        f.count_named[a] = g(an + ":count_named");
        f.count_other[a] = g(an + ":count_other");
        f.count_referenced[a] = g(an + ":count_referenced");
        f.extreme_named[a] = g(an + ":extreme_named");
        f.extreme_other[a] = g(an + ":extreme_other");
      } else if (entity_args[k] & (1u << a)) {
        f.in_child_set[a] = g(an + ":in_child_set");
        f.counted_member_named[a] = g(an + ":counted_member_named");
        f.counted_member_other[a] = g(an + ":counted_member_other");
        f.set_rank_named[a] = g(an + ":set_rank_named");
        f.set_rank_other[a] = g(an + ":set_rank_other");
        f.ref_superlative_named[a] = g(an + ":ref_superlative_named");
        f.ref_superlative_other[a] = g(an + ":ref_superlative_other");
      }
    }
  }
}

CompiledSpace CompiledSpace::symbols(const Schema& s, const World& w, const SymbolSpace& sp, const FeatureIdFn& g,
                                     const Schema* lexicon) {
  CompiledSpace cs;
  cs.set_world(w, s.world_frame);
  for (size_t d = 0; d < s.domains.size(); ++d)
    for (const auto& v : s.domain_values(s.domains[d], w)) {
      int id = cs.intern_value(v);
      if (d < 32) cs.value_domains_[static_cast<size_t>(id)] |= 1u << d;
    }
  // Nearest entity of each class to the robot.
  int nearest[2] = {-1, -1};
  double best[2] = {1e300, 1e300};
  for (size_t e = 0; e < w.entities.size(); ++e) {
    if (w.entities[e].type == "robot") continue;
    int c = static_cast<int>(w.entities[e].cls);
    double d = std::hypot(cs.centres_[e].x - cs.robot_.x, cs.centres_[e].y - cs.robot_.y);
    if (d < best[c]) best[c] = d, nearest[c] = static_cast<int>(e);
  }
  // Ranks among entities of the same class and type (only where there are several):
  // by distance to the robot (near/far) and by lateral position as the robot faces (left/right).
  // Scale-free: "near=1" (the nearest) and "near=other" (any other) whatever the group's size; an
  // ordinal "near=2", "near=3" only where it is nearer the near end than the far one (in a pair the
  // second nearest is the farthest: it gets "far=1", not "near=2"), so that a model trained on pairs
  // judges "the farthest kitchen" among ten as it did between two.
  std::vector<std::vector<std::string>> ranks(w.entities.size());
  {
    double hx = std::cos(cs.robot_yaw_), hy = std::sin(cs.robot_yaw_);
    std::map<std::pair<int, std::string>, std::vector<int>> groups;
    for (size_t e = 0; e < w.entities.size(); ++e)
      groups[{static_cast<int>(w.entities[e].cls), w.entities[e].type}].push_back(static_cast<int>(e));
    for (auto& [key, group] : groups) { const auto& members = group;  // clang 14 cannot capture bindings in lambdas
      if (members.size() < 2) continue;
      auto rank_by = [&](const char* name, auto key_of) {
        std::vector<int> order = members;
        std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return key_of(a) < key_of(b); });
        const size_t n = order.size();
        for (size_t r = 0; r < n; ++r) {
          if (r > 0) ranks[order[r]].push_back(std::string(name) + "=other");
          if (r < 3 && (r == 0 || r + 1 < n - r)) ranks[order[r]].push_back(std::string(name) + "=" + std::to_string(r + 1));
        }
      };
      auto dist = [&](int e) { return std::hypot(cs.centres_[e].x - cs.robot_.x, cs.centres_[e].y - cs.robot_.y); };
      auto lat = [&](int e) { return -((cs.centres_[e].y - cs.robot_.y) * hx - (cs.centres_[e].x - cs.robot_.x) * hy); };
      rank_by("near", dist);
      rank_by("far", [&](int e) { return -dist(e); });
      rank_by("left", lat);
      rank_by("right", [&](int e) { return -lat(e); });
      for (int e : members) cs.peers_[static_cast<size_t>(e)] = 1;
      // Positions on each axis (superlative_axis bits 1 near, 2 far, 4 left, 8 right). The far order is
      // the near order reversed, so that with ties one entity never holds both ends.
      auto positions = [&](int low_axis, auto key_of) {
        std::vector<int> order = members;
        std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return key_of(a) < key_of(b); });
        const size_t n = order.size();
        for (size_t r = 0; r < n; ++r) {
          auto cap = [](size_t v) { return static_cast<uint8_t>(std::min<size_t>(v, 255)); };
          cs.axis_rank_[static_cast<size_t>(order[r])][static_cast<size_t>(low_axis)] = cap(r + 1);
          cs.axis_rank_[static_cast<size_t>(order[r])][static_cast<size_t>(low_axis + 1)] = cap(n - r);
        }
      };
      positions(0, dist);
      positions(2, lat);
      if (members.size() >= 3) {
        // The middle along the group's principal axis (as a set's, SetInfo::member_rank slot 4).
        const auto [c, axis] = principal_axis(cs.centres_, members);
        auto along = [&, c = c, axis = axis](int e) {
          return (cs.centres_[static_cast<size_t>(e)].x - c.x) * axis.x + (cs.centres_[static_cast<size_t>(e)].y - c.y) * axis.y;
        };
        std::vector<int> order = members;
        std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return along(a) < along(b); });
        const size_t k = order.size();
        cs.central_[static_cast<size_t>(order[(k - 1) / 2])] = 1;
        if (k % 2 == 0) cs.central_[static_cast<size_t>(order[k / 2])] = 1;
      }
    }
  }
  // Ranks by distance to each other entity ("the office closest to the lab"), within (class, type) groups.
  {
    const size_t n = w.entities.size();
    cs.ref_n_ = static_cast<int>(n);
    cs.peer_group_.assign(n, -1);
    std::map<std::pair<int, std::string>, int> group_of;
    for (size_t e = 0; e < n; ++e) {
      if (w.entities[e].type == "robot") continue;
      auto [it, fresh] = group_of.try_emplace({static_cast<int>(w.entities[e].cls), w.entities[e].type}, static_cast<int>(cs.peer_members_.size()));
      if (fresh) cs.peer_members_.emplace_back();
      cs.peer_group_[e] = it->second;
      cs.peer_members_[static_cast<size_t>(it->second)].push_back(static_cast<int>(e));
    }
    if (n <= static_cast<size_t>(kMaxReferenceRanked)) {
      cs.ref_rank_.assign(n * n, {0, 0});
      std::vector<std::pair<double, int>> order;
      for (size_t b = 0; b < n; ++b)
        for (const auto& members : cs.peer_members_) {
          order.clear();
          for (int a : members)
            if (a != static_cast<int>(b))
              order.emplace_back(std::hypot(cs.centres_[static_cast<size_t>(a)].x - cs.centres_[b].x, cs.centres_[static_cast<size_t>(a)].y - cs.centres_[b].y), a);
          if (order.size() < 2) continue;
          std::stable_sort(order.begin(), order.end(), [](const auto& x, const auto& y) { return x.first < y.first; });
          const size_t k = order.size();
          for (size_t r = 0; r < k; ++r)
            cs.ref_rank_[static_cast<size_t>(order[r].second) * n + b] = {static_cast<uint8_t>(std::min<size_t>(r + 1, 255)), static_cast<uint8_t>(std::min<size_t>(k - r, 255))};
        }
    }
  }
  std::vector<std::string> kind_names;
  std::vector<int> nargs;
  std::vector<unsigned> set_args, entity_args;
  // Per kind, the static feature strings' prefixes.
  for (const auto& k : s.kinds) {
    kind_names.push_back(k.name);
    nargs.push_back(static_cast<int>(k.args.size()));
    unsigned sets = 0, ents = 0;
    for (size_t a = 0; a < k.args.size() && a < static_cast<size_t>(kMaxKindArgs); ++a) {
      if (k.args[a].type == ArgSpec::Type::EntitySet) sets |= 1u << a;
      if (k.args[a].type == ArgSpec::Type::Entity) ents |= 1u << a;
    }
    set_args.push_back(sets), entity_args.push_back(ents);
  }
  std::unordered_map<std::string, int> entity_index;
  for (size_t e = 0; e < w.entities.size(); ++e) entity_index.emplace(w.entities[e].id, static_cast<int>(e));
  cs.items_.reserve(sp.size());
  cs.static_off_.reserve(sp.size() + 1);
  cs.static_off_.push_back(0);
  // Static features repeat across constituents: cache the id of each string.
  std::unordered_map<std::string, int> cache;
  auto id = [&](const std::string& str) {
    auto it = cache.find(str);
    if (it != cache.end()) return it->second;
    int v = g(str);
    cache.emplace(str, v);
    return v;
  };
  std::vector<std::string> set_strings;
  std::vector<int> rank_ids;  // per item, after its other features: a superlative phrase judges by its superlative instead
  for (int i = 0; i < sp.size(); ++i) {
    const Constituent& c = sp[i];
    int k = sp.kind_of(i);
    const Kind& kind = s.kinds[k];
    Item it;
    it.kind = static_cast<int16_t>(k);
    it.nargs = static_cast<int8_t>(std::min<size_t>(c.args.size(), kMaxKindArgs));
    auto push = [&](int f) {
      if (f >= 0) cs.static_feats_.push_back(f);
    };
    push(id(kind.name));
    rank_ids.clear();
    for (int a = 0; a < it.nargs; ++a) {
      const ArgSpec& spec = kind.args[a];
      std::string an = kind.name + "." + spec.name;
      if (spec.type == ArgSpec::Type::EntitySet) {
        int e = cs.set_entity(w, c.args[a], entity_index, set_strings);
        it.entity_mask |= static_cast<uint8_t>(1u << a);
        it.arg[a] = e;
        push(id(an + ".type=" + cs.values_[static_cast<size_t>(cs.entity_type_[static_cast<size_t>(e)])]));
        for (const auto& str : set_strings) {
          push(id(an + ":" + str));
          // The shape with each enumerated argument before it: "a row" is a line, "a group" need not be.
          if (str.rfind("shape=", 0) == 0 || str.rfind("line=", 0) == 0)
            for (int b = 0; b < a; ++b)
              if (kind.args[b].type == ArgSpec::Type::Enum) push(id(an + ":" + str + "&" + kind.args[b].name + "=" + c.args[b]));
        }
      } else if (spec.type == ArgSpec::Type::Entity) {
        int e = entity_index.at(c.args[a]);
        it.entity_mask |= static_cast<uint8_t>(1u << a);
        it.arg[a] = e;
        const Entity& ent = w.entities[e];
        push(id(an + ".type=" + ent.type));
        if (ent.color != "na") push(id(an + ".color=" + ent.color));
        if (e == nearest[static_cast<int>(ent.cls)]) push(id(an + ":nearest_robot"));
        for (const auto& r : ranks[e])
          if (int f = id(an + ":rank_" + r); f >= 0) rank_ids.push_back(f);
      } else {
        it.arg[a] = cs.intern_value(c.args[a]);
        if (spec.domain == "spatial_relation") it.relation_arg = static_cast<int16_t>(a);
        push(id(an + "=" + c.args[a]));
      }
    }
    cs.static_feats_.insert(cs.static_feats_.end(), rank_ids.begin(), rank_ids.end());
    it.rank_feats = static_cast<int16_t>(rank_ids.size());
    cs.items_.push_back(it);
    cs.static_off_.push_back(static_cast<int>(cs.static_feats_.size()));
  }
  cs.finish_kinds(kind_names, nargs, set_args, entity_args, g);
  for (size_t k = 0; k < s.kinds.size(); ++k)
    for (size_t a = 0; a < s.kinds[k].args.size() && a < static_cast<size_t>(kMaxKindArgs); ++a) {
      const ArgSpec& spec = s.kinds[k].args[a];
      if (spec.type == ArgSpec::Type::Entity) continue;
      for (size_t d = 0; d < s.domains.size() && d < 32; ++d)
        if (s.domains[d].name == spec.domain) cs.kind_feats_[k].arg_domains[a] |= 1u << d;
    }
  cs.add_domain_words(s, w, lexicon ? *lexicon : s);
  cs.finish_values(s, w);
  return cs;
}

CompiledSpace CompiledSpace::rules(const Schema& s, const World& w, const RuleSpace& rs, const FeatureIdFn& g,
                                   const Schema* lexicon) {
  CompiledSpace cs;
  cs.set_world(w, s.world_frame);
  std::vector<std::string> cats = s.rule_categories();
  for (int r = 0; r < rs.size(); ++r)
    if (std::find(cats.begin(), cats.end(), rs[r].category) == cats.end()) cats.push_back(rs[r].category);
  std::vector<std::string> names;
  std::vector<int> nargs;
  for (const auto& c : cats) names.push_back("rule." + c), nargs.push_back(1);
  // Every schema value, as in symbols(): the word classes and yield_other must not depend on which
  // values this world's rules happen to mention.
  for (size_t d = 0; d < s.domains.size(); ++d)
    for (const auto& v : s.domain_values(s.domains[d], w)) {
      int id = cs.intern_value(v);
      if (d < 32) cs.value_domains_[static_cast<size_t>(id)] |= 1u << d;
    }
  cs.static_off_.push_back(0);
  for (int r = 0; r < rs.size(); ++r) {
    const Rule& rule = rs[r];
    Item it;
    it.kind = static_cast<int16_t>(std::find(cats.begin(), cats.end(), rule.category) - cats.begin());
    it.nargs = 1;
    it.arg[0] = cs.intern_value(rule.value);
    if (rule.category == "spatial_relation") it.relation_arg = 0;
    int f1 = g("rule." + rule.category);
    int f2 = g("rule." + rule.category + "=" + rule.value);
    if (f1 >= 0) cs.static_feats_.push_back(f1);
    if (f2 >= 0) cs.static_feats_.push_back(f2);
    cs.items_.push_back(it);
    cs.static_off_.push_back(static_cast<int>(cs.static_feats_.size()));
  }
  cs.finish_kinds(names, nargs, std::vector<unsigned>(names.size(), 0), std::vector<unsigned>(names.size(), 0), g);
  for (size_t k = 0; k < cats.size(); ++k)  // a rule category named as a domain takes its values
    for (size_t d = 0; d < s.domains.size() && d < 32; ++d)
      if (s.domains[d].name == cats[k]) cs.kind_feats_[k].arg_domains[0] |= 1u << d;
  cs.add_domain_words(s, w, lexicon ? *lexicon : s);
  cs.finish_values(s, w);
  return cs;
}

std::vector<std::string> language_feature_strings(const Phrase& p) { return language_feature_strings(p, nullptr); }

std::vector<std::string> language_feature_strings(const Phrase& p, const CompiledSpace* cs) {
  std::vector<std::string> out;
  out.push_back("bias");
  out.push_back("label=" + p.label);
  out.push_back("nwords=" + std::to_string(std::min<size_t>(p.words.size(), 3)));
  out.push_back("nchildren=" + std::to_string(std::min<size_t>(p.children.size(), 2)));
  for (const auto& w : p.words) {
    const std::string lw = lower(w.text), st = stem(lw);
    out.push_back("pos=" + w.pos);
    // A word of a class (Domain::words: "leave" and "exit" name constraint_type "outside") stands as
    // its class, names=outside, not as itself: what is learnt of one is known of the others.
    if (cs) {
      const std::vector<int> named = cs->values_of_word(lw, w.pos);
      for (int v : named) {
        out.push_back("names=" + cs->value(v));
        out.push_back("names_pos=" + cs->value(v) + "/" + w.pos);
      }
      if (!named.empty()) continue;
    }
    out.push_back("word=" + lw);
    out.push_back("stem=" + st);
    out.push_back("word_pos=" + lw + "/" + w.pos);
  }
  std::string lc = "label_children=" + p.label + ">";
  for (size_t i = 0; i < p.children.size(); ++i) {
    out.push_back("child_label=" + p.children[i].label);
    lc += (i ? "+" : "") + p.children[i].label;
  }
  if (!p.children.empty()) out.push_back(lc);
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

std::string cardinal_word(int n) {
  static const char* const small[] = {"",        "one",     "two",       "three",    "four",     "five",    "six",
                                      "seven",   "eight",   "nine",      "ten",      "eleven",   "twelve",  "thirteen",
                                      "fourteen", "fifteen", "sixteen",  "seventeen", "eighteen", "nineteen"};
  static const char* const tens[] = {"", "", "twenty", "thirty", "forty", "fifty", "sixty", "seventy", "eighty", "ninety"};
  if (n > 0 && n < 20) return small[n];
  if (n >= 20 && n < 100 && n % 10 == 0) return tens[n / 10];
  return "";
}

int ordinal_of(const std::string& w) {
  static const char* const words[] = {"first", "second", "third", "fourth", "fifth", "sixth", "seventh", "eighth", "ninth", "tenth"};
  static const char* const short_forms[] = {"1st", "2nd", "3rd", "4th", "5th", "6th", "7th", "8th", "9th", "10th"};
  for (int i = 0; i < 10; ++i)
    if (w == words[i] || w == short_forms[i]) return i + 1;
  return 0;
}

unsigned superlative_axis(const std::string& w) {
  if (w == "nearest" || w == "closest") return 1u;
  if (w == "farthest" || w == "furthest" || w == "last") return 2u;
  if (w == "leftmost") return 4u;
  if (w == "rightmost") return 8u;
  return 0u;
}

PhraseFeatures phrase_features(const Phrase& p, const FeatureIdFn& lang, const CompiledSpace& cs) {
  PhraseFeatures pf;
  for (const auto& s : language_feature_strings(p, &cs)) {
    int id = lang(s);
    if (id >= 0) pf.lang.push_back(id);
  }
  auto add = [&](std::vector<int>& dst, const Word& w) {
    std::string lw = lower(w.text);
    auto put = [&](int v) {
      if (v >= 0 && std::find(dst.begin(), dst.end(), v) == dst.end()) dst.push_back(v);
    };
    int v = cs.value_id(lw);
    if (v < 0) v = cs.value_of_stem(stem(lw));
    put(v);
    for (int named : cs.values_of_word(lw, w.pos)) put(named);
  };
  // A noun before another noun of the same domain modifies it: "the hall closet" is a closet, not the
  // hall (English compounds are headed on the right). Of different domains both count ("the block
  // column": a column of blocks).
  auto modifier = [&](const Phrase& q, size_t i) {
    if (q.label != "NP" || i + 1 >= q.words.size() || q.words[i].pos.rfind("NN", 0) != 0 || q.words[i + 1].pos.rfind("NN", 0) != 0) return false;
    std::vector<int> a, b;
    add(a, q.words[i]);
    add(b, q.words[i + 1]);
    for (int x : a)
      for (int y : b)
        if (cs.value_domains(x) & cs.value_domains(y)) return true;
    return false;
  };
  bool ordinal = false;
  bool names_relation = false;  // a noun of the phrase names a relation value ("end": back)
  for (const auto& w : p.words)
    if (w.pos.rfind("NN", 0) == 0)
      for (int v : cs.values_of_word(lower(w.text), w.pos)) names_relation |= cs.relation_axis(v) != 0;
  for (size_t i = 0; i < p.words.size(); ++i) {
    const Word& w = p.words[i];
    if (!modifier(p, i)) add(pf.word_values, w);
    const std::string lw = lower(w.text);
    const bool np = p.label == "NP";
    // "last" and the ordinals only in a noun phrase ("the last office", not "at last"; "the second
    // office", not "first go to ...").
    if (lw != "last" || np) pf.superlative_axes |= superlative_axis(lw);
    // An adjective of distance before a noun means the extreme: "the far staircase", "the near kitchen";
    // not before a noun that names a relation itself ("the far end (of the hall)": the back, not the farthest).
    if (np && w.pos == "JJ" && (lw == "far" || lw == "near") && !names_relation) pf.superlative_axes |= lw == "far" ? 2u : 1u;
    if (int n = ordinal_of(lw); n > 0 && np) pf.superlative_rank = n, pf.ordinal = n, ordinal = true;
  }
  // An ordinal alone counts from the robot: "the second office" is the second nearest.
  if (ordinal && !pf.superlative_axes) pf.superlative_axes = 1u;
  auto subtree = [&](const Phrase& q, auto&& self) -> void {
    for (size_t i = 0; i < q.words.size(); ++i)
      if (!modifier(q, i)) add(pf.yield_values, q.words[i]);
    for (const auto& c : q.children) self(c, self);
  };
  subtree(p, subtree);
  // The count said with the phrase's head, outside its PPs: "the two closest (chairs) in the row of four"
  // is two. A count is a number word or numeral greater than one, not an ordinal; a value it names may
  // also be an index ("2"), but must be of some other domain too.
  std::vector<const Word*> head;
  // A PP led by a superlative ("the two blocks (nearest the robot)", as H2SL's parses read it) says the
  // superlative of the head: its leading word counts with the head's.
  auto outside_pps = [&](const Phrase& q, auto&& self) -> void {
    for (const auto& w : q.words) head.push_back(&w);
    for (const auto& c : q.children)
      if (c.label != "PP") self(c, self);
      else if (!c.words.empty() && lower(c.words.front().text) != "last" && superlative_axis(lower(c.words.front().text)))
        head.push_back(&c.words.front());
  };
  outside_pps(p, outside_pps);
  for (const Word* w : head) pf.head_axes |= superlative_axis(lower(w->text));
  for (const Word* w : head) {
    const std::string lw = lower(w->text);
    if (int n = ordinal_of(lw); n > 0) pf.head_rank = n;
    if (lw == "nearest" || lw == "closest") pf.reference_words |= 1u;
    if (lw == "farthest" || lw == "furthest") pf.reference_words |= 2u;
  }
  // The superlative's complement: "the nearest stairs (to the lab)", "the farthest office (from the lab)".
  if (pf.reference_words & pf.superlative_axes)
    for (size_t c = 0; c < p.children.size() && pf.complement_child < 0; ++c) {
      const Phrase& k = p.children[c];
      if (k.label != "PP" || k.words.empty()) continue;
      const std::string lw = lower(k.words.front().text);
      if (lw == "to" || lw == "from") pf.complement_child = static_cast<int>(c);
    }
  for (const Word* w : head) {
    if (ordinal_of(lower(w->text)) > 0) continue;
    std::vector<int> named;
    add(named, *w);
    for (int v : named)
      if (cs.value_int(v) > 1 && (cs.value_domains(v) & ~cs.index_domains())) pf.head_count = std::max(pf.head_count, cs.value_int(v));
  }
  // "The farthest block (in the column of four)": one block, whatever sets its words could describe.
  bool singular = false, plural = false;
  for (const Word* w : head) {
    if (w->pos == "NNS" || w->pos == "NNPS") plural = true;
    if (w->pos != "NN" || singular) continue;
    std::vector<int> named;
    add(named, *w);
    for (int v : named)
      for (int e = 0; e < cs.entity_count() && !singular; ++e) singular = cs.entity_type_value(e) == v;
  }
  pf.head_singular = singular && !plural && pf.head_count == 0;
  for (int v : pf.yield_values) pf.yield_domains |= cs.value_domains(v);
  pf.has_children = !p.children.empty();
  return pf;
}

std::vector<double> phrase_weights(const FactorModel& m, const PhraseFeatures& pf) {
  const size_t G = static_cast<size_t>(m.ground.size());
  std::vector<double> u(G, 0.0);
  if (!m.w.empty())
    for (int l : pf.lang) {
      const double* row = m.w.data() + static_cast<size_t>(l) * G;
      for (size_t g = 0; g < G; ++g) u[g] += row[g];
    }
  return u;
}

static void word_marks(const CompiledSpace& cs, const PhraseFeatures& pf, Workspace& ws) {
  if (ws.word_mark.size() < static_cast<size_t>(cs.value_count())) {
    ws.word_mark.assign(cs.value_count(), 0);
    ws.yield_mark.assign(cs.value_count(), 0);
    ws.word_epoch = 0;
  }
  ++ws.word_epoch;
  for (int v : pf.word_values) ws.word_mark[v] = ws.word_epoch;
  for (int v : pf.yield_values) ws.yield_mark[v] = ws.word_epoch;
  ws.has_children = pf.has_children;
  ws.superlative_axes = pf.superlative_axes;
  ws.superlative_rank = pf.superlative_rank;
  ws.ordinal = pf.ordinal;
  ws.yield_domains = pf.yield_domains;
  ws.head_count = pf.head_count;
  ws.head_singular = pf.head_singular;
  ws.head_axes = pf.head_axes;
  ws.head_rank = pf.head_rank;
  ws.reference_words = pf.reference_words;
  ws.complement_child = pf.complement_child;
  ws.word_axis = 0;
  for (const auto& [v, axis] : cs.axis_values())
    if (ws.word_mark[static_cast<size_t>(v)] == ws.word_epoch) ws.word_axis |= axis;
}

void begin_phrase(const FactorModel& m, const CompiledSpace& cs, const PhraseFeatures& pf, Workspace& ws) {
  const size_t G = static_cast<size_t>(m.ground.size());
  ws.u.assign(G, 0.0);
  if (!m.w.empty())
    for (int l : pf.lang) {
      const double* row = m.w.data() + static_cast<size_t>(l) * G;
      double* u = ws.u.data();
      for (size_t g = 0; g < G; ++g) u[g] += row[g];
    }
  ws.u_ptr = ws.u.data();
  word_marks(cs, pf, ws);
}

void begin_phrase(const std::vector<double>& u, const CompiledSpace& cs, const PhraseFeatures& pf, Workspace& ws) {
  ws.u_ptr = u.data();
  word_marks(cs, pf, ws);
}

void begin_context(const CompiledSpace& cs, const std::vector<const std::vector<int>*>& child_sets, Workspace& ws) {
  if (ws.item_mark.size() < static_cast<size_t>(cs.size()) || ws.entity_mark.size() < static_cast<size_t>(cs.entity_count()) ||
      ws.value_mark.size() < static_cast<size_t>(cs.value_count())) {
    ws.item_mark.assign(std::max<size_t>(ws.item_mark.size(), cs.size()), 0);
    ws.entity_mark.assign(std::max<size_t>(ws.entity_mark.size(), cs.entity_count()), 0);
    ws.member_mark.assign(ws.entity_mark.size(), 0);
    ws.member_rank.assign(ws.entity_mark.size(), {0, 0, 0, 0, 0});
    ws.member_size.assign(ws.entity_mark.size(), 0);
    ws.value_mark.assign(std::max<size_t>(ws.value_mark.size(), cs.value_count()), 0);
    ws.group_mark.assign(ws.value_mark.size(), 0);
    ws.group_objects.assign(ws.value_mark.size(), 0);
    ws.group_set_members.assign(ws.value_mark.size(), 0);
    ws.epoch = 0;
  }
  ++ws.epoch;
  ws.child_relations.clear();
  ws.child_kinds.clear();
  ws.children_empty = true;
  ws.child_counts = 0;
  ws.largest_child_set = 0;
  ws.child_dirs = 0;
  ws.child_axis = 0;
  ws.child_index = 0;
  ws.child_sets = false;
  auto group = [&](int t) {
    if (ws.group_mark[static_cast<size_t>(t)] != ws.epoch)
      ws.group_mark[static_cast<size_t>(t)] = ws.epoch, ws.group_objects[static_cast<size_t>(t)] = 0, ws.group_set_members[static_cast<size_t>(t)] = 0;
    return static_cast<size_t>(t);
  };
  for (const auto* set : child_sets) {
    for (int id : *set) {
      ws.children_empty = false;
      ws.item_mark[id] = ws.epoch;
      const Item& it = cs.item(id);
      if (std::find(ws.child_kinds.begin(), ws.child_kinds.end(), it.kind) == ws.child_kinds.end())
        ws.child_kinds.push_back(it.kind);
      const CompiledSpace::KindFeatures& kf = cs.kind_features(it.kind);
      int entity = -1;
      for (int a = 0; a < it.nargs; ++a) {
        if (it.entity_mask & (1u << a)) {
          const int e = it.arg[a];
          ws.entity_mark[e] = ws.epoch;
          ws.value_mark[cs.entity_type_value(e)] = ws.epoch;
          entity = e;
          // A set a child places something relative to ("in front of the robot": region_container(front, the
          // hands)) is a reference, not a set to choose members from.
          if (cs.is_set(e) && it.relation_arg < 0) {
            ws.child_sets = true;
            const CompiledSpace::SetInfo& si = cs.set_info(e);
            for (size_t m = 0; m < si.members.size(); ++m) {
              const size_t x = static_cast<size_t>(si.members[m]);
              // Ranked in the largest child set that holds it: "the two nearest (of them) in the column" ranks
              // within the column, not within the pair the first child already chose.
              const uint16_t n = static_cast<uint16_t>(std::min<size_t>(si.members.size(), 65535));
              ws.largest_child_set = std::max(ws.largest_child_set, n);
              if (ws.member_mark[x] != ws.epoch || ws.member_size[x] < n)
                ws.member_mark[x] = ws.epoch, ws.member_rank[x] = si.member_rank[m], ws.member_size[x] = n;
            }
            ws.group_set_members[group(si.group_value)] |= si.mask;
          } else {
            ws.group_objects[group(cs.entity_type_value(e))] |= cs.entity_bit(e);
          }
        } else {
          ws.value_mark[it.arg[a]] = ws.epoch;
          if ((kf.arg_domains[a] & cs.index_domains()) && cs.value_int(it.arg[a]) > 0 && !ws.child_index) ws.child_index = cs.value_int(it.arg[a]);
          else if (cs.value_int(it.arg[a]) > 1) ws.child_counts |= uint64_t{1} << std::min(cs.value_int(it.arg[a]), 63);
          ws.child_dirs |= cs.line_direction(it.arg[a]);
        }
      }
      if (it.relation_arg >= 0) {
        if (entity >= 0) ws.child_relations.emplace_back(it.arg[it.relation_arg], entity);
        ws.child_axis |= cs.relation_axis(it.arg[it.relation_arg]);
      }
    }
  }
  // Several axes named by the children: a side or the centre wins over distance ("the farthest block"
  // with "on the left" is the leftmost: H2SL's annotators read "the second farthest to the left" so).
  if (const unsigned lateral = ws.child_axis & (4u | 8u | 16u)) ws.child_axis = lateral;
  ws.child_named_index = ws.child_index > 0;
  if (!ws.child_index) ws.child_index = 1;
  // "The office closest to the lab": the superlative (the phrase's or below it, outside PPs) measured from
  // the reference of a relation a child expressed.
  // "The office closest to the lab": nearest/farthest said outside the PPs (the phrase's own words, or an
  // ADJP or relative clause below it) with a near/far relation a child expressed, measured from its reference.
  // The superlative's complement ("to the lab") gives its entities as references too.
  ws.reference_entities.clear();
  ws.reference_axes = 0;
  if (ws.reference_words) {
    // The robot (or a part of it) is no reference: "the barrel farthest (away) from the robot" is the
    // superlative from the robot, judged by the robot's own ranks.
    for (const auto& [rel, other] : ws.child_relations)
      if (cs.distance_relation(rel) && !cs.is_robot(other)) ws.reference_entities.push_back(other);
    if (ws.complement_child >= 0 && static_cast<size_t>(ws.complement_child) < child_sets.size())
      for (int id : *child_sets[static_cast<size_t>(ws.complement_child)]) {
        const Item& it = cs.item(id);
        for (int a = 0; a < it.nargs; ++a)
          if ((it.entity_mask & (1u << a)) && !cs.is_set(it.arg[a]) && !cs.is_robot(it.arg[a])) ws.reference_entities.push_back(it.arg[a]);
      }
    if (!ws.reference_entities.empty()) ws.reference_axes = ws.reference_words;
  }
}

namespace {

template <class F>
inline void for_each_feature(const CompiledSpace& cs, int i, const Workspace& ws, F&& f) {
  const Item& it = cs.item(i);
  // In a superlative phrase the ranks are off: "the second nearest" is judged by superlative_named, the
  // same feature as "the furthest", not by which rank its words were seen with.
  // So are they when a child names the index ("the fourth block (from the left)"): set_rank judges it.
  const int* static_stop = cs.static_end(i) - (ranks_dropped(ws) ? it.rank_feats : 0);
  for (const int* p = cs.static_begin(i); p != static_stop; ++p) f(*p);
  const CompiledSpace::KindFeatures& kf = cs.kind_features(it.kind);
  if (ws.item_mark[i] == ws.epoch) f(kf.child_expressed);
  if (ws.has_children && ws.children_empty) f(kf.children_empty);
  unsigned mask = 0;
  for (int a = 0; a < it.nargs; ++a) {
    bool ent = it.entity_mask & (1u << a);
    int v = ent ? cs.entity_type_value(it.arg[a]) : it.arg[a];
    bool ref = ent ? ws.entity_mark[it.arg[a]] == ws.epoch : ws.value_mark[v] == ws.epoch;
    if (ref) f(kf.referenced[a]), mask |= 1u << a;
    if (ws.word_mark[v] == ws.word_epoch) f(kf.word_is[a]), f(ent ? cs.entity_word_is() : cs.value_word_is());
    if (!ent && ws.yield_mark[v] != ws.word_epoch && (ws.yield_domains & kf.arg_domains[a])) f(kf.yield_other[a]);
    if (!ent && kf.cooccurs[a] >= 0)
      for (int other : cs.cooccurring(v))
        if (ws.value_mark[static_cast<size_t>(other)] == ws.epoch) {
          f(kf.cooccurs[a]);
          break;
        }
    if (ws.yield_mark[v] == ws.word_epoch) f(kf.yield_is[a]);
    // An index against the phrase's ordinal, whatever the number: "the fourth block" is index 4 as "the
    // second block" is index 2, so a rank seen rarely in training is named as the common ones are.
    if (!ent && ws.ordinal && (kf.arg_domains[a] & cs.index_domains()))
      f(cs.value_int(v) == ws.ordinal ? kf.ordinal_named[a] : kf.ordinal_other[a]);
    // From the robot, unless the superlative is measured from a reference ("the office closest (to the lab)").
    if (const unsigned robot_axes = ws.superlative_axes & ~ws.reference_axes; ent && robot_axes && cs.has_peers(it.arg[a])) {
      // "The two leftmost barrels": any of the first that many when a count goes with the superlative.
      bool named = cs.axes_at_rank(it.arg[a], ws.superlative_rank) & robot_axes;
      if (ws.superlative_rank == 1)
        for (int k = 2; k <= std::min(ws.head_count, 255) && !named; ++k) named = cs.axes_at_rank(it.arg[a], k) & robot_axes;
      f(named ? kf.superlative_named[a] : kf.superlative_other[a]);
    }
    // A near/far relation a superlative measures ("closest to the lab") is no filter: "the office nearest
    // the lab" is one office, not every office near it; the superlative below judges it.
    if (ent)
      for (const auto& [rel, other] : ws.child_relations)
        if (!(ws.reference_axes && cs.distance_relation(rel)) && cs.relation_holds(rel, it.arg[a], other)) {
          f(kf.in_child_relation[a]);
          break;
        }
    if (ent && ws.reference_axes) {
      // Nearest (farthest) of its type to a reference: the n-th with an ordinal ("the second closest to"),
      // any of the first that many with a count ("the two offices closest to the lab").
      const int n = ws.superlative_axes ? ws.superlative_rank : ws.head_rank;
      const int upto = n == 1 && ws.head_count > 1 ? std::min(ws.head_count, 255) : n;
      const int from = upto == n ? n : 1;
      bool ranked = false, named = false;
      for (int other : ws.reference_entities) {
        const std::array<uint8_t, 2> r = cs.reference_rank(it.arg[a], other);
        ranked |= r[0] != 0;
        named |= ((ws.reference_axes & 1u) && r[0] >= from && r[0] <= upto) || ((ws.reference_axes & 2u) && r[1] >= from && r[1] <= upto);
      }
      if (ranked) {
        f(named ? kf.ref_superlative_named[a] : kf.ref_superlative_other[a]);
        // Said with the phrase's own words ("the second nearest office (to the elevator)"): the superlative
        // feature too, measured from the reference instead of the robot, so that what "the nearest office"
        // taught serves it.
        if (ws.superlative_axes & ws.reference_axes) f(named ? kf.superlative_named[a] : kf.superlative_other[a]);
      }
    }
    if (ent && ws.child_counts && !cs.is_set(it.arg[a])) {
      // "The column of four blocks" said below, with no set of it expressed: a member of a closed line (or
      // group) of that many of its type, in the direction the children's container type names.
      const auto& mc = cs.member_counts(it.arg[a]);
      const uint64_t lines = (ws.child_dirs & 1u ? mc[0] : 0) | (ws.child_dirs & 2u ? mc[1] : 0) | (ws.child_dirs & 3u ? 0 : mc[2]);
      f(lines & ws.child_counts ? kf.counted_member_named[a] : kf.counted_member_other[a]);
    }
    if (ent && cs.is_set(it.arg[a])) {
      // A set against the children's objects and sets, and its count against the numbers said.
      const CompiledSpace::SetInfo& si = cs.set_info(it.arg[a]);
      const size_t t = static_cast<size_t>(si.group_value);
      if (si.mask && ws.group_mark[t] == ws.epoch) {
        if (ws.group_objects[t] == si.mask) f(kf.members_expressed[a]);
        if (ws.group_set_members[t] && (si.mask & ~ws.group_set_members[t]) == 0 && ws.entity_mark[it.arg[a]] != ws.epoch)
          f(kf.within_child_set[a]);
      }
      const int cv = si.count_value;
      if (ws.yield_mark[cv] == ws.word_epoch) f(kf.count_named[a]);
      else if (ws.yield_domains & cs.value_domains(cv)) f(kf.count_other[a]);
      if (ws.value_mark[cv] == ws.epoch) f(kf.count_referenced[a]);
      // "The two closest (chairs of the row)": every member among the first that many on the axis named,
      // in the child's set when they belong to one, else among their type; "the two middle": all central.
      unsigned axis = ws.superlative_axes ? ws.superlative_axes : ws.child_axis ? ws.child_axis : ws.word_axis ? ws.word_axis : ws.head_axes;
      if (axis) {
        const int k = static_cast<int>(si.members.size());
        bool named = false;
        for (int b = 0; b < 4 && !named; ++b) {
          if (!((axis >> b) & 1u)) continue;
          bool all = true;
          for (int m : si.members) {
            // Its rank in the child's set when it belongs to one, else among its type; members of a child's
            // set all from the largest the children named (not the column's nearest with the pair's second).
            const bool in_set = ws.member_mark[m] == ws.epoch;
            const int r = in_set ? ws.member_rank[m][static_cast<size_t>(b)] : cs.axis_rank(m, b);
            all &= r >= 1 && r <= k && (!in_set || ws.member_size[m] == ws.largest_child_set);
          }
          named = all;
        }
        if (axis & 16u) {
          // Central in the child's set, or, when no child expressed a set of its type, among its type.
          const bool type_set = ws.group_mark[t] == ws.epoch && ws.group_set_members[t] != 0;
          bool all = true;
          for (int m : si.members) all &= ws.member_mark[m] == ws.epoch ? ws.member_rank[m][4] != 0 : !type_set && cs.central(m);
          named |= all;
        }
        // A singular head with no count names one entity, not a set at the extreme ("the farthest block (from
        // the robot in the column of four)" is not the column, though the column is the four farthest).
        if (ws.head_singular) named = false;
        f(named ? kf.extreme_named[a] : kf.extreme_other[a]);
      }
    } else if (ent && (ws.child_sets || ws.child_named_index)) {
      // A member of a child's set, and its rank there (or, when a child names an index, among its type)
      // on the axis the phrase or a child names: "the second cone from the left (in the row)".
      const int e = it.arg[a];
      const bool member = ws.member_mark[e] == ws.epoch;
      if (member) f(kf.in_child_set[a]);
      if (member || (ws.child_named_index && cs.has_peers(e))) {
        unsigned axis = ws.superlative_axes;
        int n = ws.superlative_rank;
        if (!axis) axis = ws.child_axis, n = ws.child_index;
        if (!axis) axis = ws.word_axis, n = 1;
        if (!axis) axis = ws.head_axes, n = 1;
        if (axis) {
          // The entity's rank on axis bit b: in the child's set, else among the entities of its type.
          auto at_rank = [&](int b, int k) {
            return (member ? ws.member_rank[e][static_cast<size_t>(b)] : cs.axis_rank(e, b)) == k;
          };
          // A count said with the superlative ("the two closest") takes the first that many.
          const int upto = n == 1 && ws.head_count > 1 ? std::min(ws.head_count, 255) : n;
          bool named = false;
          for (int b = 0; b < 4; ++b)
            if ((axis >> b) & 1u)
              for (int k = upto == n ? n : 1; k <= upto && !named; ++k) named = at_rank(b, k);
          // Outside the largest set the children named, the first that many of a set of no more than that
          // many is no choice ("the two nearest" pair beside "the column of four"): not what a rank names.
          if (member && upto > 1 && ws.member_size[e] <= upto && ws.largest_child_set > ws.member_size[e]) named = false;
          // The centre: the middle member of the child's set, else the middle one of its type ("the middle block").
          if (axis & 16u) named |= member ? ws.member_rank[e][4] != 0 : cs.central(e);
          f(named ? kf.set_rank_named[a] : kf.set_rank_other[a]);
        }
      }
    }
  }
  if (ws.has_children) {
    f(kf.refmask[mask]);
    for (int k : ws.child_kinds) f(kf.child_kind[k]);
  }
}

}  // namespace

void item_features(const CompiledSpace& cs, int i, Workspace& ws) {
  ws.feats.clear();
  for_each_feature(cs, i, ws, [&](int g) {
    if (g >= 0) ws.feats.push_back(g);
  });
}

double item_score(const CompiledSpace& cs, int i, const Workspace& ws) {
  double s = 0;
  const double* u = ws.u_ptr;
  for_each_feature(cs, i, ws, [&](int g) {
    if (g >= 0) s += u[g];
  });
  return s;
}

std::vector<Contribution> explain(const FactorModel& m, const CompiledSpace& cs, const PhraseFeatures& pf, int i, Workspace& ws) {
  item_features(cs, i, ws);
  const size_t G = static_cast<size_t>(m.ground.size());
  std::vector<Contribution> out;
  if (m.w.empty()) return out;
  for (int g : ws.feats)
    for (int l : pf.lang) out.push_back({l, g, m.w[static_cast<size_t>(l) * G + static_cast<size_t>(g)]});
  std::stable_sort(out.begin(), out.end(), [](const Contribution& a, const Contribution& b) { return std::fabs(a.weight) > std::fabs(b.weight); });
  return out;
}

}  // namespace hdcg
