// thmc Python bindings: the library's enums as Python IntEnum classes (values = the C++ values).
#pragma once

#include <utility>
#include <vector>

#include "common.hpp"
#include "thmc/bond/envelope.hpp"
#include "thmc/bond/law.hpp"
#include "thmc/bond/saturation.hpp"
#include "thmc/hydrate/stability.hpp"
#include "thmc/hydrate/strength.hpp"
#include "thmc/hydrate/weibull.hpp"
#include "thmc/math/roots.hpp"

namespace thmc_py {

/// Which equilibrium curve: the paper's (eqs. 15, 18) or Moridis (2003), pure water only.
enum class EquilibriumCurve { paper, moridis };

}  // namespace thmc_py

template <>
struct thmc::EnumTable<thmc_py::EquilibriumCurve> {
  static constexpr const char* name = "EquilibriumCurve";
  static constexpr const char* doc =
      "Equilibrium curve: 'paper' (the paper's bilinear fit, eqs. 15/18) or 'moridis' (Moridis 2003, pure water, "
      "190-305 K; docs/physics.md section 10).";
  static constexpr std::array<EnumName<thmc_py::EquilibriumCurve>, 2> values{
      {{"paper", thmc_py::EquilibriumCurve::paper}, {"moridis", thmc_py::EquilibriumCurve::moridis}}};
};

namespace thmc_py {

// The library's enums: name, doc and values from their thmc::EnumTable (one definition).
template <class E>
struct EnumInfo {
  static constexpr const char* name = thmc::EnumTable<E>::name;
  static constexpr const char* doc = thmc::EnumTable<E>::doc;
  static inline PyObject* type = nullptr;
  static std::vector<std::pair<const char*, E>> members() {
    std::vector<std::pair<const char*, E>> m;
    for (const auto& e : thmc::EnumTable<E>::values) m.emplace_back(e.name, e.value);
    return m;
  }
};

}  // namespace thmc_py
