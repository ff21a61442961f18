"""Bond layer: geometry and hydrate volume (eqs. 10-13), creation rule, S_MH and the lambda solver
(eq. 14), stiffness (Table 2 bottom), failure envelope (eqs. 5-9), bond properties. Checked against
docs/physics.md values, independent quadrature, and direct C++ calls (thmc._core._scalar)."""
import math

import numpy as np
import pytest

import thmc
from thmc import _core
from _thmc_helpers import assert_quoted, bisect, gauss_legendre, geometric_gauss_legendre


# ---- geometry and volume ------------------------------------------------------------------------

# docs/physics.md section 3, Monte Carlo check values with r1 = 1: (r2, R_b, g) -> V.
MONTE_CARLO = [(1, 0.9, 0.09, 1.47652), (1, 0.9, 0.0, 1.24750), (1, 0.9, -0.1, 1.00848),
               (1, 0.9, -0.5, 0.33513), (2, 0.9, -0.3, 0.30623), (3, 0.5, -0.05, 0.03435)]


def gap_height(u, r1, r2, g):
    """Axial length of the bond cylinder outside both spheres at rho^2 = u (negative: inside the lens)."""
    return g + (r1 - np.sqrt(r1 * r1 - u)) + (r2 - np.sqrt(r2 * r2 - u))


def quadrature_volume(r1, r2, g, lam):
    """V = pi int_{u0}^{R_b^2} max(0, h(u)) du (u = rho^2), Gauss-Legendre past the lens edge u0."""
    U = (lam * min(r1, r2)) ** 2
    u0 = 0.0 if g >= 0 else bisect(lambda u: gap_height(u, r1, r2, g), 0.0, U)
    return math.pi * gauss_legendre(lambda u: gap_height(u, r1, r2, g), u0, U, 60)


@pytest.mark.parametrize("r2, Rb, g, V", MONTE_CARLO)
def test_volume_matches_monte_carlo_values_and_quadrature(r2, Rb, g, V):
    got = thmc.bond_volume(1.0, r2, g, Rb)
    assert got == pytest.approx(V, rel=1e-3)
    assert got == pytest.approx(quadrature_volume(1.0, r2, g, Rb), rel=1e-11)


def test_volume_scales_with_the_cube_of_length_down_to_micrometres():
    for scale in (1e-6, 1e-4, 1e3):
        for r2, Rb, g, _ in MONTE_CARLO:
            assert thmc.bond_volume(scale, r2 * scale, g * scale, Rb) == pytest.approx(
                thmc.bond_volume(1.0, r2, g, Rb) * scale ** 3, rel=1e-13)


def test_volume_vanishes_once_the_lens_is_wider_than_the_bond():
    h = thmc.cap_height(1.0, 0.5)
    assert thmc.bond_volume(1.0, 1.0, -2 * h * 1.0001, 0.5) == 0.0
    assert thmc.bond_volume(1.0, 1.0, -2 * h * 0.999, 0.5) > 0.0


def test_geometry_fields():
    r1, r2, g, lam = 1e-4, 2.5e-4, -3e-6, 0.8
    b = thmc.bond_geometry(r1, r2, g, lam)
    Rb = lam * r1
    assert b.bond_radius == pytest.approx(Rb, rel=1e-15) and b.bond_width == pytest.approx(2 * Rb, rel=1e-15)
    assert b.cap_height_1 == pytest.approx(r1 - math.sqrt(r1 * r1 - Rb * Rb), rel=1e-9)
    assert b.cap_height_2 == pytest.approx(r2 - math.sqrt(r2 * r2 - Rb * Rb), rel=1e-9)
    assert b.lens_cap_height_1 + b.lens_cap_height_2 == pytest.approx(-g, rel=1e-14)  # h3 + h4 = -g
    assert b.centre_distance == pytest.approx(r1 + r2 + g, rel=1e-15)
    assert b.rim_height == pytest.approx(g + b.cap_height_1 + b.cap_height_2, rel=1e-14)
    assert b.equivalent_diameter == pytest.approx(4 * r1 * r2 / (r1 + r2), rel=1e-15)
    assert b.slenderness == pytest.approx(g / (2 * Rb), rel=1e-15)
    assert b.diameter_ratio == pytest.approx(b.equivalent_diameter / (2 * Rb), rel=1e-15)
    assert thmc.lens_cap_height(r1, r2, 1e-6) == 0.0


