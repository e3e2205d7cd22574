// The headless CLI as a user runs it: exit codes and messages.
// Acceptance 5 of the core issue: the bad-input suite.
#include <sys/wait.h>

#include <gtest/gtest.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <algorithm>
#include <map>
#include <set>

#include "../test_util.h"
#include "corpus/json.h"
#include "corpus/formats.h"

namespace fs = std::filesystem;

struct CliRun {
  int exit_code = -1;
  bool crashed = false;
  std::string output;
};

static CliRun run_shell(const std::string& cmd);

static CliRun run(const std::string& args) { return run_shell(std::string(HDCG_CLI) + " " + args + " 2>&1"); }

// `cmd` as the shell reads it; the result is what reaches the pipe.
static CliRun run_shell(const std::string& cmd) {
  CliRun r;
  FILE* p = popen(cmd.c_str(), "r");
  if (!p) return r;
  std::array<char, 4096> buf;
  size_t n;
  while ((n = fread(buf.data(), 1, buf.size(), p)) > 0) r.output.append(buf.data(), n);
  int st = pclose(p);
  r.crashed = WIFSIGNALED(st);
  r.exit_code = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
  return r;
}

static std::string bad(const std::string& f) { return hdcg::test::source_dir() + "/tests/data/bad/" + f; }

class BadInput : public ::testing::TestWithParam<std::string> {};

TEST_P(BadInput, OneClearLineWithFileAndLineAndNonZeroExit) {
  std::string f = bad(GetParam());
  CliRun r = run("validate '" + f + "'");
  EXPECT_FALSE(r.crashed) << r.output;
  EXPECT_NE(r.exit_code, 0) << r.output;
  EXPECT_TRUE(r.exit_code == 1 || r.exit_code == 2) << r.exit_code;
  // The first line: "<file>:<line>: <message>", line >= 1, and a message.
  std::string first = r.output.substr(0, r.output.find('\n'));
  // Split "<file>:<line>: <message>" at the first ":<digits>: ".
  size_t colon = first.find(".json:") != std::string::npos ? first.find(".json:") + 5 : first.find(".xml:") + 4;
  ASSERT_NE(colon, std::string::npos + 4) << first;
  size_t end = first.find(": ", colon + 1);
  ASSERT_NE(end, std::string::npos) << first;
  std::string file = first.substr(0, colon), line = first.substr(colon + 1, end - colon - 1),
              message = first.substr(end + 2);
  ASSERT_FALSE(line.empty()) << first;
  ASSERT_TRUE(std::all_of(line.begin(), line.end(), ::isdigit)) << first;
  EXPECT_GE(std::stoi(line), 1) << first;
  EXPECT_GT(message.size(), 10u) << first;
  EXPECT_NE(file.find(GetParam()), std::string::npos) << first;
  std::cout << first << "\n";
}

// A tree whose words run in another order than its instruction is the data's own mistake (three of H2SL's
// manipulation files): a warning at its line, the file loads as it is and validate exits 0.
TEST(Cli, WordOrderBrokenIsAWarningAtItsLineAndTheFileStillLoads) {
  std::string f = bad("word_order.json");
  CliRun r = run("validate '" + f + "'");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("word_order.json:"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find(": warning: word order broken: the tree reads"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("0 problem(s), 1 warning(s)"), std::string::npos) << r.output;
  hdcg::Corpus c = hdcg::load_corpus({f});
  EXPECT_EQ(c.examples.size(), 1u);
  EXPECT_TRUE(c.issues.empty());
}

INSTANTIATE_TEST_SUITE_P(
    Suite, BadInput,
    ::testing::Values("truncated.xml", "unknown_tag.xml", "missing_object.xml", "nonnumeric_position.xml",
                      "duplicate_ids.xml", "external_entity.xml", "entity_bomb.xml", "bad_order.xml",
                      "unknown_grounding.xml", "wrong_root.xml", "no_tree.xml", "empty.json", "garbage.xml",
                      "truncated.json", "wrong_version.json", "unknown_kind.json", "bad_constituent_syntax.json",
                      "world_missing.json", "cyclic_world_ref.json", "degenerate_region.json", "not_a_number.json",
                      "unknown_entity_class.json", "missing_region.json", "duplicate_entity.json",
                      "empty_phrase.json", "unknown_schema.json", "unknown_rule_category.json", "duplicate_key.json"),
    [](const auto& param_info) {
      std::string s = param_info.param;
      for (char& c : s)
        if (!isalnum(static_cast<unsigned char>(c))) c = '_';
      return s;
    });

static std::string temp_file(const std::string& name, const std::string& content) {
  static const fs::path d = hdcg::test::test_dir("hdcg_cli_files_");  // one per process
  std::ofstream(d / name) << content;
  return (d / name).string();
}

TEST(BadInputGenerated, TenThousandDeepXmlIsRefused) {
  std::string s = "<?xml version=\"1.0\"?>\n<root>\n<world/>\n";
  for (int i = 0; i < 10000; ++i) s += "<NP>";
  for (int i = 0; i < 10000; ++i) s += "</NP>";
  s += "\n</root>\n";
  CliRun r = run("validate " + temp_file("deep.xml", s));
  EXPECT_FALSE(r.crashed);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.output.find("deep.xml:"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("depth"), std::string::npos) << r.output;
}

TEST(BadInputGenerated, TenThousandDeepJsonIsRefused) {
  std::string s = "{\"format\": \"hdcg-example\", \"version\": 1, \"tree\": ";
  for (int i = 0; i < 10000; ++i) s += "[";
  CliRun r = run("validate " + temp_file("deep.json", s));
  EXPECT_FALSE(r.crashed);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.output.find("deep.json:1: JSON nested deeper than"), std::string::npos) << r.output;
}

TEST(Validate, CleanFilesExitZero) {
  CliRun r = run("validate " + hdcg::test::source_dir() + "/tests/data/good_example.json " + hdcg::test::source_dir() +
              "/assets");
  EXPECT_EQ(r.exit_code, 0) << r.output;
}

TEST(Validate, UnreadableFileExitsTwo) {
  CliRun r = run("validate /nonexistent/file.json");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("/nonexistent/file.json"), std::string::npos);
}

TEST(Validate, TheSharedCorporaAreClean) {
  HDCG_REQUIRE_CORPUS(p32, "paper-32");
  HDCG_REQUIRE_CORPUS(e34, "example-34");
  CliRun r = run("validate " + p32 + " " + e34);
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("66 file(s), 0 problem(s)"), std::string::npos) << r.output;  // 32 + 34 validated, not 0
}

TEST(Info, PrintsCountsAndJson) {
  HDCG_REQUIRE_CORPUS(e34, "example-34");
  CliRun r = run("info --json " + e34);
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("\"loaded\": 34"), std::string::npos);
  EXPECT_NE(r.output.find("\"constituents\":"), std::string::npos);
  CliRun t = run("info " + hdcg::test::source_dir() + "/assets/corpus/navigation");
  EXPECT_NE(t.output.find("70 constituents, 13 rules; root rules admit 9"), std::string::npos) << t.output;
}

TEST(Convert, XmlToJsonAndBack) {
  HDCG_REQUIRE_CORPUS(p32, "paper-32");
  fs::path out = hdcg::test::test_dir("hdcg_convert_test_");
  fs::remove_all(out);
  CliRun a = run("convert " + p32 + " --to json --out " + (out / "json").string());
  EXPECT_EQ(a.exit_code, 0) << a.output;
  EXPECT_TRUE(fs::exists(out / "json" / "example_0001.json"));
  CliRun b = run("convert " + (out / "json").string() + " --to h2sl-master --out " + (out / "xml").string());
  EXPECT_EQ(b.exit_code, 0) << b.output;
  EXPECT_TRUE(fs::exists(out / "xml" / "example_0032.xml"));
  CliRun bad_fmt = run("convert " + p32 + " --to yaml --out " + out.string());
  EXPECT_NE(bad_fmt.exit_code, 0);
  fs::remove_all(out);
}

// Reliability (issue 14, item 14): two corpora with the same file names into one folder.
TEST(Convert, NameCollisionsAreDisambiguatedNeverOverwritten) {
  HDCG_REQUIRE_CORPUS(p32, "paper-32");
  HDCG_REQUIRE_CORPUS(e34, "example-34");
  fs::path out = hdcg::test::test_dir("hdcg_convert_collide_");
  fs::remove_all(out);
  CliRun a = run("convert " + p32 + " " + e34 + " --to json --out " + out.string());
  EXPECT_EQ(a.exit_code, 0) << a.output;
  size_t files = 0;
  for (const auto& e : fs::directory_iterator(out)) files += e.path().extension() == ".json";
  EXPECT_EQ(files, 66u);
  EXPECT_NE(a.output.find("wrote 66 example(s)"), std::string::npos) << a.output;
  EXPECT_NE(a.output.find("32 renamed"), std::string::npos) << a.output;
  EXPECT_TRUE(fs::exists(out / "example-34_example_0001.json"));
  fs::remove_all(out);
}

TEST(Space, ThePapersWorkedExample) {
  std::string w = hdcg::test::source_dir() + "/assets/corpus/navigation/worlds/fig2.json";
  CliRun r = run("space " + w + " --schema navigation --rules region_type:kitchen,region_type:hallway,spatial_relation:back --list");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("70 constituents (region 7, spatial_relation 56, goal 7), 13 rules"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("admit 9 constituents"), std::string::npos) << r.output;
}

TEST(Cli, BadArgumentsExitNonZero) {
  EXPECT_NE(run("").exit_code, 0);
  EXPECT_NE(run("frobnicate").exit_code, 0);
  EXPECT_NE(run("convert x").exit_code, 0);
}

// ---- train / infer / eval -------------------------------------------------

static std::string nav_dir() { return hdcg::test::source_dir() + "/assets/corpus/navigation"; }
static std::string hw_dir() { return hdcg::test::source_dir() + "/assets/corpus/handwritten"; }

