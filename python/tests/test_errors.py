"""Every class of invalid input raises ValueError (thmc.InvalidArgument) whose message names the
parameter and the value; no NaN comes out silently."""
import math

import numpy as np
import pytest

import thmc

nan, inf = math.nan, math.inf
R = thmc.bond_resistances(5e6, 400e6, 9e-5)
H = thmc.hydrate_properties(278.0, 10e6, 3.0)

# (call, parameter named in the message, the rejected value: a number, or the option text)
CASES = [
    # phase equilibrium and stability
    (lambda: thmc.equilibrium_pressure(-1.0, 0.0), "temperature T", -1),
    (lambda: thmc.equilibrium_pressure(0.0, 0.0), "temperature T", 0),
    (lambda: thmc.equilibrium_pressure(nan, 0.0), "temperature T", nan),
    (lambda: thmc.equilibrium_pressure(inf, 0.0), "temperature T", inf),
    (lambda: thmc.equilibrium_pressure(278.0, -0.5), "salinity w", -0.5),
    (lambda: thmc.equilibrium_pressure(278.0, 30.0), "salinity w", 30),
    (lambda: thmc.equilibrium_pressure(278.0, nan), "salinity w", nan),
    (lambda: thmc.equilibrium_pressure(150.0, 0.0, curve="moridis"), "temperature T", 150),
    (lambda: thmc.equilibrium_pressure(278.0, 3.0, curve="moridis"), "salinity w", 3),
    (lambda: thmc.equilibrium_pressure(278.0, 0.0, curve="nist"), "curve", "'nist'"),
    (lambda: thmc.equilibrium_temperature(0.0, 0.0), "pressure P", 0),
    (lambda: thmc.equilibrium_temperature(1e22, 0.0), "pressure P", 1e+22),
    (lambda: thmc.stability_distance(278.0, -5.0, 0.0), "pressure P", -5),
    (lambda: thmc.stability_distance(278.0, 1e7, 0.0, "euclid"), "normalisation", "'euclid'"),
    (lambda: thmc.stability_zone(278.0, nan, 0.0), "pressure P", nan),
    (lambda: thmc.zone_boundary_pressure(-3.0, 0.0), "temperature T", -3),
    # strength, modulus, Weibull
    (lambda: thmc.compressive_strength(278.0, 1e7, 0.0, alpha_s=0.0), "alpha_s", 0),
    (lambda: thmc.tensile_strength(278.0, 1e7, 0.0, alpha_s=-2.0), "alpha_s", -2),
    (lambda: thmc.solve_tensile_strength(278.0, 1e7, 0.0, solver="secant"), "solver", "'secant'"),
    (lambda: thmc.secant_modulus(-0.1), "stability distance L", -0.1),
    (lambda: thmc.peak_deviator_stress(nan), "stability distance L", nan),
    (lambda: thmc.wright_omega(inf), "xi", inf),
    (lambda: thmc.weibull_strength_ratio(1.0, 0.0, 5.0), "volume v", 0),
    (lambda: thmc.weibull_strength_ratio(1.0, 1e-9, -5.0), "Weibull modulus m", -5),
    (lambda: thmc.weibull_modulus_from_ratio(1.0, 1.0, 1e-9), "strength ratio", 1),
    (lambda: thmc.weibull_size_effect(0.0), "size_effect.weibull_modulus", 0),
    (lambda: thmc.constant_size_effect(-1.0), "size_effect.alpha", -1),
    (lambda: thmc.SizeEffect(kind="power"), "size_effect.kind", "'power'"),
    (lambda: thmc.hydrate_properties(278.0, 1e7, 0.0, size_effect=thmc.weibull_size_effect(5.5)), "bond volume",
     0),
    (lambda: thmc.hydrate_properties(278.0, 1e7, 0.0, tensile_solver="guess"), "tensile_solver", "'guess'"),
    # geometry, saturation
    (lambda: thmc.bond_volume(0.0, 1e-4, 0.0, 0.9), "r1", 0),
    (lambda: thmc.bond_volume(1e-4, nan, 0.0, 0.9), "r2", nan),
    (lambda: thmc.bond_volume(1e-4, 1e-4, -3e-4, 0.9), "gap", -0.0003),
    (lambda: thmc.bond_volume(1e-4, 1e-4, 0.0, 0.0), "lambda", 0),
    (lambda: thmc.bond_volume(1e-4, 1e-4, 0.0, 1.5), "lambda", 1.5),
    (lambda: thmc.forms_bond(1e-4, 1e-4, 0.0, 0.9, -0.1), "m_cri", -0.1),
    (lambda: thmc.cap_height(1e-4, 2e-4), "bond_radius", 0.0002),
    (lambda: thmc.hydrate_saturation([1e-4, -1e-4], 1e-4, 0.0, 1e-9, 0.9), "pairs[1].r1", -0.0001),
    (lambda: thmc.hydrate_saturation(1e-4, 1e-4, 0.0, 0.0, 0.9), "void_volume", 0),
    (lambda: thmc.solve_radius_multiplier(1e-4, 1e-4, 0.0, 1e-9, 0.99), "target_saturation", 0.99),
    (lambda: thmc.solve_radius_multiplier(1e-4, 1e-4, 0.0, 1e-9, 0.1, tolerance=0.0), "tolerance", 0),
    (lambda: thmc.solve_radius_multiplier(1e-4, 1e-4, 0.0, 1e-9, 0.1, max_iterations=0), "max_iterations", 0),
    # stiffness
    (lambda: thmc.bond_stiffness(0.0, 0.3, 1e-4, 1e-4, 0.0, 0.9), "E_b", 0),
    (lambda: thmc.bond_stiffness(3e8, -1.0, 1e-4, 1e-4, 0.0, 0.9), "nu_b", -1),
    (lambda: thmc.bond_stiffness(3e8, 0.6, 1e-4, 1e-4, 0.0, 0.9), "nu_b", 0.6),
    (lambda: thmc.bond_stiffness(3e8, 0.3, 1e-4, 1e-4, 0.0, 0.9, m_floor=0.0), "m_floor", 0),
    (lambda: thmc.bond_stiffness(3e8, 0.3, 1e-4, 1e-4, inf, 0.9), "gap", inf),
    (lambda: thmc.normal_stiffness_factor(0.5, 0.1), "n", 0.5),
    (lambda: thmc.rolling_stiffness_factor(2.0, 0.0), "m", 0),
    # envelope and bond properties
    (lambda: thmc.bond_resistances(-1.0, 1e6, 1e-4), "tensile_strength", -1),
    (lambda: thmc.envelope_check(nan, 0.0, 0.0, 0.0, R), "normal_bond_force", nan),
    (lambda: thmc.envelope_check(0.0, -1.0, 0.0, 0.0, R), "shear_force_magnitude", -1),
    (lambda: thmc.is_broken(0.0, 0.0, -1.0, 0.0, R), "rolling_moment_magnitude", -1),
    (lambda: thmc.shear_resistance(0.0, (1.0, -1.0, 1e-4)), "resistances.compressive", -1),
    (lambda: thmc.BondParameters(slenderness_floor=0.0), "bond.slenderness_floor", 0),
    (lambda: thmc.BondParameters(radius_multiplier=1.2), "bond.radius_multiplier", 1.2),
    (lambda: thmc.bond_properties(1e-4, 1e-4, 0.0, H._replace(youngs_modulus=-1.0)), "hydrate.youngs_modulus", -1),
    # contact law parameters
    (lambda: thmc.ParticleParameters(friction=-0.1), "particle.friction", -0.1),
    (lambda: thmc.ParticleParameters(youngs_modulus=nan), "particle.youngs_modulus", nan),
    (lambda: thmc.ContactParameters(bond=thmc.BondParameters(poisson_ratio=0.7)), "bond.poisson_ratio", 0.7),
    (lambda: thmc.contact_state("bonded"), "model", "'bonded'"),
]


