#pragma once
// Third-party PLUTO outputs kept beside the repository (../shared/fixtures/pluto/, never copied
// into it). A test that reads them starts with DUSTFLOW_NEEDS_SHARED("fixtures/...") and is
// skipped, naming what it needs, when the path is absent (a user's clone); with
// DUSTFLOW_REQUIRE_SHARED=1 in the environment an absent path is a failure instead.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <string>

#include "test_paths.h"

namespace dustflow::test {

/// `relative` under the shared folder, e.g. sharedPath("fixtures/pluto/polar-2d-flt").
inline std::string sharedPath(const std::string& relative) { return sharedDir() + "/" + relative; }

/// What a test that reads ../shared/`relative` lacks, or "" when the path is there.
inline std::string missingShared(const std::string& relative) {
  if (std::filesystem::exists(sharedPath(relative))) return "";
  return "needs ../shared/" + relative + " (" + sharedPath(relative) + " is absent)";
}

/// True when DUSTFLOW_REQUIRE_SHARED=1: an absent shared path fails the test.
inline bool sharedRequired() {
  const char* v = std::getenv("DUSTFLOW_REQUIRE_SHARED");
  return v != nullptr && std::string(v) == "1";
}

}  // namespace dustflow::test

/// Skips the current test (or fails it under DUSTFLOW_REQUIRE_SHARED=1) when
/// ../shared/`relative` is absent.
#define DUSTFLOW_NEEDS_SHARED(relative)                                              \
  do {                                                                               \
    const std::string dustflow_missing_ = ::dustflow::test::missingShared(relative); \
    if (!dustflow_missing_.empty()) {                                                \
      if (::dustflow::test::sharedRequired()) FAIL() << dustflow_missing_;           \
      GTEST_SKIP() << dustflow_missing_;                                             \
    }                                                                                \
  } while (false)
