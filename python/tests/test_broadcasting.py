"""numpy behaviour of the bindings: scalars in -> scalars out, broadcasting, dtypes, memory layouts,
enum and named-tuple results."""
import pickle

import numpy as np
import pytest

import thmc
from thmc import _core

GEOMETRIC = int(thmc.Normalisation.geometric)  # the default reading, as the internal loop takes it


def test_scalars_in_scalars_out():
    assert type(thmc.equilibrium_pressure(278.0, 3.0)) is float
    assert type(thmc.stability_distance(278, 10e6, 0)) is float  # Python ints
    assert type(thmc.stability_distance(np.float64(278.0), np.array(10e6), 0.0)) is float  # numpy scalar, 0-d
    assert type(thmc.bond_volume(1e-4, 1e-4, 0.0, 0.9)) is float
    assert type(thmc.forms_bond(1e-4, 1e-4, 0.0, 0.9)) is bool
    assert thmc.stability_zone(278.0, 10e6, 0.0) is thmc.Zone.I
    k = thmc.bond_stiffness(3e8, 0.3, 1e-4, 1e-4, 1e-6, 0.9)
    assert all(type(v) is float for v in k)
    s = thmc.stability(278.0, 10e6, 0.0)
    assert type(s.distance) is float and s.zone is thmc.Zone.I


def test_one_element_arrays_stay_arrays():
    out = thmc.stability_distance([278.0], 10e6, 0.0)
    assert isinstance(out, np.ndarray) and out.shape == (1,)


def test_shape_3x1_with_4_gives_3x4():
    T = np.array([[265.0], [275.0], [285.0]])
    P = np.array([5e6, 10e6, 20e6, 40e6])
    L = thmc.stability_distance(T, P, 3.0)
    assert L.shape == (3, 4) and L.dtype == np.float64
    for i in range(3):
        for j in range(4):
            assert L[i, j] == _core._scalar.stability_distance(T[i, 0], P[j], 3.0, GEOMETRIC)
    k = thmc.bond_stiffness(3e8, 0.3, np.array([[1e-4], [2e-4], [3e-4]]), 1e-4, np.array([0, 1, 2, 3]) * 1e-6, 0.9)
    assert all(v.shape == (3, 4) for v in k)
    h = thmc.hydrate_properties(T, P, 3.0)
    assert all(np.shape(v) == (3, 4) for v in h) and h.zone.dtype == np.uint8


def test_float32_and_integer_inputs_compute_in_float64():
    T32 = np.array([265.0, 275.3, 285.7], dtype=np.float32)
    L = thmc.stability_distance(T32, np.float32(1e7), np.int32(3))
    assert L.dtype == np.float64
    np.testing.assert_array_equal(L, thmc.stability_distance(T32.astype(np.float64), 1e7, 3.0))
    T16 = T32.astype(np.float16)
    np.testing.assert_array_equal(thmc.equilibrium_pressure(T16, 0),
                                  thmc.equilibrium_pressure(T16.astype(np.float64), 0.0))
    assert thmc.equilibrium_pressure(np.uint16(278), np.int64(3)) == thmc.equilibrium_pressure(278.0, 3.0)
    big_endian = np.array([278.0, 280.0], dtype=">f8")
    np.testing.assert_array_equal(thmc.equilibrium_pressure(big_endian, 0.0), thmc.equilibrium_pressure([278.0, 280.0], 0.0))
    assert thmc.equilibrium_pressure([278, 280], [0, 3]).dtype == np.float64  # lists of ints


