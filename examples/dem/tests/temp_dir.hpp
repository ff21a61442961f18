// Test helpers of the reference DEM's tests: a fresh directory of this process (ctest runs the
// tests in parallel processes, so the process id keeps their directories apart), and the skip of a
// whole-sample physics test in a sanitizer build.
#pragma once

#include <filesystem>
#include <string>
#include <utility>

#include <unistd.h>

#include "config.hpp"
#include "dem.hpp"

namespace dem_test {

inline std::string temp_dir(const std::string& name) {
  const auto d = std::filesystem::temp_directory_path() /
                 ("thmc_dem_test_" + std::to_string(::getpid()) + "_" + name);
  std::filesystem::remove_all(d);
  std::filesystem::create_directories(d);
  return d.string();
}

/// A sample prepared (test = prepare) once per test process, on the first call of path(): a test
/// that is skipped prepares none. remove() (a suite's TearDownTestSuite) deletes it.
class PreparedSample {
 public:
  explicit PreparedSample(std::string name) : name_(std::move(name)) {}
  /// The sample file of `settings` (their prepare keys; the first call's settings make it).
  std::string path(dem::Config settings) {
    if (dir_.empty()) {
      dir_ = temp_dir(name_);
      settings.sample_file.clear();
      settings.test = "prepare";
      settings.out = dir_ + "/prepare";
      dem::Simulation(settings).run();
    }
    return dir_ + "/prepare/sample.bin";
  }
  void remove() {
    if (!dir_.empty()) std::filesystem::remove_all(dir_);
    dir_.clear();
  }

 private:
  std::string name_, dir_;
};

// A build with AddressSanitizer (g++ defines __SANITIZE_ADDRESS__) runs the DEM 60 to 200 times
// slower than the Release build. The whole-sample and long-run tests check physics, which the
// Release build checks; their code paths (both kernels, the energy budget, the environment path,
// checkpoints) are walked under the sanitizers by the short tests and one sample test, a triaxial
// compression with the energy budget. Under the sanitizers they are skipped, visibly.
#if defined(__SANITIZE_ADDRESS__)
inline constexpr bool sanitized_build = true;
#else
inline constexpr bool sanitized_build = false;
#endif

}  // namespace dem_test

#define THMC_DEM_PHYSICS_ONLY()                                                                      \
  do {                                                                                              \
    if (dem_test::sanitized_build)                                                                  \
      GTEST_SKIP() << "physics of a whole sample: checked in the Release build, not repeated under " \
                      "the sanitizers";                                                            \
  } while (0)