// End to end from raw text (issue 13): eval --folds --raw --train-also, and parse-eval --with.
TEST(Cli, RawTextCrossValidationAndParseEvalWithMoreTrees) {
  CliRun no_folds = run("eval " + hw_dir() + " --raw");
  EXPECT_EQ(no_folds.exit_code, 1) << no_folds.output;  // a usage error
  EXPECT_NE(no_folds.output.find("--raw and --train-also go with --folds K"), std::string::npos) << no_folds.output;
  const std::string kinds = hdcg::test::source_dir() + "/tests/data/handwritten/second_round_kinds.tsv";
  // The cross-validations on the two new worlds' 41 examples (the whole corpus is generalisation_test's):
  // every one is in the kinds table, which lists more.
  const fs::path part = hdcg::test::test_dir("hdcg_cli_raw_");
  fs::copy(hw_dir() + "/worlds", part / "worlds", fs::copy_options::recursive);
  for (const auto& f : fs::directory_iterator(hw_dir())) {
    const std::string name = f.path().filename().string();
    if (name.rfind("hw_annex_", 0) == 0 || name.rfind("hw_wing_", 0) == 0) fs::copy_file(f.path(), part / name);
  }
  CliRun raw = run("eval " + part.string() + " --folds 5 --raw --lambdas 0.02 --engine hdcg --train-also " + nav_dir() + " --json --kinds " + kinds);
  ASSERT_EQ(raw.exit_code, 0) << raw.output;
  EXPECT_NE(raw.output.find("\"parse\": \"exact\""), std::string::npos);
  EXPECT_EQ(raw.output.find("\"parse\": \"no parse\""), std::string::npos);
  EXPECT_EQ(raw.output.find("nav_0001"), std::string::npos) << "a --train-also example was tested";
  CliRun text = run("eval " + part.string() + " --folds 5 --raw --lambdas 0.02 --engine dcg --train-also " + nav_dir() + " --kinds " + kinds);
  ASSERT_EQ(text.exit_code, 0) << text.output;
  // --kinds: a row per kind of the table (14 relations, 17 superlatives with a reference, 10 loose type
  // words in these two worlds), no row of unlisted examples (there are none), and the table's entries
  // for the other worlds said to name no example evaluated.
  EXPECT_NE(text.output.find("by kind, dcg: relation "), std::string::npos) << text.output;
  EXPECT_NE(text.output.find("relation "), std::string::npos) << text.output;
  EXPECT_NE(text.output.find("/14 ("), std::string::npos) << text.output;
  EXPECT_NE(text.output.find("; superlative-with-reference "), std::string::npos) << text.output;
  EXPECT_EQ(text.output.find("(unlisted)"), std::string::npos) << text.output;
  EXPECT_NE(text.output.find("39 of 80 entries name no example evaluated"), std::string::npos) << text.output;
  EXPECT_NE(raw.output.find("\"by_kind\": {"), std::string::npos);
  EXPECT_NE(raw.output.find("\"loose-type-word\": {"), std::string::npos);
  fs::remove_all(part);
  // A bad table is refused before any work, naming its line; a missing one exits 2.
  const std::string bad = (fs::temp_directory_path() / "hdcg_cli_bad_kinds.tsv").string();
  hdcg::write_file_atomic(bad, "relation\thw_fig2_0037.json\nrelation hw_fig2_0038.json\n");
  CliRun refused = run("eval " + hw_dir() + " --model /nonexistent.model --engine hdcg --kinds " + bad);
  EXPECT_EQ(refused.exit_code, 1) << refused.output;
  EXPECT_NE(refused.output.find(bad + ":2: expected 'kind<TAB>file' (one tab)"), std::string::npos) << refused.output;
  EXPECT_EQ(run("eval " + hw_dir() + " --model /nonexistent.model --engine hdcg --kinds /nonexistent.tsv").exit_code, 2);
  fs::remove(bad);
  EXPECT_NE(text.output.find("5-fold cross-validation from raw text, dcg: root "), std::string::npos) << text.output;
  EXPECT_NE(text.output.find("complete accuracy is not defined"), std::string::npos);
  CliRun pe = run("parse-eval " + hw_dir() + " --with " + nav_dir());
  ASSERT_EQ(pe.exit_code, 0) << pe.output;
  EXPECT_NE(pe.output.find("leave-one-out over 205 trees (with 77 more in every grammar)"), std::string::npos) << pe.output;
  CliRun missing = run("parse-eval " + hw_dir() + " --with /nonexistent/corpus");
  EXPECT_EQ(missing.exit_code, 2) << missing.output;
  // The same examples scored and in the extra training data: refused, never a leak.
  CliRun leak = run("eval " + hw_dir() + " --folds 5 --raw --train-also " + hw_dir());
  EXPECT_EQ(leak.exit_code, 1) << leak.output;
  EXPECT_NE(leak.output.find("is both cross-validated and in --train-also"), std::string::npos) << leak.output;
  CliRun leak2 = run("parse-eval " + hw_dir() + " --with " + hw_dir());
  EXPECT_EQ(leak2.exit_code, 1) << leak2.output;
  EXPECT_NE(leak2.output.find("is both scored and in --with"), std::string::npos) << leak2.output;
  // Raw text: the JSON totals say how the trees were found and give no complete accuracy.
  EXPECT_NE(raw.output.find("\"parses\": {"), std::string::npos) << raw.output.substr(0, 400);
  EXPECT_EQ(raw.output.find("\"complete_accuracy\""), std::string::npos);
}

TEST(TrainInferEval, OnTheBundledPaperExample) {
  fs::path d = hdcg::test::test_dir("hdcg_cli_train_");
  fs::create_directories(d);
  std::string model = (d / "m.json").string();
  CliRun t = run("train " + nav_dir() + " --out " + model + " --lambda 0.02 --max-iter 100");
  ASSERT_EQ(t.exit_code, 0) << t.output;
  EXPECT_NE(t.output.find("symbols model:"), std::string::npos) << t.output;
  EXPECT_NE(t.output.find("rules model:"), std::string::npos) << t.output;
  CliRun i = run("infer --model " + model + " --example " + nav_dir() + "/paper_fig6.json --engine hdcg");
  ASSERT_EQ(i.exit_code, 0) << i.output;
  EXPECT_NE(i.output.find("Γ* = goal(r2)"), std::string::npos) << i.output;
  CliRun w = run("infer --model " + model + " --world " + nav_dir() + "/worlds/fig2.json --tree "
                 "'(VP (VB go) (PP (TO to) (NP (DT the) (NN kitchen))))' --engine dcg --json");
  ASSERT_EQ(w.exit_code, 0) << w.output;
  EXPECT_NE(w.output.find("\"groundings\""), std::string::npos) << w.output;
  CliRun e = run("eval " + nav_dir() + " --model " + model + " --engine dcg --json");
  ASSERT_EQ(e.exit_code, 0) << e.output;
  for (const char* key : {"\"examples\"", "\"root_accuracy\"", "\"complete_accuracy\"", "\"factor_evaluations\"",
                          "\"factor_evaluations_per_phrase\"", "\"cpu_seconds\"", "\"cpu_seconds_per_phrase\"",
                          "\"per_example\""})
    EXPECT_NE(e.output.find(key), std::string::npos) << key;
  EXPECT_NE(e.output.find("\"root_accuracy\": 1"), std::string::npos) << e.output;
  // G3 refuses a 70-constituent space with a message, not a hang.
  CliRun g = run("eval " + nav_dir() + " --model " + model + " --engine g3");
  EXPECT_EQ(g.exit_code, 1);
  EXPECT_NE(g.output.find("G3: phrase"), std::string::npos) << g.output;
  fs::remove_all(d);
}

TEST(TrainInferEval, BadArgumentsAndFilesExitNonZeroWithAMessage) {
  std::string bad_model = bad("truncated.json");
  CliRun a = run("eval " + nav_dir() + " --model " + bad_model + " --engine dcg");
  EXPECT_NE(a.exit_code, 0);
  EXPECT_NE(a.output.find("truncated.json:"), std::string::npos) << a.output;
  CliRun b = run("eval " + nav_dir() + " --model /nonexistent.json --engine dcg");
  EXPECT_NE(b.exit_code, 0);
  EXPECT_NE(b.output.find("/nonexistent.json"), std::string::npos) << b.output;
  CliRun c = run("eval " + nav_dir() + " --model x.json --engine g4");
  EXPECT_NE(c.exit_code, 0);
  CliRun d = run("infer --model x.json --beam 0");
  EXPECT_NE(d.exit_code, 0);
  CliRun e = run("train " + bad("unknown_kind.json") + " --out /tmp/hdcg_never.json");
  EXPECT_NE(e.exit_code, 0);
  EXPECT_FALSE(fs::exists("/tmp/hdcg_never.json"));
  CliRun f = run("train " + nav_dir() + " --out /tmp/x.json --lambda -1");
  EXPECT_NE(f.exit_code, 0);
}

TEST(Bench, JsonHasOneEntryPerWorkload) {
  CliRun b = run("bench " + nav_dir() + " --repeats 1 --json --no-generated");
  ASSERT_EQ(b.exit_code, 0) << b.output;
  EXPECT_EQ(b.output.front(), '{') << b.output;
  EXPECT_NE(b.output.find("\"workloads\""), std::string::npos);
  EXPECT_NE(b.output.find("\"ns_per_factor_evaluation\""), std::string::npos);
}

TEST(Parse, PrintsNBestWithLogProbabilities) {
  CliRun p = run("parse 'go to the kitchen that is down the hall' --n 3");
  ASSERT_EQ(p.exit_code, 0) << p.output;
  EXPECT_NE(p.output.find("(VP (VB go) (PP (TO to) (NP (NP (DT the) (NN kitchen)) (SBAR"), std::string::npos) << p.output;
  CliRun u = run("parse 'scurry towards the gazebo' --n 2");
  EXPECT_EQ(u.exit_code, 0) << u.output;
  fs::path g = hdcg::test::test_dir("hdcg_grammar_") / "g.json";
  CliRun s = run("parse 'go to the lab' --save " + g.string());
  ASSERT_EQ(s.exit_code, 0) << s.output;
  CliRun l = run("parse 'go to the lab' --grammar " + g.string());
  EXPECT_EQ(l.output, s.output);
  fs::remove(g);
  CliRun bad_g = run("parse 'go' --grammar " + bad("truncated.json"));
  EXPECT_NE(bad_g.exit_code, 0);
  EXPECT_NE(bad_g.output.find("truncated.json:"), std::string::npos) << bad_g.output;
}

