// Locating ../shared/data for tests that need real motion capture. Tests that need it call
// MOTIONSEG_REQUIRE_DATA() and are skipped, with a message saying so, where it is absent.
#pragma once
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <string>

namespace motionseg::test {

// $MOTIONSEG_DATA, else the shared/data folder beside the checkout.
inline std::string sharedDataDir() {
  if (const char* env = std::getenv("MOTIONSEG_DATA")) return env;
  return MOTIONSEG_SHARED_DATA;
}

inline bool haveSharedData() { return std::filesystem::exists(sharedDataDir() + "/SOURCES.md"); }

inline std::string dataPath(const std::string& relative) { return sharedDataDir() + "/" + relative; }

// Path of the native CLI built beside the tests.
inline std::string cliPath() { return MOTIONSEG_CLI; }

// The project's benchmark manifest (bench/manifest.json).
inline std::string benchManifest() { return MOTIONSEG_BENCH_MANIFEST; }

}  // namespace motionseg::test

// With MOTIONSEG_DATA_REQUIRED=1 (CI) a missing data folder fails the test instead.
#define MOTIONSEG_REQUIRE_DATA()                                                                                   \
  do {                                                                                                             \
    if (!::motionseg::test::haveSharedData()) {                                                                    \
      const char* required = std::getenv("MOTIONSEG_DATA_REQUIRED");                                               \
      if (required && std::string(required) == "1")                                                                \
        FAIL() << "MOTIONSEG_DATA_REQUIRED=1 but ../shared/data is not at " << ::motionseg::test::sharedDataDir(); \
      GTEST_SKIP() << "needs ../shared/data (not found at " << ::motionseg::test::sharedDataDir()                  \
                   << "); set MOTIONSEG_DATA";                                                                     \
    }                                                                                                              \
  } while (0)
