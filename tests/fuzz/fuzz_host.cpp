// libFuzzer target: validate() of every parameter struct, validate(PairKinematics),
// validate_state and checked_step (include/thmc/host.hpp) on arbitrary numbers, for every
// composition under test. A validation either throws thmc::invalid_argument or accepts; an
// accepted checked_step returns finite forces and a state that passes validate_state again (at
// any magnitudes: checked_step throws for a step that is not representable).
#include <thmc/bond.hpp>

#include "fuzz_models.hpp"

namespace {

using fuzz::call_checked;

template <class Model>
void run(fuzz::Input& in) {
  using Real = fuzz::real_of<Model>;
  using State = typename Model::State;
  const bool valid_params = in.choice(2) == 0, valid_kinematics = in.choice(2) == 0;
  const auto params = fuzz::draw_parameters<Model>(in, valid_params);
  const auto kin = fuzz::draw_kinematics<Real>(in, valid_kinematics);
  State state{};
  if (in.choice(2) == 0) state = fuzz::draw_state_bytes<State>(in);
  const Real dt = fuzz::to_real<Real>(in.real(0.0, 1e-6));
  const std::int64_t step_index = std::int64_t(in.bits64());

  call_checked("validate(Parameters)", [&] { thmc::validate(params); });
  call_checked("validate(particle parameters)", [&] { thmc::validate(params.particle); });
  call_checked("validate(kinematics)", [&] { thmc::validate(kin); });
  call_checked("validate_state", [&] { thmc::validate_state(state); });
  fuzz::print_fields("kinematics", kin);
  fuzz::print_fields("state", state);
  call_checked("checked_step", [&] {
    const auto r = thmc::checked_step<Model>(params, state, kin, dt, step_index);
    fuzz::expect_finite_forces("checked_step", r.forces);
    fuzz::expect_valid_state("checked_step", r.state);
    thmc::validate_state(r.state);  // must not throw
  });
}

void bond_parameters(fuzz::Input& in, bool as_float) {
  auto go = [&](auto zero) {
    using Real = decltype(zero);
    thmc::BondParameters<Real> b{};
    fuzz::draw_table<thmc::BondParameters<Real>, Real>(in, b, in.choice(2) == 0);
    call_checked("validate(BondParameters)", [&] { thmc::validate(b); });
  };
  if (as_float)
    go(0.0f);
  else
    go(0.0);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return fuzz::run_input(data, size, [&] {
    fuzz::Input in(data, size);
    const unsigned which = in.choice(13);
    if (which >= 11) {
      bond_parameters(in, which == 12);
      return;
    }
    fuzz::with_model(which, [&](auto model) { run<decltype(model)>(in); });
  });
}
