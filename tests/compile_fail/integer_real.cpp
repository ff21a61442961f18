// Must NOT compile: the real type must be floating point.
#include <thmc/bond.hpp>

int main() {
  thmc::ContactModel<int, thmc::feature::full>::State s{};
  (void)s;
  return 0;
}
