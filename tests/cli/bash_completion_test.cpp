// The bash completion script generated from the CLI11 App (`dustflow completion`): the
// words it offers, checked by running bash's programmable completion on the real binary.
#include "dustflow/cli/bash_completion.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>

#include "../support/netcdf_test_util.h"
#include "../support/test_paths.h"

namespace dustflow::test {
namespace {

TEST(BashCompletion, ScriptListsSubcommandsOptionsAndValuedOptions) {
  CLI::App app{"test"};
  std::string value;
  bool flag = false;
  auto* sub = app.add_subcommand("draw", "a subcommand");
  sub->add_option("-o,--output", value, "a valued option");
  sub->add_flag("--force", flag, "a flag");
  auto* hidden = app.add_subcommand("secret", "hidden");
  hidden->group("");
  const std::string s = bashCompletionScript(app, {{"draw", {"alpha", "beta"}}});
  EXPECT_NE(s.find("\"draw -h --help\""), std::string::npos) << s;
  EXPECT_EQ(s.find("secret"), std::string::npos) << "hidden subcommands are not offered";
  EXPECT_NE(s.find("opts=\"-h --help -o --output --force\""), std::string::npos) << s;
  EXPECT_NE(s.find("valued=\" -o --output \""), std::string::npos) << "flags take no value";
  EXPECT_NE(s.find("first=\"alpha beta\""), std::string::npos) << s;
  EXPECT_NE(s.find("complete -o filenames -o bashdefault -F _dustflow dustflow"),
            std::string::npos);
}

// The words bash offers for the command line `words` (the last one being completed).
std::string complete(const std::string& words) {
  const std::string script =
      (std::filesystem::temp_directory_path() / "dustflow_completion_test.sh").string();
  std::ofstream(script) << "source <(" << shellQuote(binary()) << " completion)\n"
                        << "COMP_WORDS=(" << words << ")\n"
                        << "COMP_CWORD=$(( ${#COMP_WORDS[@]} - 1 ))\n"
                        << "_dustflow\n"
                        << "echo \"${COMPREPLY[*]}\"\n";
  CommandResult r = runCaptured("cd " + shellQuote(sourceDir()) + " && bash " + shellQuote(script));
  std::remove(script.c_str());
  EXPECT_EQ(r.exit_code, 0) << r.output;
  while (!r.output.empty() && r.output.back() == '\n') r.output.pop_back();
  return r.output;
}

TEST(BashCompletion, BashCompletesTheRealCommandLine) {
  EXPECT_EQ(complete("dustflow ra"), "radfield");
  EXPECT_EQ(complete("dustflow m"), "mhd-info make-wind");
  EXPECT_EQ(complete("dustflow run --th"), "--threads");
  EXPECT_EQ(complete("dustflow fields x.toml --f"), "--force");
  EXPECT_EQ(complete("dustflow plot ti"), "timeline");
  EXPECT_EQ(complete("dustflow plot snap"), "snapshots");
  EXPECT_EQ(complete("dustflow completion"), "") << "the hidden command is not offered";
  // after a valued option, file names (here the inputs/ folder of the source tree)
  EXPECT_EQ(complete("dustflow run x.toml -o inpu"), "inputs");
  EXPECT_EQ(complete("dustflow run inputs/herbig_ae_rim_non"),
            "inputs/herbig_ae_rim_nonradial.toml");
}

}  // namespace
}  // namespace dustflow::test
