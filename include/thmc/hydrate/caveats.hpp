// thmc: where an accepted environment lies outside the data the correlations were fitted on
// (docs/physics.md section 17, "Fitted range"). Such a value is possible, so it is not refused: the
// library gives it as a status (Caveats) and the host decides how to report it; CaveatLog reports
// each cause once per run.
#pragma once

#include <array>
#include <cstdint>

#include "thmc/enums.hpp"
#include "thmc/hydrate/equilibrium.hpp"
#include "thmc/hydrate/properties.hpp"

namespace thmc {

/// A cause for which the correlations are extrapolated, not fitted.
enum class Caveat : Code {
  /// w above 24 wt%, the most saline of the six series eqs. 18-20 were fitted on (3 to 24 wt%).
  salinity_above_data,
  /// w > 0 and T < T0(w): the hydrate-ice branch of a saline equilibrium line, which the paper
  /// assumes parallel to pure water's (no saline data on that branch).
  saline_ice_branch,
};

template <>
struct EnumTable<Caveat> {
  static constexpr const char* name = "Caveat";
  static constexpr const char* doc = "Why an accepted environment is outside the fitted range of the correlations (docs/physics.md 17).";
  static constexpr std::array<EnumName<Caveat>, 2> values{
      {{"salinity_above_data", Caveat::salinity_above_data}, {"saline_ice_branch", Caveat::saline_ice_branch}}};
};

namespace domain {
/// The most saline series of the equilibrium data behind eqs. 18-20 [wt%] (the paper's section 2.4.2).
inline constexpr double max_fitted_salinity = 24.0;

/// What a caveat means, for a warning (one sentence, no numbers of the particular input).
constexpr const char* explain(Caveat c) noexcept {
  switch (c) {
    case Caveat::salinity_above_data:
      return "salinity w above 24 wt%, the most saline series eqs. 18-20 were fitted on: the shift of the equilibrium line is extrapolated";
    case Caveat::saline_ice_branch:
      return "temperature T below the kink T0(w) of a saline pore water: the hydrate-ice branch of eq. 18 is the paper's assumption (no saline data on it)";
  }
  return "?";
}
}  // namespace domain

/// A set of caveats (a status; empty inside the fitted range).
class Caveats {
 public:
  constexpr Caveats() noexcept = default;
  constexpr bool empty() const noexcept { return bits_ == 0; }
  constexpr bool has(Caveat c) const noexcept { return (bits_ >> unsigned(c)) & 1u; }
  constexpr void add(Caveat c) noexcept { bits_ |= 1u << unsigned(c); }
  constexpr Caveats& operator|=(Caveats o) noexcept {
    bits_ |= o.bits_;
    return *this;
  }
  /// The caveats of this set that are not in `o`.
  constexpr Caveats without(Caveats o) const noexcept { return Caveats(bits_ & ~o.bits_); }
  constexpr bool operator==(Caveats o) const noexcept { return bits_ == o.bits_; }
  /// Bit k set for the caveat of code k: for hosts that combine sets across processes (MPI_BOR).
  constexpr std::uint32_t bits() const noexcept { return bits_; }
  static constexpr Caveats from_bits(std::uint32_t bits) noexcept {
    return Caveats(bits & ((1u << enum_count<Caveat>()) - 1u));
  }
  /// Calls f(Caveat) for each member, in the order of EnumTable<Caveat>.
  template <class F>
  void for_each(F&& f) const {
    for (const auto& e : EnumTable<Caveat>::values)
      if (has(e.value)) f(e.value);
  }

 private:
  constexpr explicit Caveats(std::uint32_t bits) noexcept : bits_(bits) {}
  std::uint32_t bits_ = 0;
};

namespace domain {
/// The caveats of an environment that passed the checks (T [K], w [wt%]; P does not enter).
template <class Real>
constexpr Caveats caveats(Real temperature, Real salinity) noexcept {
  Caveats c;
  if (salinity > Real(max_fitted_salinity)) c.add(Caveat::salinity_above_data);
  if (salinity > Real(0) && temperature < unchecked::kink_temperature(salinity)) c.add(Caveat::saline_ice_branch);
  return c;
}
template <class Real>
constexpr Caveats caveats(const Environment<Real>& env) noexcept {
  return caveats(env.temperature, env.salinity);
}
}  // namespace domain

/// Each cause once: `first_seen` returns the caveats not seen before and remembers them, so a host
/// that reports what it returns reports each cause once per run however many contacts share it.
class CaveatLog {
 public:
  Caveats first_seen(Caveats c) noexcept {
    const Caveats fresh = c.without(seen_);
    seen_ |= c;
    return fresh;
  }
  Caveats seen() const noexcept { return seen_; }

 private:
  Caveats seen_;
};

}  // namespace thmc
