"""The contact law: state dtype round trips, the pure single step, the batched step, bond creation,
breakage, environment updates, stiffness and the critical time step."""
import io
import math
import types

import numpy as np
import pytest

import thmc
from thmc import _core

MODELS = ["full", "particle_only", "all"]
PARAMS = thmc.ContactParameters()
H = thmc.hydrate_properties(278.0, 10e6, 3.0)


def pair(r1, r2, distance, velocity_j=(0.0, 0.0, 0.0), **kw):
    """Sphere i at the origin, j on +z at the given centre distance."""
    return thmc.make_kinematics([0.0, 0.0, 0.0], [0.0, 0.0, distance], r1, r2, velocity_j=velocity_j, **kw)


def random_fields(dtype, rng):
    """A dict of random values for every field of a state dtype (nested for bond)."""
    out = {}
    for name in dtype.names:
        sub = dtype.fields[name][0]
        if sub.names:
            out[name] = random_fields(sub, rng)
        elif sub.shape == (3,):
            out[name] = tuple(rng.normal(size=3))
        elif name == "bond_status":
            out[name] = int(rng.integers(0, 3))
        elif name == "failure_side":
            out[name] = int(rng.integers(0, 2))
        elif name == "failure_term":
            out[name] = int(rng.integers(0, 4))
        elif name == "breakage_step":
            out[name] = int(rng.integers(-2 ** 62, 2 ** 62))
        else:
            out[name] = float(rng.normal())
    return out


def assign(state, fields):
    for name, value in fields.items():
        if isinstance(value, dict):
            for sub, v in value.items():
                state[name][sub] = v
        else:
            state[name] = value


def read(state):
    out = {}
    for name in state.dtype.names:
        value = state[name]
        if state.dtype.fields[name][0].names:
            out[name] = {sub: float(value[sub]) for sub in state.dtype.fields[name][0].names}
        elif value.shape == (3,):
            out[name] = tuple(float(v) for v in value)
        elif np.issubdtype(value.dtype, np.integer):
            out[name] = int(value)
        else:
            out[name] = float(value)
    return out


# ---- the state as a numpy structured array ------------------------------------------------------

@pytest.mark.parametrize("model", MODELS)
def test_state_dtype_matches_the_cpp_layout(model):
    dt = thmc.state_dtype(model)
    assert dt.itemsize == _core._testing.state_size(model)
    assert thmc.kinematics_dtype.itemsize == _core._testing.kinematics_size()
    rng = np.random.default_rng(11)
    # numpy -> C++: fields written by name in numpy are the members C++ reads.
    fields = random_fields(dt, rng)
    state = thmc.contact_state(model)
    assign(state, fields)
    assert _core._testing.state_fields(state) == fields
    # C++ -> numpy: members written in C++ are the fields numpy reads.
    fields = random_fields(dt, rng)
    assert read(_core._testing.state_from_fields(model, fields)) == fields


@pytest.mark.parametrize("model", MODELS)
def test_new_state_is_the_value_initialised_cpp_state(model):
    s = thmc.contact_state(model)
    assert s.shape == () and s.dtype == thmc.state_dtype(model)
    assert s.tobytes() == _core._testing.state_from_fields(model, _core._testing.state_fields(s)).tobytes()
    def zero(value):
        if isinstance(value, dict):
            return all(zero(v) for v in value.values())
        return np.all(np.asarray(value) == 0)
    assert zero(read(s))  # State{} zero-initialises every member
    assert not thmc.bonded(s)
    assert thmc.contact_state(model, (2, 3)).shape == (2, 3) and thmc.contact_state(model, 4).shape == (4,)


def test_state_survives_save_and_load():
    s = thmc.create_bond(thmc.contact_state("full"), thmc.bond_properties(1e-4, 1e-4, 1e-6, H))
    k = pair(1e-4, 1e-4, 2e-4 + 1e-6, velocity_j=(0.01, 0.002, 0.005), angular_velocity_i=[0, 300.0, 50.0])
    for i in range(5):
        _, s = thmc.step(PARAMS, s, k, 1e-8, i)
    buffer = io.BytesIO()
    np.save(buffer, s)
    buffer.seek(0)
    loaded = np.load(buffer)
    assert loaded.dtype == s.dtype and _core._testing.state_fields(loaded) == _core._testing.state_fields(s)
    for i in range(5, 10):
        fa, s = thmc.step(PARAMS, s, k, 1e-8, i)
        fb, loaded = thmc.step(PARAMS, loaded, k, 1e-8, i)
        assert all(np.array_equal(a, b) for a, b in zip(fa, fb))
    assert _core._testing.state_fields(loaded) == _core._testing.state_fields(s)