TEST(Generate, IsByteIdenticalAndInfoReportsTheSize) {
  fs::path root = hdcg::test::test_dir("hdcg_gen_cli_"), a = root / "a", b = root / "b";
  fs::remove_all(a), fs::remove_all(b);
  ASSERT_EQ(run("generate --regions 10000 --seed 4 --examples 2 --out " + a.string()).exit_code, 0);
  ASSERT_EQ(run("generate --regions 10000 --seed 4 --examples 2 --out " + b.string()).exit_code, 0);
  {
    std::string cmd = "diff -r " + a.string() + " " + b.string() + " > /dev/null";
    EXPECT_EQ(std::system(cmd.c_str()), 0) << "generate is deterministic";
  }
  CliRun i = run("info " + a.string());
  EXPECT_NE(i.output.find("100000 constituents"), std::string::npos) << i.output;
  fs::remove_all(a), fs::remove_all(b);
}

// ---- experiments (--quick): the CSVs' structure, not the timings -------------

static std::vector<std::vector<std::string>> read_csv(const std::string& path) {
  std::ifstream in(path);
  std::vector<std::vector<std::string>> rows;
  std::string line;
  while (std::getline(in, line)) {
    std::vector<std::string> cells;
    size_t start = 0;
    for (;;) {
      size_t c = line.find(',', start);
      cells.push_back(line.substr(start, c == std::string::npos ? std::string::npos : c - start));
      if (c == std::string::npos) break;
      start = c + 1;
    }
    rows.push_back(cells);
  }
  return rows;
}

TEST(Experiment, ScalingQuickWritesTheCsvAndPlots) {
  fs::path d = hdcg::test::test_dir("hdcg_exp_scaling_");
  fs::remove_all(d);
  CliRun r = run("experiment scaling " + nav_dir() + " --quick --out " + d.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  auto rows = read_csv((d / "scaling.csv").string());
  ASSERT_GT(rows.size(), 10u);
  EXPECT_EQ(rows[0], (std::vector<std::string>{"source", "engine", "subset_size", "repeat", "example", "groundings",
                                               "phrases", "factor_evaluations", "cpu_seconds",
                                               "factor_evaluations_per_phrase", "cpu_seconds_per_phrase", "root_correct"}));
  std::set<std::string> engines, sources;
  for (size_t i = 1; i < rows.size(); ++i) {
    ASSERT_EQ(rows[i].size(), rows[0].size()) << i;
    engines.insert(rows[i][1]);
    sources.insert(rows[i][0]);
    EXPECT_GT(std::stoi(rows[i][5]), 0);
    EXPECT_GT(std::stoll(rows[i][7]), 0);
    EXPECT_GE(std::stod(rows[i][8]), 0);
    // Every DCG/HDCG row is scored (the cost comes with its accuracy); G3's reduced spaces are not.
    if (rows[i][1] != "g3") {
      EXPECT_TRUE(rows[i][11] == "0" || rows[i][11] == "1") << rows[i][11];
    }
    // Trained on the whole corpus and tested on it in a space cut down to a subset's symbols: a phrase's
    // features do not depend on the cut (the word classes are the whole schema's), so every answer is right.
    if (rows[i][0] == "corpus" && rows[i][1] != "g3") {
      EXPECT_EQ(rows[i][11], "1") << rows[i][1] << " " << rows[i][4] << " subset of " << rows[i][2];
    }
  }
  EXPECT_NE(r.output.find("generated root accuracy (a model trained on the bundled corpus: worlds it never saw): dcg "), std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("HDCG rule threshold 0.01 (an addition to the paper's method"), std::string::npos) << r.output;
  EXPECT_EQ(engines, (std::set<std::string>{"dcg", "hdcg", "g3"}));
  EXPECT_EQ(sources, (std::set<std::string>{"corpus", "generated"}));
  EXPECT_TRUE(fs::exists(d / "fig9-runtime.svg"));
  EXPECT_TRUE(fs::exists(d / "fig10-factor-evaluations.svg"));
  // The claims' outcomes, machine-readable. G3 searches the power set: its cost must grow exponentially
  // (exact factor counts, so this is deterministic). Every other claim has an outcome and its fit's r2.
  std::string claims = hdcg::read_file((d / "scaling-claims.csv").string());
  EXPECT_NE(claims.find("\n\"G3 exponential\",holds,"), std::string::npos) << claims;
  for (const char* c : {"corpus: HDCG slope below DCG's", "generated: HDCG slope below DCG's", "generated: HDCG intercept above DCG's"}) {
    size_t at = claims.find(std::string("\"") + c + "\",");
    ASSERT_NE(at, std::string::npos) << c << "\n" << claims;
    std::string row = claims.substr(at, claims.find('\n', at) - at);
    EXPECT_TRUE(row.find("\",holds,") != std::string::npos || row.find("\",does not hold,") != std::string::npos ||
                row.find("\",undetermined,\"") != std::string::npos) << row;
    EXPECT_NE(row.find("HDCG r2 "), std::string::npos) << row;
    if (row.find("undetermined") != std::string::npos) {
      EXPECT_NE(row.find("the fits cannot carry the claim"), std::string::npos) << row;
    }
  }
  fs::remove_all(d);
}

TEST(Experiment, LearningCurveQuickWritesTheCsvAndPlot) {
  fs::path d = hdcg::test::test_dir("hdcg_exp_lc_");
  fs::remove_all(d);
  CliRun r = run("experiment learning-curve " + nav_dir() + " --quick --out " + d.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  auto rows = read_csv((d / "learning-curve.csv").string());
  ASSERT_EQ(rows.size(), 1u + 3 * 2);  // 0, 50, 100 % × DCG, HDCG, one repeat
  EXPECT_EQ(rows[0], (std::vector<std::string>{"percent", "repeat", "engine", "train_examples", "correct", "tested",
                                               "accuracy"}));
  for (size_t i = 1; i < rows.size(); ++i) {
    double acc = std::stod(rows[i][6]);
    EXPECT_GE(acc, 0.0);
    EXPECT_LE(acc, 1.0);
    if (rows[i][0] == "0") {
      EXPECT_EQ(rows[i][3], "0");
    }
  }
  EXPECT_TRUE(fs::exists(d / "fig11-learning-curve.svg"));
  // Trained and tested on the same examples, both engines are near 100 %: the claim must hold.
  std::string claims = hdcg::read_file((d / "learning-curve-claims.csv").string());
  EXPECT_NE(claims.find("\n\"HDCG accuracy within 5 points of DCG on average\",holds,"), std::string::npos) << claims;
  fs::remove_all(d);
}

TEST(Experiment, UnknownCorpusIsAnError) {
  CliRun r = run("experiment scaling /nonexistent --quick --out /tmp/hdcg_never_x");
  EXPECT_NE(r.exit_code, 0);
}

TEST(Validate, AWorldSavedAsH2slXmlIsReadAsAWorld) {
  // Bug 11 of the foundation issue: what the workbench saves as .xml (world_to_h2sl_xml, a bare <world>),
  // `hdcg validate` refused with "the top element must be <root>".
  hdcg::World w;
  hdcg::Entity robot, box;
  robot.id = "robot", robot.type = "robot";
  box.id = "o1", box.type = "box", box.position = {1, 2, 0};
  w.entities = {robot, box};
  std::string f = temp_file("saved_world.xml", hdcg::world_to_h2sl_xml(w));
  CliRun r = run("validate " + f);
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(r.output.find("<root>"), std::string::npos) << r.output;
  // A broken one names the problem.
  w.entities.push_back(box);
  CliRun d = run("validate " + temp_file("dup_world.xml", hdcg::world_to_h2sl_xml(w)));
  EXPECT_EQ(d.exit_code, 1);
  EXPECT_NE(d.output.find("duplicate entity id 'o1'"), std::string::npos) << d.output;
}

TEST(TrainInferEval, PerExampleDetailHeadlessAndRefusals) {
  fs::path d = hdcg::test::test_dir("hdcg_cli_detail_");
  fs::remove_all(d);
  fs::create_directories(d);
  std::string model = (d / "m.json").string(), dcg = (d / "dcg.json").string();
  ASSERT_EQ(run("train " + nav_dir() + " --out " + model + " --max-iter 30").exit_code, 0);
  // Text: a line per example; the wrong ones show expected and inferred.
  CliRun t = run("eval " + nav_dir() + " --model " + model + " --engine hdcg --csv " + (d / "rows.csv").string());
  ASSERT_EQ(t.exit_code, 0) << t.output;
  if (t.output.find("WRONG") != std::string::npos) {
    EXPECT_NE(t.output.find("expected: "), std::string::npos) << t.output;
    EXPECT_NE(t.output.find("inferred: "), std::string::npos) << t.output;
  }
  std::string csv = hdcg::read_file((d / "rows.csv").string());
  EXPECT_EQ(csv.rfind("file,instruction,engine,fold,root_correct,complete_correct,expected,inferred,", 0), 0u) << csv;
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 1 + 77) << "a header and one row per example";
  EXPECT_NE(csv.find("goal(r"), std::string::npos);
  // Cross-validation lists every example with its fold.
  CliRun f = run("eval " + nav_dir() + " --folds 3 --engine dcg --json --lambdas 0.02");
  ASSERT_EQ(f.exit_code, 0) << f.output;
  EXPECT_NE(f.output.find("\"lambda\": 0.02"), std::string::npos) << f.output;
  EXPECT_NE(f.output.find("\"per_example\""), std::string::npos);
  EXPECT_NE(f.output.find("\"fold\": 3"), std::string::npos);
  EXPECT_NE(f.output.find("\"inferred\""), std::string::npos);
  // A model without a rule model is refused for HDCG, once, with the reason; never a silent 0 %.
  ASSERT_EQ(run("train " + nav_dir() + " --out " + dcg + " --engine dcg --max-iter 20").exit_code, 0);
  CliRun h = run("eval " + nav_dir() + " --model " + dcg + " --engine hdcg");
  EXPECT_EQ(h.exit_code, 1);
  EXPECT_NE(h.output.find("no rule model"), std::string::npos) << h.output;
  EXPECT_EQ(h.output.find("0.0%"), std::string::npos) << h.output;
  CliRun hi = run("infer --model " + dcg + " --example " + nav_dir() + "/paper_fig6.json --engine hdcg");
  EXPECT_EQ(hi.exit_code, 1);
  EXPECT_NE(hi.output.find("no rule model"), std::string::npos) << hi.output;
  // Non-finite option values are refused before training.
  CliRun n = run("train " + nav_dir() + " --out " + (d / "nan.json").string() + " --lambda nan");
  EXPECT_NE(n.exit_code, 0);
  EXPECT_FALSE(fs::exists(d / "nan.json"));
  // The train help lists the table's options with their defaults.
  CliRun help = run("train --help");
  for (const char* flag : {"--lambda", "--max-iter", "--tolerance"}) EXPECT_NE(help.output.find(flag), std::string::npos) << flag;
  fs::remove_all(d);
}

TEST(TrainInferEval, AModelOfAnotherSchemaIsRefusedWithTheReason) {
  HDCG_REQUIRE_CORPUS(p32, "paper-32");
  fs::path d = hdcg::test::test_dir("hdcg_cli_schema_");
  fs::create_directories(d);
  std::string model = (d / "h2sl.json").string();
  ASSERT_EQ(run("train " + p32 + " --out " + model + " --max-iter 10").exit_code, 0);
  CliRun e = run("infer --model " + model + " --example " + nav_dir() + "/paper_fig6.json --engine dcg");
  EXPECT_EQ(e.exit_code, 1) << e.output;
  EXPECT_NE(e.output.find("schema"), std::string::npos) << e.output;
  // Issue 27, item 14: the same mismatch through --world was accepted and answered nothing.
  for (const std::string& input : {std::string(" --tree \"(VP (VB go) (PP (TO to) (NP (DT the) (NN kitchen))))\""),
                                   std::string(" \"go to the kitchen\"")}) {
    CliRun w = run("infer --model " + model + " --world " + nav_dir() + "/worlds/fig2.json" + input + " --engine dcg");
    EXPECT_EQ(w.exit_code, 1) << w.output;
    EXPECT_NE(w.output.find("fig2.json: the world does not fit schema 'h2sl': no kind takes regions; their types"),
              std::string::npos) << w.output;
    EXPECT_NE(w.output.find("kitchen"), std::string::npos) << w.output;
    EXPECT_NE(w.output.find("the world fits schema navigation: use a model of it"), std::string::npos) << w.output;
  }
  fs::remove_all(d);
}

// ---- annotate / agree -----------------------------------------------------------

// One model for the annotate tests, trained on the bundled corpus as TrainInferEval does.
class Annotate : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    // One folder per process: ctest runs the tests of this suite in parallel processes.
    fs::path d = fs::temp_directory_path() / ("hdcg_cli_annotate_model_" + std::to_string(::getpid()));
    fs::remove_all(d);
    fs::create_directories(d);
    model_ = (d / "m.json").string();
    CliRun t = run("train " + nav_dir() + " --out " + model_ + " --lambda 0.02 --max-iter 100");
    ASSERT_EQ(t.exit_code, 0) << t.output;
  }
  static void TearDownTestSuite() {
    fs::remove_all(fs::path(model_).parent_path());
  }
  static std::string annotate(const std::string& args) { return "annotate --model " + model_ + " " + args; }
  static inline std::string model_;
};

