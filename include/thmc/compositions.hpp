// thmc: the named compositions of the contact law, listed once. The Python module binds those
// whose parameters it exposes, the LAMMPS pair and the reference DEM name the one they run, and the
// tests walk the list; a composition added here reaches all of them.
//
//   thmc::for_each_composition([](auto c) { using Law = typename decltype(c)::template law<double>; ... });
//   thmc::with_composition("hertz_mindlin", [](auto c) { ... });   // by name; unknown names refused
#pragma once

#include <string>
#include <tuple>

#include "thmc/error.hpp"
#include "thmc/law.hpp"

namespace thmc {
namespace compositions {

struct ParticleOnly {
  static constexpr const char* name = "particle_only";
  static constexpr const char* doc = "linear grains with rolling and twisting resistance, no bond (Table 2 top)";
  template <class Real>
  using law = ContactModel<Real, feature::particle_only>;
};
struct Full {
  static constexpr const char* name = "full";
  static constexpr const char* doc = "the paper's law (Table 2): linear grains and the hydrate bond, rolling and twisting";
  template <class Real>
  using law = ContactModel<Real, feature::full>;
};
struct All {
  static constexpr const char* name = "all";
  static constexpr const char* doc = "full, with bond properties that follow a changing T, P, w (environment updates)";
  template <class Real>
  using law = ContactModel<Real, feature::all>;
};
struct AllEnergy {
  static constexpr const char* name = "all_energy";
  static constexpr const char* doc = "all, with the energy budget: each step also returns what it dissipated";
  template <class Real>
  using law = ContactModel<Real, feature::all | feature::energy_budget>;
};
struct HertzMindlin {
  static constexpr const char* name = "hertz_mindlin";
  static constexpr const char* doc = "Hertz-Mindlin grains and the hydrate bond, rolling and twisting";
  template <class Real>
  using law = ContactModel<Real, feature::full, HertzMindlinParticle>;
};
struct Damped {
  static constexpr const char* name = "damped";
  static constexpr const char* doc = "full, with viscous normal and tangential dashpots from a restitution coefficient";
  template <class Real>
  using law = ContactModel<Real, feature::full | feature::damping>;
};

/// Every named composition, in the order hosts list them.
using List = std::tuple<ParticleOnly, Full, All, AllEnergy, HertzMindlin, Damped>;

}  // namespace compositions

/// Calls f(tag) for every named composition (tag::name, tag::doc, tag::law<Real>).
template <class F>
void for_each_composition(F&& f) {
  std::apply([&](auto... c) { (f(c), ...); }, compositions::List{});
}

/// The names, "particle_only, full, ..." (for messages).
inline std::string composition_names() {
  std::string names;
  for_each_composition([&](auto c) { names += (names.empty() ? "" : ", ") + std::string(decltype(c)::name); });
  return names;
}

/// Calls f(tag) for the composition called `name`; refuses an unknown name, listing the valid ones.
template <class F>
void with_composition(const std::string& name, F&& f) {
  bool found = false;
  for_each_composition([&](auto c) {
    if (!found && name == decltype(c)::name) {
      found = true;
      f(c);
    }
  });
  if (!found)
    throw invalid_argument("composition", 0.0L,
                           "thmc: unknown composition '" + name + "' (one of " + composition_names() + ")");
}

}  // namespace thmc