@pytest.mark.parametrize("call, parameter, value", CASES, ids=[f"{c[1]}={c[2]}" for c in CASES])
def test_invalid_input_raises_value_error_naming_parameter_and_value(call, parameter, value):
    with pytest.raises(ValueError) as err:
        call()
    assert isinstance(err.value, thmc.InvalidArgument)
    message = str(err.value)
    assert message.startswith("thmc: invalid " + parameter + " = "), message
    assert err.value.parameter == parameter
    shown = message[len("thmc: invalid " + parameter + " = "):].split(" ")[0]
    if isinstance(value, str):  # an option name
        assert shown == value and err.value.value is None
    else:  # the number in the message and the attribute are the rejected value
        assert float(shown) == pytest.approx(value, rel=1e-15, nan_ok=True)
        assert err.value.value == pytest.approx(value, rel=1e-15, nan_ok=True)


def test_array_error_names_the_first_bad_element():
    T = np.full((2, 3), 278.0)
    T[1, 2] = -4.0
    T[1, 0] = nan
    with pytest.raises(thmc.InvalidArgument) as err:
        thmc.stability_distance(T, 1e7, 0.0)
    assert err.value.index == (1, 0)
    assert "at index (1, 0)" in str(err.value) and "temperature T = nan" in str(err.value)
    assert math.isnan(err.value.value)
    with pytest.raises(thmc.InvalidArgument) as err:
        thmc.stability_distance(278.0, 1e7, [0.0, 3.0, 40.0])
    assert err.value.index == (2,) and err.value.value == 40.0 and err.value.parameter == "salinity w"


