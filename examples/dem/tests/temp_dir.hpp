// Test helper of the reference DEM's tests: a fresh directory of this process (ctest runs the
// tests in parallel processes, so the process id keeps their directories apart).
#pragma once

#include <filesystem>
#include <string>

#include <unistd.h>

namespace dem_test {

inline std::string temp_dir(const std::string& name) {
  const auto d = std::filesystem::temp_directory_path() /
                 ("thmc_dem_test_" + std::to_string(::getpid()) + "_" + name);
  std::filesystem::remove_all(d);
  std::filesystem::create_directories(d);
  return d.string();
}

}  // namespace dem_test
