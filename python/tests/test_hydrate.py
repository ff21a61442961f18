"""Hydrate layer (eqs. 15-24): docs/physics.md reference values, independent checks, and equality with
direct C++ calls (thmc._core._scalar binds the same functions one value at a time)."""
import math

import numpy as np
import pytest

import thmc
from thmc import _core
from _thmc_helpers import assert_quoted

MPa = 1e6
W = [0.0, 3.0, 6.0, 10.0]


# ---- docs/physics.md section 6 ---------------------------------------------------------------------

def test_equilibrium_pressure_at_278K_matches_physics_md():
    assert_quoted(thmc.equilibrium_pressure(278.0, W) / MPa, [4.185, 4.668, 5.426, 7.072], 3)


def test_kink_temperatures_match_physics_md():
    assert_quoted(thmc.kink_temperature(W), [273.00, 272.15, 270.99, 268.97], 2)


def test_salinity_factor_is_one_for_pure_water_and_meets_the_kink_at_P0():
    assert thmc.salinity_factor(0.0) == 1.0
    # The two branches of eq. 18 meet at P0 = 2.23 MPa at the kink temperature.
    T0 = thmc.kink_temperature(np.array(W))
    np.testing.assert_allclose(thmc.equilibrium_pressure(T0, W), 2.23e6, rtol=1e-12)


def test_salt_suppression_at_10MPa_matches_physics_md():
    T_pure = thmc.equilibrium_temperature(10e6, 0.0)
    dT = T_pure - thmc.equilibrium_temperature(10e6, [3.0, 6.0, 10.0])
    assert_quoted(dT, [0.93, 2.19, 4.40], 2)


def test_equilibrium_temperature_inverts_pressure():
    T = np.linspace(250.0, 295.0, 46)[:, None]
    w = np.array(W)
    P = thmc.equilibrium_pressure(T, w)
    np.testing.assert_allclose(thmc.equilibrium_temperature(P, w), np.broadcast_to(T, P.shape), rtol=1e-13)


# ---- docs/physics.md section 10: independent anchors -----------------------------------------------

EXPERIMENT = [(190.15, 0.089), (243.15, 0.983), (262.4, 1.840), (278.1, 4.249),
              (283.8, 7.579), (289.4, 14.414), (294.7, 28.866), (302.1, 74.291)]


def test_moridis_curve_gives_4_245MPa_at_278K():
    assert_quoted(thmc.equilibrium_pressure(278.0, 0.0, curve="moridis") / MPa, 4.245, 3)


def test_moridis_polynomial_equals_published_coefficients_above_275K():
    # ln(P/MPa) = sum a_i T^i, the published coefficients (docs/physics.md 10), evaluated in exact rational
    # arithmetic (fractions of the decimal strings) so the cancellation of the raw polynomial does not matter.
    from fractions import Fraction
    a = [Fraction(c) for c in ("-1.94138504464560e5", "3.31018213397926e3", "-2.25540264493806e1",
                               "7.67559117787059e-2", "-1.30465829788791e-4", "8.86065316687571e-8")]
    for T in (276.0, 280.0, 290.0, 300.0):
        ln_p = float(sum(c * Fraction(T) ** i for i, c in enumerate(a)))
        assert thmc.equilibrium_pressure(T, 0.0, curve="moridis") == pytest.approx(1e6 * math.exp(ln_p), rel=1e-12)


def test_experimental_points_paper_within_13_percent_moridis_within_6_percent():
    T = np.array([t for t, _ in EXPERIMENT])
    P = np.array([p for _, p in EXPERIMENT]) * MPa
    paper = thmc.equilibrium_pressure(T, 0.0)
    moridis = thmc.equilibrium_pressure(T, 0.0, curve="moridis")
    assert np.all(np.abs(paper / P - 1) <= 0.13)
    assert np.all(np.abs(moridis / P - 1) <= 0.06)


# ---- docs/physics.md section 7: the reference table at 278 K, 10 MPa, alpha_s = 30 ------------------

