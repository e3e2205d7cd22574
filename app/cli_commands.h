// cli_commands.h — the headless commands, as plain functions of parsed options.
// cli_main.cpp owns the argument parsing (CLI11); these own the work. Each
// returns the process exit code and writes results to `out`, messages to `err`.
#pragma once

#include <iosfwd>
#include <string>
#include <vector>

namespace hdcg::cli {

// validate: 0 clean, 1 problems found, 2 a file could not be read.
int validate(const std::vector<std::string>& paths, std::ostream& out, std::ostream& err);
// convert: writes one file per example into out_dir; 0 when all converted.
int convert(const std::vector<std::string>& paths, const std::string& to, const std::string& out_dir,
            std::ostream& out, std::ostream& err);
// info: per example phrases, words, constituents, rules; --json for machines.
int info(const std::vector<std::string>& paths, bool as_json, std::ostream& out, std::ostream& err);
// space: the symbol space of a world under a schema, optionally reduced by rules.
int space(const std::string& world_path, const std::string& schema, const std::vector<std::string>& rules,
          bool list, std::ostream& out, std::ostream& err);
// rules-compare: derived rules vs H2SL's rule_examples/.
int rules_compare(const std::vector<std::string>& dirs, bool root_union, bool show_differences, std::ostream& out,
                  std::ostream& err);

}  // namespace hdcg::cli
