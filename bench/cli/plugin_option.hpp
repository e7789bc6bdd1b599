#pragma once
// `--plugin PATH` (repeatable) on any subcommand: the plug-ins are loaded after the command
// line is parsed and before anything reads a scenario (ikb/runner/plugins.hpp).
#include <CLI/CLI.hpp>

#include <string>
#include <vector>

namespace ikb::cli {

void add_plugin_option(CLI::App& subcommand, std::vector<std::string>& paths);
void load_plugins(const std::vector<std::string>& paths);

}  // namespace ikb::cli
