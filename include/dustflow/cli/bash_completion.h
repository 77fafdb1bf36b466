// Bash completion script of the dustflow command line, generated from the CLI11 App: the
// subcommands, their options (those taking a value complete file names after them) and extra
// words per subcommand (the views of `dustflow plot`). Printed by the hidden `dustflow
// completion` and installed as share/bash-completion/completions/dustflow.
#pragma once

#include <CLI/CLI.hpp>
#include <map>
#include <string>
#include <vector>

namespace dustflow {

// extra_words: per subcommand name, the words offered as its first argument.
std::string bashCompletionScript(
    const CLI::App& app, const std::map<std::string, std::vector<std::string>>& extra_words);

}  // namespace dustflow
