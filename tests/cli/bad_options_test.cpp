// Bad command-line options of every subcommand (docs/reliability.md): each exits with 2, names
// the option or the file and what was expected, writes nothing, and never reports a runtime
// failure.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "../support/cli_test_util.h"
#include "../support/netcdf_test_util.h"
#include "../support/test_paths.h"

namespace dustflow::test {
namespace {

namespace fs = std::filesystem;

using Result = CommandResult;

struct Case {
  std::string args;
  std::vector<std::string> needles;
};

TEST(BadOptions, EverySubcommandRejectsBadOptionsWithExit2) {
  ScratchDir dir;
  writeText(dir.file("cfg.toml"), kGrain);
  writeText(dir.file("ol.lnk"), "# test\n3 3.71\n0.2 1.60 0.10\n1.0 1.65 0.01\n100 3.0 0.2\n");
  const std::vector<Case> cases = {
      {"run cfg.toml -o out.nc --threads 0", {"--threads"}},
      {"run cfg.toml -o out.nc --threads many", {"--threads"}},
      {"run cfg.toml -o out.nc --set integrator.rtol",
       {"--set", "integrator.rtol", "section.key=value"}},
      {"run cfg.toml -o out.nc --set integrator.nonsense=1",
       {"integrator.nonsense", "(from --set)"}},
      {"run cfg.toml -o out.nc --set integrator.rtol=abc", {"integrator.rtol", "(from --set)"}},
      {"run missing.toml -o out.nc", {"missing.toml", "cannot open"}},
      {"run cfg.toml -o out.nc --bogus", {"--bogus"}},
      {"run", {"config"}},
      {"check cfg.toml --set =1", {"--set"}},
      {"check cfg.toml --threads 2", {"--threads"}},
      {"fields cfg.toml", {"--output"}},
      {"fields cfg.toml -o out.nc --set fields.n_rho=1", {"fields.n_rho", "(from --set)", ">= 2"}},
      {"radfield cfg.toml -o out.nc --threads -1", {"--threads"}},
      {"radfield cfg.toml -o out.txt --set radfield.spectral=\"'\"bands\"'\"",
       {"out.txt", "netCDF"}},
      {"optics", {"--lnk"}},
      {"optics --lnk missing.lnk", {"missing.lnk", "no such file"}},
      {"optics --lnk ol.lnk --radius-um -1", {"--radius-um", "> 0"}},
      {"optics --lnk ol.lnk --radius-um two", {"--radius-um"}},
      {"optics --lnk ol.lnk --tstar 0", {"--tstar", "52-22000 K"}},
      {"optics --lnk ol.lnk --tstar 1e6", {"--tstar"}},
      {"optics --lnk ol.lnk --sweep --density -3", {"--density", "> 0"}},
      {"mhd-info", {"directory"}},
      {"mhd-info nowhere", {"nowhere"}},
      {"mhd-info . --format gz", {"--format", "gz"}},
      {"make-wind cfg.toml", {"--output"}},
      {"make-wind cfg.toml -o cfg.toml", {"-o cfg.toml", "not a folder"}},
  };
  for (const Case& c : cases) {
    const Result r = dustflowIn(dir.path(), c.args);
    EXPECT_EQ(r.exit_code, 2) << c.args << "\n" << r.output;
    for (const auto& n : c.needles)
      EXPECT_NE(r.output.find(n), std::string::npos) << c.args << ": '" << n << "' in\n"
                                                     << r.output;
    EXPECT_EQ(r.output.find("runtime failure"), std::string::npos) << c.args << "\n" << r.output;
    EXPECT_FALSE(fs::exists(dir.file("out.nc"))) << c.args;
    EXPECT_FALSE(fs::exists(dir.file("out.txt"))) << c.args;
  }
  EXPECT_EQ(test::fileText(dir.file("cfg.toml")), kGrain);  // never overwritten
}

// A numeric option out of range says the range in words a reader can use (not the 309 digits
// of the largest double).
TEST(BadOptions, ThreadCountsOutOfRangeSayTheRange) {
  ScratchDir dir;
  writeText(dir.file("cfg.toml"), kGrain);
  for (const std::string bad : {"0", "-1", "1.5", "4097", "99999999999999999999", "many"}) {
    for (const std::string command : {"run cfg.toml -o out.nc", "radfield cfg.toml -o out.nc"}) {
      const Result r = dustflowIn(dir.path(), command + " --threads " + bad);
      EXPECT_EQ(r.exit_code, 2) << command << " " << bad << "\n" << r.output;
      EXPECT_NE(r.output.find("--threads"), std::string::npos) << r.output;
      EXPECT_NE(r.output.find("'" + bad + "': expected a whole number from 1 to 4096"),
                std::string::npos)
          << r.output;
      EXPECT_EQ(r.output.find("179769"), std::string::npos) << r.output;
    }
  }
  EXPECT_FALSE(fs::exists(dir.file("out.nc")));
}

}  // namespace
}  // namespace dustflow::test