def test_creation_rule_threshold():
    r, lam, m_cri = 1e-4, 0.9, 0.05
    w = 2 * lam * r
    assert thmc.forms_bond(r, r, m_cri * w, lam, m_cri)
    assert not thmc.forms_bond(r, r, m_cri * w * (1 + 1e-12), lam, m_cri)
    assert thmc.forms_bond(r, r, -0.5 * r, lam)  # overlapping pairs always bond
    out = thmc.forms_bond(r, r, np.array([0.0, 1e-5, 2e-5]), lam)
    assert out.dtype == np.bool_ and list(out) == [True, False, False]


def test_volume_arrays_equal_scalar_cpp_calls():
    r1 = np.array([1e-4, 2e-4, 5e-5])[:, None, None]
    r2 = np.array([1e-4, 3e-4])[None, :, None]
    g = np.array([-2e-5, -1e-6, 0.0, 1e-6, 1e-5])
    V = thmc.bond_volume(r1, r2, g, 0.9)
    assert V.shape == (3, 2, 5)
    for i, j, k in np.ndindex(V.shape):
        assert V[i, j, k] == _core._scalar.hydrate_volume(r1[i, 0, 0], r2[0, j, 0], g[k], 0.9)


# ---- saturation and the lambda solver -----------------------------------------------------------

def packing(n_particles=100, Z=6, r=1e-4):
    pairs = n_particles * Z // 2
    return np.full(pairs, r), np.full(pairs, r), np.zeros(pairs), n_particles * 4.0 / 3.0 * math.pi * r ** 3


def test_saturation_check_value_0_149_per_bond():
    r1, r2, g, void = packing()
    s = thmc.hydrate_saturation(r1, r2, g, void, 0.9)
    assert s.bonded_pairs == 300
    assert_quoted(s.saturation / 6, 0.149, 3)  # S_MH = 0.149 Z_b (docs/physics.md 3), e = 1
    assert s.hydrate_volume == pytest.approx(300 * thmc.bond_volume(1e-4, 1e-4, 0.0, 0.9), rel=1e-13)


def test_radius_multiplier_recovers_lambda():
    r1, r2, g, void = packing()
    target = thmc.hydrate_saturation(r1, r2, g, void, 0.9).saturation
    res = thmc.solve_radius_multiplier(r1, r2, g, void, target, tolerance=1e-12)
    assert res.status is thmc.RadiusMultiplierStatus.converged
    assert res.lambda_ == pytest.approx(0.9, rel=1e-9)
    assert abs(res.achieved_saturation - target) <= 1e-12
    assert res.lambda_below <= res.lambda_ <= res.lambda_above


def test_radius_multiplier_reports_a_target_inside_a_jump():
    # A second pair starts to bond at lambda = 0.5 (g = m_cri w_MH): S_MH jumps there.
    r = 1e-4
    g = np.array([0.0, 0.05 * 2 * 0.5 * r])
    void = 1e-11
    below = thmc.hydrate_saturation(r, r, g, void, 0.5 * (1 - 1e-9)).saturation
    above = thmc.hydrate_saturation(r, r, g, void, 0.5).saturation
    assert above > 1.5 * below
    res = thmc.solve_radius_multiplier(r, r, g, void, 0.5 * (below + above), tolerance=1e-15)
    assert res.status is thmc.RadiusMultiplierStatus.inside_jump
    assert res.lambda_below == pytest.approx(0.5, rel=1e-9) and res.lambda_above == pytest.approx(0.5, rel=1e-9)


# ---- stiffness ----------------------------------------------------------------------------------

# docs/physics.md section 4, per unit E_b, n = 1/0.9: m -> K_nb / (E w), K_rb / (E w^3).
STIFFNESS = [(0.2, 1.938, 0.0937), (0.1, 2.789, 0.1203), (0.05, 3.767, 0.1428),
             (0.01, 6.331, 0.1748), (0.001, 10.27, 0.1887), (1e-6, 22.31, 0.1914)]


@pytest.mark.parametrize("m, kn, kr", STIFFNESS)
def test_equal_sphere_stiffness_matches_physics_md(m, kn, kr):
    r, lam = 1e-4, 0.9
    w = 2 * lam * r
    E = 3.5e8
    k = thmc.bond_stiffness(E, 0.3, r, r, m * w, lam, m_floor=1e-9)
    digits_n = 3 if kn < 10 else 2
    assert_quoted(k.kn / (E * w), kn, digits_n)
    # One unit of the last quoted digit: docs/physics.md's 0.1748 at m = 0.01 is 0.174746 (30-digit mpmath
    # quadrature of the defining integral), a rounding slip; the other entries round exactly.
    assert abs(k.kr / (E * w ** 3) - kr) <= 1e-4
    assert thmc.normal_stiffness_factor(1 / 0.9, m) == pytest.approx(k.kn / (E * w), rel=1e-13)
    assert thmc.rolling_stiffness_factor(1 / 0.9, m) == pytest.approx(k.kr / (E * w ** 3), rel=1e-13)