# Every vectorised function with a NaN in one element of its first argument raises.
VECTORISED = [
    (thmc.salinity_factor, ()), (thmc.kink_temperature, ()), (thmc.equilibrium_pressure, (0.0,)),
    (thmc.equilibrium_temperature, (0.0,)), (thmc.zone_boundary_pressure, (0.0,)),
    (thmc.stability_zone, (1e7, 0.0)), (thmc.stability, (1e7, 0.0)), (thmc.stability_distance, (1e7, 0.0)),
    (thmc.peak_deviator_stress, ()), (thmc.secant_modulus, ()), (thmc.compressive_strength, (1e7, 0.0)),
    (thmc.tensile_strength, (1e7, 0.0)), (thmc.solve_tensile_strength, (1e7, 0.0)), (thmc.wright_omega, ()),
    (thmc.weibull_strength_ratio, (1e-9, 5.0)), (thmc.weibull_modulus_from_ratio, (1.0, 1e-9)),
    (thmc.hydrate_properties, (1e7, 0.0)), (thmc.bond_radius, (1e-4, 0.9)), (thmc.bond_width, (1e-4, 0.9)),
    (thmc.cap_height, (1e-5,)), (thmc.lens_cap_height, (1e-4, 0.0)), (thmc.equivalent_diameter, (1e-4,)),
    (thmc.slenderness, (1e-4,)), (thmc.diameter_ratio, (1e-4,)), (thmc.bond_geometry, (1e-4, 0.0, 0.9)),
    (thmc.bond_volume, (1e-4, 0.0, 0.9)), (thmc.hydrate_volume, (1e-4, 0.0, 0.9)), (thmc.forms_bond, (1e-4, 0.0, 0.9)),
    (thmc.bond_stiffness, (0.3, 1e-4, 1e-4, 0.0, 0.9)), (thmc.normal_stiffness_factor, (0.1,)),
    (thmc.rolling_stiffness_factor, (0.1,)), (thmc.bond_shear_stiffness, (0.3,)),
    (thmc.bond_twisting_stiffness, (0.3,)), (thmc.bond_resistances, (1e6, 1e-4)),
    (thmc.envelope_discriminant, (R,)), (thmc.shear_resistance, (R,)), (thmc.rolling_resistance, (R,)),
    (thmc.twisting_resistance, (R,)), (thmc.is_broken, (0.0, 0.0, 0.0, R)), (thmc.envelope_check, (0.0, 0.0, 0.0, R)),
]
FIRST = {thmc.equilibrium_pressure: 278.0, thmc.zone_boundary_pressure: 278.0, thmc.stability_zone: 278.0,
         thmc.stability: 278.0, thmc.stability_distance: 278.0, thmc.compressive_strength: 278.0,
         thmc.tensile_strength: 278.0, thmc.solve_tensile_strength: 278.0, thmc.hydrate_properties: 278.0,
         thmc.equilibrium_temperature: 1e7, thmc.weibull_strength_ratio: 1e-4, thmc.normal_stiffness_factor: 2.0,
         thmc.rolling_stiffness_factor: 2.0, thmc.bond_resistances: 1e6, thmc.diameter_ratio: 2e-4,
         thmc.bond_stiffness: 3e8, thmc.weibull_modulus_from_ratio: 2.0, thmc.cap_height: 1e-4,
         thmc.slenderness: 1e-6, thmc.kink_temperature: 3.0, thmc.salinity_factor: 3.0}


