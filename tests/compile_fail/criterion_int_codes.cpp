// Must NOT compile: a failure criterion whose Side and Term are int enums would not fit the
// state's one-byte codes; the message says how to declare them.
#include <thmc/bond.hpp>

enum class WideSide { tension };
enum class WideTerm { normal };

struct WideCriterion {
  using Side = WideSide;
  using Term = WideTerm;
};

int main() {
  using Bond = thmc::HydrateBond<double, true, true, false, WideCriterion>;
  Bond::State s{};
  (void)s;
  return 0;
}