def test_shear_and_twisting_follow_the_poisson_ratio():
    k = thmc.bond_stiffness(3e8, [0.0, 0.25, 0.5], 1e-4, 2e-4, 1e-6, 0.9)
    nu = np.array([0.0, 0.25, 0.5])
    np.testing.assert_allclose(k.ks, k.kn / (2 * (1 + nu)), rtol=1e-15)
    np.testing.assert_allclose(k.kt, k.kr / (1 + nu), rtol=1e-15)
    np.testing.assert_allclose(thmc.bond_shear_stiffness(k.kn, nu), k.ks, rtol=1e-15)
    np.testing.assert_allclose(thmc.bond_twisting_stiffness(k.kr, nu), k.kt, rtol=1e-15)


def quadrature_stiffness(E, r1, r2, g, lam):
    """K_nb = pi E int_0^U dt / h, K_rb = (pi E / 2) int_0^U t dt / h, t = rho^2, U = R_b^2 (docs/physics.md 4),
    Gauss-Legendre on panels doubling in width away from t = 0, where the integrand peaks."""
    U = (lam * min(r1, r2)) ** 2
    h = lambda t: gap_height(t, r1, r2, g)  # noqa: E731
    first = g * min(r1, r2) / 10
    kn = math.pi * E * geometric_gauss_legendre(lambda t: 1 / h(t), 0.0, U, first)
    kr = math.pi * E / 2 * geometric_gauss_legendre(lambda t: t / h(t), 0.0, U, first)
    return kn, kr


@pytest.mark.parametrize("ratio", [1.0, 1.5, 3.0, 10.0])
@pytest.mark.parametrize("m", [1e-3, 0.05, 0.5])
def test_stiffness_equals_quadrature_of_the_defining_integrals(ratio, m):
    r1, lam, E = 1e-4, 0.9, 2e8
    r2 = ratio * r1
    g = m * 2 * lam * r1
    k = thmc.bond_stiffness(E, 0.3, r1, r2, g, lam, m_floor=1e-9)
    kn, kr = quadrature_stiffness(E, r1, r2, g, lam)
    assert k.kn == pytest.approx(kn, rel=1e-11)
    assert k.kr == pytest.approx(kr, rel=1e-11)


def test_stiffness_floor_applies_to_thin_and_overlapping_bonds():
    r, lam = 1e-4, 0.9
    w = 2 * lam * r
    at_floor = thmc.bond_stiffness(3e8, 0.3, r, r, 0.05 * w, lam)
    for g in (0.0, 0.01 * w, -1e-6):
        assert thmc.bond_stiffness(3e8, 0.3, r, r, g, lam) == at_floor


def test_stiffness_arrays_equal_scalar_cpp_calls():
    r2 = np.array([1e-4, 1.7e-4, 4e-4])[:, None]
    g = np.array([-1e-6, 0.0, 2e-6, 3e-5])
    k = thmc.bond_stiffness(3e8, 0.32, 1e-4, r2, g, 0.9)
    assert k.kn.shape == (3, 4)
    for i, j in np.ndindex(3, 4):
        assert (k.kn[i, j], k.ks[i, j], k.kr[i, j], k.kt[i, j]) == _core._scalar.bond_stiffness(
            3e8, 0.32, 1e-4, r2[i, 0], g[j], 0.9, 0.05)


# ---- failure envelope ---------------------------------------------------------------------------

def resistances():
    return thmc.bond_resistances(5e6, 400e6, 9e-5)


def test_resistances_are_strength_times_bond_area():
    r = resistances()
    A = math.pi * 9e-5 ** 2
    assert r.tensile == pytest.approx(5e6 * A, rel=1e-15)
    assert r.compressive == pytest.approx(400e6 * A, rel=1e-15)
    assert r.bond_radius == 9e-5


def test_resistances_follow_eqs_7_to_9():
    r = resistances()
    F = np.linspace(-0.99 * r.tensile, 0.99 * r.compressive, 101)
    S = (r.tensile + r.compressive) ** 2 - (2 * F - r.compressive + r.tensile) ** 2  # printed form
    np.testing.assert_allclose(thmc.envelope_discriminant(F, r), S, rtol=1e-9)
    np.testing.assert_allclose(thmc.shear_resistance(F, r), 0.145 * np.sqrt(S), rtol=1e-9)
    np.testing.assert_allclose(thmc.rolling_resistance(F, r), 0.175 * 9e-5 * np.sqrt(S), rtol=1e-9)
    np.testing.assert_allclose(thmc.twisting_resistance(F, r), 0.189 * 9e-5 * np.sqrt(S), rtol=1e-9)
    assert thmc.shear_resistance(-1.01 * r.tensile, r) == 0.0