// Issue 27, item 11: annotate --out over its world replaced the world 18 examples share, and a
// single sentence replaced an existing example; both exit 0. Now refused unless --force.
TEST_F(Annotate, TheOutputNeverReplacesTheWorldOrAnExistingExampleWithoutForce) {
  fs::path d = hdcg::test::test_dir("hdcg_cli_overwrite_");
  fs::copy(nav_dir(), d / "corpus", fs::copy_options::recursive);
  std::string world = (d / "corpus" / "worlds" / "fig2.json").string();
  const std::string before = hdcg::read_file(world);
  CliRun w = run(annotate("--world " + world + " \"go to the kitchen\" --out " + world));
  EXPECT_EQ(w.exit_code, 1) << w.output;
  EXPECT_NE(w.output.find("refusing to write " + world + ": it is an input of this command"), std::string::npos) << w.output;
  EXPECT_EQ(hdcg::read_file(world), before) << "the shared world is as it was";
  std::string example = (d / "corpus" / "paper_fig6.json").string();
  const std::string example_before = hdcg::read_file(example);
  CliRun e = run(annotate("--world " + world + " \"go to the office\" --out " + example));
  EXPECT_EQ(e.exit_code, 1) << e.output;
  EXPECT_NE(e.output.find("the file exists (give --force to replace it)"), std::string::npos) << e.output;
  EXPECT_EQ(hdcg::read_file(example), example_before);
  CliRun f = run(annotate("--world " + world + " \"go to the office\" --out " + example + " --force"));
  EXPECT_EQ(f.exit_code, 0) << f.output;
  EXPECT_EQ(hdcg::read_example(example).instruction, "go to the office");

  // Issue 27, item 7: a binary file, or a sentence with control characters, wrote examples that
  // validate refuses, exit 0. Refused at the byte; the other sentences are written and read back.
  std::string binary = (d / "binary.txt").string();
  hdcg::write_file_atomic(binary, std::string("go to the kitchen\n\x7f" "ELF\x02\x01\x01\xff\xfe\n"));
  CliRun b = run(annotate("--world " + world + " --from " + binary + " --out " + (d / "from_binary").string()));
  EXPECT_EQ(b.exit_code, 1) << b.output;
  EXPECT_NE(b.output.find(binary + ":2: not valid UTF-8 at byte 25"), std::string::npos) << b.output;
  EXPECT_FALSE(fs::exists(d / "from_binary") && !fs::is_empty(d / "from_binary")) << "nothing written";
  std::string controls = (d / "controls.txt").string();
  hdcg::write_file_atomic(controls, "go to the kitchen\ngo to\x01 the office\n");
  CliRun c = run(annotate("--world " + world + " --from " + controls + " --out " + (d / "from_controls").string()));
  EXPECT_EQ(c.exit_code, 1) << c.output;
  EXPECT_NE(c.output.find(controls + ":2: the sentence holds a control character (U+0001) at byte 5"), std::string::npos) << c.output;
  CliRun v = run("validate " + (d / "from_controls").string());
  EXPECT_EQ(v.exit_code, 0) << "what was written validates: " << v.output;
  CliRun s = run(annotate("--world " + world + " \"$(printf 'go to the \\377 kitchen')\" --out " + (d / "bad.json").string()));
  EXPECT_EQ(s.exit_code, 1) << s.output;
  EXPECT_NE(s.output.find("the sentence is not valid UTF-8 at byte 10 (0xff)"), std::string::npos) << s.output;
  fs::remove_all(d);
}

static void clear_reviewed(hdcg::Phrase& p) {
  p.visit_postorder_mut([](hdcg::Phrase& q) { q.reviewed = true; });
}

TEST_F(Annotate, ThePapersSentenceGivesFig6UnreviewedAndValid) {
  fs::path d = hdcg::test::test_dir("hdcg_cli_");
  std::string out = (d / "sub" / "fig6.json").string();
  CliRun r = run(annotate("--world " + nav_dir() + "/worlds/fig2.json \"go to the kitchen that is down the hall\" --out " + out));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("Γ* = goal(r2)"), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("warning"), std::string::npos) << r.output;
  CliRun v = run("validate " + out);
  EXPECT_EQ(v.exit_code, 0) << v.output;

  hdcg::Example ex = hdcg::read_example(out), paper = hdcg::read_example(nav_dir() + "/paper_fig6.json");
  // The world lies outside the example's folder: written inline (readers follow no reference out of it).
  EXPECT_EQ(ex.world_ref, "");
  EXPECT_EQ(ex.world, paper.world);
  EXPECT_EQ(ex.instruction, paper.instruction);
  EXPECT_EQ(ex.schema, "navigation");
  int phrases = 0, unreviewed = 0;
  ex.tree.visit_postorder([&](const hdcg::Phrase& p) { ++phrases, unreviewed += !p.reviewed; });
  EXPECT_EQ(phrases, 10);
  EXPECT_EQ(unreviewed, phrases) << "every proposed phrase is marked \"reviewed\": false";
  // Groundings, rules and tree: the paper's annotation.
  clear_reviewed(ex.tree);
  EXPECT_EQ(ex.tree, paper.tree) << "annotated: " << hdcg::example_to(ex, "json");

  // Agreement of the proposal with the paper's annotation: κ = 1.
  CliRun a = run("agree " + nav_dir() + "/paper_fig6.json " + out);
  ASSERT_EQ(a.exit_code, 0) << a.output;
  EXPECT_NE(a.output.find("1 pair(s) matched: 1 compared"), std::string::npos) << a.output;
  EXPECT_NE(a.output.find("groundings: exact match 1 (10/10 phrases), κ = 1 ("), std::string::npos) << a.output;
}

