// Must NOT compile: a particle part without its state description breaks the part contract, and
// the message names what is missing.
#include <thmc/bond.hpp>

template <class Real>
struct HalfAPart {
  using Parameters = thmc::ParticleParameters<Real>;
  static constexpr bool has_rolling = false;
  static constexpr bool has_twisting = false;
};

int main() {
  thmc::ContactLaw<double, HalfAPart<double>>::State s{};
  (void)s;
  return 0;
}
