// A minimal host: includes the host's door header and evaluates a bond property.
#include <thmc/bond.hpp>

#include <cstdio>

int main() {
  std::printf("thmc %d.%d.%d\n", THMC_VERSION_MAJOR, THMC_VERSION_MINOR, THMC_VERSION_PATCH);
  return 0;
}