TEST_F(Annotate, FromAFileWritesOneExamplePerSentence) {
  fs::path d = hdcg::test::test_dir("hdcg_cli_");
  std::ofstream(d / "sentences.txt") << "go to the kitchen\n\n# a comment\ngo to the kitchen\ngo to the stairs\n";
  fs::path out = d / "new" / "folder";
  CliRun r = run(annotate("--world " + nav_dir() + "/worlds/fig2.json --from " + (d / "sentences.txt").string() + " --out " +
                          out.string() + " --engine dcg"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("wrote 3 example(s)"), std::string::npos) << r.output;
  std::set<std::string> names;
  for (const auto& e : fs::directory_iterator(out)) names.insert(e.path().filename().string());
  EXPECT_EQ(names, (std::set<std::string>{"go_to_the_kitchen.json", "go_to_the_kitchen_2.json", "go_to_the_stairs.json"}));
  CliRun v = run("validate " + out.string());
  EXPECT_EQ(v.exit_code, 0) << v.output;
  hdcg::Example ex = hdcg::read_example((out / "go_to_the_stairs.json").string());
  EXPECT_EQ(ex.instruction, "go to the stairs");
  EXPECT_FALSE(ex.tree.reviewed);
  EXPECT_EQ(ex.world_ref, "");  // outside the output folder: inline
  EXPECT_EQ(ex.world, hdcg::read_example(nav_dir() + "/paper_fig6.json").world);
  // A second run never writes over the first one's files.
  CliRun again = run(annotate("--world " + nav_dir() + "/worlds/fig2.json --from " + (d / "sentences.txt").string() + " --out " +
                              out.string()));
  ASSERT_EQ(again.exit_code, 0) << again.output;
  EXPECT_TRUE(fs::exists(out / "go_to_the_kitchen_4.json"));
  EXPECT_TRUE(fs::exists(out / "go_to_the_stairs_2.json"));
}

TEST_F(Annotate, AnExampleWorldIsCopiedAndUnparsedOrUngroundedSentencesAreSaid) {
  fs::path d = hdcg::test::test_dir("hdcg_cli_");
  // The world of an example goes inline.
  std::string flat = (d / "flat.json").string();
  CliRun r = run(annotate("--world " + nav_dir() + "/paper_fig6.json 'hall the down' --out " + flat));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(hdcg::read_file(flat).find("\"world\": {"), std::string::npos);
  // No exact parse: a tree by the grammar's backoff (a VP over the words, in order), and a warning naming the sentence.
  EXPECT_NE(r.output.find("warning: the grammar has no exact parse for \"hall the down\": a tree by its backoff ("), std::string::npos)
      << r.output;
  hdcg::Example ex = hdcg::read_example(flat);
  EXPECT_EQ(ex.tree.label, "VP");
  EXPECT_EQ(ex.tree.text(), "hall the down") << hdcg::to_ptb(ex.tree);
  EXPECT_EQ(run("validate " + flat).exit_code, 0);
  // An empty Γ* at the root is said on stderr, and still written.
  std::string odd = (d / "odd.json").string();
  CliRun o = run(annotate("--world " + nav_dir() + "/worlds/fig2.json 'scurry towards the gazebo quickly' --out " + odd));
  ASSERT_EQ(o.exit_code, 0) << o.output;
  ASSERT_TRUE(fs::exists(odd));
  bool empty = hdcg::read_example(odd).tree.groundings.empty();
  EXPECT_EQ(o.output.find("\"scurry towards the gazebo quickly\" grounds to nothing") != std::string::npos, empty) << o.output;
}

TEST_F(Annotate, UsageErrorsExitOne) {
  fs::path d = hdcg::test::test_dir("hdcg_cli_");
  std::string w = " --world " + nav_dir() + "/worlds/fig2.json";
  std::string out = " --out " + (d / "x.json").string();
  CliRun none = run(annotate(w + out));  // neither a sentence nor --from
  EXPECT_EQ(none.exit_code, 1) << none.output;
  EXPECT_NE(none.output.find("give a sentence"), std::string::npos) << none.output;
  EXPECT_EQ(run(annotate(w + out + " 'go' --from " + (d / "s.txt").string())).exit_code, 1);
  EXPECT_EQ(run(annotate(w + out + " 'go' --engine g3")).exit_code, 1);
  EXPECT_EQ(run(annotate(w + " 'go'")).exit_code, 1);  // no --out
  EXPECT_EQ(run(annotate(w + out + " '...'")).exit_code, 1);  // no words
  EXPECT_EQ(run(annotate(w + " 'go' --out " + d.string())).exit_code, 1);  // one sentence into a folder
  EXPECT_FALSE(fs::exists(d / "x.json"));
  // Bad input is a failure (1) naming the file.
  CliRun bad_world = run(annotate(" --world " + bad("truncated.json") + out + " 'go to the kitchen'"));
  EXPECT_EQ(bad_world.exit_code, 1) << bad_world.output;
  EXPECT_NE(bad_world.output.find("truncated.json:"), std::string::npos) << bad_world.output;
}

TEST(Agree, TheBundledCorpusAgainstItselfIsKappaOne) {
  CliRun r = run("agree " + nav_dir() + " " + nav_dir());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("77 pair(s) matched: 77 compared, 0 refused; unmatched: 0 in A, 0 in B"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("groundings: exact match 1 ("), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("groundings: exact match 1 (443/443 phrases), κ = 1 ("), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("rules: exact match 1 (443/443 phrases), κ = 1 ("), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("bracket F1: 1 "), std::string::npos) << r.output;
  CliRun j = run("agree --json " + nav_dir() + " " + nav_dir());
  ASSERT_EQ(j.exit_code, 0) << j.output;
  EXPECT_EQ(j.output.front(), '{') << j.output;
  EXPECT_NE(j.output.find("\"kappa\": 1,"), std::string::npos) << j.output;
  EXPECT_NE(j.output.find("\"compared\": 77"), std::string::npos) << j.output;
}

TEST(Agree, NoPartnerAndBadArgumentsExitOneAndAMissingSideTwo) {
  CliRun r = run("agree " + nav_dir() + "/paper_fig6.json " + nav_dir() + "/fig2_0001.json");
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("no example of"), std::string::npos) << r.output;
  EXPECT_EQ(run("agree " + nav_dir()).exit_code, 1);  // usage: bad input
  CliRun missing = run("agree " + nav_dir() + " /nonexistent/b");
  EXPECT_EQ(missing.exit_code, 2) << missing.output;  // README "Exit codes": an input that cannot be read
  EXPECT_NE(missing.output.find("/nonexistent/b"), std::string::npos) << missing.output;
}

TEST(TrainInferEval, InferJsonHasTheTreeTheParseAndTheTraceAndDotWritesTheGraph) {
  fs::path d = hdcg::test::test_dir("hdcg_cli_");
  std::string model = (d / "m.json").string();
  ASSERT_EQ(run("train " + nav_dir() + " --out " + model).exit_code, 0);
  CliRun j = run("infer --model " + model + " --example " + nav_dir() + "/paper_fig6.json --engine hdcg --json --trace");
  ASSERT_EQ(j.exit_code, 0) << j.output.substr(0, 2000);
  // --explain: the root's factor for the kitchen down the hall and the other one, by grounding feature.
  CliRun x = run("infer --model " + model + " --example " + nav_dir() + "/paper_fig6.json --explain 'goal(r2)' --explain 'goal(r3)'");
  ASSERT_EQ(x.exit_code, 0) << x.output;
  EXPECT_NE(x.output.find("explain phrase 9 VP \"go to the kitchen that is down the hall\" (children's sets: the engine's)"),
            std::string::npos) << x.output;
  EXPECT_NE(x.output.find("goal(r2): p(true) = "), std::string::npos) << x.output;
  EXPECT_NE(x.output.find("(expressed in the answer)"), std::string::npos) << x.output;
  EXPECT_NE(x.output.find("goal.0:referenced"), std::string::npos) << "the child's kitchen is what decides: " << x.output;
  CliRun xg = run("infer --model " + model + " --example " + nav_dir() + "/paper_fig6.json --explain 'region(r2)' --explain-phrase 0 --explain-context gold");
  EXPECT_EQ(xg.exit_code, 0) << xg.output;
  EXPECT_NE(xg.output.find("explain phrase 0 NP \"the kitchen\" (children's sets: the annotation's)"), std::string::npos) << xg.output;
  for (const std::string& bad : {std::string(" --explain 'goal(r2' "), std::string(" --explain 'goal(r99)'"),
                                 std::string(" --explain 'goal(r2)' --explain-phrase 10"), std::string(" --explain 'goal(r2)' --json")}) {
    CliRun b = run("infer --model " + model + " --example " + nav_dir() + "/paper_fig6.json" + bad);
    EXPECT_EQ(b.exit_code, 1) << bad << ": " << b.output;
    EXPECT_NE(b.output.find("error: --explain"), std::string::npos) << bad << ": " << b.output;
    EXPECT_EQ(b.output.find("Γ* ="), std::string::npos) << bad << ": refused before anything is inferred: " << b.output;
  }
  hdcg::json::Value v = hdcg::json::parse_json(j.output);
  const auto& phrases = v.get("phrases")->items();
  ASSERT_EQ(phrases.size(), 10u);
  EXPECT_EQ(v.get("root")->as_number(), 9);
  ASSERT_EQ(phrases[9].get("children")->items().size(), 1u);  // the root VP's one child phrase, the PP
  EXPECT_EQ(phrases[static_cast<size_t>(phrases[9].get("children")->items()[0].as_number())].get("label")->as_string(), "PP");
  int kept = 0, factors = 0;
  double beam_factors = 0;  // each beam event's count of its phrase's evaluations in its pass
  std::set<size_t> sizes;
  for (const auto& e : v.get("trace")->get("events")->items()) {
    std::string type = e.get("type")->as_string();
    factors += type == "factor";
    if (type == "beam") beam_factors += e.get("factor_evaluations")->as_number();
    if (type == "rule_set" && e.get("kept")->as_bool()) ++kept, sizes.insert(e.get("space")->items().size());
  }
  EXPECT_EQ(kept, static_cast<int>(v.get("reduced_spaces")->items().size()));
  EXPECT_TRUE(sizes.count(9)) << "the paper's 70 -> 9 is among the rule sets kept";
  EXPECT_EQ(factors, v.get("factor_evaluations")->as_number());
  EXPECT_EQ(beam_factors, v.get("factor_evaluations")->as_number());
  EXPECT_FALSE(v.get("trace")->get("factors_truncated")->as_bool());
  // With a limit on the factor events alone: 5 of them, every beam still there, and a warning saying so.
  CliRun few = run("infer --model " + model + " --example " + nav_dir() + "/paper_fig6.json --engine hdcg --json --trace --trace-factor-limit 5");
  ASSERT_EQ(few.exit_code, 0) << few.output;
  const std::string few_json = few.output.substr(few.output.find('{'));
  const hdcg::json::Value fv = hdcg::json::parse_json(few_json);
  int few_factors = 0;
  double few_beam_factors = 0;
  for (const auto& e : fv.get("trace")->get("events")->items()) {
    few_factors += e.get("type")->as_string() == "factor";
    if (e.get("type")->as_string() == "beam") few_beam_factors += e.get("factor_evaluations")->as_number();
  }
  EXPECT_EQ(few_factors, 5);
  EXPECT_EQ(few_beam_factors, v.get("factor_evaluations")->as_number());
  EXPECT_TRUE(fv.get("trace")->get("factors_truncated")->as_bool());
  EXPECT_FALSE(fv.get("trace")->get("truncated")->as_bool());
  EXPECT_NE(fv.get("trace")->get("message")->as_string().find("trace_factor_limit"), std::string::npos);
  // A phrase the model knows nothing of: no training root of the bundled corpus grounds to nothing, so the
  // answer is the most probable that grounds to something, said doubtful and at a confidence that shows it;
  // --allow-empty-root gives the most probable, the empty one.
  const std::string zebra = "infer --model " + model + " --world " + nav_dir() + "/worlds/fig2.json --tree '(NP (DT the) (NN zebra))' --engine dcg --json";
  CliRun forced = run(zebra);
  ASSERT_EQ(forced.exit_code, 0) << forced.output;
  const hdcg::json::Value zv = hdcg::json::parse_json(forced.output.substr(forced.output.find('{')));
  EXPECT_FALSE(zv.get("groundings")->items().empty());
  ASSERT_TRUE(zv.get("empty_root_passed_over_p")) << forced.output;
  EXPECT_GT(zv.get("empty_root_passed_over_p")->as_number(), 0.5);
  EXPECT_LT(zv.get("confidence")->as_number(), 0.5);
  EXPECT_NE(forced.output.find("the most probable answer grounds the root to nothing"), std::string::npos) << forced.output;
  CliRun allowed = run(zebra + " --allow-empty-root");
  ASSERT_EQ(allowed.exit_code, 0) << allowed.output;
  const hdcg::json::Value av = hdcg::json::parse_json(allowed.output.substr(allowed.output.find('{')));
  EXPECT_TRUE(av.get("groundings")->items().empty());
  EXPECT_FALSE(av.get("empty_root_passed_over_p"));
  // Raw text: the parse used is part of the answer.
  CliRun raw = run("infer --model " + model + " --world " + nav_dir() + "/worlds/fig2.json 'go to the kitchen that is down the hall' --json");
  ASSERT_EQ(raw.exit_code, 0) << raw.output;
  EXPECT_EQ(hdcg::json::parse_json(raw.output).get("parse")->as_string().substr(0, 15), "(VP (VB go) (PP");
  // With the parses' agreement on the answer (a share of their probability), and only for raw text.
  const hdcg::json::Value rv = hdcg::json::parse_json(raw.output);
  const auto* agreement = rv.get("parse_agreement");
  ASSERT_NE(agreement, nullptr) << raw.output;
  EXPECT_GT(agreement->as_number(), 0);
  EXPECT_LE(agreement->as_number(), 1);
  EXPECT_EQ(v.get("parse_agreement"), nullptr);
  CliRun text = run("infer --model " + model + " --world " + nav_dir() + "/worlds/fig2.json go to the kitchen that is down the hall");
  EXPECT_NE(text.output.find("% of the kept solutions; the parses agree "), std::string::npos) << text.output;
  // DOT of HDCG's symbol pass, and a refusal for a graph of the other engine.
  std::string dot = (d / "g.dot").string();
  CliRun g = run("infer --model " + model + " --example " + nav_dir() + "/paper_fig6.json --engine hdcg --dot " + dot + " --graph hdcg-symbols");
  ASSERT_EQ(g.exit_code, 0) << g.output;
  EXPECT_NE(g.output.find("10 phrases, 9 constituents, 90 variables, 90 factors"), std::string::npos) << g.output;
  EXPECT_NE(hdcg::read_file(dot).find("graph factor_graph {"), std::string::npos);
  CliRun bad = run("infer --model " + model + " --example " + nav_dir() + "/paper_fig6.json --engine hdcg --dot " + dot + " --graph dcg");
  EXPECT_EQ(bad.exit_code, 1);
  EXPECT_NE(bad.output.find("needs --engine dcg"), std::string::npos) << bad.output;
  fs::remove_all(d);
}