def test_strength_table_published_normalisation():
    P = "published"
    L = thmc.stability_distance(278.0, 10e6, W, P)
    assert_quoted(L, [0.23223, 0.20255, 0.16153, 0.08919], 5)
    assert_quoted(thmc.peak_deviator_stress(L) / MPa, [16.112, 14.053, 11.207, 6.188], 3)
    assert_quoted(thmc.secant_modulus(L) / MPa, [356.9, 330.5, 294.1, 229.8], 1)
    assert_quoted(thmc.compressive_strength(278.0, 10e6, W, normalisation=P) / MPa, [483.4, 421.6, 336.2, 185.6], 1)
    sol = thmc.solve_tensile_strength(278.0, 10e6, W, normalisation=P)
    assert_quoted(sol.failure_stress / MPa, [4.2745, 4.7669, 5.5414, 7.2224], 4)
    assert_quoted(sol.tensile_strength / MPa, [5.725, 5.233, 4.459, 2.778], 3)
    assert_quoted(thmc.tensile_strength(278.0, 10e6, W, normalisation=P) / MPa, [5.725, 5.233, 4.459, 2.778], 3)


def test_strength_table_geometric_normalisation():
    L = thmc.stability_distance(278.0, 10e6, W, normalisation="geometric")
    assert_quoted(L, [0.024878, 0.021759, 0.017461, 0.009895], 6)
    assert_quoted(thmc.compressive_strength(278.0, 10e6, W, normalisation="geometric") / MPa,
                  [51.8, 45.3, 36.3, 20.6], 1)
    assert_quoted(thmc.tensile_strength(278.0, 10e6, W, normalisation="geometric") / MPa,
                  [5.416, 4.929, 4.179, 2.611], 3)


def test_geometric_is_the_default_reading_of_every_entry_point():
    geo = {"normalisation": "geometric"}
    assert np.array_equal(thmc.stability_distance(278.0, 10e6, W), thmc.stability_distance(278.0, 10e6, W, **geo))
    assert np.array_equal(thmc.stability(278.0, 10e6, W).distance, thmc.stability_distance(278.0, 10e6, W, **geo))
    for f in (thmc.compressive_strength, thmc.tensile_strength):
        assert np.array_equal(f(278.0, 10e6, W), f(278.0, 10e6, W, **geo))
    assert np.array_equal(thmc.solve_tensile_strength(278.0, 10e6, W).tensile_strength,
                          thmc.tensile_strength(278.0, 10e6, W, **geo))
    assert np.array_equal(thmc.hydrate_properties(278.0, 10e6, W).compressive_strength,
                          thmc.compressive_strength(278.0, 10e6, W, **geo))
    # and it is the geometric table of docs/physics.md 7, not the published one
    assert_quoted(thmc.stability_distance(278.0, 10e6, W), [0.024878, 0.021759, 0.017461, 0.009895], 6)


def test_hydrate_properties_reproduce_the_table():
    h = thmc.hydrate_properties(278.0, 10e6, W, normalisation="published")
    assert_quoted(h.youngs_modulus / MPa, [356.9, 330.5, 294.1, 229.8], 1)
    assert_quoted(h.compressive_strength / MPa, [483.4, 421.6, 336.2, 185.6], 1)
    assert_quoted(h.tensile_strength / MPa, [5.725, 5.233, 4.459, 2.778], 3)
    assert np.all(h.zone == thmc.Zone.I)


def test_outside_the_field_strengths_vanish_and_modulus_is_E50_of_zero():
    h = thmc.hydrate_properties(290.0, 5e6, 0.0)  # P_eq(290 K) is about 14 MPa
    assert h.zone is thmc.Zone.III
    assert h.stability_distance == 0.0 and h.compressive_strength == 0.0 and h.tensile_strength == 0.0
    assert h.youngs_modulus == pytest.approx(150.49e6, rel=1e-15)


# ---- independent checks ------------------------------------------------------------------------

def test_geometric_L_is_the_euclidean_distance_to_the_equilibrium_curve():
    # Brute force: distance to every segment of the sampled boundary y = 35 (f - x) (x <= f),
    # 7.5 (f - x) (x > f) in the plane x = T0/T, y = ln(P/P0) (docs/physics.md 6), the kink a vertex.
    rng = np.random.default_rng(1)
    for w in W:
        f = 1 + 0.00253 * (w / 3) + 0.00059 * (w / 3) ** 2
        xs = f + np.linspace(-0.4, 0.4, 4001)
        ys = np.where(xs <= f, 35 * (f - xs), 7.5 * (f - xs))
        ax, ay, dx, dy = xs[:-1], ys[:-1], np.diff(xs), np.diff(ys)
        for _ in range(5):
            T = rng.uniform(255.0, 290.0)
            P = thmc.equilibrium_pressure(T, w) * rng.uniform(1.2, 6.0)
            x, y = 273.0 / T, math.log(P / 2.23e6)
            u = np.clip(((x - ax) * dx + (y - ay) * dy) / (dx * dx + dy * dy), 0.0, 1.0)
            brute = np.min(np.hypot(ax + u * dx - x, ay + u * dy - y))
            assert thmc.stability_distance(T, P, w, "geometric") == pytest.approx(brute, rel=1e-10)