# ---- the single step ----------------------------------------------------------------------------

def test_particle_normal_force_is_2_Ep_R_overlap():
    r1, r2, overlap = 1e-4, 2e-4, 1e-6
    forces, state = thmc.step(PARAMS, thmc.contact_state("particle_only"), pair(r1, r2, r1 + r2 - overlap), 1e-8)
    R = 2 * r1 * r2 / (r1 + r2)  # docs/physics.md section 2
    assert forces.force_i.shape == (3,)
    np.testing.assert_allclose(forces.force_i, [0.0, 0.0, -2 * 7e8 * R * overlap], rtol=1e-12, atol=0)
    assert np.all(forces.bond_force_i == 0) and np.all(forces.torque_i == 0)
    np.testing.assert_array_equal(state["normal"], [0.0, 0.0, 1.0])


def test_step_is_pure():
    s = thmc.create_bond(thmc.contact_state("full"), thmc.bond_properties(1e-4, 1e-4, 1e-6, H))
    before = s.copy()
    k = pair(1e-4, 1e-4, 2e-4 + 1e-6, velocity_j=(0.01, 0.0, 0.003))
    first = thmc.step(PARAMS, s, k, 1e-8)
    second = thmc.step(PARAMS, s, k, 1e-8)
    assert s.tobytes() == before.tobytes()
    assert first[1].tobytes() == second[1].tobytes()
    assert all(np.array_equal(a, b) for a, b in zip(first[0], second[0]))


def test_bond_spring_then_tensile_failure_at_the_analytic_step():
    r, gap, dt = 1e-4, 1e-6, 1e-8
    props = thmc.bond_properties(r, r, gap, H)
    state = thmc.create_bond(thmc.contact_state("full"), props)
    assert thmc.bonded(state) and thmc.BondStatus(int(state["bond_status"])) is thmc.BondStatus.intact
    # Pull j away at v so that R_nt is reached after 40.5 increments of K_nb v dt: breaks in step 40.
    # As a host does: one evaluation at the formation gap (dt = 0), then j moves by v dt per step;
    # the bond's normal spring follows the positions.
    v = props.tensile_resistance / (props.normal_stiffness * dt * 40.5)
    k = pair(r, r, 2 * r + gap, velocity_j=(0.0, 0.0, v))
    _, state = thmc.step(PARAMS, state, k, 0.0, 0)
    gap0 = (2 * r + gap) - 2 * r  # the gap as the law computes it from the positions
    for i in range(40):
        k = pair(r, r, 2 * r + gap + v * dt * (i + 1), velocity_j=(0.0, 0.0, v))
        forces, state = thmc.step(PARAMS, state, k, dt, i)
        extension = ((2 * r + gap + v * dt * (i + 1)) - 2 * r) - gap0
        assert extension == pytest.approx(v * dt * (i + 1), rel=1e-8)  # to the rounding of the positions
        assert float(state["bond_normal_force"]) == pytest.approx(-props.normal_stiffness * extension, rel=1e-12)
        np.testing.assert_allclose(forces.force_i, [0, 0, props.normal_stiffness * extension], rtol=1e-12)
        np.testing.assert_array_equal(forces.bond_force_i, forces.force_i)  # no particle contact: all bond
    assert thmc.bonded(state)
    k = pair(r, r, 2 * r + gap + v * dt * 41, velocity_j=(0.0, 0.0, v))
    forces, state = thmc.step(PARAMS, state, k, dt, 40)
    assert not thmc.bonded(state)
    assert int(state["bond_status"]) == thmc.BondStatus.broken and int(state["breakage_step"]) == 40
    assert int(state["failure_side"]) == thmc.FailureSide.tension
    assert int(state["failure_term"]) == thmc.FailureTerm.normal
    assert np.all(forces.force_i == 0)  # no debris: only the particle part remains, and it is apart
    forces, state = thmc.step(PARAMS, state, k, dt, 41)
    assert np.all(forces.force_i == 0) and int(state["breakage_step"]) == 40