// Exit codes, the same for every command (README "Exit codes", issue 14): 1 bad input (a malformed
// --tree, a bad argument, a usage error), 2 a missing input file, 3 an output that cannot be written.
// A schema's "wordnet" domains need WordNet's database: without it, train and infer say so, naming the
// folder, and exit 2 (an input cannot be read), never a model with other features.
TEST(Cli, AMissingWordNetDatabaseIsNamedAndExitsTwo) {
  HDCG_REQUIRE_CORPUS(dir, "example-34");
  fs::path d = hdcg::test::test_dir("hdcg_wordnet_missing_");
  setenv("WNSEARCHDIR", "/nonexistent/wordnet", 1);
  CliRun t = run("train " + dir + " --out " + (d / "m.json").string() + " --max-iter 5");
  unsetenv("WNSEARCHDIR");
  EXPECT_EQ(t.exit_code, 2) << t.output;
  EXPECT_NE(t.output.find("WordNet's database could not be opened from /nonexistent/wordnet"), std::string::npos) << t.output;
  EXPECT_FALSE(fs::exists(d / "m.json"));
  CliRun ok = run("train " + dir + " --out " + (d / "m.json").string() + " --max-iter 5");
  ASSERT_EQ(ok.exit_code, 0) << ok.output;
  setenv("WNSEARCHDIR", "/nonexistent/wordnet", 1);
  CliRun i = run("infer --model " + (d / "m.json").string() + " --example " + dir + "/example_0001.xml");
  unsetenv("WNSEARCHDIR");
  EXPECT_EQ(i.exit_code, 2) << i.output;
  EXPECT_NE(i.output.find("/nonexistent/wordnet"), std::string::npos) << i.output;
  fs::remove_all(d);
}

TEST(Cli, ExitCodesAreTheSameForEveryCommand) {
  const std::string ex = nav_dir() + "/paper_fig6.json";
  const std::string model = (hdcg::test::test_dir("hdcg_cli_exit_") / "m.json").string();
  fs::create_directories(fs::path(model).parent_path());
  ASSERT_EQ(run("train " + nav_dir() + " --out " + model + " --max-iter 5").exit_code, 0);
  // 1: bad input
  for (const std::string& args : {std::string("infer --model " + model + " --world " + ex + " --tree '(VP (VB go'"),
                                  std::string("infer --model " + model + " --example " + ex + " --beam 100000"),
                                  std::string("infer --model " + model + " --world " + ex + " --tree '(VP (VB go))' --rule-beam 0"),
                                  std::string("validate " + bad("duplicate_key.json")), std::string("convert x"), std::string("frobnicate"),
                                  std::string("train --lambda nan " + nav_dir() + " --out " + model + ".2"),
                                  std::string("parse --grammar " + bad("duplicate_key.json") + " 'go to the kitchen'")}) {
    CliRun r = run(args);
    EXPECT_EQ(r.exit_code, 1) << args << "\n" << r.output;
    EXPECT_FALSE(r.crashed) << args;
  }
  // 2: an input that cannot be read
  for (const std::string& args : {std::string("validate /nonexistent/x.json"), std::string("infer --model /nonexistent/m.json --example " + ex),
                                  std::string("infer --model " + model + " --example /nonexistent/x.json"),
                                  std::string("space /nonexistent/w.json"), std::string("parse --grammar /nonexistent/g.json 'go'"),
                                  // a corpus folder that is not there, for every command that loads one
                                  std::string("train /nonexistent/corpus --out " + model + ".3"),
                                  std::string("eval --model " + model + " --engine dcg /nonexistent/corpus"),
                                  std::string("eval --folds 2 --engine dcg /nonexistent/corpus"), std::string("info /nonexistent/corpus"),
                                  std::string("convert /nonexistent/corpus --to json --out " + model + ".d"),
                                  std::string("agree " + nav_dir() + " /nonexistent/corpus"),
                                  std::string("experiment learning-curve /nonexistent/corpus --quick --out " + model + ".e")}) {
    CliRun r = run(args);
    EXPECT_EQ(r.exit_code, 2) << args << "\n" << r.output;
    EXPECT_NE(r.output.find("/nonexistent/"), std::string::npos) << args << "\n" << r.output;
    EXPECT_EQ(r.output.find("/nonexistent/corpus: /nonexistent/corpus"), std::string::npos) << "named twice: " << r.output;
  }
  // Schema problems name the file they come from.
  {
    std::string text = hdcg::read_file(model);
    size_t at = text.find("\"schema\": \"navigation\"");
    ASSERT_NE(at, std::string::npos);
    std::string other = (fs::path(model).parent_path() / "other.json").string();
    hdcg::write_file_atomic(other, text.replace(at, 22, "\"schema\": \"nosuch\""));
    CliRun r = run("infer --model " + other + " --example " + ex);
    EXPECT_EQ(r.exit_code, 1) << r.output;
    EXPECT_NE(r.output.find(other + ": the model was trained with schema 'nosuch', not 'navigation' (the schema of " + ex + ")"),
              std::string::npos) << r.output;
    r = run("infer --model " + other + " --world " + nav_dir() + "/worlds/fig2.json 'go to the kitchen'");
    EXPECT_EQ(r.exit_code, 1) << r.output;
    EXPECT_NE(r.output.find(other + ": the model's schema 'nosuch' is unknown"), std::string::npos) << r.output;
    std::string exam = hdcg::read_file(ex);
    at = exam.find("\"schema\": \"navigation\"");
    ASSERT_NE(at, std::string::npos);
    fs::create_directories(fs::path(model).parent_path() / "worlds");
    fs::copy_file(nav_dir() + "/worlds/fig2.json", fs::path(model).parent_path() / "worlds" / "fig2.json", fs::copy_options::overwrite_existing);
    std::string odd = (fs::path(model).parent_path() / "odd.json").string();
    hdcg::write_file_atomic(odd, exam.replace(at, 22, "\"schema\": \"nosuch\""));
    r = run("infer --model " + model + " --example " + odd);
    EXPECT_EQ(r.exit_code, 1) << r.output;
    EXPECT_NE(r.output.find(odd + ": unknown schema 'nosuch'"), std::string::npos) << r.output;
  }
  // 3: an output that cannot be written
  for (const std::string& args : {std::string("train " + nav_dir() + " --out /nonexistent/m.json"),
                                  std::string("convert " + ex + " --to json --out /proc/hdcg-no"),
                                  std::string("infer --model " + model + " --example " + ex + " --dot /nonexistent/g.dot")}) {
    CliRun r = run(args);
    EXPECT_EQ(r.exit_code, 3) << args << "\n" << r.output;
  }
  fs::remove_all(fs::path(model).parent_path());
}

// Commands that did nothing useful say so and exit non-zero; locations name the right file (issue 14).
TEST(Cli, NothingDoneIsNotSuccessAndLocationsNameTheRightFile) {
  CliRun g = run("validate " + temp_file("grammar.xml", "<?xml version=\"1.0\"?>\n<grammar>\n</grammar>\n"));
  EXPECT_EQ(g.exit_code, 1) << g.output;
  EXPECT_NE(g.output.find("an H2SL grammar file, not corpus data"), std::string::npos) << g.output;
  EXPECT_NE(g.output.find("nothing was validated"), std::string::npos) << g.output;
  CliRun b = run("bench /nonexistent/corpus");
  EXPECT_EQ(b.exit_code, 2) << b.output;
  EXPECT_NE(b.output.find("/nonexistent/corpus: no such folder"), std::string::npos) << b.output;
  // A missing file: no ":0" location.
  CliRun m = run("validate /nonexistent/x.json");
  EXPECT_EQ(m.output.find(":0:"), std::string::npos) << m.output;
  // A problem in a referenced world file is reported at that file's line.
  fs::path d = hdcg::test::test_dir("hdcg_cli_world_line_");
  fs::create_directories(d / "worlds");
  std::string world = hdcg::read_file(nav_dir() + "/worlds/fig2.json");
  size_t at = world.find("\"kitchen\"");
  ASSERT_NE(at, std::string::npos);
  world.replace(at, 9, "\"\"");  // an entity with no type
  size_t brace = world.rfind('{', at);  // the entity's own line
  int line = 1 + static_cast<int>(std::count(world.begin(), world.begin() + static_cast<long>(brace), '\n'));
  hdcg::write_file_atomic((d / "worlds" / "fig2.json").string(), world);
  fs::copy_file(nav_dir() + "/paper_fig6.json", d / "ex.json");
  CliRun v = run("validate " + (d / "ex.json").string());
  EXPECT_EQ(v.exit_code, 1) << v.output;
  EXPECT_NE(v.output.find((d / "worlds" / "fig2.json").string() + ":" + std::to_string(line) + ": "), std::string::npos) << v.output;
  EXPECT_NE(v.output.find("has no type (the world of " + (d / "ex.json").string() + ")"), std::string::npos) << v.output;
  fs::remove_all(d);
}