def test_zones_and_the_I_II_boundary():
    T, w = 260.0, 3.0  # below the kink: Zone II exists between P_eq and the bisector
    P_eq = thmc.equilibrium_pressure(T, w)
    P_b = thmc.zone_boundary_pressure(T, w)
    assert P_b > P_eq
    zones = thmc.stability_zone(T, [0.99 * P_eq, 1.01 * P_eq, 0.99 * P_b, 1.01 * P_b], w)
    assert list(zones) == [thmc.Zone.III, thmc.Zone.II, thmc.Zone.II, thmc.Zone.I]
    # Only the geometric reading is continuous across the bisector (docs/physics.md 6).
    L = thmc.stability_distance(T, P_b * np.array([1 - 1e-9, 1 + 1e-9]), w, "geometric")
    assert L[0] == pytest.approx(L[1], rel=1e-6)
    L = thmc.stability_distance(T, P_b * np.array([1 - 1e-9, 1 + 1e-9]), w, "published")
    assert L[1] / L[0] > 5


def test_tensile_strength_solves_eq_23_and_all_solvers_agree():
    T = np.array([255.0, 262.0, 270.0, 278.0, 285.0])[:, None]
    P = np.array([3e6, 10e6, 30e6])
    w, alpha = 3.0, 30.0
    closed = thmc.solve_tensile_strength(T, P, w, alpha)
    inside = closed.tensile_strength > 0
    s = closed.failure_stress
    # Residual of eq. 23 at s, with L evaluated independently at s: P - s = alpha 69.38 MPa L(T, s, w),
    # or (where L jumps) s is the jump point: P_eq or the I/II bisector.
    L_s = thmc.stability_distance(np.broadcast_to(T, s.shape), s * (1 + 1e-12), w)
    residual = (P - s) - alpha * 69.38e6 * L_s
    jump = np.isclose(s, thmc.equilibrium_pressure(np.broadcast_to(T, s.shape), w), rtol=1e-9) | np.isclose(
        s, thmc.zone_boundary_pressure(np.broadcast_to(T, s.shape), w), rtol=1e-9)
    assert np.all(np.abs(residual[inside & ~jump]) <= 1e-9 * P.max())  # the 1e-12 shift of s gives ~1e-4 Pa
    for solver in ("newton", "bisection", "brent"):
        other = thmc.solve_tensile_strength(T, P, w, alpha, solver=solver)
        np.testing.assert_allclose(other.tensile_strength, closed.tensile_strength, rtol=1e-12, atol=1e-6)
        assert np.all(other.status == thmc.RootStatus.converged)


def test_wright_omega_solves_its_equation():
    xi = np.array([-50.0, -3.0, -1.0, 0.0, 1.0, 2.5, 10.0, 1e3])
    w = thmc.wright_omega(xi)
    np.testing.assert_allclose(w + np.log(w), xi, rtol=1e-14, atol=1e-14)
    assert thmc.wright_omega(1.0) == pytest.approx(1.0, rel=1e-15)


# ---- docs/physics.md section 8: Weibull size effect ------------------------------------------------

def test_reference_cylinder_and_the_alpha_30_modulus():
    v_ref = thmc.reference_cylinder_volume()
    assert_quoted(v_ref * 1e9 / 1e5, 1.4726, 4)  # 1.4726e5 mm^3
    v_bond = thmc.bond_volume(1e-4, 1e-4, 0.0, 0.9)  # lambda = 0.9 between 0.1 mm spheres, g = 0
    assert_quoted(v_bond * 1e9 * 1e3, 1.25, 2)  # 1.25e-3 mm^3
    assert_quoted(thmc.weibull_modulus_from_ratio(30.0, v_ref, v_bond), 5.46, 2)
    assert thmc.weibull_strength_ratio(v_ref, v_bond, 5.46) == pytest.approx(30.0, rel=5e-3)  # m quoted to 0.005


