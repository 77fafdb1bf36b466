#include "dustflow/cli/bash_completion.h"

#include <sstream>

namespace dustflow {
namespace {

struct OptionWords {
  std::vector<std::string> all;     // every option name: -o --output --force ...
  std::vector<std::string> valued;  // the names that take a value
};

OptionWords optionWords(const CLI::App& app) {
  OptionWords w;
  for (const CLI::Option* opt : app.get_options()) {
    if (opt->get_positional() && opt->get_lnames().empty() && opt->get_snames().empty()) continue;
    const bool valued = opt->get_items_expected_max() > 0;  // flags expect none
    for (const std::string& s : opt->get_snames()) {
      w.all.push_back("-" + s);
      if (valued) w.valued.push_back("-" + s);
    }
    for (const std::string& l : opt->get_lnames()) {
      w.all.push_back("--" + l);
      if (valued) w.valued.push_back("--" + l);
    }
  }
  return w;
}

std::string joined(const std::vector<std::string>& words) {
  std::string out;
  for (const std::string& w : words) out += (out.empty() ? "" : " ") + w;
  return out;
}

// One `case` branch: the options of a subcommand, the valued ones and its first words.
std::string subcommandCase(const CLI::App& sub, const std::vector<std::string>& first_words) {
  const OptionWords w = optionWords(sub);
  std::ostringstream s;
  s << "    " << sub.get_name() << ")\n"
    << "      opts=\"" << joined(w.all) << "\"\n"
    << "      valued=\" " << joined(w.valued) << " \"\n"
    << "      first=\"" << joined(first_words) << "\" ;;\n";
  return s.str();
}

}  // namespace

std::string bashCompletionScript(
    const CLI::App& app, const std::map<std::string, std::vector<std::string>>& extra_words) {
  std::vector<std::string> commands;
  std::ostringstream cases;
  for (const CLI::App* sub : app.get_subcommands({})) {
    if (sub->get_group().empty()) continue;  // hidden (the completion command itself)
    commands.push_back(sub->get_name());
    const auto extra = extra_words.find(sub->get_name());
    cases << subcommandCase(
        *sub, extra == extra_words.end() ? std::vector<std::string>{} : extra->second);
  }
  std::vector<std::string> top = commands;
  for (const std::string& o : optionWords(app).all) top.push_back(o);
  std::ostringstream s;
  s << "# bash completion of dustflow, generated from its command line by `dustflow completion`\n"
    << "_dustflow() {\n"
    << "  local cur=\"${COMP_WORDS[COMP_CWORD]}\" prev=\"${COMP_WORDS[COMP_CWORD-1]}\"\n"
    << "  if [[ $COMP_CWORD -eq 1 ]]; then\n"
    << "    COMPREPLY=($(compgen -W \"" << joined(top) << "\" -- \"$cur\")); return\n"
    << "  fi\n"
    << "  local opts=\"\" valued=\" \" first=\"\"\n"
    << "  case \"${COMP_WORDS[1]}\" in\n"
    << cases.str() << "    *) return ;;\n"
    << "  esac\n"
    << "  if [[ $COMP_CWORD -eq 2 && -n $first && $cur != -* ]]; then\n"
    << "    COMPREPLY=($(compgen -W \"$first\" -- \"$cur\")); return\n"
    << "  fi\n"
    << "  if [[ $cur == -* && $valued != *\" $prev \"* ]]; then\n"
    << "    COMPREPLY=($(compgen -W \"$opts\" -- \"$cur\")); return\n"
    << "  fi\n"
    << "  COMPREPLY=($(compgen -f -- \"$cur\"))\n"
    << "}\n"
    << "complete -o filenames -o bashdefault -F _dustflow dustflow\n";
  return s.str();
}

}  // namespace dustflow