// Messages (issue 14): ranges in a few digits, NaN refused, one reason said once for many examples.
TEST(Cli, MessagesAreShortAndSaidOnce) {
  CliRun l = run("train " + nav_dir() + " --out /tmp/hdcg-never-written.json --lambda -1");
  EXPECT_EQ(l.exit_code, 1);
  EXPECT_NE(l.output.find("--lambda: -1 is not a finite number from 0 to 1e+06"), std::string::npos) << l.output;
  EXPECT_LT(l.output.size(), 200u) << l.output;
  EXPECT_NE(run("infer --model x --example y --rule-threshold nan").output.find("nan is not a finite number"), std::string::npos);
  HDCG_REQUIRE_CORPUS(e34, "example-34");
  fs::path d = hdcg::test::test_dir("hdcg_cli_once_");
  fs::create_directories(d);
  std::string model = (d / "h2sl.json").string();
  ASSERT_EQ(run("train " + e34 + " --out " + model + " --max-iter 5").exit_code, 0);
  CliRun e = run("eval " + nav_dir() + " --model " + model + " --engine dcg");
  EXPECT_EQ(e.exit_code, 1);
  size_t first = e.output.find("the example uses schema 'navigation', the model 'h2sl'");
  ASSERT_NE(first, std::string::npos) << e.output;
  EXPECT_NE(e.output.find("... and 76 more example(s): the example uses schema"), std::string::npos) << e.output;
  EXPECT_LT(std::count(e.output.begin(), e.output.end(), '\n'), 6) << e.output;
  fs::remove_all(d);
}

// Issue 27, item 9: every write to stdout is checked; a full disk is exit 3, not 0 with a truncated result.
TEST(Cli, AFullStandardOutputIsExit3) {
  if (!fs::exists("/dev/full")) GTEST_SKIP() << "no /dev/full on this machine";
  const std::string cli = HDCG_CLI;
  // (validate prints its summary on stderr: to a full stdout it succeeds.)
  for (const std::string& args : {"info " + nav_dir(), "info --json " + nav_dir(), std::string("parse \"go to the kitchen\" --n 3"),
                                 "space " + nav_dir() + "/worlds/fig2.json --schema navigation --list"}) {
    CliRun r = run_shell(cli + " " + args + " 2>&1 >/dev/full");
    EXPECT_EQ(r.exit_code, 3) << args << ": " << r.output;
    EXPECT_NE(r.output.find("the standard output could not be written (No space left on device)"), std::string::npos) << r.output;
    EXPECT_EQ(run(args).exit_code, 0) << args << ": the same to a pipe succeeds";
  }
}

// Issue 27, item 10: an output folder that cannot be made is exit 3 with a plain message, not 1 with
// "filesystem error: ... [path]".
TEST(Cli, AnOutputFolderThatCannotBeMadeIsExit3) {
  fs::path d = hdcg::test::test_dir("hdcg_cli_unwritable_");
  hdcg::write_file_atomic((d / "a_file").string(), "x");
  const std::string under = (d / "a_file" / "out").string();  // a folder inside a file: ENOTDIR, as root too
  CliRun g = run("generate --examples 2 --out " + under);
  EXPECT_EQ(g.exit_code, 3) << g.output;
  EXPECT_EQ(g.output.find("filesystem error"), std::string::npos) << g.output;
  EXPECT_NE(g.output.find("cannot create directories: Not a directory"), std::string::npos) << g.output;
  hdcg::write_file_atomic((d / "s.txt").string(), "go to the kitchen\n");
  std::string model = (d / "m.json").string();
  ASSERT_EQ(run("train " + nav_dir() + " --out " + model + " --max-iter 2").exit_code, 0);
  CliRun a = run("annotate --model " + model + " --world " + nav_dir() + "/worlds/fig2.json --from " + (d / "s.txt").string() +
                 " --out " + under);
  EXPECT_EQ(a.exit_code, 3) << a.output;
  CliRun c = run("convert " + nav_dir() + "/paper_fig6.json --to json --out " + under);
  EXPECT_EQ(c.exit_code, 3) << c.output;
  fs::remove_all(d);
}

// Issue 27, item 11: train --out over a corpus example turned it into a model; convert --out over its
// inputs rewrote the originals. Both refused unless --force; a model is still retrained in place.
TEST(Cli, TrainAndConvertNeverReplaceTheirInputsWithoutForce) {
  fs::path d = hdcg::test::test_dir("hdcg_cli_inputs_");
  fs::copy(hw_dir(), d / "corpus", fs::copy_options::recursive);
  std::string corpus = (d / "corpus").string();
  std::vector<std::string> files = hdcg::expand_paths({corpus});
  ASSERT_GT(files.size(), 2u);
  std::map<std::string, std::string> before;
  for (const auto& f : files) before[f] = hdcg::read_file(f);
  std::string example;
  for (const auto& f : files)
    if (f.find("worlds") == std::string::npos) example = f;
  CliRun t = run("train " + corpus + " --out " + example + " --max-iter 2");
  EXPECT_EQ(t.exit_code, 1) << t.output;
  EXPECT_NE(t.output.find("refusing to write " + example + ": it is an input of this command"), std::string::npos) << t.output;
  std::string other = (d / "notes.json").string();
  hdcg::write_file_atomic(other, "{\"mine\": 1}\n");
  CliRun n = run("train " + corpus + " --out " + other + " --max-iter 2");
  EXPECT_EQ(n.exit_code, 1) << n.output;
  EXPECT_NE(n.output.find("it exists and is not a model"), std::string::npos) << n.output;
  std::string model = (d / "m.json").string();
  ASSERT_EQ(run("train " + corpus + " --out " + model + " --max-iter 2").exit_code, 0);
  EXPECT_EQ(run("train " + corpus + " --out " + model + " --max-iter 2").exit_code, 0) << "a model is retrained in place";
  CliRun c = run("convert " + corpus + " --to json --out " + corpus);
  EXPECT_EQ(c.exit_code, 1) << c.output;
  EXPECT_NE(c.output.find("not converted: refusing to write"), std::string::npos) << c.output;
  for (const auto& f : files) EXPECT_EQ(hdcg::read_file(f), before[f]) << f << " was changed";
  CliRun forced = run("convert " + corpus + " --to json --out " + corpus + " --force");
  EXPECT_EQ(forced.exit_code, 0) << forced.output;
  fs::remove_all(d);
}

// Issue 27, item 8: infer --json wrote a sentence's invalid byte raw into the JSON, and every --json
// output printed a file name's: the sentence is refused at its byte, names are escaped (U+FFFD).
TEST(Cli, JsonOutputIsValidWhateverTheBytesOfNamesAndSentencesAreRefusedAtTheirByte) {
  fs::path d = hdcg::test::test_dir("hdcg_cli_utf8_");
  std::string odd = (d / "odd\xff.json").string();
  fs::copy_file(nav_dir() + "/paper_fig6.json", odd);
  fs::create_directories(d / "worlds");
  fs::copy_file(nav_dir() + "/worlds/fig2.json", d / "worlds" / "fig2.json");
  CliRun i = run("info --json " + (d).string());
  ASSERT_EQ(i.exit_code, 0) << i.output;
  EXPECT_NO_THROW(hdcg::json::parse_json(i.output)) << i.output;
  EXPECT_NE(i.output.find("odd\xef\xbf\xbd.json"), std::string::npos) << i.output;
  std::string model = (d / "m.json").string();
  ASSERT_EQ(run("train " + nav_dir() + " --out " + model + " --max-iter 2").exit_code, 0);
  CliRun t = run("infer --model " + model + " --world " + nav_dir() + "/worlds/fig2.json \"$(printf 'go to the \\377 kitchen')\" --json");
  EXPECT_EQ(t.exit_code, 1) << t.output;
  EXPECT_NE(t.output.find("the sentence is not valid UTF-8 at byte 10 (0xff)"), std::string::npos) << t.output;
  fs::remove_all(d);
}

// Issue 27, item 15: a folder that cannot be listed was an empty corpus (exit 1, "no corpus files");
// it is an input that cannot be read: exit 2 naming it. /proc/1/map_files cannot be listed even by root.
TEST(Cli, AFolderThatCannotBeListedIsExit2NamingIt) {
  std::error_code ec;
  fs::directory_iterator probe("/proc/1/map_files", ec);
  if (!ec) GTEST_SKIP() << "/proc/1/map_files can be listed here";
  for (const char* cmd : {"validate", "info", "train --out /tmp/hdcg-never-written.json", "convert --to json --out /tmp/hdcg-never"}) {
    CliRun r = run(std::string(cmd) + " /proc/1/map_files");
    EXPECT_EQ(r.exit_code, 2) << cmd << ": " << r.output;
    EXPECT_NE(r.output.find("/proc/1/map_files: the folder cannot be listed (Permission denied)"), std::string::npos) << r.output;
  }
  EXPECT_FALSE(fs::exists("/tmp/hdcg-never-written.json"));
}