def test_step_accepts_numpy_void_and_plain_objects():
    s = thmc.contact_state("full")[()]
    assert isinstance(s, np.void)
    k = types.SimpleNamespace(position_i=(0.0, 0.0, 0.0), position_j=(0.0, 0.0, 2e-4 - 1e-6), radius_i=1e-4,
                              radius_j=1e-4, velocity_i=[0.1, 0.0, 0.0])
    forces, new = thmc.step(PARAMS, s, k, 1e-8)
    assert isinstance(new, np.void)
    ref_forces, ref = thmc.step(PARAMS, thmc.contact_state("full"),
                                pair(1e-4, 1e-4, 2e-4 - 1e-6, velocity_i=[0.1, 0.0, 0.0]), 1e-8)
    assert new.tobytes() == ref.tobytes() and all(np.array_equal(a, b) for a, b in zip(forces, ref_forces))
    one = thmc.contact_state("full", 1)
    assert thmc.step(PARAMS, one, k, 1e-8)[1].shape == (1,)


# ---- the batched step ---------------------------------------------------------------------------

def random_contacts(n, rng):
    r1 = rng.uniform(0.8e-4, 1.2e-4, n)
    r2 = rng.uniform(0.8e-4, 1.2e-4, n)
    gap = rng.uniform(-2e-6, 3e-6, n)
    direction = rng.normal(size=(n, 3))
    direction /= np.linalg.norm(direction, axis=1, keepdims=True)
    xi = rng.normal(size=(n, 3)) * 1e-3
    xj = xi + direction * (r1 + r2 + gap)[:, None]
    k = thmc.make_kinematics(xi, xj, r1, r2, velocity_i=rng.normal(size=(n, 3)) * 1e-2,
                             velocity_j=rng.normal(size=(n, 3)) * 1e-2,
                             angular_velocity_i=rng.normal(size=(n, 3)) * 100,
                             angular_velocity_j=rng.normal(size=(n, 3)) * 100)
    return r1, r2, gap, k


def test_batch_step_equals_single_steps():
    rng = np.random.default_rng(5)
    n = 60
    r1, r2, gap, k = random_contacts(n, rng)
    states = thmc.create_bond(thmc.contact_state("full", n), thmc.bond_properties(r1, r2, gap, H))
    states[::3] = thmc.contact_state("full")  # some unbonded
    for step_index in range(3):
        forces, new = thmc.step_batch(PARAMS, states, k, 1e-8, step_index)
        assert new.shape == (n,) and forces.force_i.shape == (n, 3)
        for c in range(n):
            f, s = thmc.step(PARAMS, states[c], k[c], 1e-8, step_index)
            assert s.tobytes() == new[c].tobytes()
            for batch, single in zip(forces, f):
                np.testing.assert_array_equal(batch[c], single)
        states = new


def same_fields(a, b):
    """Bit-equal in every field (the dtype's padding bytes carry no state and are not compared)."""
    for name in a.dtype.names:
        x, y = a[name], b[name]
        if not (same_fields(x, y) if x.dtype.names else x.tobytes() == y.tobytes()):
            return False
    return True


def test_batch_step_in_place_equals_the_pure_step():
    rng = np.random.default_rng(7)
    n = 40
    r1, r2, gap, k = random_contacts(n, rng)
    pure = thmc.create_bond(thmc.contact_state("full", n), thmc.bond_properties(r1, r2, gap, H))
    in_place = pure.copy()
    for step_index in range(5):
        forces, pure = thmc.step_batch(PARAMS, pure, k, 1e-8, step_index)
        forces_ip, returned = thmc.step_batch(PARAMS, in_place, k, 1e-8, step_index, out=in_place)
        assert returned is in_place
        assert same_fields(in_place, pure)
        for a, b in zip(forces, forces_ip):
            np.testing.assert_array_equal(a, b)
    other = np.empty_like(in_place)
    thmc.step_batch(PARAMS, in_place, k, 1e-8, out=other)  # into another array: the input is untouched
    assert same_fields(in_place, pure)
    with pytest.raises(ValueError, match="out must have the broadcast shape"):
        thmc.step_batch(PARAMS, in_place, k, 1e-8, out=in_place[:3])
    with pytest.raises(TypeError, match="out must have dtype"):
        thmc.step_batch(PARAMS, in_place, k, 1e-8, out=thmc.contact_state("particle_only", n))
    with pytest.raises(ValueError, match="C-contiguous"):
        thmc.step_batch(PARAMS, in_place[::2], k[::2], 1e-8, out=thmc.contact_state("full", 2 * n)[::4])


