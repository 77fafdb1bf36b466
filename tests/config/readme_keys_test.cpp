// Every configuration key is documented: each key of the effective configuration (the dump of
// every section, for a Herbig Ae, an MHD-wind and an analytic input) appears in the README's
// configuration table, either as `section.key` or by its name in the section's own row; the
// [radfield], [wind] and [analytic] keys may instead be in their tables in docs/.
#include <gtest/gtest.h>

#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <sstream>
#include <string>

#include "../support/test_paths.h"
#include "dustflow/config/config.h"

namespace dustflow {
namespace {

/// (section, key) of every `key = value` line under a plain [section] header of a dump.
std::set<std::pair<std::string, std::string>> dumpedKeys(const std::string& dump) {
  std::set<std::pair<std::string, std::string>> keys;
  const std::regex header(R"(^\[([a-z_]+)\]\s*$)"), entry(R"(^([a-z_0-9]+) = )");
  std::istringstream in(dump);
  std::string line, section;
  std::smatch m;
  while (std::getline(in, line)) {
    if (std::regex_search(line, m, header)) {
      section = m[1];
    } else if (line.rfind("[[", 0) == 0) {
      section.clear();
    } else if (!section.empty() && std::regex_search(line, m, entry)) {
      keys.insert({section, m[1]});
    }
  }
  return keys;
}

bool documented(const std::string& readme, const std::map<std::string, std::string>& docs,
                const std::string& section, const std::string& key) {
  if (readme.find("`" + section + "." + key + "`") != std::string::npos) return true;
  std::istringstream in(readme);
  std::string row;
  while (std::getline(in, row)) {
    const bool own =
        row.rfind("| `" + section + ".", 0) == 0 || row.rfind("| `[" + section + "]`", 0) == 0;
    if (own && row.find("`" + key + "`") != std::string::npos) return true;
  }
  const auto d = docs.find(section);
  return d != docs.end() && d->second.find("`" + key + "`") != std::string::npos;
}

TEST(ReadmeKeys, EveryEffectiveConfigurationKeyIsDocumented) {
  const std::string root = test::sourceDir();
  const std::string readme = test::fileText(root + "/README.md");
  const std::map<std::string, std::string> docs = {
      {"radfield", test::fileText(root + "/docs/radiation_field.md")},
      {"wind", test::fileText(root + "/docs/ttau_wind.md")},
      {"analytic", test::fileText(root + "/docs/validation.md")}};
  std::set<std::pair<std::string, std::string>> keys;
  for (const char* input : {"/inputs/herbig_ae_rim.toml", "/inputs/ttau_inner_edge_norad.toml",
                            "/validation/03_stratified_settling/input.toml"}) {
    const auto k = dumpedKeys(effectiveToml(loadConfig(root + input)));
    keys.insert(k.begin(), k.end());
  }
  EXPECT_GT(keys.size(), 100u);
  for (const auto& [section, key] : keys) {
    EXPECT_TRUE(documented(readme, docs, section, key)) << section << "." << key;
  }
}

}  // namespace
}  // namespace dustflow
