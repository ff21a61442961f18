"""Inputs outside the data the correlations were fitted on (docs/physics.md 17) are answered, with a
thmc.FittedRangeWarning per cause; inputs inside it give no warning."""
import warnings

import numpy as np
import pytest

import thmc


def kink(w):
    """T0(w) = 273 K / f(w) with f from eqs. 19/20, written out here."""
    x = w / 3.0
    return 273.0 / (1.0 + 0.00253 * x + 0.00059 * x * x)


def caught(call):
    with warnings.catch_warnings(record=True) as seen:
        warnings.simplefilter("always")
        result = call()
    return result, [w for w in seen if issubclass(w.category, thmc.FittedRangeWarning)]


def test_the_category_is_a_user_warning():
    assert issubclass(thmc.FittedRangeWarning, UserWarning)
    assert [c.name for c in thmc.Caveat] == ["salinity_above_data", "saline_ice_branch"]


@pytest.mark.parametrize("call", [
    lambda: thmc.hydrate_properties(278.0, 10e6, 3.0),
    lambda: thmc.stability_distance(np.linspace(kink(24.0) + 0.01, 290.0, 7), 10e6, 24.0),
    lambda: thmc.equilibrium_pressure(250.0, 0.0),  # pure water's ice branch is eq. 15, fitted
    lambda: thmc.salinity_factor(np.array([0.0, 3.0, 24.0])),
])
def test_inside_the_data_no_warning(call):
    _, found = caught(call)
    assert found == []


@pytest.mark.parametrize("call, cause", [
    (lambda: thmc.hydrate_properties(278.0, 10e6, 25.0), "salinity_above_data"),
    (lambda: thmc.salinity_factor(26.0), "salinity_above_data"),
    (lambda: thmc.equilibrium_temperature(10e6, 24.5), "salinity_above_data"),
    (lambda: thmc.hydrate_properties(kink(3.0) - 0.01, 10e6, 3.0), "saline_ice_branch"),
    (lambda: thmc.equilibrium_pressure(250.0, 3.0), "saline_ice_branch"),
    (lambda: thmc.stability(260.0, 10e6, 0.5), "saline_ice_branch"),
    (lambda: thmc.stability_zone(260.0, 10e6, 10.0), "saline_ice_branch"),
    (lambda: thmc.compressive_strength(260.0, 10e6, 10.0), "saline_ice_branch"),
    (lambda: thmc.solve_tensile_strength(260.0, 10e6, 10.0), "saline_ice_branch"),
])
def test_outside_the_data_one_warning_naming_the_cause(call, cause):
    result, found = caught(call)
    assert len(found) == 1, [str(w.message) for w in found]
    assert str(found[0].message).startswith(f"thmc: {cause}: "), str(found[0].message)
    assert found[0].filename == __file__  # reported at the caller's line
    assert np.all(np.isfinite(np.asarray(result[0] if isinstance(result, tuple) else result, dtype=float)))


def test_an_array_gives_one_warning_per_cause_not_per_element():
    T = np.full(1000, 250.0)
    w = np.where(np.arange(1000) % 2 == 0, 3.0, 25.0)
    _, found = caught(lambda: thmc.hydrate_properties(T, 10e6, w))
    assert sorted(str(x.message).split(":")[1].strip() for x in found) == ["saline_ice_branch", "salinity_above_data"]


def test_the_user_can_make_it_an_error_or_silence_it():
    with warnings.catch_warnings():
        warnings.simplefilter("error", thmc.FittedRangeWarning)
        with pytest.raises(thmc.FittedRangeWarning, match="salinity_above_data"):
            thmc.hydrate_properties(278.0, 10e6, 25.0)
    with warnings.catch_warnings():
        warnings.simplefilter("error")  # any other warning would fail
        warnings.simplefilter("ignore", thmc.FittedRangeWarning)  # the filter inserted last comes first
        thmc.hydrate_properties(278.0, 10e6, 25.0)