def test_batch_step_broadcasts_states_and_kinematics():
    k = pair(1e-4, 1e-4, 2e-4 - 1e-6)
    states = thmc.contact_state("particle_only", (2, 3))
    forces, new = thmc.step_batch(PARAMS, states, k, 1e-8)
    assert new.shape == (2, 3) and forces.torque_j.shape == (2, 3, 3)
    strided = thmc.contact_state("particle_only", 10)[::2]
    assert thmc.step_batch(PARAMS, strided, k, 1e-8)[1].shape == (5,)


def test_environment_update_scales_stiffness_and_resets_resistances():
    props = thmc.bond_properties(1e-4, 1e-4, 1e-6, H)
    s = thmc.create_bond(thmc.contact_state("all"), props, H.youngs_modulus)
    salty = thmc.hydrate_properties(278.0, 10e6, 10.0)
    u = thmc.update_environment(s, salty)
    scale = salty.youngs_modulus / H.youngs_modulus
    assert float(u["bond"]["normal_stiffness"]) == pytest.approx(props.normal_stiffness * scale, rel=1e-14)
    assert float(u["bond"]["rolling_stiffness"]) == pytest.approx(props.rolling_stiffness * scale, rel=1e-14)
    area = math.pi * props.bond_radius ** 2
    assert float(u["bond"]["tensile_resistance"]) == pytest.approx(salty.tensile_strength * area, rel=1e-14)
    assert float(u["bond"]["compressive_resistance"]) == pytest.approx(salty.compressive_strength * area, rel=1e-14)
    assert float(u["bond_youngs_modulus"]) == salty.youngs_modulus


# ---- stiffness and time step --------------------------------------------------------------------

def test_particle_stiffness_follows_table_2():
    p = thmc.ParticleParameters()
    k = thmc.particle_stiffness(p, 1e-4, [1e-4, 3e-4])
    R = 2 * 1e-4 * np.array([1e-4, 3e-4]) / (1e-4 + np.array([1e-4, 3e-4]))
    np.testing.assert_allclose(k.normal, 2 * 7e8 * R, rtol=1e-15)
    np.testing.assert_allclose(k.shear, k.normal / 5, rtol=1e-15)
    np.testing.assert_allclose(k.contact_radius, 0.25 * R, rtol=1e-15)
    np.testing.assert_allclose(k.rolling, 0.25 * k.normal * k.contact_radius ** 2, rtol=1e-15)
    np.testing.assert_allclose(k.twisting, 0.5 * k.shear * k.contact_radius ** 2, rtol=1e-15)


def test_contact_stiffness_sums_the_active_parts():
    props = thmc.bond_properties(1e-4, 1e-4, 1e-6, H)
    bonded = thmc.create_bond(thmc.contact_state("full"), props)
    nu = PARAMS.bond.poisson_ratio
    k = thmc.contact_stiffness(PARAMS, bonded, 1e-4, 1e-4, 1e-6)  # apart: bond only
    assert k == (props.normal_stiffness, props.normal_stiffness / (2 * (1 + nu)), props.rolling_stiffness,
                 props.rolling_stiffness / (1 + nu))
    p = thmc.particle_stiffness(PARAMS.particle, 1e-4, 1e-4)
    k = thmc.contact_stiffness(PARAMS, thmc.contact_state("full"), 1e-4, 1e-4, -1e-6)  # overlapping, unbonded
    assert k == (p.normal, p.shear, p.rolling, p.twisting)


def test_critical_time_step_of_a_normal_spring():
    k, m = 2e5, 3e-9
    stiffness = thmc.ContactStiffness(k, 0.0, 0.0, 0.0)
    dt = thmc.critical_time_step(stiffness, m, 1e-17, 1e-4, m, 1e-17, 1e-4)
    assert dt == pytest.approx(2 / math.sqrt(2 * k / m), rel=1e-15)  # two masses on one spring
    none = thmc.ContactStiffness(0.0, 0.0, 0.0, 0.0)
    assert thmc.critical_time_step(none, m, 1e-17, 1e-4, m, 1e-17, 1e-4) == math.inf
