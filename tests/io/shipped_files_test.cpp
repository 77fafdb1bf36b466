// The files shipped under inputs/, data/ and docs/ name no absolute path of the machine that made
// them (/work/, /root/, /home/, /tmp/, /farm/), in text or in the bytes of a netCDF file (its
// attributes: history, radfield_summary, dustflow_config, ...). A Markdown code block may show a
// scratch file under /tmp/ in an example command. The documentation's own checkers in docs/tests/
// are code, not shipped text: they name the prefixes they look for.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "../support/test_paths.h"

namespace dustflow::test {
namespace {

namespace fs = std::filesystem;

const char* const kMachinePrefixes[] = {"/work/", "/root/", "/home/", "/tmp/", "/farm/"};

// The lines of `bytes` outside Markdown code blocks (the whole content for other files).
std::string proseOf(const std::string& bytes) {
  std::string out;
  bool in_block = false;
  std::size_t start = 0;
  while (start < bytes.size()) {
    std::size_t end = bytes.find('\n', start);
    if (end == std::string::npos) end = bytes.size();
    const std::string line = bytes.substr(start, end - start);
    if (line.rfind("```", 0) == 0)
      in_block = !in_block;
    else if (!in_block)
      out += line + "\n";
    start = end + 1;
  }
  return out;
}

// "file: prefix at byte N" for every machine path in the file.
std::vector<std::string> machinePaths(const fs::path& file) {
  const std::string bytes = fileText(file.string());
  const bool markdown = file.extension() == ".md";
  std::vector<std::string> found;
  for (const char* prefix : kMachinePrefixes) {
    const std::string& where = markdown && std::string(prefix) == "/tmp/" ? proseOf(bytes) : bytes;
    const std::size_t at = where.find(prefix);
    if (at != std::string::npos)
      found.push_back(file.string() + ": " +
                      where.substr(at, std::min<std::size_t>(60, where.size() - at)));
  }
  return found;
}

TEST(ShippedFiles, NameNoAbsoluteMachinePath) {
  std::size_t scanned = 0;
  std::vector<std::string> found;
  const fs::path checks = fs::path(sourceDir()) / "docs" / "tests";  // the site's own checkers,
                                                                   // which name these prefixes
  for (const char* folder : {"inputs", "data", "docs"}) {
    for (auto it = fs::recursive_directory_iterator(sourceDir() + "/" + folder);
         it != fs::recursive_directory_iterator(); ++it) {
      if (it->path() == checks || it->path().filename() == "__pycache__") {
        it.disable_recursion_pending();
        continue;
      }
      const fs::directory_entry& e = *it;
      if (!e.is_regular_file()) continue;
      ++scanned;
      for (const std::string& f : machinePaths(e.path())) found.push_back(f);
    }
  }
  EXPECT_GE(scanned, 10u);  // the shipped field files, configurations, optical constants, docs
  for (const std::string& f : found) ADD_FAILURE() << f;
}

// The scan can fail: a machine path in text and in netCDF-like bytes is found, a /tmp/ example
// in a Markdown code block is not.
TEST(ShippedFiles, TheScanFindsPlantedPaths) {
  const fs::path dir = fs::temp_directory_path() / "dustflow_shipped_scan";
  fs::create_directories(dir);
  {
    std::ofstream(dir / "a.toml") << "field_file = \"/work/main/inputs/f.nc\"\n";
    std::ofstream(dir / "b.nc", std::ios::binary)
        << std::string("\x89HDF\0\0history=", 14) << "x /farm/x/dustflow radfield";
    std::ofstream(dir / "c.md") << "run\n```\ndustflow run a.toml -o /tmp/x.nc\n```\n";
    std::ofstream(dir / "d.md") << "see /tmp/x.nc\n";
  }
  EXPECT_EQ(machinePaths(dir / "a.toml").size(), 1u);
  EXPECT_EQ(machinePaths(dir / "b.nc").size(), 1u);
  EXPECT_TRUE(machinePaths(dir / "c.md").empty());
  EXPECT_EQ(machinePaths(dir / "d.md").size(), 1u);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace dustflow::test
