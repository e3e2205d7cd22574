// hdcg — the headless command-line client. Argument parsing only: the work
// is in cli_commands.cpp and the libraries. Links no GL and no ImGui.
#include <CLI/CLI.hpp>
#include <iostream>

#include "app/cli_commands.h"

int main(int argc, char** argv) {
  CLI::App app{"hdcg: ground natural-language instructions with G3, DCG and the Hierarchical DCG"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "hdcg 0.1.0");

  std::vector<std::string> paths;
  auto* validate = app.add_subcommand("validate", "Check examples, worlds and schemas; prints file:line: message");
  validate->add_option("paths", paths, "Files or folders")->required();

  std::string to, out_dir;
  auto* convert = app.add_subcommand("convert", "Convert examples between formats");
  convert->add_option("inputs", paths, "Files or folders")->required();
  convert->add_option("--to", to, "Target format: json, h2sl (adcg dialect) or h2sl-master")
      ->required()
      ->check(CLI::IsMember({"json", "h2sl", "h2sl-master"}));
  convert->add_option("--out", out_dir, "Output folder")->required();

  bool as_json = false;
  auto* info = app.add_subcommand("info", "Per example: phrases, words, constituents in the space, rules");
  info->add_option("paths", paths, "Files or folders")->required();
  info->add_flag("--json", as_json, "Print one JSON object");

  std::string world, schema;
  std::vector<std::string> rules;
  bool list = false;
  auto* space = app.add_subcommand("space", "The symbol space Γ(Υ) of a world, and Γ(P) for a rule set P");
  space->add_option("world", world, "A world JSON file, or an example whose world to use")->required();
  space->add_option("--schema", schema, "Schema name (default: the example's, or navigation)");
  space->add_option("--rules", rules, "Rules category:value (comma-separated)")->delimiter(',');
  space->add_flag("--list", list, "List the constituents (and rules)");

  bool root_union = false, diffs = false;
  auto* rc = app.add_subcommand("rules-compare", "Compare derived rules with H2SL's rule_examples/ files");
  rc->add_option("dirs", paths, "H2SL corpus folders holding rule_examples/")->required();
  rc->add_flag("--root-union", root_union, "Give the root the union of the tree's rules (the paper's Fig. 8)");
  rc->add_flag("--differences", diffs, "List every phrase that differs");

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  }
  try {
    if (*validate) return hdcg::cli::validate(paths, std::cout, std::cerr);
    if (*convert) return hdcg::cli::convert(paths, to, out_dir, std::cout, std::cerr);
    if (*info) return hdcg::cli::info(paths, as_json, std::cout, std::cerr);
    if (*space) return hdcg::cli::space(world, schema, rules, list, std::cout, std::cerr);
    if (*rc) return hdcg::cli::rules_compare(paths, root_union, diffs, std::cout, std::cerr);
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 2;
  }
  return 2;
}
