// Must NOT compile: environment updates without the bond part are an invalid combination.
#include <thmc/bond.hpp>

int main() {
  thmc::ContactModel<double, thmc::feature::particle_only | thmc::feature::environment_updates>::State s{};
  (void)s;
  return 0;
}
