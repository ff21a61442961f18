// thmc Python bindings, internal submodules (not public API):
//   _core._scalar   the C++ functions bound one value at a time, without the broadcasting layer, so the
//                   tests can compare the array results with direct C++ calls;
//   _core._bench    plain C++ loops for the speed comparison (python/bench_stability.py);
//   _core._testing  C++ member access to contact states (dtype round-trip tests).
#include "bench_loop.hpp"
#include "common.hpp"
#include "enums.hpp"
#include "thmc/bond/envelope.hpp"
#include "thmc/bond/geometry.hpp"
#include "thmc/bond/stiffness.hpp"
#include "thmc/hydrate.hpp"

namespace thmc_py {

namespace {

thmc::Normalisation normalisation(int code) { return static_cast<thmc::Normalisation>(code); }

}  // namespace

void init_internal(py::module_& m) {
  py::module_ s = m.def_submodule("_scalar", "The C++ functions bound for one value at a time (tests only).");
  s.def("equilibrium_pressure", [](double T, double w) { return thmc::equilibrium_pressure(T, w); });
  s.def("equilibrium_pressure_moridis",
        [](double T, double w) { return thmc::equilibrium_pressure<thmc::MoridisCurve>(T, w); });
  s.def("equilibrium_temperature", [](double P, double w) { return thmc::equilibrium_temperature(P, w); });
  s.def("stability_distance", [](double T, double P, double w, int n) {
    return thmc::stability_distance(T, P, w, normalisation(n));
  });
  s.def("stability_zone", [](double T, double P, double w) { return static_cast<int>(thmc::stability_zone(T, P, w)); });
  s.def("compressive_strength", [](double T, double P, double w, double a, int n) {
    return thmc::compressive_strength(T, P, w, a, normalisation(n));
  });
  s.def("tensile_strength", [](double T, double P, double w, double a, int n) {
    return thmc::tensile_strength(T, P, w, a, normalisation(n));
  });
  s.def("secant_modulus", [](double L) { return thmc::secant_modulus(L); });
  s.def("hydrate_properties", [](double T, double P, double w) {
    const thmc::HydrateProperties<double> h = thmc::hydrate_properties(thmc::Environment<double>{T, P, w});
    return py::make_tuple(h.youngs_modulus, h.compressive_strength, h.tensile_strength, h.stability_distance,
                          static_cast<int>(h.zone));
  });
  s.def("hydrate_volume", [](double r1, double r2, double g, double lam) { return thmc::hydrate_volume(r1, r2, g, lam); });
  s.def("bond_stiffness", [](double E, double nu, double r1, double r2, double g, double lam, double m_floor) {
    const thmc::BondStiffness<double> k = thmc::bond_stiffness(E, nu, r1, r2, g, lam, m_floor);
    return py::make_tuple(k.normal, k.shear, k.rolling, k.twisting);
  });
  s.def("envelope_check", [](double fn, double fs, double mr, double mt, double rt, double rc, double rb) {
    const thmc::EnvelopeResult<double> e = thmc::envelope_check(fn, fs, mr, mt, thmc::BondResistances<double>{rt, rc, rb});
    return py::make_tuple(e.utilisation, e.broken, static_cast<int>(e.side), static_cast<int>(e.dominant));
  });

  py::module_ b = m.def_submodule("_bench", "Plain C++ loops for speed comparisons (bench_stability.py).");
  b.def(
      "stability_distance_loop",
      [](py::array_t<double, py::array::c_style | py::array::forcecast> T,
         py::array_t<double, py::array::c_style | py::array::forcecast> P,
         py::array_t<double, py::array::c_style | py::array::forcecast> w, int n, int repeats, bool checked) {
        const ssize size = T.size();
        if (P.size() != size || w.size() != size) throw py::value_error("T, P, w must have the same size");
        LoopTiming t{};
        {
          py::gil_scoped_release nogil;
          t = stability_distance_loop(T.data(), P.data(), w.data(), size, n, repeats, checked);
        }
        return py::make_tuple(t.best_seconds, t.checksum);
      },
      "Best time [s] of `repeats` C++ loops out[i] = stability_distance(T[i], P[i], w[i]) (checked or unchecked) "
      "into a freshly allocated vector, and a checksum.",
      py::arg("T"), py::arg("P"), py::arg("w"), py::arg("normalisation") = 0, py::arg("repeats") = 5,
      py::arg("checked") = true);

  py::module_ t = m.def_submodule("_testing", "C++ member access to contact states (tests only).");
  init_law_testing(t);
}

}  // namespace thmc_py
