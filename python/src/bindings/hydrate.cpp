// thmc Python bindings: the hydrate layer (eqs. 15-24): phase equilibrium, stability distance L and
// zone, strength and modulus, Weibull size effect, hydrate properties from T, P, w.
#include "common.hpp"
#include "enums.hpp"
#include "thmc/hydrate.hpp"

namespace thmc_py {

namespace {

using SizeEffect = thmc::SizeEffect<double>;

SizeEffect parse_size_effect(py::handle obj) {
  if (obj.is_none()) return SizeEffect{};
  if (py::isinstance<SizeEffect>(obj)) {
    const SizeEffect effect = obj.cast<SizeEffect>();
    thmc::validate(effect);
    return effect;
  }
  return thmc::constant_size_effect(real_scalar(obj, "size_effect"));
}

/// The name of the library's default reading of L (thmc::default_normalisation), for the Python defaults.
const char* default_normalisation_name() {
  for (const auto& member : EnumInfo<thmc::Normalisation>::members())
    if (member.second == thmc::default_normalisation) return member.first;
  return "geometric";
}

const std::string kPaperAlpha = thmc::shortest_decimal(thmc::paper_alpha_s);  // "30"

const char* const kStateArgs = "T: temperature [K]; P: pore pressure [Pa]; w: salinity [wt% NaCl], 0 to 26.4.";

std::string doc(const std::string& head, const std::string& tail = "") {
  return head + (tail.empty() ? "" : "\n\n" + tail) +
         "\n\nArguments broadcast like numpy arrays (scalars in, scalar out). Invalid input raises "
         "thmc.InvalidArgument (a ValueError) naming the parameter and value.";
}

}  // namespace

void init_hydrate(py::module_& m) {
  using A = std::array<const char*, 1>;
  using A2 = std::array<const char*, 2>;
  using A3 = std::array<const char*, 3>;
  using A4 = std::array<const char*, 4>;

  m.attr("paper_alpha_s") = thmc::paper_alpha_s;  // the default alpha_s of every argument below

  // ---- phase equilibrium (eqs. 15, 18-20) ----
  m.def(
      "salinity_factor",
      [](ArrayLike w) {
        return map_environment<1>({w}, A{"w"}, 1, 0, [](const std::array<double, 1>& x) { return thmc::salinity_factor(x[0]); });
      },
      doc("Salinity factor f(w) = 1 + 0.00253 (w/w0) + 0.00059 (w/w0)^2 [-] (eqs. 19/20), w0 = 3 wt%.",
          "w: salinity [wt% NaCl], 0 to 26.4.")
          .c_str(),
      py::arg("w"));
  m.def(
      "kink_temperature",
      [](ArrayLike w) {
        return map_environment<1>({w}, A{"w"}, 1, 0, [](const std::array<double, 1>& x) { return thmc::kink_temperature(x[0]); });
      },
      doc("Kink temperature T0(w) = 273 K / f(w) [K] where the two branches of eq. 18 meet (docs/physics.md 6).",
          "w: salinity [wt% NaCl], 0 to 26.4.")
          .c_str(),
      py::arg("w"));
  m.def(
      "equilibrium_pressure",
      [](ArrayLike T, ArrayLike w, OptionArg curve) {
        if (parse_enum<EquilibriumCurve>(curve, "curve") == EquilibriumCurve::moridis)
          return map_environment<2>({T, w}, A2{"T", "w"}, 0, 1, [](const std::array<double, 2>& x) {
            return thmc::equilibrium_pressure<thmc::MoridisCurve>(x[0], x[1]);
          });
        return map_environment<2>({T, w}, A2{"T", "w"}, 0, 1,
                            [](const std::array<double, 2>& x) { return thmc::equilibrium_pressure(x[0], x[1]); });
      },
      doc("Hydrate equilibrium pressure P_eq(T, w) [Pa] (eqs. 15/18, branches as corrected in docs/physics.md 6).",
          "T: temperature [K]; w: salinity [wt% NaCl], 0 to 26.4. curve: 'paper' (default, the paper's bilinear "
          "curve) or 'moridis' (Moridis 2003, pure water only, T in [190, 305] K; docs/physics.md 10).")
          .c_str(),
      py::arg("T"), py::arg("w"), py::arg("curve") = "paper");
  m.def(
      "equilibrium_temperature",
      [](ArrayLike P, ArrayLike w, OptionArg curve) {
        if (parse_enum<EquilibriumCurve>(curve, "curve") == EquilibriumCurve::moridis)
          return map_environment<2>({P, w}, A2{"P", "w"}, 2, 1, [](const std::array<double, 2>& x) {
            return thmc::equilibrium_temperature<thmc::MoridisCurve>(x[0], x[1]);
          });
        return map_environment<2>({P, w}, A2{"P", "w"}, 2, 1,
                            [](const std::array<double, 2>& x) { return thmc::equilibrium_temperature(x[0], x[1]); });
      },
      doc("Hydrate equilibrium temperature T_eq(P, w) [K]: the inverse of equilibrium_pressure (eq. 18).",
          "P: pressure [Pa]; w: salinity [wt% NaCl]. curve: 'paper' or 'moridis' (see equilibrium_pressure).")
          .c_str(),
      py::arg("P"), py::arg("w"), py::arg("curve") = "paper");

  // ---- stability distance and zone (eqs. 21, 22) ----
  m.def(
      "zone_boundary_pressure",
      [](ArrayLike T, ArrayLike w) {
        return map_environment<2>({T, w}, A2{"T", "w"}, 0, 1,
                            [](const std::array<double, 2>& x) { return thmc::zone_boundary_pressure(x[0], x[1]); });
      },
      doc("Pressure on the Zone I / Zone II boundary (the bisector of the kink of eq. 18) at T [K] [Pa]; inside "
          "the stability field only where T < T0(w).",
          "T: temperature [K]; w: salinity [wt% NaCl].")
          .c_str(),
      py::arg("T"), py::arg("w"));
  m.def(
      "stability_zone",
      [](ArrayLike T, ArrayLike P, ArrayLike w) {
        thmc::Caveats found;
        const Broadcast<3> b = broadcast_reals<3>({T, P, w}, A3{"T", "P", "w"});
        py::array_t<thmc::Code> zone = output<thmc::Code>(b.shape());
        thmc::Code* z = zone.mutable_data();
        b.run([&](ssize i, const std::array<const char*, 3>& p) {
          z[i] = static_cast<thmc::Code>(thmc::stability_zone(load(p[0]), load(p[1]), load(p[2])));
          found |= thmc::domain::caveats(load(p[0]), load(p[2]));
        });
        warn_fitted_range(found);
        return finish_enum<thmc::Zone>(zone, b.scalar());
      },
      doc("Stability zone of (T, P, w) (eqs. 21/22): thmc.Zone.III where P <= P_eq, else I or II by the nearer "
          "boundary line. Arrays come back as uint8 codes comparable with thmc.Zone members.",
          kStateArgs)
          .c_str(),
      py::arg("T"), py::arg("P"), py::arg("w"));
  m.def(
      "stability",
      [](ArrayLike T, ArrayLike P, ArrayLike w, OptionArg normalisation) {
        const auto n = parse_enum<thmc::Normalisation>(normalisation, "normalisation");
        thmc::Caveats found;
        const Broadcast<3> b = broadcast_reals<3>({T, P, w}, A3{"T", "P", "w"});
        py::array_t<double> distance = output<double>(b.shape());
        py::array_t<thmc::Code> zone = output<thmc::Code>(b.shape());
        double* L = distance.mutable_data();
        thmc::Code* z = zone.mutable_data();
        b.run([&](ssize i, const std::array<const char*, 3>& p) {
          const thmc::Stability<double> s = thmc::stability(load(p[0]), load(p[1]), load(p[2]), n);
          L[i] = s.distance;
          z[i] = static_cast<thmc::Code>(s.zone);
          found |= thmc::domain::caveats(load(p[0]), load(p[2]));
        });
        warn_fitted_range(found);
        return make_result("Stability", finish(distance, b.scalar()), finish_enum<thmc::Zone>(zone, b.scalar()));
      },
      doc("Stability distance L [-] and zone (eqs. 21/22) as thmc.Stability(distance, zone).",
          std::string(kStateArgs) + " normalisation: 'geometric' (true distance, default), 'published' (eq. 22 as "
                                    "printed) or 'exact' (eq. 21 unrounded); docs/physics.md 6.")
          .c_str(),
      py::arg("T"), py::arg("P"), py::arg("w"), py::arg("normalisation") = default_normalisation_name());
  m.def(
      "stability_distance",
      [](ArrayLike T, ArrayLike P, ArrayLike w, OptionArg normalisation) {
        const auto n = parse_enum<thmc::Normalisation>(normalisation, "normalisation");
        return map_environment<3>({T, P, w}, A3{"T", "P", "w"}, 0, 2, [n](const std::array<double, 3>& x) {
          return thmc::stability_distance(x[0], x[1], x[2], n);
        });
      },
      doc("Stability distance L(T, P, w) [-] (eqs. 21/22): distance of the state point from the equilibrium "
          "curve in (T0/T, ln(P/P0)); 0 outside the stability field.",
          std::string(kStateArgs) + " P in Pa. normalisation: 'geometric' (true distance, default), 'published' "
                                    "(eq. 22 as printed) or 'exact' (eq. 21 unrounded); docs/physics.md 6.")
          .c_str(),
      py::arg("T"), py::arg("P"), py::arg("w"), py::arg("normalisation") = default_normalisation_name());

  // ---- strength and modulus (eqs. 16, 17, 23) ----
  m.def(
      "peak_deviator_stress",
      [](ArrayLike L) {
        return map_reals<1>({L}, A{"L"},
                            [](const std::array<double, 1>& x) { return thmc::peak_deviator_stress(x[0]); });
      },
      doc("Peak deviator stress of pure hydrate q_max = 69.38 MPa * L [Pa] (eq. 16).", "L: stability distance [-].")
          .c_str(),
      py::arg("L"));
  m.def(
      "secant_modulus",
      [](ArrayLike L) {
        return map_reals<1>({L}, A{"L"}, [](const std::array<double, 1>& x) { return thmc::secant_modulus(x[0]); });
      },
      doc("Secant modulus E50 = 888.78 MPa * L + 150.49 MPa [Pa] (eq. 17); the bond modulus E_b.",
          "L: stability distance [-].")
          .c_str(),
      py::arg("L"));
  m.def(
      "compressive_strength",
      [](ArrayLike T, ArrayLike P, ArrayLike w, ArrayLike alpha_s, OptionArg normalisation) {
        const auto n = parse_enum<thmc::Normalisation>(normalisation, "normalisation");
        return map_environment<4>({T, P, w, alpha_s}, A4{"T", "P", "w", "alpha_s"}, 0, 2, [n](const std::array<double, 4>& x) {
          return thmc::compressive_strength(x[0], x[1], x[2], x[3], n);
        });
      },
      doc("Bond compressive strength sigma_c = alpha_s * 69.38 MPa * L(T, P, w) [Pa] (eq. 23, first line).",
          std::string(kStateArgs) + " alpha_s: size-effect factor [-] (default: the paper's, " + kPaperAlpha + "). normalisation: see "
                                    "stability_distance.")
          .c_str(),
      py::arg("T"), py::arg("P"), py::arg("w"), py::arg("alpha_s") = thmc::paper_alpha_s, py::arg("normalisation") = default_normalisation_name());
  m.def(
      "tensile_strength",
      [](ArrayLike T, ArrayLike P, ArrayLike w, ArrayLike alpha_s, OptionArg normalisation) {
        const auto n = parse_enum<thmc::Normalisation>(normalisation, "normalisation");
        return map_environment<4>({T, P, w, alpha_s}, A4{"T", "P", "w", "alpha_s"}, 0, 2, [n](const std::array<double, 4>& x) {
          return thmc::tensile_strength(x[0], x[1], x[2], x[3], n);
        });
      },
      doc("Bond tensile strength sigma_t = P - s [Pa] (eq. 23, second line), s solving "
          "P - s = alpha_s * 69.38 MPa * L(T, s, w); closed form (Wright omega).",
          std::string(kStateArgs) + " alpha_s: size-effect factor [-] (default: the paper's, " + kPaperAlpha + ").")
          .c_str(),
      py::arg("T"), py::arg("P"), py::arg("w"), py::arg("alpha_s") = thmc::paper_alpha_s, py::arg("normalisation") = default_normalisation_name());
  m.def(
      "solve_tensile_strength",
      [](ArrayLike T, ArrayLike P, ArrayLike w, ArrayLike alpha_s, OptionArg normalisation, OptionArg solver) {
        const auto n = parse_enum<thmc::Normalisation>(normalisation, "normalisation");
        const auto how = parse_enum<thmc::TensileSolver>(solver, "solver");
        thmc::Caveats found;
        const Broadcast<4> b = broadcast_reals<4>({T, P, w, alpha_s}, A4{"T", "P", "w", "alpha_s"});
        auto strength = output<double>(b.shape());
        auto stress = output<double>(b.shape());
        auto zone = output<thmc::Code>(b.shape());
        auto iterations = output<std::int32_t>(b.shape());
        auto status = output<thmc::Code>(b.shape());
        double* st = strength.mutable_data();
        double* s = stress.mutable_data();
        thmc::Code* z = zone.mutable_data();
        std::int32_t* it = iterations.mutable_data();
        thmc::Code* ok = status.mutable_data();
        b.run([&](ssize i, const std::array<const char*, 4>& p) {
          const auto r = thmc::solve_tensile_strength(load(p[0]), load(p[1]), load(p[2]), load(p[3]), n, how);
          st[i] = r.tensile_strength;
          s[i] = r.failure_stress;
          z[i] = static_cast<thmc::Code>(r.zone);
          it[i] = r.iterations;
          ok[i] = static_cast<thmc::Code>(r.status);
          found |= thmc::domain::caveats(load(p[0]), load(p[2]));
        });
        warn_fitted_range(found);
        const bool sc = b.scalar();
        return make_result("TensileSolution", finish(strength, sc), finish(stress, sc),
                           finish_enum<thmc::Zone>(zone, sc), finish(iterations, sc),
                           finish_enum<thmc::math::RootStatus>(status, sc));
      },
      doc("Tensile strength by eq. 23 (second line) with the chosen solver, as thmc.TensileSolution("
          "tensile_strength [Pa], failure_stress s [Pa], zone, iterations, status).",
          std::string(kStateArgs) + " alpha_s [-]; solver: 'closed_form' (default), 'newton', 'bisection' or "
                                    "'brent'.")
          .c_str(),
      py::arg("T"), py::arg("P"), py::arg("w"), py::arg("alpha_s") = thmc::paper_alpha_s, py::arg("normalisation") = default_normalisation_name(),
      py::arg("solver") = "closed_form");
  m.def(
      "wright_omega",
      [](ArrayLike xi) {
        return map_reals<1>({xi}, A{"xi"}, [](const std::array<double, 1>& x) { return thmc::wright_omega(x[0]); });
      },
      doc("Wright omega function: the w > 0 with w + ln w = xi (= W0(exp(xi))) [-]; used by eq. 23's closed form.",
          "xi: any finite real [-].")
          .c_str(),
      py::arg("xi"));

  // ---- Weibull size effect (eq. 24) ----
  m.def("reference_cylinder_volume", [] { return thmc::reference_cylinder_volume<double>(); },
        "Volume of the laboratory reference cylinder, 50 mm diameter x 75 mm height [m^3] (eq. 24, docs/physics.md 8).");
  m.def(
      "weibull_strength_ratio",
      [](ArrayLike v_ref, ArrayLike v, ArrayLike m_w) {
        return map_reals<3>({v_ref, v, m_w}, A3{"reference_volume", "volume", "weibull_modulus"},
                            [](const std::array<double, 3>& x) { return thmc::weibull_strength_ratio(x[0], x[1], x[2]); });
      },
      doc("Weibull strength ratio sigma(v) / sigma(v_ref) = (v_ref / v)^(1/m) [-] (eq. 24).",
          "reference_volume, volume: [m^3] > 0; weibull_modulus m [-] > 0.")
          .c_str(),
      py::arg("reference_volume"), py::arg("volume"), py::arg("weibull_modulus"));
  m.def(
      "weibull_modulus_from_ratio",
      [](ArrayLike ratio, ArrayLike v_ref, ArrayLike v) {
        return map_reals<3>({ratio, v_ref, v}, A3{"ratio", "reference_volume", "volume"},
                            [](const std::array<double, 3>& x) {
                              return thmc::weibull_modulus_from_ratio(x[0], x[1], x[2]);
                            });
      },
      doc("Weibull modulus m = ln(v_ref / v) / ln(ratio) [-]: eq. 24 inverted for the modulus.",
          "ratio [-] > 0; reference_volume, volume [m^3] > 0.")
          .c_str(),
      py::arg("ratio"), py::arg("reference_volume"), py::arg("volume"));

  py::class_<SizeEffect>(m, "SizeEffect",
                         ("Size-effect factor alpha_s of eq. 23: constant (the paper's " + kPaperAlpha +
                          ") or Weibull scaling per bond, alpha_s = (v_ref / v_bond)^(1/m) (eq. 24). Build with "
                          "constant_size_effect() or weibull_size_effect().")
                             .c_str())
      .def(py::init([](OptionArg kind, double alpha, double weibull_modulus, double reference_volume) {
             SizeEffect e;
             e.kind = parse_enum<thmc::SizeEffectKind>(kind, "size_effect.kind");
             e.alpha = alpha;
             e.weibull_modulus = weibull_modulus;
             e.reference_volume = reference_volume;
             thmc::validate(e);
             return e;
           }),
           py::arg("kind") = "constant", py::arg("alpha") = SizeEffect{}.alpha,
           py::arg("weibull_modulus") = SizeEffect{}.weibull_modulus,
           py::arg("reference_volume") = SizeEffect{}.reference_volume)
      .def_property(
          "kind", [](const SizeEffect& e) { return enum_member(e.kind); },
          [](SizeEffect& e, OptionArg kind) { e.kind = parse_enum<thmc::SizeEffectKind>(kind, "size_effect.kind"); },
          "thmc.SizeEffectKind: constant or weibull")
      .def_readwrite("alpha", &SizeEffect::alpha, ("constant alpha_s [-] (default: the paper's, " + kPaperAlpha + "), used when kind is constant").c_str())
      .def_readwrite("weibull_modulus", &SizeEffect::weibull_modulus, "Weibull modulus m [-], used when weibull")
      .def_readwrite("reference_volume", &SizeEffect::reference_volume,
                     "reference volume v_ref [m^3] (default: the 50 x 75 mm cylinder), used when weibull")
      .def("validate", [](const SizeEffect& e) { thmc::validate(e); },
           "Raises thmc.InvalidArgument if a field is invalid.")
      .def("__repr__",
           [](const SizeEffect& e) {
             return std::string("SizeEffect(kind='") +
                    (e.kind == thmc::SizeEffectKind::constant ? "constant" : "weibull") + "', alpha=" + number(e.alpha) +
                    ", weibull_modulus=" + number(e.weibull_modulus) +
                    ", reference_volume=" + number(e.reference_volume) + ")";
           })
      .def("__eq__",
           [](const SizeEffect& a, const SizeEffect& b) {
             return a.kind == b.kind && a.alpha == b.alpha && a.weibull_modulus == b.weibull_modulus &&
                    a.reference_volume == b.reference_volume;
           })
      .def(py::pickle(
          [](const SizeEffect& e) {
            return py::make_tuple(static_cast<int>(e.kind), e.alpha, e.weibull_modulus, e.reference_volume);
          },
          [](const py::tuple& t) {
            SizeEffect e;
            e.kind = static_cast<thmc::SizeEffectKind>(t[0].cast<int>());
            e.alpha = t[1].cast<double>();
            e.weibull_modulus = t[2].cast<double>();
            e.reference_volume = t[3].cast<double>();
            thmc::validate(e);
            return e;
          }));
  m.def("constant_size_effect", [](double alpha) { return thmc::constant_size_effect(alpha); },
        "The paper's constant size effect, alpha_s = alpha [-] (eq. 23).", py::arg("alpha") = thmc::paper_alpha_s);
  m.def(
      "weibull_size_effect",
      [](double weibull_modulus, double reference_volume) {
        return thmc::weibull_size_effect(weibull_modulus, reference_volume);
      },
      "Per-bond Weibull size effect alpha_s = (v_ref / v_bond)^(1/m) (eq. 24); m [-], v_ref [m^3].",
      py::arg("weibull_modulus"), py::arg("reference_volume") = thmc::reference_cylinder_volume<double>());
  m.def(
      "alpha_s",
      [](py::object size_effect, ArrayLike bond_volume) {
        const SizeEffect e = parse_size_effect(size_effect);
        return map_reals<1>({bond_volume}, A{"bond_volume"},
                            [&e](const std::array<double, 1>& x) { return thmc::alpha_s(e, x[0]); });
      },
      doc("Size-effect factor alpha_s [-] of a bond of volume bond_volume [m^3] (eq. 24; the volume is ignored "
          "for a constant size effect).",
          "size_effect: a thmc.SizeEffect, a number (constant alpha_s) or None (constant " + kPaperAlpha + ").")
          .c_str(),
      py::arg("size_effect"), py::arg("bond_volume") = 0.0);

  // ---- hydrate properties (eqs. 17, 21-24) ----
  m.def(
      "hydrate_properties",
      [](ArrayLike T, ArrayLike P, ArrayLike w, OptionArg normalisation, py::object size_effect,
         OptionArg tensile_solver, ArrayLike bond_volume) {
        thmc::HydrateOptions<double> options;
        options.normalisation = parse_enum<thmc::Normalisation>(normalisation, "normalisation");
        options.size_effect = parse_size_effect(size_effect);
        options.tensile_solver = parse_enum<thmc::TensileSolver>(tensile_solver, "tensile_solver");
        thmc::Caveats found;
        const Broadcast<4> b = broadcast_reals<4>({T, P, w, bond_volume}, A4{"T", "P", "w", "bond_volume"});
        auto E = output<double>(b.shape());
        auto sc = output<double>(b.shape());
        auto st = output<double>(b.shape());
        auto L = output<double>(b.shape());
        auto zone = output<thmc::Code>(b.shape());
        double *e = E.mutable_data(), *c = sc.mutable_data(), *t = st.mutable_data(), *l = L.mutable_data();
        thmc::Code* z = zone.mutable_data();
        b.run([&](ssize i, const std::array<const char*, 4>& p) {
          const thmc::Environment<double> env{load(p[0]), load(p[1]), load(p[2])};
          const thmc::HydrateProperties<double> h = thmc::hydrate_properties(env, options, load(p[3]));
          e[i] = h.youngs_modulus;
          c[i] = h.compressive_strength;
          t[i] = h.tensile_strength;
          l[i] = h.stability_distance;
          z[i] = static_cast<thmc::Code>(h.zone);
          found |= thmc::domain::caveats(env);
        });
        warn_fitted_range(found);
        const bool s = b.scalar();
        return make_result("HydrateProperties", finish(E, s), finish(sc, s), finish(st, s), finish(L, s),
                           finish_enum<thmc::Zone>(zone, s));
      },
      doc("Hydrate bond properties from the environment (eqs. 17, 21-24) as thmc.HydrateProperties("
          "youngs_modulus E_b [Pa], compressive_strength sigma_c [Pa], tensile_strength sigma_t [Pa], "
          "stability_distance L [-], zone). Outside the stability field both strengths are 0 and E_b = E50(0).",
          std::string(kStateArgs) +
              " normalisation: see stability_distance. size_effect: thmc.SizeEffect, a number (constant alpha_s) "
              "or None (constant " + kPaperAlpha + "). tensile_solver: see solve_tensile_strength. bond_volume [m^3]: needed (> 0) "
              "for a Weibull size effect only.")
          .c_str(),
      py::arg("T"), py::arg("P"), py::arg("w"), py::arg("normalisation") = default_normalisation_name(),
      py::arg("size_effect") = py::none(), py::arg("tensile_solver") = "closed_form", py::arg("bond_volume") = 0.0);
}

}  // namespace thmc_py