def test_failure_modes():
    r = resistances()
    Rt, Rc, Rb = r.tensile, r.compressive, r.bond_radius
    centre = 0.5 * (Rc - Rt)
    Rs = 0.145 * (Rt + Rc)  # at the centre S = (R_nt + R_nc)^2
    cases = [  # (F_n, F_s, M_r, M_t) -> broken, side, dominant
        ((-1.01 * Rt, 0, 0, 0), True, thmc.FailureSide.tension, thmc.FailureTerm.normal),
        ((1.01 * Rc, 0, 0, 0), True, thmc.FailureSide.compression, thmc.FailureTerm.normal),
        ((centre, 1.01 * Rs, 0, 0), True, thmc.FailureSide.tension, thmc.FailureTerm.shear),
        ((centre * 1.5, 0, 1.01 * 0.175 * Rb * (Rt + Rc), 0), True, thmc.FailureSide.compression,
         thmc.FailureTerm.rolling),
        ((centre, 0, 0, 0.99 * 0.189 * Rb * (Rt + Rc)), False, thmc.FailureSide.tension, thmc.FailureTerm.twisting),
        ((0.0, 0, 0, 0), False, thmc.FailureSide.tension, thmc.FailureTerm.normal),
    ]
    for (fn, fs, mr, mt), broken, side, dominant in cases:
        e = thmc.envelope_check(fn, fs, mr, mt, r)
        assert (e.broken, e.side, e.dominant) == (broken, side, dominant), (fn, fs, mr, mt)
        assert e.broken == thmc.is_broken(fn, fs, mr, mt, r)
        assert isinstance(e.side, thmc.FailureSide) and isinstance(e.broken, bool)


def test_utilisation_is_the_lhs_of_eq_5():
    r = resistances()
    rng = np.random.default_rng(3)
    F = rng.uniform(-0.9 * r.tensile, 0.9 * r.compressive, 200)
    S = (r.tensile + r.compressive) ** 2 - (2 * F - r.compressive + r.tensile) ** 2
    Rs, Rr, Rt = 0.145 * np.sqrt(S), 0.175 * r.bond_radius * np.sqrt(S), 0.189 * r.bond_radius * np.sqrt(S)
    fs, mr, mt = rng.uniform(0, 1, (3, 200)) * np.array([Rs, Rr, Rt])
    e = thmc.envelope_check(F, fs, mr, mt, r)
    lhs = (fs / Rs) ** 2 + (mr / Rr) ** 2 + (mt / Rt) ** 2
    np.testing.assert_allclose(e.utilisation, lhs, rtol=1e-8)
    assert np.array_equal(e.broken, e.utilisation >= 1)
    assert np.array_equal(e.side == thmc.FailureSide.compression, 2 * F > r.compressive - r.tensile)
    for i in range(200):
        ref = _core._scalar.envelope_check(F[i], fs[i], mr[i], mt[i], r.tensile, r.compressive, r.bond_radius)
        assert (e.utilisation[i], bool(e.broken[i]), int(e.side[i]), int(e.dominant[i])) == ref


def test_resistances_accept_arrays_and_plain_tuples():
    r = thmc.bond_resistances([5e6, 6e6], 400e6, 9e-5)
    assert thmc.shear_resistance(0.0, r).shape == (2,)
    assert thmc.shear_resistance(0.0, (r.tensile[0], r.compressive[0], 9e-5)) == thmc.shear_resistance(0.0, r)[0]


# ---- bond properties ----------------------------------------------------------------------------

def test_bond_properties_combine_stiffness_and_resistances():
    h = thmc.hydrate_properties(278.0, 10e6, [0.0, 10.0])
    bond = thmc.BondParameters(radius_multiplier=0.8)
    p = thmc.bond_properties(1e-4, 1.5e-4, 2e-6, h, bond)
    k = thmc.bond_stiffness(h.youngs_modulus, 0.0, 1e-4, 1.5e-4, 2e-6, 0.8)
    np.testing.assert_array_equal(p.normal_stiffness, k.kn)
    np.testing.assert_array_equal(p.rolling_stiffness, k.kr)
    np.testing.assert_allclose(p.tensile_resistance, h.tensile_strength * math.pi * (0.8e-4) ** 2, rtol=1e-15)
    np.testing.assert_allclose(p.compressive_resistance, h.compressive_strength * math.pi * (0.8e-4) ** 2,
                               rtol=1e-15)
    np.testing.assert_array_equal(p.bond_radius, [0.8e-4, 0.8e-4])
