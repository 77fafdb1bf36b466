#pragma once
// Running the dustflow executable from the command-line tests.
#include <string>

#include "netcdf_test_util.h"
#include "test_paths.h"

namespace dustflow::test {

/// Runs `dustflow <args>` in `dir` and captures its exit code and output.
inline CommandResult dustflowIn(const std::string& dir, const std::string& args) {
  return runCaptured("cd " + shellQuote(dir) + " && " + shellQuote(binary()) + " " + args);
}

/// The smallest valid run: one grain on the τ = 0.1 surface at 46 R*, 2 days.
inline const char* const kGrain = R"(
[integrator]
t_end_days = 2.0
[[grains]]
rho_rstar = 46.0
tau = 0.1
)";

}  // namespace dustflow::test
