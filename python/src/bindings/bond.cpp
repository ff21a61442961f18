// thmc Python bindings: the bond layer: geometry and hydrate volume (eqs. 10-13), creation rule,
// saturation and the lambda solver (eq. 14), stiffness (Table 2 bottom), failure envelope (eqs. 5-9),
// bond properties.
#include <vector>

#include "common.hpp"
#include "descriptors.hpp"
#include "enums.hpp"
#include "thmc/bond/envelope.hpp"
#include "thmc/bond/geometry.hpp"
#include "thmc/bond/properties.hpp"
#include "thmc/bond/saturation.hpp"
#include "thmc/bond/stiffness.hpp"

namespace thmc_py {

namespace {

using A1 = std::array<const char*, 1>;
using A2 = std::array<const char*, 2>;
using A3 = std::array<const char*, 3>;
using A4 = std::array<const char*, 4>;
using Arr1 = std::array<double, 1>;
using Arr2 = std::array<double, 2>;
using Arr3 = std::array<double, 3>;
using Arr4 = std::array<double, 4>;

const char* const kBroadcast =
    "Arguments broadcast like numpy arrays (scalars in, scalar out). Invalid input raises thmc.InvalidArgument "
    "(a ValueError) naming the parameter and value.";

std::string doc(const std::string& head, const std::string& args) {
  return head + "\n\n" + args + "\n\n" + kBroadcast;
}

const char* const kPair =
    "r1, r2: particle radii [m] > 0; gap: surface gap g = centre distance - r1 - r2 [m] (< 0 when the particles "
    "overlap, > -(r1 + r2)); lam: radius multiplier lambda in (0, 1], R_b = lambda min(r1, r2).";

/// Fields of a BondResistances-like object (named tuple, any object with the attributes, or a 3-tuple).
std::array<py::object, 3> resistance_fields(py::handle r) {
  if (py::hasattr(r, "tensile") && py::hasattr(r, "compressive") && py::hasattr(r, "bond_radius"))
    return {r.attr("tensile"), r.attr("compressive"), r.attr("bond_radius")};
  if (py::isinstance<py::tuple>(r) && py::len(r) == 3) {
    const py::tuple t = py::reinterpret_borrow<py::tuple>(r);
    return {t[0], t[1], t[2]};
  }
  throw py::type_error(
      "thmc: resistances must be a thmc.BondResistances (from bond_resistances()) or have the attributes "
      "tensile [N], compressive [N] and bond_radius [m]");
}

thmc::BondParameters<double> parse_bond_parameters(py::handle obj) {
  if (obj.is_none()) return thmc::BondParameters<double>{};
  if (!py::isinstance<thmc::BondParameters<double>>(obj))
    throw py::type_error("thmc: bond must be a thmc.BondParameters or None");
  return obj.cast<thmc::BondParameters<double>>();
}

/// Every (r1, r2, gap) broadcast and flattened into pairs.
std::vector<thmc::ParticlePair<double>> particle_pairs(ArrayLike r1, ArrayLike r2, ArrayLike gap) {
  const Broadcast<3> b = broadcast_reals<3>({r1, r2, gap}, A3{"r1", "r2", "gap"});
  std::vector<thmc::ParticlePair<double>> pairs(static_cast<std::size_t>(b.size()));
  b.run([&](ssize i, const std::array<const char*, 3>& p) {
    pairs[static_cast<std::size_t>(i)] = {load(p[0]), load(p[1]), load(p[2])};
  });
  return pairs;
}

}  // namespace

void init_bond(py::module_& m) {
  // ---- geometry (eqs. 10-13) ----
  m.def(
      "bond_radius",
      [](ArrayLike r1, ArrayLike r2, ArrayLike lam) {
        return map_reals<3>({r1, r2, lam}, A3{"r1", "r2", "lam"},
                            [](const Arr3& x) { return thmc::bond_radius(x[0], x[1], x[2]); });
      },
      doc("Bond radius R_b = lambda min(r1, r2) [m] (section 2.3).", "r1, r2 [m] > 0; lam in (0, 1].").c_str(),
      py::arg("r1"), py::arg("r2"), py::arg("lam"));
  m.def(
      "bond_width",
      [](ArrayLike r1, ArrayLike r2, ArrayLike lam) {
        return map_reals<3>({r1, r2, lam}, A3{"r1", "r2", "lam"},
                            [](const Arr3& x) { return thmc::bond_width(x[0], x[1], x[2]); });
      },
      doc("Bond width w_MH = 2 R_b [m].", "r1, r2 [m] > 0; lam in (0, 1].").c_str(), py::arg("r1"), py::arg("r2"),
      py::arg("lam"));
  m.def(
      "cap_height",
      [](ArrayLike r, ArrayLike bond_radius) {
        return map_reals<2>({r, bond_radius}, A2{"r", "bond_radius"},
                            [](const Arr2& x) { return thmc::cap_height(x[0], x[1]); });
      },
      doc("Cap height h = r - sqrt(r^2 - R_b^2) of a particle inside the bond cylinder [m] (eqs. 11a,b).",
          "r [m] > 0; bond_radius R_b [m] in [0, r].")
          .c_str(),
      py::arg("r"), py::arg("bond_radius"));
  m.def(
      "lens_cap_height",
      [](ArrayLike r_own, ArrayLike r_other, ArrayLike gap) {
        return map_reals<3>({r_own, r_other, gap}, A3{"r_own", "r_other", "gap"},
                            [](const Arr3& x) { return thmc::lens_cap_height(x[0], x[1], x[2]); });
      },
      doc("Cap height of particle r_own inside the overlap lens with r_other [m] (eqs. 13a,b with the corrected "
          "eq. 13c, d = r1 + r2 + g); 0 for gap >= 0.",
          "r_own, r_other [m] > 0; gap [m] > -(r_own + r_other).")
          .c_str(),
      py::arg("r_own"), py::arg("r_other"), py::arg("gap"));
  m.def(
      "equivalent_diameter",
      [](ArrayLike r1, ArrayLike r2) {
        return map_reals<2>({r1, r2}, A2{"r1", "r2"},
                            [](const Arr2& x) { return thmc::equivalent_diameter(x[0], x[1]); });
      },
      doc("Equivalent particle diameter D_b = 4 r1 r2 / (r1 + r2) [m] (2 r for equal spheres).", "r1, r2 [m] > 0.")
          .c_str(),
      py::arg("r1"), py::arg("r2"));
  m.def(
      "slenderness",
      [](ArrayLike gap, ArrayLike bond_width) {
        return map_reals<2>({gap, bond_width}, A2{"gap", "bond_width"},
                            [](const Arr2& x) { return thmc::slenderness(x[0], x[1]); });
      },
      doc("Bond slenderness m = g / w_MH [-] (docs/physics.md 3).", "gap [m]; bond_width [m] > 0.").c_str(),
      py::arg("gap"), py::arg("bond_width"));
  m.def(
      "diameter_ratio",
      [](ArrayLike equivalent_diameter, ArrayLike bond_width) {
        return map_reals<2>({equivalent_diameter, bond_width}, A2{"equivalent_diameter", "bond_width"},
                            [](const Arr2& x) { return thmc::diameter_ratio(x[0], x[1]); });
      },
      doc("Diameter ratio n = D_b / w_MH [-] (docs/physics.md 3).", "equivalent_diameter, bond_width [m] > 0.").c_str(),
      py::arg("equivalent_diameter"), py::arg("bond_width"));
  m.def(
      "bond_geometry",
      [](ArrayLike r1, ArrayLike r2, ArrayLike gap, ArrayLike lam) {
        const Broadcast<4> b = broadcast_reals<4>({r1, r2, gap, lam}, A4{"r1", "r2", "gap", "lam"});
        constexpr std::size_t F = 11;
        const Outputs<F> outputs(b.shape());
        const auto& out = outputs.arrays;
        const auto& o = outputs.data;
        b.run([&](ssize i, const std::array<const char*, 4>& p) {
          const thmc::BondGeometry<double> g = thmc::bond_geometry(load(p[0]), load(p[1]), load(p[2]), load(p[3]));
          const double v[F] = {g.bond_radius,       g.bond_width,        g.cap_height_1, g.cap_height_2,
                               g.lens_cap_height_1, g.lens_cap_height_2, g.centre_distance,
                               g.rim_height,        g.equivalent_diameter, g.slenderness, g.diameter_ratio};
          for (std::size_t k = 0; k < F; ++k) o[k][i] = v[k];
        });
        py::tuple fields(F);
        for (std::size_t k = 0; k < F; ++k) fields[k] = finish(out[k], b.scalar());
        return result_type("BondGeometry")(*fields);
      },
      doc("Derived geometry of a bond (eqs. 10-13) as thmc.BondGeometry.", kPair).c_str(), py::arg("r1"),
      py::arg("r2"), py::arg("gap"), py::arg("lam"));
  const auto volume = [](ArrayLike r1, ArrayLike r2, ArrayLike gap, ArrayLike lam) {
    return map_reals<4>({r1, r2, gap, lam}, A4{"r1", "r2", "gap", "lam"},
                        [](const Arr4& x) { return thmc::hydrate_volume(x[0], x[1], x[2], x[3]); });
  };
  const std::string volume_doc =
      doc("Hydrate volume of a bond [m^3]: eq. 10 (gap >= 0) and eq. 12 with the corrected eq. 13c (gap < 0); "
          "exactly 0 once the overlap lens is as wide as the bond.",
          kPair);
  m.def("bond_volume", volume, volume_doc.c_str(), py::arg("r1"), py::arg("r2"), py::arg("gap"), py::arg("lam"));
  m.def("hydrate_volume", volume, ("Same as bond_volume.\n\n" + volume_doc).c_str(), py::arg("r1"), py::arg("r2"),
        py::arg("gap"), py::arg("lam"));
  m.def(
      "forms_bond",
      [](ArrayLike r1, ArrayLike r2, ArrayLike gap, ArrayLike lam, ArrayLike m_cri) {
        const Broadcast<5> b = Broadcast<5>(
            {real_array(r1, "r1"), real_array(r2, "r2"), real_array(gap, "gap"), real_array(lam, "lam"),
             real_array(m_cri, "m_cri")},
            {"r1", "r2", "gap", "lam", "m_cri"});
        py::array_t<bool> out = output<bool>(b.shape());
        bool* o = out.mutable_data();
        b.run([&](ssize i, const std::array<const char*, 5>& p) {
          o[i] = thmc::forms_bond(load(p[0]), load(p[1]), load(p[2]), load(p[3]), load(p[4]));
        });
        return finish(out, b.scalar());
      },
      doc("Bond creation rule at hydrate formation: a bond forms where g <= m_cri w_MH (docs/physics.md 3; "
          "overlapping pairs always bond).",
          std::string(kPair) + " m_cri: critical slenderness [-] >= 0 (default 0.05).")
          .c_str(),
      py::arg("r1"), py::arg("r2"), py::arg("gap"), py::arg("lam"), py::arg("m_cri") = 0.05);

  // ---- saturation (eq. 14) ----
  m.def(
      "hydrate_saturation",
      [](ArrayLike r1, ArrayLike r2, ArrayLike gap, double void_volume, double lam, double m_cri) {
        const std::vector<thmc::ParticlePair<double>> pairs = particle_pairs(r1, r2, gap);
        const thmc::SaturationResult<double> s = thmc::hydrate_saturation(pairs, void_volume, lam, m_cri);
        return make_result("SaturationResult", s.saturation, s.hydrate_volume, s.bonded_pairs);
      },
      "Hydrate saturation S_MH = sum of bonded hydrate volumes / V_V (eq. 14) of the candidate pairs "
      "(r1, r2, gap) (arrays broadcast together, one pair per element) at radius multiplier lam; a pair counts "
      "where forms_bond holds. Returns thmc.SaturationResult(saturation [-], hydrate_volume [m^3], bonded_pairs)."
      "\n\nr1, r2 [m] > 0; gap [m]; void_volume V_V [m^3] > 0; lam in (0, 1]; m_cri [-] >= 0.",
      py::arg("r1"), py::arg("r2"), py::arg("gap"), py::arg("void_volume"), py::arg("lam"), py::arg("m_cri") = 0.05);
  m.def(
      "solve_radius_multiplier",
      [](ArrayLike r1, ArrayLike r2, ArrayLike gap, double void_volume, double target, double m_cri,
         double tolerance, int max_iterations) {
        const std::vector<thmc::ParticlePair<double>> pairs = particle_pairs(r1, r2, gap);
        const thmc::RadiusMultiplierResult<double> r =
            thmc::solve_radius_multiplier(pairs, void_volume, target, m_cri, tolerance, max_iterations);
        return make_result("RadiusMultiplierResult", r.lambda, r.achieved_saturation, r.bonded_pairs, r.iterations,
                           enum_member(r.status), r.lambda_below, r.saturation_below, r.lambda_above,
                           r.saturation_above);
      },
      "The radius multiplier lambda in (0, 1] whose S_MH (eq. 14) equals target_saturation within tolerance "
      "(absolute on S_MH), by a bracketed solve (S_MH jumps where pairs start to bond). Returns "
      "thmc.RadiusMultiplierResult; a target inside a jump is a status (inside_jump), a target above S_MH(1) "
      "raises thmc.InvalidArgument.\n\nr1, r2 [m] > 0; gap [m] (arrays, one pair per element); void_volume [m^3] > 0; "
      "target_saturation [-] > 0; m_cri [-] >= 0; tolerance [-] > 0; max_iterations >= 1.",
      py::arg("r1"), py::arg("r2"), py::arg("gap"), py::arg("void_volume"), py::arg("target_saturation"),
      py::arg("m_cri") = 0.05, py::arg("tolerance") = 1e-9, py::arg("max_iterations") = 200);

  // ---- stiffness (Table 2 bottom, docs/physics.md 4) ----
  m.def(
      "bond_stiffness",
      [](ArrayLike E_b, ArrayLike nu_b, ArrayLike r1, ArrayLike r2, ArrayLike gap, ArrayLike lam,
         ArrayLike m_floor) {
        const Broadcast<7> b(
            {real_array(E_b, "E_b"), real_array(nu_b, "nu_b"), real_array(r1, "r1"), real_array(r2, "r2"),
             real_array(gap, "gap"), real_array(lam, "lam"), real_array(m_floor, "m_floor")},
            {"E_b", "nu_b", "r1", "r2", "gap", "lam", "m_floor"});
        auto kn = output<double>(b.shape());
        auto ks = output<double>(b.shape());
        auto kr = output<double>(b.shape());
        auto kt = output<double>(b.shape());
        double *n = kn.mutable_data(), *s = ks.mutable_data(), *r = kr.mutable_data(), *t = kt.mutable_data();
        b.run([&](ssize i, const std::array<const char*, 7>& p) {
          const thmc::BondStiffness<double> k = thmc::bond_stiffness(
              load(p[0]), load(p[1]), load(p[2]), load(p[3]), load(p[4]), load(p[5]), load(p[6]));
          n[i] = k.normal;
          s[i] = k.shear;
          r[i] = k.rolling;
          t[i] = k.twisting;
        });
        const bool sc = b.scalar();
        return make_result("BondStiffness", finish(kn, sc), finish(ks, sc), finish(kr, sc), finish(kt, sc));
      },
      doc("Bond stiffnesses (Table 2 bottom with the corrected prefactors, docs/physics.md 4) as thmc.BondStiffness("
          "kn, ks [N/m], kr, kt [N m/rad]): parallel springs over the bond disk, K_nb = int E_b 2 pi rho / h, "
          "K_rb = int E_b pi rho^3 / h, K_sb = K_nb / (2 (1 + nu_b)), K_tb = K_rb / (1 + nu_b); exact integrals "
          "for equal and unequal radii, slenderness floored at m_floor.",
          std::string("E_b: bond Young's modulus [Pa] > 0; nu_b: bond Poisson ratio [-] in (-1, 0.5]; ") + kPair +
              " m_floor [-] > 0: the stiffness uses max(g / w_MH, m_floor) (default 0.05 = m_cri).")
          .c_str(),
      py::arg("E_b"), py::arg("nu_b"), py::arg("r1"), py::arg("r2"), py::arg("gap"), py::arg("lam"),
      py::arg("m_floor") = thmc::default_slenderness_floor<double>());
  m.def(
      "normal_stiffness_factor",
      [](ArrayLike n, ArrayLike m_) {
        return map_reals<2>({n, m_}, A2{"n", "m"},
                            [](const Arr2& x) { return thmc::normal_stiffness_factor(x[0], x[1]); });
      },
      doc("K_nb / (E_b w_MH) for equal spheres [-] (Table 2, corrected prefactor pi E_b D_b / 2; docs/physics.md 4).",
          "n = D_b / w_MH >= 1; m = g / w_MH > 0.")
          .c_str(),
      py::arg("n"), py::arg("m"));
  m.def(
      "rolling_stiffness_factor",
      [](ArrayLike n, ArrayLike m_) {
        return map_reals<2>({n, m_}, A2{"n", "m"},
                            [](const Arr2& x) { return thmc::rolling_stiffness_factor(x[0], x[1]); });
      },
      doc("K_rb / (E_b w_MH^3) for equal spheres [-] (Table 2, corrected prefactor pi E_b D_b^3 / 16; "
          "docs/physics.md 4).",
          "n = D_b / w_MH >= 1; m = g / w_MH > 0.")
          .c_str(),
      py::arg("n"), py::arg("m"));
  m.def(
      "bond_shear_stiffness",
      [](ArrayLike kn, ArrayLike nu_b) {
        return map_reals<2>({kn, nu_b}, A2{"normal_stiffness", "nu_b"},
                            [](const Arr2& x) { return thmc::bond_shear_stiffness(x[0], x[1]); });
      },
      doc("K_sb = K_nb / (2 (1 + nu_b)) [N/m] (Table 2).", "normal_stiffness K_nb [N/m] >= 0; nu_b in (-1, 0.5].")
          .c_str(),
      py::arg("normal_stiffness"), py::arg("nu_b"));
  m.def(
      "bond_twisting_stiffness",
      [](ArrayLike kr, ArrayLike nu_b) {
        return map_reals<2>({kr, nu_b}, A2{"rolling_stiffness", "nu_b"},
                            [](const Arr2& x) { return thmc::bond_twisting_stiffness(x[0], x[1]); });
      },
      doc("K_tb = K_rb / (1 + nu_b) [N m/rad] (Table 2).", "rolling_stiffness K_rb [N m/rad] >= 0; nu_b in (-1, 0.5].")
          .c_str(),
      py::arg("rolling_stiffness"), py::arg("nu_b"));

  // ---- failure envelope (eqs. 5-9) ----
  m.def(
      "bond_resistances",
      [](ArrayLike sigma_t, ArrayLike sigma_c, ArrayLike rb) {
        const Broadcast<3> b =
            broadcast_reals<3>({sigma_t, sigma_c, rb}, A3{"tensile_strength", "compressive_strength", "bond_radius"});
        auto t = output<double>(b.shape());
        auto c = output<double>(b.shape());
        auto r = output<double>(b.shape());
        double *pt = t.mutable_data(), *pc = c.mutable_data(), *pr = r.mutable_data();
        b.run([&](ssize i, const std::array<const char*, 3>& p) {
          const thmc::BondResistances<double> res = thmc::bond_resistances(load(p[0]), load(p[1]), load(p[2]));
          pt[i] = res.tensile;
          pc[i] = res.compressive;
          pr[i] = res.bond_radius;
        });
        const bool sc = b.scalar();
        return make_result("BondResistances", finish(t, sc), finish(c, sc), finish(r, sc));
      },
      doc("Normal resistances R_nt = sigma_t A_b, R_nc = sigma_c A_b, A_b = pi R_b^2 (eqs. 6a,b), as "
          "thmc.BondResistances(tensile [N], compressive [N], bond_radius [m]).",
          "tensile_strength, compressive_strength [Pa] >= 0; bond_radius [m] >= 0.")
          .c_str(),
      py::arg("tensile_strength"), py::arg("compressive_strength"), py::arg("bond_radius"));

  const char* const kResistances =
      "resistances: a thmc.BondResistances (from bond_resistances(); fields may be arrays) or any object with "
      "attributes tensile [N], compressive [N], bond_radius [m].";
  const auto resistance_function = [](auto f) {
    return [f](ArrayLike normal_force, py::object resistances) {
      const std::array<py::object, 3> r = resistance_fields(resistances);
      return map_reals<4>({normal_force, r[0], r[1], r[2]},
                          A4{"normal_bond_force", "resistances.tensile", "resistances.compressive",
                             "resistances.bond_radius"},
                          [f](const Arr4& x) { return f(x[0], thmc::BondResistances<double>{x[1], x[2], x[3]}); });
    };
  };
  m.def("envelope_discriminant",
        resistance_function([](double F, const thmc::BondResistances<double>& r) {
          return thmc::envelope_discriminant(F, r);
        }),
        doc("Envelope size S = (R_nt + R_nc)^2 - (2 F_n - R_nc + R_nt)^2 [N^2] (eqs. 7-9); negative beyond the tips.",
            std::string("normal_force: normal bond force F_n [N], compression > 0. ") + kResistances)
            .c_str(),
        py::arg("normal_force"), py::arg("resistances"));
  m.def("shear_resistance",
        resistance_function(
            [](double F, const thmc::BondResistances<double>& r) { return thmc::shear_resistance(F, r); }),
        doc("Shear resistance R_s = 0.145 sqrt(S) [N] (eq. 7); 0 at and beyond the tips.",
            std::string("normal_force F_n [N], compression > 0. ") + kResistances)
            .c_str(),
        py::arg("normal_force"), py::arg("resistances"));
  m.def("rolling_resistance",
        resistance_function(
            [](double F, const thmc::BondResistances<double>& r) { return thmc::rolling_resistance(F, r); }),
        doc("Rolling resistance R_r = 0.175 R_b sqrt(S) [N m] (eq. 8).",
            std::string("normal_force F_n [N], compression > 0. ") + kResistances)
            .c_str(),
        py::arg("normal_force"), py::arg("resistances"));
  m.def("twisting_resistance",
        resistance_function(
            [](double F, const thmc::BondResistances<double>& r) { return thmc::twisting_resistance(F, r); }),
        doc("Twisting resistance R_t = 0.189 R_b sqrt(S) [N m] (eq. 9).",
            std::string("normal_force F_n [N], compression > 0. ") + kResistances)
            .c_str(),
        py::arg("normal_force"), py::arg("resistances"));

  const char* const kLoads =
      "normal_force: F_n,b [N], compression > 0; shear_force |F_s,b| [N] >= 0; rolling_moment |M_r,b| [N m] >= 0; "
      "twisting_moment |M_t,b| [N m] >= 0.";
  m.def(
      "is_broken",
      [](ArrayLike fn, ArrayLike fs, ArrayLike mr, ArrayLike mt, py::object resistances) {
        const std::array<py::object, 3> r = resistance_fields(resistances);
        const Broadcast<7> b({real_array(fn, "normal_force"), real_array(fs, "shear_force"),
                              real_array(mr, "rolling_moment"), real_array(mt, "twisting_moment"),
                              real_array(r[0], "resistances.tensile"), real_array(r[1], "resistances.compressive"),
                              real_array(r[2], "resistances.bond_radius")},
                             {"normal_force", "shear_force", "rolling_moment", "twisting_moment",
                              "resistances.tensile", "resistances.compressive", "resistances.bond_radius"});
        py::array_t<bool> out = output<bool>(b.shape());
        bool* o = out.mutable_data();
        b.run([&](ssize i, const std::array<const char*, 7>& p) {
          o[i] = thmc::is_broken(load(p[0]), load(p[1]), load(p[2]), load(p[3]),
                                 thmc::BondResistances<double>{load(p[4]), load(p[5]), load(p[6])});
        });
        return finish(out, b.scalar());
      },
      doc("Failure criterion (eq. 5): (F_s/R_s)^2 + (M_r/R_r)^2 + (M_t/R_t)^2 >= 1, or S <= 0 (beyond a tip).",
          std::string(kLoads) + " " + kResistances)
          .c_str(),
      py::arg("normal_force"), py::arg("shear_force"), py::arg("rolling_moment"), py::arg("twisting_moment"),
      py::arg("resistances"));
  m.def(
      "envelope_check",
      [](ArrayLike fn, ArrayLike fs, ArrayLike mr, ArrayLike mt, py::object resistances) {
        const std::array<py::object, 3> r = resistance_fields(resistances);
        const Broadcast<7> b({real_array(fn, "normal_force"), real_array(fs, "shear_force"),
                              real_array(mr, "rolling_moment"), real_array(mt, "twisting_moment"),
                              real_array(r[0], "resistances.tensile"), real_array(r[1], "resistances.compressive"),
                              real_array(r[2], "resistances.bond_radius")},
                             {"normal_force", "shear_force", "rolling_moment", "twisting_moment",
                              "resistances.tensile", "resistances.compressive", "resistances.bond_radius"});
        auto util = output<double>(b.shape());
        auto broken = output<bool>(b.shape());
        auto side = output<thmc::Code>(b.shape());
        auto term = output<thmc::Code>(b.shape());
        double* u = util.mutable_data();
        bool* br = broken.mutable_data();
        thmc::Code *sd = side.mutable_data(), *tm = term.mutable_data();
        b.run([&](ssize i, const std::array<const char*, 7>& p) {
          const thmc::EnvelopeResult<double> e =
              thmc::envelope_check(load(p[0]), load(p[1]), load(p[2]), load(p[3]),
                                   thmc::BondResistances<double>{load(p[4]), load(p[5]), load(p[6])});
          u[i] = e.utilisation;
          br[i] = e.broken;
          sd[i] = static_cast<thmc::Code>(e.side);
          tm[i] = static_cast<thmc::Code>(e.dominant);
        });
        const bool sc = b.scalar();
        return make_result("EnvelopeResult", finish(util, sc), finish(broken, sc),
                           finish_enum<thmc::FailureSide>(side, sc), finish_enum<thmc::FailureTerm>(term, sc));
      },
      doc("Failure criterion (eq. 5) with the failure mode, as thmc.EnvelopeResult(utilisation [-], broken, side "
          "(thmc.FailureSide), dominant (thmc.FailureTerm)).",
          std::string(kLoads) + " " + kResistances)
          .c_str(),
      py::arg("normal_force"), py::arg("shear_force"), py::arg("rolling_moment"), py::arg("twisting_moment"),
      py::arg("resistances"));

  // ---- bond parameters and properties ----
  using BP = thmc::BondParameters<double>;
  py::class_<BP> bond_parameters(
      m, "BondParameters",
      (std::string("Parameters of the hydrate bond part (paper Table 3 defaults): formation (lambda, m_cri, m_floor) and the step (nu_b); ContactParameters.bond. Validated on construction and when "
                   "unpickled; messages name bond.<field>.\n\nFields:") +
       parameter_list_doc<BP>())
          .c_str());
  def_parameter_init(bond_parameters, std::make_index_sequence<kParameterCount<BP>>{});
  def_parameter_attributes(bond_parameters);
  def_parameter_methods(bond_parameters, "BondParameters", "Raises thmc.InvalidArgument for an invalid field.", true);
  bond_parameters.def("__eq__", [](const BP& a, const BP& b) { return parameters_equal(a, b); });

  // bond_properties: thmc.BondProperties, the fields of the state's bond group (bond_property_fields).
  std::string properties_fields;
  for (const BondPropertyField& f : bond_property_fields())
    properties_fields += (properties_fields.empty() ? "" : ", ") + f.name + " " + f.meaning + " [" + f.unit + "]";
  m.def(
      "bond_properties",
      [](ArrayLike r1, ArrayLike r2, ArrayLike gap, py::object hydrate, py::object bond) {
        const BP params = parse_bond_parameters(bond);
        for (const char* f : {"youngs_modulus", "compressive_strength", "tensile_strength"})
          if (!py::hasattr(hydrate, f))
            throw py::type_error(std::string("thmc: hydrate must be a thmc.HydrateProperties (has no ") + f + ")");
        const Broadcast<6> b({real_array(r1, "r1"), real_array(r2, "r2"), real_array(gap, "gap"),
                              real_array(hydrate.attr("youngs_modulus"), "hydrate.youngs_modulus"),
                              real_array(hydrate.attr("compressive_strength"), "hydrate.compressive_strength"),
                              real_array(hydrate.attr("tensile_strength"), "hydrate.tensile_strength")},
                             {"r1", "r2", "gap", "hydrate.youngs_modulus", "hydrate.compressive_strength",
                              "hydrate.tensile_strength"});
        constexpr std::size_t F = kBondPropertyCount;
        const std::vector<BondPropertyField>& property_fields = bond_property_fields();
        const Outputs<F> outputs(b.shape());
        const auto& out = outputs.arrays;
        const auto& o = outputs.data;
        b.run([&](ssize i, const std::array<const char*, 6>& p) {
          thmc::HydrateProperties<double> h{};
          h.youngs_modulus = load(p[3]);
          h.compressive_strength = load(p[4]);
          h.tensile_strength = load(p[5]);
          const thmc::BondProperties<double> bp = thmc::bond_properties(load(p[0]), load(p[1]), load(p[2]), params, h);
          for (std::size_t k = 0; k < F; ++k)
            std::memcpy(&o[k][i], reinterpret_cast<const char*>(&bp) + property_fields[k].offset, sizeof(double));
        });
        py::tuple fields(F);
        for (std::size_t k = 0; k < F; ++k) fields[k] = finish(out[k], b.scalar());
        return result_type("BondProperties")(*fields);
      },
      doc("Per-bond constants at bond formation as thmc.BondProperties(" + properties_fields +
              ") (Table 2 bottom, eqs. 6a,b).",
          "r1, r2 [m] > 0; gap [m]; hydrate: a thmc.HydrateProperties (hydrate_properties(), fields may be arrays); "
          "bond: a thmc.BondParameters (None: the defaults).")
          .c_str(),
      py::arg("r1"), py::arg("r2"), py::arg("gap"), py::arg("hydrate"), py::arg("bond") = py::none());
}

}  // namespace thmc_py
