// dustflow check --keys: the configuration reference printed from the key tables, as Markdown
// (what the documentation includes) and as JSON; bad uses of it are input errors (exit 2).
#include <gtest/gtest.h>

#include <sstream>
#include <string>

#include "../support/cli_test_util.h"
#include "dustflow/config/config_keys.h"

namespace dustflow::test {
namespace {

CommandResult keys(const std::string& args) { return dustflowIn(sourceDir(), "check --keys " + args); }

/// The lines of `text` that start with `prefix`.
int countLines(const std::string& text, const std::string& prefix) {
  std::istringstream in(text);
  int n = 0;
  for (std::string line; std::getline(in, line);) n += line.rfind(prefix, 0) == 0;
  return n;
}

TEST(CheckKeys, MarkdownHasAKnownKeyWithItsDefaultAndUnit) {
  const CommandResult r = keys("");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("### `[integrator]`"), std::string::npos);
  EXPECT_NE(r.output.find("| `integrator.t_end_days` | `700` | d | > 0 | end time |"),
            std::string::npos)
      << r.output.substr(0, 2000);
  EXPECT_NE(r.output.find("| `integrator.rtol` | `1e-08` |  | [1e-15, 0.1) |"), std::string::npos);
  EXPECT_NE(r.output.find("| `disc.model` | `\"herbig_ae\"` |"), std::string::npos);
  EXPECT_NE(r.output.find("| `star.luminosity_lsun` | `35` | L\\_sun |"), std::string::npos);
}

TEST(CheckKeys, MarkdownHasOneRowPerTableKey) {
  const CommandResult r = keys("--format markdown");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::vector<KeyInfo> all = allKeys();
  EXPECT_EQ(countLines(r.output, "| `"), static_cast<int>(all.size()));
  for (const KeyInfo& k : all)
    EXPECT_NE(r.output.find("| `" + k.section + "." + k.name + "` |"), std::string::npos)
        << k.section << "." << k.name;
}

TEST(CheckKeys, JsonParsesWithEveryKey) {
  const CommandResult raw = keys("--format json");
  ASSERT_EQ(raw.exit_code, 0) << raw.output;
  // Debian's Python parses it and reports the count and one key's fields.
  const CommandResult r = runCaptured(
      "cd " + shellQuote(sourceDir()) + " && " + shellQuote(binary()) +
      " check --keys --format json | /usr/bin/python3 -c 'import json, sys\n"
      "d = json.load(sys.stdin)\n"
      "k = [x for x in d if x[\"section\"] == \"integrator\" and x[\"key\"] == \"t_end_days\"][0]\n"
      "print(len(d), k[\"default\"], k[\"unit\"], k[\"range\"][\"min\"], k[\"range\"][\"text\"])'");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(r.output, std::to_string(allKeys().size()) + " 700.0 d None > 0\n");
}

TEST(CheckKeys, ConfigurationFileOrBadFormatIsAnInputError) {
  const CommandResult with_file = keys("inputs/herbig_ae_rim.toml");
  EXPECT_EQ(with_file.exit_code, 2) << with_file.output;
  EXPECT_NE(with_file.output.find("inputs/herbig_ae_rim.toml"), std::string::npos);
  const CommandResult yaml = keys("--format yaml");
  EXPECT_EQ(yaml.exit_code, 2) << yaml.output;
  EXPECT_NE(yaml.output.find("--format"), std::string::npos) << yaml.output;
  const CommandResult nothing = dustflowIn(sourceDir(), "check");
  EXPECT_EQ(nothing.exit_code, 2) << nothing.output;
  EXPECT_NE(nothing.output.find("configuration file"), std::string::npos) << nothing.output;
}

}  // namespace
}  // namespace dustflow::test