@pytest.mark.parametrize("function, rest", VECTORISED, ids=[f.__name__ for f, _ in VECTORISED])
def test_no_silent_nan(function, rest):
    good = FIRST.get(function, 1e-4 if function not in (thmc.envelope_discriminant, thmc.shear_resistance,
                                                        thmc.rolling_resistance, thmc.twisting_resistance,
                                                        thmc.is_broken, thmc.envelope_check) else 0.0)
    function(np.array([good, good]), *rest)  # the valid input works
    with pytest.raises(thmc.InvalidArgument) as err:
        function(np.array([good, nan]), *rest)
    assert err.value.index == (1,) and "nan" in str(err.value)


def test_contact_law_input_errors():
    params = thmc.ContactParameters()
    state = thmc.contact_state("full")
    kin = thmc.make_kinematics([0, 0, 0], [0, 0, 2e-4], 1e-4, 1e-4)
    with pytest.raises(thmc.InvalidArgument, match="dt = -1e-08"):
        thmc.step(params, state, kin, -1e-8)
    thmc.step(params, state, kin, 0.0)  # dt = 0: an initial evaluation (nothing advances)
    # make_kinematics refuses what the step would refuse; a kinematics array edited afterwards is
    # refused by the step itself.
    with pytest.raises(thmc.InvalidArgument, match="kinematics.radius_j = -1e-04"):
        thmc.make_kinematics([0, 0, 0], [0, 0, 2e-4], 1e-4, -1e-4)
    with pytest.raises(thmc.InvalidArgument, match="kinematics.velocity_i.x = nan") as err:
        thmc.make_kinematics(np.zeros((2, 3)), [0, 0, 2e-4], 1e-4, 1e-4, velocity_i=[[0, 0, 0], [nan, 0, 0]])
    assert err.value.index == (1,)
    edited = kin.copy()
    edited["radius_j"] = -1e-4
    with pytest.raises(thmc.InvalidArgument, match="kinematics.radius_j = -1e-04"):
        thmc.step(params, state, edited, 1e-8)
    with pytest.raises(thmc.InvalidArgument, match="kinematics.radius_j = -1e-04"):
        thmc.validate_kinematics(edited)
    with pytest.raises(thmc.InvalidArgument, match="centre distance"):
        thmc.step(params, state, thmc.make_kinematics([0, 0, 0], [0, 0, 0], 1e-4, 1e-4), 1e-8)
    edited = kin.copy()
    edited["velocity_i"] = [nan, 0, 0]
    with pytest.raises(thmc.InvalidArgument, match="kinematics.velocity_i.x = nan"):
        thmc.step(params, state, edited, 1e-8)
    bad = state.copy()
    bad["bond_shear_force"] = [0.0, nan, 0.0]
    with pytest.raises(thmc.InvalidArgument, match="state.bond_shear_force.y = nan"):
        thmc.step(params, bad, kin, 1e-8)
    bad = state.copy()
    bad["bond_status"] = 7
    with pytest.raises(thmc.InvalidArgument, match="state.bond_status = 7"):
        thmc.step(params, bad, kin, 1e-8)
    broken_params = thmc.ContactParameters()
    broken_params.particle.friction = -1.0  # fields are writable; every step validates
    with pytest.raises(thmc.InvalidArgument, match="particle.friction"):
        thmc.step(broken_params, state, kin, 1e-8)
    states = thmc.contact_state("full", 3)
    with pytest.raises(thmc.InvalidArgument, match="centre distance") as err:
        thmc.make_kinematics(np.zeros((3, 3)), [[0, 0, 2e-4], [0, 0, 2e-4], [0, 0, 0]], 1e-4, 1e-4)
    assert err.value.index == (2,)
    kins = thmc.make_kinematics(np.zeros((3, 3)), [0, 0, 2e-4], 1e-4, 1e-4)
    kins[2]["position_j"] = 0.0
    with pytest.raises(thmc.InvalidArgument) as err:
        thmc.step_batch(params, states, kins, 1e-8)
    assert err.value.index == (2,)
    props = thmc.bond_properties(1e-4, 1e-4, 0.0, H)
    with pytest.raises(thmc.InvalidArgument, match="properties.tensile_resistance"):
        thmc.create_bond(state, props._replace(tensile_resistance=-1.0))
    with pytest.raises(thmc.InvalidArgument, match="youngs_modulus = 0"):
        thmc.create_bond(thmc.contact_state("all"), props)  # model 'all' needs E_b at formation


