// Hostile configuration texts fail with an input error before the TOML parser sees them: deep
// nesting (which exhausted the parser's stack), huge files, directories and devices.
#include "dustflow/config/toml_limits.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "dustflow/config/config.h"
#include "../support/test_paths.h"

namespace dustflow {
namespace {

std::string repeat(const std::string& s, int n) {
  std::string out;
  for (int i = 0; i < n; ++i) out += s;
  return out;
}

void expectInputError(const std::string& text, const std::string& needle) {
  try {
    parseConfig(text, "hostile.toml");
    FAIL() << "expected an input error for: " << text.substr(0, 80);
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
  }
}

TEST(TomlLimits, DeepNestingIsAnInputErrorNamingTheLine) {
  expectInputError("[star]\n[" + repeat("a.", 50000) + "b]\n", "hostile.toml:2: keys, tables or arrays nested deeper");
  expectInputError(repeat("a.", 50000) + "b = 1\n", "nested deeper than 32");
  expectInputError("x = " + repeat("[", 50000) + repeat("]", 50000) + "\n", "nested deeper than 32");
  expectInputError("x = " + repeat("{a = ", 40) + "1" + repeat("}", 40) + "\n", "nested deeper than 32");
}

TEST(TomlLimits, OrdinaryNestingStringsAndCommentsPass) {
  // Dots and brackets inside strings, comments and numbers do not count.
  const std::string text = "# [a.b.c.d.e.f] " + repeat("[", 100) + "\n"
                           "title = \"" + repeat("[a.", 100) + "\"\n"
                           "lit = '''" + repeat("{.", 100) + "'''\n"
                           "x = [[1.5, 2.5], [3.5, 4.5]]\n"
                           "t = {a.b = 1.25, c.d = [0.5, {e = 2.5}]}\n"
                           "[[seeds]]\n[s.t.u]\nv.w.x = 1.0\n";
  EXPECT_NO_THROW(checkTomlLimits(text, "fine.toml"));
  EXPECT_NO_THROW(checkTomlLimits(repeat("a.", 30) + "b = 1\n", "fine.toml"));
}

TEST(TomlLimits, EveryShippedInputPasses) {
  for (const auto& dir : {"/inputs", "/bench/problems", "/validation"}) {
    for (const auto& e : std::filesystem::recursive_directory_iterator(test::sourceDir() + dir)) {
      if (e.path().extension() != ".toml") continue;
      std::ifstream in(e.path());
      const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
      EXPECT_NO_THROW(checkTomlLimits(text, e.path().string())) << e.path();
    }
  }
}

TEST(TomlLimits, HugeFilesDirectoriesAndDevicesAreInputErrors) {
  const std::string big = (std::filesystem::temp_directory_path() / "dustflow_big_config.toml").string();
  {
    std::ofstream out(big);
    const std::string line = "# " + std::string(1022, 'x') + "\n";
    for (std::size_t i = 0; i <= kMaxConfigBytes / line.size(); ++i) out << line;
  }
  try {
    loadConfig(big);
    FAIL() << "expected an input error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("at most 16 MiB"), std::string::npos) << e.what();
  }
  std::filesystem::remove(big);
  try {
    loadConfig(test::sourceDir() + "/inputs");
    FAIL() << "expected an input error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("is a directory"), std::string::npos) << e.what();
  }
  try {
    loadConfig("/dev/zero");
    FAIL() << "expected an input error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("is a device"), std::string::npos) << e.what();
  }
}

TEST(TomlLimits, DeepOverridesAreInputErrorsNamingTheOverride) {
  try {
    parseConfig("[star]\n", "ok.toml", {repeat("a.", 50000) + "b=1"});
    FAIL() << "expected an input error";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_EQ(what.rfind("--set a.a.a", 0), 0u) << what.substr(0, 200);
    EXPECT_LT(what.size(), 400u);
  }
}

}  // namespace
}  // namespace dustflow
