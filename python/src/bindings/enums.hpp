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

#define THMC_PY_ENUM(Type, Name, Doc, ...)                                                    \
  template <>                                                                              \
  struct EnumInfo<Type> {                                                                  \
    static constexpr const char* name = Name;                                              \
    static constexpr const char* doc = Doc;                                                \
    static inline PyObject* type = nullptr;                                                \
    static std::vector<std::pair<const char*, Type>> members() { return {__VA_ARGS__}; }   \
  };

THMC_PY_ENUM(thmc::Zone, "Zone",
             "Stability zone of a state point (eqs. 21/22): I nearer the hydrate-liquid-water line, II nearer the "
             "hydrate-ice line, III outside the stability field (P <= P_eq, L = 0).",
             {"I", thmc::Zone::I}, {"II", thmc::Zone::II}, {"III", thmc::Zone::III})
THMC_PY_ENUM(thmc::Normalisation, "Normalisation",
             "Reading of eqs. 21/22 for the stability distance L: 'published' (eq. 22 as printed, the paper's "
             "own), 'exact' (eq. 21 unrounded) or 'geometric' (true Euclidean distance). docs/physics.md section 6.",
             {"published", thmc::Normalisation::published}, {"exact", thmc::Normalisation::exact},
             {"geometric", thmc::Normalisation::geometric})
THMC_PY_ENUM(thmc::TensileSolver, "TensileSolver",
             "How eq. 23 is solved for the tensile strength (all give the same s).",
             {"closed_form", thmc::TensileSolver::closed_form}, {"newton", thmc::TensileSolver::newton},
             {"bisection", thmc::TensileSolver::bisection}, {"brent", thmc::TensileSolver::brent})
THMC_PY_ENUM(thmc::SizeEffectKind, "SizeEffectKind",
             "Size-effect factor alpha_s of eq. 23: a constant (paper: 30) or Weibull scaling per bond (eq. 24).",
             {"constant", thmc::SizeEffectKind::constant}, {"weibull", thmc::SizeEffectKind::weibull})
THMC_PY_ENUM(thmc::FailureSide, "FailureSide",
             "Side of the bond envelope (eq. 5): compression when 2 F_n > R_nc - R_nt, tension otherwise.",
             {"tension", thmc::FailureSide::tension}, {"compression", thmc::FailureSide::compression})
THMC_PY_ENUM(thmc::FailureTerm, "FailureTerm",
             "Dominant term of eq. 5: normal (at or beyond a tip, or no shear/moment load), shear, rolling or "
             "twisting.",
             {"normal", thmc::FailureTerm::normal}, {"shear", thmc::FailureTerm::shear},
             {"rolling", thmc::FailureTerm::rolling}, {"twisting", thmc::FailureTerm::twisting})
THMC_PY_ENUM(thmc::BondStatus, "BondStatus", "Bond of a contact: none, intact or broken.",
             {"none", thmc::BondStatus::none}, {"intact", thmc::BondStatus::intact},
             {"broken", thmc::BondStatus::broken})
THMC_PY_ENUM(thmc::math::RootStatus, "RootStatus", "Outcome of a bracketed root solve.",
             {"converged", thmc::math::RootStatus::converged},
             {"max_iterations", thmc::math::RootStatus::max_iterations},
             {"not_bracketed", thmc::math::RootStatus::not_bracketed})
THMC_PY_ENUM(thmc::RadiusMultiplierStatus, "RadiusMultiplierStatus",
             "Outcome of solve_radius_multiplier (eq. 14 inverted for lambda).",
             {"converged", thmc::RadiusMultiplierStatus::converged},
             {"inside_jump", thmc::RadiusMultiplierStatus::inside_jump},
             {"resolution_limit", thmc::RadiusMultiplierStatus::resolution_limit},
             {"max_iterations", thmc::RadiusMultiplierStatus::max_iterations},
             {"unreachable", thmc::RadiusMultiplierStatus::unreachable})
THMC_PY_ENUM(EquilibriumCurve, "EquilibriumCurve",
             "Equilibrium curve: 'paper' (the paper's bilinear fit, eqs. 15/18) or 'moridis' (Moridis 2003, "
             "pure water, 190-305 K; docs/physics.md section 10).",
             {"paper", EquilibriumCurve::paper}, {"moridis", EquilibriumCurve::moridis})

#undef THMC_PY_ENUM

}  // namespace thmc_py