def test_contact_law_type_errors():
    params = thmc.ContactParameters()
    kin = thmc.make_kinematics([0, 0, 0], [0, 0, 2e-4], 1e-4, 1e-4)
    with pytest.raises(TypeError, match="state must have dtype"):
        thmc.step(params, np.zeros(3), kin, 1e-8)
    with pytest.raises(TypeError, match="kinematics must have dtype"):
        thmc.step(params, thmc.contact_state(), np.zeros(3), 1e-8)
    with pytest.raises(TypeError, match="bond feature"):
        thmc.create_bond(thmc.contact_state("particle_only"), thmc.bond_properties(1e-4, 1e-4, 0.0, H))
    with pytest.raises(TypeError, match="environment_updates"):
        thmc.update_environment(thmc.contact_state("full"), H)
    with pytest.raises(ValueError, match="use step_batch"):
        thmc.step(params, thmc.contact_state("full", 2), kin, 1e-8)
    with pytest.raises(TypeError, match="resistances must be"):
        thmc.shear_resistance(0.0, 5.0)


@pytest.mark.parametrize("call, parameter, hint", [
    (lambda: thmc.hydrate_properties(5.0, 10e6, 3.0), "temperature T = 5 K", "a temperature in degrees C or F?"),
    (lambda: thmc.hydrate_properties(278.0, 10.0, 3.0), "pressure P = 10 Pa", "a pressure in MPa or bar?"),
    (lambda: thmc.hydrate_properties(278.0, 3e9, 3.0), "pressure P = 3e+09 Pa", "beyond any sediment"),
    (lambda: thmc.stability_distance(1.0, 10e6, 3.0), "temperature T = 1 K", "degrees C or F"),
    (lambda: thmc.equilibrium_pressure(700.0, 0.0), "temperature T = 700 K", "critical point of water"),
])
def test_unit_mistakes_are_refused_naming_the_likely_unit(call, parameter, hint):
    """A value no user can mean (thmc/hydrate/domain.hpp) is refused, never answered with numbers."""
    with pytest.raises(ValueError) as e:
        call()
    assert parameter in str(e.value) and hint in str(e.value), str(e.value)


def test_fields_outside_their_physical_range_are_refused():
    """Every field has a physical range by unit (docs/physics.md section 17): beyond it a state,
    kinematics, dt or parameter is refused naming the field, its component and the bound."""
    params = thmc.ContactParameters()
    state = thmc.create_bond(thmc.contact_state("full"), thmc.bond_properties(1e-4, 1e-4, 0.0, H))
    kin = thmc.make_kinematics([0, 0, 0], [0, 0, 2e-4], 1e-4, 1e-4)
    thmc.step(params, state, kin, 1e-8)
    bad = state.copy()
    bad["bond_shear_force"] = [0.0, 0.0, -2e12]
    with pytest.raises(thmc.InvalidArgument, match=r"state.bond_shear_force.z = -2e\+12 N \(must be at most 1e\+12 N"):
        thmc.step(params, bad, kin, 1e-8)
    bad = state.copy()
    bad["normal"] = [0.0, 3.0, 0.0]
    with pytest.raises(thmc.InvalidArgument, match=r"state.normal \|n\| = 3 \(must be a unit vector"):
        thmc.step(params, bad, kin, 1e-8)
    bad = state.copy()
    bad["bond"]["normal_stiffness"] = 1e-300
    with pytest.raises(thmc.InvalidArgument, match="0 or at least 1e-14 N/m"):
        thmc.step(params, bad, kin, 1e-8)
    with pytest.raises(thmc.InvalidArgument, match=r"kinematics.velocity_j.x = 20000 m/s \(must be at most 10000"):
        thmc.make_kinematics([0, 0, 0], [0, 0, 2e-4], 1e-4, 1e-4, velocity_j=[2e4, 0, 0])
    with pytest.raises(thmc.InvalidArgument, match=r"dt = 10 s \(must be at most 1 s"):
        thmc.step(params, state, kin, 10.0)
    params.particle.youngs_modulus = 7e13
    with pytest.raises(thmc.InvalidArgument, match=r"particle.youngs_modulus = 7e\+13 Pa \(must be at most 1e\+13"):
        thmc.step(params, state, kin, 1e-8)