def test_non_contiguous_layouts_equal_contiguous_copies():
    rng = np.random.default_rng(7)
    T = rng.uniform(260.0, 290.0, (6, 8))
    P = rng.uniform(3e6, 40e6, (8, 6))
    w = rng.uniform(0.0, 10.0, 8)
    views = [
        (T, P.T, w),              # transposed (Fortran-ordered) operand
        (T[:, ::-1], P.T, w),     # negative stride
        (T[::2], P.T[::2], w),    # strided rows
        (T, P.T, np.broadcast_to(w, (6, 8))),  # zero-stride broadcast view
    ]
    for a, b, c in views:
        expected = thmc.stability_distance(np.ascontiguousarray(a), np.ascontiguousarray(b), np.ascontiguousarray(c))
        np.testing.assert_array_equal(thmc.stability_distance(a, b, c), expected)
    field = np.zeros(5, dtype=[("T", "f8"), ("tag", "i1")])  # unaligned, strided field view
    field["T"] = np.linspace(260, 290, 5)
    np.testing.assert_array_equal(thmc.equilibrium_pressure(field["T"], 0.0),
                                  thmc.equilibrium_pressure(np.linspace(260, 290, 5), 0.0))


def test_empty_arrays_and_large_arrays():
    assert thmc.stability_distance(np.empty((0, 3)), 1e7, 0.0).shape == (0, 3)
    assert thmc.bond_stiffness(3e8, 0.3, np.empty(0), 1e-4, 0.0, 0.9).kn.shape == (0,)
    T = np.linspace(250.0, 300.0, 20000)  # above the GIL-release threshold
    L = thmc.stability_distance(T, 10e6, 3.0)
    assert L[123] == _core._scalar.stability_distance(T[123], 10e6, 3.0, GEOMETRIC)
    T[17777] = np.nan
    with pytest.raises(thmc.InvalidArgument) as err:
        thmc.stability_distance(T, 10e6, 3.0)
    assert err.value.index == (17777,)


def test_results_are_fresh_writable_arrays():
    T = np.array([270.0, 280.0])
    P = thmc.equilibrium_pressure(T, 0.0)
    assert P.flags.writeable and P.flags.c_contiguous and not np.shares_memory(P, T)
    P[0] = 0.0
    assert T[0] == 270.0


def test_incompatible_shapes_raise_value_error():
    with pytest.raises(ValueError, match="could not be broadcast"):
        thmc.stability_distance(np.ones(3), np.ones(4), 0.0)


@pytest.mark.parametrize("bad", [1j, np.array([1 + 2j]), "278", np.array(["a"]), None, object(), [1, "x"],
                                 np.array([np.datetime64("2020-01-01")])])
def test_non_real_inputs_raise_type_error(bad):
    with pytest.raises(TypeError, match="T must be real numbers"):
        thmc.stability_distance(bad, 1e7, 0.0)


def test_enum_arguments_accept_members_and_case_insensitive_names():
    ref = thmc.stability_distance(278.0, 10e6, 0.0, "geometric")
    assert thmc.stability_distance(278.0, 10e6, 0.0, thmc.Normalisation.geometric) == ref
    assert thmc.stability_distance(278.0, 10e6, 0.0, "GEOMETRIC") == ref
    with pytest.raises(TypeError):
        thmc.stability_distance(278.0, 10e6, 0.0, 2)
    zones = thmc.stability_zone(278.0, [1e6, 1e7], 0.0)
    assert zones.dtype == np.uint8 and list(zones == thmc.Zone.III) == [True, False]
    assert [thmc.Zone(z) for z in zones] == [thmc.Zone.III, thmc.Zone.I]
    assert int(thmc.BondStatus.broken) == 2 and thmc.FailureSide.compression == 1


def test_named_tuple_results_unpack_and_pickle():
    kn, ks, kr, kt = thmc.bond_stiffness(3e8, 0.3, 1e-4, 1e-4, 1e-6, 0.9)
    assert kn > ks > 0 and kr > kt > 0
    for obj in (thmc.bond_stiffness(3e8, 0.3, [1e-4, 2e-4], 1e-4, 1e-6, 0.9), thmc.stability(278.0, 1e7, 0.0),
                thmc.hydrate_properties(278.0, 1e7, 0.0), thmc.ContactParameters(), thmc.BondParameters(),
                thmc.weibull_size_effect(5.5)):
        back = pickle.loads(pickle.dumps(obj))
        assert type(back) is type(obj)
        assert repr(back) == repr(obj)
    assert thmc.BondStiffness._fields == ("kn", "ks", "kr", "kt")