// Issue 27, item 15: nested cross-validation shows its progress on a terminal and Ctrl+C cancels it
// between trainings, reporting the examples tested so far (exit 130), instead of running to the end.
TEST(Cli, CrossValidationIsCancelledByCtrlCAndSaysWhatItDid) {
  const std::string cmd = std::string(HDCG_CLI) + " eval " + nav_dir() + " --folds 5 2>&1 & pid=$!; sleep 2; kill -INT $pid; wait $pid";
  CliRun r = run_shell("sh -c '" + cmd + "; echo rc=$?'");
  EXPECT_NE(r.output.find("rc=130"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("warning: interrupted after "), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("the figures are of the examples tested so far"), std::string::npos) << r.output;
}

// --version names the version, the git revision and the data folder; --data-dir (before or after the
// command) and HDCG_DATA_DIR choose the data folder; a folder that does not exist is a usage error (issue 30).
TEST(Cli, VersionAndDataDir) {
  const std::string src = fs::path(hdcg::test::source_dir()).lexically_normal().string();
  CliRun v = run("--version");
  ASSERT_EQ(v.exit_code, 0) << v.output;
  EXPECT_EQ(v.output.rfind("hdcg 0.", 0), 0u) << v.output;
  EXPECT_NE(v.output.find("(revision "), std::string::npos) << v.output;
  EXPECT_NE(v.output.find("\ndata: " + src + "/assets\n"), std::string::npos) << v.output;
  fs::path d = hdcg::test::test_dir("hdcg_cli_data_dir_");
  fs::copy(src + "/assets/schemas", d / "schemas");
  fs::copy(src + "/assets/corpus", d / "corpus", fs::copy_options::recursive);
  CliRun w = run("--data-dir " + d.string() + " --version");
  EXPECT_NE(w.output.find("\ndata: " + d.string() + "\n"), std::string::npos) << w.output;
  CliRun after = run("validate " + src + "/assets/corpus/navigation/fig2_0001.json --data-dir " + d.string());
  EXPECT_EQ(after.exit_code, 0) << after.output;
  CliRun missing = run("--data-dir " + (d / "nope").string() + " validate " + src + "/assets/corpus/navigation/fig2_0001.json");
  EXPECT_EQ(missing.exit_code, 1) << missing.output;
  EXPECT_NE(missing.output.find("--data-dir"), std::string::npos) << missing.output;
  CliRun empty = run_shell("HDCG_DATA_DIR=" + (d / "corpus").string() + " " + HDCG_CLI + " validate " + src +
                           "/assets/corpus/navigation/fig2_0001.json 2>&1");
  EXPECT_NE(empty.exit_code, 0) << empty.output;
  EXPECT_NE(empty.output.find((d / "corpus" / "schemas").string()), std::string::npos) << empty.output;
  // A data folder with no ../shared beside it: bench says which default corpora it could not find.
  CliRun b = run("bench --no-generated --repeats 1 --data-dir " + d.string());
  EXPECT_EQ(b.exit_code, 0) << b.output;
  EXPECT_NE(b.output.find("example-34, paper-32, manipulation not found beside the source tree"), std::string::npos) << b.output;
  EXPECT_NE(b.output.find("navigation: 77 examples"), std::string::npos) << b.output;
  fs::remove_all(d);
}

// The annotation queue, headless (issue 29): new from a text file with odd lines, rank deterministic, status.
TEST(CliQueue, NewRefusesOddLinesWithTheLineAndWritesNothing) {
  fs::path d = fs::temp_directory_path() / ("hdcg_cli_queue_" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  const std::string world = hdcg::test::source_dir() + "/assets/corpus/navigation/worlds/fig2.json";
  std::ofstream(d / "bad.txt") << "go to the office\n\nwalk to the \xc3\x28 lobby\n";
  CliRun r = run("queue new --from " + (d / "bad.txt").string() + " --world " + world + " --out " + (d / "q.json").string());
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("bad.txt:3: not valid UTF-8 at byte 13 of the line"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(d / "q.json")) << "nothing written";
  std::string long_line;
  for (int i = 0; i < 70; ++i) long_line += "walk ";
  std::ofstream(d / "long.txt") << "go to the office\n" << long_line << "\n";
  r = run("queue new --from " + (d / "long.txt").string() + " --world " + world + " --out " + (d / "q.json").string());
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.output.find("long.txt:2: the sentence has 70 words; the limit is 60"), std::string::npos) << r.output;
  // Blank lines and comments skipped, a duplicate queued once with a warning.
  std::ofstream(d / "ok.txt") << "# from the survey\ngo to the office\n\nGo to the office.\nwalk to the lobby\n";
  r = run("queue new --from " + (d / "ok.txt").string() + " --world " + world + " --out " + (d / "q.json").string());
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("warning: " + (d / "ok.txt").string() + ":4: the same sentence as line 2 on the same world: queued once"),
            std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("2 sentence(s) on 1 world(s); 1 duplicate(s) queued once"), std::string::npos) << r.output;
  // The trial's P13: a world that is not one is refused when the queue is made (1); a missing one is an input
  // that cannot be read (2); the sentences are never the output, --force or not.
  r = run("queue new --from " + (d / "ok.txt").string() + " --world " + hdcg::test::source_dir() + "/README.md --out " + (d / "x.json").string());
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("README.md is not a world"), std::string::npos) << r.output;
  r = run("queue new --from " + (d / "ok.txt").string() + " --world " + (d / "nope.json").string() + " --out " + (d / "x.json").string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  r = run("queue new --from " + (d / "ok.txt").string() + " --world " + world + " --out " + (d / "ok.txt").string() + " --force");
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("it is the sentences the queue is made from"), std::string::npos) << r.output;
  EXPECT_NE(hdcg::read_file((d / "ok.txt").string()).find("go to the office"), std::string::npos) << "the sentences are intact";
  // Never over an existing queue without --force.
  r = run("queue new --from " + (d / "ok.txt").string() + " --world " + world + " --out " + (d / "q.json").string());
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.output.find("the file exists (give --force to replace it)"), std::string::npos) << r.output;
  fs::remove_all(d);
}

TEST(CliQueue, RankIsDeterministicAndStatusCountsTheStates) {
  fs::path d = fs::temp_directory_path() / ("hdcg_cli_queue_rank_" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  const std::string nav = hdcg::test::source_dir() + "/assets/corpus/navigation";
  std::ofstream(d / "s.txt") << "go to the office\ngo down the hall to the kitchen that is beyond the lobby\nwalk to the lobby\n";
  const std::string q = (d / "q.json").string(), m = (d / "m.json").string();
  ASSERT_EQ(run("queue new --from " + (d / "s.txt").string() + " --world " + nav + "/worlds/fig2.json --out " + q).exit_code, 0);
  ASSERT_EQ(run("train " + nav + " --out " + m + " --max-iter 40").exit_code, 0);
  CliRun a = run_shell(std::string(HDCG_CLI) + " queue rank " + q + " --model " + m + " --json 2>/dev/null");
  CliRun b = run_shell(std::string(HDCG_CLI) + " queue rank " + q + " --model " + m + " --json 2>/dev/null");
  ASSERT_EQ(a.exit_code, 0) << a.output;
  hdcg::json::Value va = hdcg::json::parse_json(a.output), vb = hdcg::json::parse_json(b.output);
  ASSERT_EQ(va.get("order")->size(), 3u);
  std::vector<double> scores;
  for (size_t i = 0; i < 3; ++i) {
    const auto& x = va.get("order")->items()[i];
    const auto& y = vb.get("order")->items()[i];
    EXPECT_EQ(x.get("id")->as_number(), y.get("id")->as_number()) << "the same order twice";
    EXPECT_EQ(x.get("uncertainty")->get("score")->as_number(), y.get("uncertainty")->get("score")->as_number());
    scores.push_back(x.get("uncertainty")->get("score")->as_number());
  }
  EXPECT_TRUE(std::is_sorted(scores.rbegin(), scores.rend())) << "highest doubt first";
  // --save writes the scores; status reads them back.
  ASSERT_EQ(run("queue rank " + q + " --model " + m + " --save").exit_code, 0);
  CliRun st = run("queue status " + q + " --json");
  ASSERT_EQ(st.exit_code, 0) << st.output;
  hdcg::json::Value vs = hdcg::json::parse_json(st.output);
  EXPECT_EQ(vs.get("total")->as_number(), 3);
  EXPECT_EQ(vs.get("scored")->as_number(), 3);
  EXPECT_EQ(vs.get("new")->as_number(), 3);
  EXPECT_EQ(vs.get("progress")->as_string(), "0 of 3 annotated");
  // A queue that is not one: the file and the line.
  std::ofstream(d / "broken.json") << "{\"hdcg_queue\": 1,\n \"entries\": [{\"id\": 1}]}\n";
  CliRun br = run("queue status " + (d / "broken.json").string());
  EXPECT_EQ(br.exit_code, 1);
  EXPECT_NE(br.output.find("broken.json:2: missing \"state\""), std::string::npos) << br.output;
  fs::remove_all(d);
}

TEST(CliQueue, SimulateWritesTheCurvesOfTheThreeStrategies) {
  fs::path d = fs::temp_directory_path() / ("hdcg_cli_queue_sim_" + std::to_string(::getpid()));
  fs::remove_all(d);
  // 30 of the bundled examples (their worlds beside them): 6 held out, a pool of 24, 10 at the start and two batches.
  const fs::path small = d / "corpus";
  fs::create_directories(small);
  fs::copy(hdcg::test::source_dir() + "/assets/corpus/navigation/worlds", small / "worlds", fs::copy_options::recursive);
  std::vector<fs::path> files;
  for (const auto& e : fs::directory_iterator(hdcg::test::source_dir() + "/assets/corpus/navigation"))
    if (e.path().extension() == ".json") files.push_back(e.path());
  std::sort(files.begin(), files.end());
  files.resize(30);
  for (const auto& f : files) fs::copy_file(f, small / f.filename());
  CliRun r = run("queue simulate " + small.string() + " --seeds 1 --start 10 --batch 10 --out " + (d / "out").string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(fs::exists(d / "out" / "queue-simulation.svg"));
  std::string csv = hdcg::read_file((d / "out" / "queue-simulation.csv").string());
  for (const char* s : {"\nuncertainty,1,10,", "\nrandom,1,10,", "\norder,1,10,"}) EXPECT_NE(csv.find(s), std::string::npos) << s << csv;
  // The summary answers the question: how many uncertainty needs to match random order with the whole pool.
  const bool answered = r.output.find("uncertainty reaches random order's accuracy with every pool example") != std::string::npos ||
                        r.output.find("uncertainty never reaches random order's final accuracy") != std::string::npos;
  EXPECT_TRUE(answered) << r.output;
  // Every strategy ends with the whole pool annotated (10, 20, 24): three rows each.
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 1 + 3 * 3) << csv;
  fs::remove_all(d);
}