def test_per_bond_weibull_alpha_scales_like_R_to_minus_3_over_m():
    effect = thmc.weibull_size_effect(5.46)
    R = np.array([0.05e-3, 0.1e-3, 0.2e-3])
    alpha = thmc.alpha_s(effect, thmc.bond_volume(R, R, 0.0, 0.9))
    assert alpha[1] == pytest.approx(30.0, rel=5e-3)
    assert alpha[0] == pytest.approx(43.0, rel=0.03)  # "~43 at R = 0.05 mm"
    assert alpha[2] == pytest.approx(20.5, rel=0.01)  # "~20.5 at 0.2 mm"
    h = thmc.hydrate_properties(278.0, 10e6, 0.0, size_effect=effect, bond_volume=thmc.bond_volume(R, R, 0.0, 0.9))
    np.testing.assert_allclose(h.compressive_strength, alpha * 69.38e6 * h.stability_distance, rtol=1e-14)
    assert thmc.alpha_s(None, 1.0) == 30.0 and thmc.alpha_s(12.5, 1.0) == 12.5


# ---- equality with direct C++ calls -------------------------------------------------------------

GRID_T = np.array([240.0, 255.0, 262.0, 270.0, 273.0, 278.0, 285.0, 295.0])
GRID_P = np.array([0.5e6, 2e6, 4e6, 10e6, 40e6])
GRID_W = np.array([0.0, 3.0, 10.0, 26.4])


def grid():
    return np.meshgrid(GRID_T, GRID_P, GRID_W, indexing="ij")


@pytest.mark.parametrize("norm", ["published", "exact", "geometric"])
def test_arrays_equal_scalar_cpp_calls(norm):
    T, P, w = grid()
    code = int(getattr(thmc.Normalisation, norm))
    L = thmc.stability_distance(T[..., None], P[..., None], w[..., None], norm)[..., 0]
    sc = thmc.compressive_strength(T, P, w, 30.0, norm)
    st = thmc.tensile_strength(T, P, w, 30.0, norm)
    zone = thmc.stability_zone(T, P, w)
    for idx in np.ndindex(T.shape):
        t, p, s = T[idx], P[idx], w[idx]
        assert L[idx] == _core._scalar.stability_distance(t, p, s, code)
        assert sc[idx] == _core._scalar.compressive_strength(t, p, s, 30.0, code)
        assert st[idx] == _core._scalar.tensile_strength(t, p, s, 30.0, code)
        assert zone[idx] == _core._scalar.stability_zone(t, p, s)


def test_equilibrium_and_properties_equal_scalar_cpp_calls():
    T, P, w = grid()
    Peq = thmc.equilibrium_pressure(T, w)
    h = thmc.hydrate_properties(T, P, w)
    Teq = thmc.equilibrium_temperature(P, w)
    for idx in np.ndindex(T.shape):
        assert Peq[idx] == _core._scalar.equilibrium_pressure(T[idx], w[idx])
        assert Teq[idx] == _core._scalar.equilibrium_temperature(P[idx], w[idx])
        ref = _core._scalar.hydrate_properties(T[idx], P[idx], w[idx])
        got = (h.youngs_modulus[idx], h.compressive_strength[idx], h.tensile_strength[idx],
               h.stability_distance[idx], int(h.zone[idx]))
        assert got == ref
    Tm = np.linspace(190.0, 305.0, 50)
    assert list(thmc.equilibrium_pressure(Tm, 0.0, curve="moridis")) == [
        _core._scalar.equilibrium_pressure_moridis(t, 0.0) for t in Tm]


def test_the_default_size_effect_is_the_papers_constant():
    """One value, thmc.paper_alpha_s = 30 (eq. 23), behind every default alpha_s."""
    assert thmc.paper_alpha_s == 30.0
    L = thmc.stability_distance(278.0, 10e6, 3.0)
    assert thmc.compressive_strength(278.0, 10e6, 3.0) == pytest.approx(30.0 * 69.38e6 * L, rel=1e-14)
    assert thmc.SizeEffect().alpha == thmc.constant_size_effect().alpha == thmc.paper_alpha_s
    h = thmc.hydrate_properties(278.0, 10e6, 3.0)
    assert h.compressive_strength == thmc.compressive_strength(278.0, 10e6, 3.0)
    assert thmc.HydrateProperties._fields == (
        "youngs_modulus", "compressive_strength", "tensile_strength", "stability_distance", "zone")
