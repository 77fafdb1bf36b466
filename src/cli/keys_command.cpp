// dustflow check --keys: the configuration reference of the key tables
// (include/dustflow/config/key_reference.h), printed for the documentation build.
#include <iostream>

#include "dustflow/cli/commands.h"
#include "dustflow/config/key_reference.h"
#include "dustflow/core/input_error.h"

namespace dustflow {

int keysCommand(const CommandOptions& opt) {
  if (!opt.config_path.empty() || !opt.overrides.empty())
    throw InputError("check --keys: the key reference takes no configuration file or --set ('" +
                     (opt.config_path.empty() ? opt.overrides.front() : opt.config_path) +
                     "' given); expected `dustflow check --keys [--format markdown|json]`");
  std::cout << (opt.keys_format == "json" ? keyReferenceJson() : keyReferenceMarkdown());
  return 0;
}

}  // namespace dustflow
