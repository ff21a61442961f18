"""Seeded random-input harness for the thmc Python bindings.

Throws random arguments at every public function of the package: scalars and arrays of random dtypes
(floats of every width, big-endian, integers, bool, complex, object, strings), shapes (empty,
broadcastable or not), strides (non-contiguous views), NaN / inf / huge / subnormal values and raw bit
patterns, wrong types, and contact states / kinematics with random field values or wrong field dtypes.

The contract: every call either raises one of the documented exception types (ValueError, of which
thmc.InvalidArgument is one, or TypeError) or returns finite results. A crash, another exception or a
NaN / inf in a result is a finding. Two results may be +inf by definition: the envelope utilisation
of a collapsed envelope and the critical time step of a contact without stiffness. Contact steps of
states or kinematics outside moderate magnitudes may overflow (a known limitation of the state
checks): their non-finite results are counted, and are findings only with --strict.

    python python/tests/fuzz_bindings.py --seconds 60 --seed 1      # prints the findings, exit 1 if any
    python python/tests/fuzz_bindings.py --seed 1 --cases 20000        # a fixed set of cases
    python python/tests/fuzz_bindings.py --seed 1 --case 1234 --trace  # replay one case, printing the call
"""
import argparse
import math
import sys
import time
import traceback

import warnings

import numpy as np

import thmc

ALLOWED = (ValueError, TypeError)  # thmc.InvalidArgument is a ValueError

KINEMATICS_FIELDS = ("position_i", "position_j", "radius_i", "radius_j", "velocity_i", "velocity_j",
                     "angular_velocity_i", "angular_velocity_j")


def pack_unchecked(vals):
    """make_kinematics' packing without its checks: kinematics the step itself must refuse."""
    arrays = {n: np.asarray(v, dtype=float) for n, v in zip(KINEMATICS_FIELDS, vals)}
    shape = np.broadcast_shapes(*(a.shape if n.startswith("radius") else a.shape[:-1] for n, a in arrays.items()))
    out = np.empty(shape, dtype=thmc.kinematics_dtype)
    for n, a in arrays.items():
        out[n] = np.broadcast_to(a, shape if n.startswith("radius") else shape + (3,))
    return out
MODERATE_MAX, MODERATE_MIN = 1e50, 1e-100

# name -> (low, high) of the plausible range of each positional argument
RANGES = {
    "T": (150.0, 350.0), "P": (1e4, 2e8), "w": (0.0, 26.4), "alpha": (0.1, 100.0), "L": (0.0, 5.0),
    "xi": (-60.0, 60.0), "vref": (1e-6, 1e-3), "v": (1e-18, 1e-3), "m": (0.5, 50.0), "ratio": (0.1, 10.0),
    "r": (1e-5, 1e-3), "gap": (-2e-4, 2e-4), "lam": (0.0, 1.0), "mcri": (0.0, 0.5), "rb": (0.0, 1e-3),
    "bw": (1e-6, 2e-3), "D": (1e-5, 2e-3), "E": (1e6, 1e10), "nu": (-1.0, 0.5), "n": (1.0, 100.0),
    "mm": (1e-4, 10.0), "floor": (1e-3, 1.0), "k": (0.0, 1e8), "st": (0.0, 1e8), "sc": (0.0, 1e9),
    "Fn": (-1e3, 1e3), "Fs": (0.0, 1e3), "M": (0.0, 1.0), "vv": (1e-13, 1e-8), "S": (0.0, 1.0),
    "mass": (1e-12, 1e-3), "inertia": (1e-20, 1e-9), "lever": (1e-5, 1e-3),
}

# function -> plausible ranges of its positional arguments; keyword options drawn separately
FUNCTIONS = {
    "salinity_factor": ["w"], "kink_temperature": ["w"], "equilibrium_pressure": ["T", "w"],
    "equilibrium_temperature": ["P", "w"], "zone_boundary_pressure": ["T", "w"], "stability_zone": ["T", "P", "w"],
    "stability": ["T", "P", "w"], "stability_distance": ["T", "P", "w"], "peak_deviator_stress": ["L"],
    "secant_modulus": ["L"], "compressive_strength": ["T", "P", "w", "alpha"],
    "tensile_strength": ["T", "P", "w", "alpha"], "solve_tensile_strength": ["T", "P", "w", "alpha"],
    "wright_omega": ["xi"], "weibull_strength_ratio": ["vref", "v", "m"],
    "weibull_modulus_from_ratio": ["ratio", "vref", "v"], "hydrate_properties": ["T", "P", "w"],
    "bond_radius": ["r", "r", "lam"], "bond_width": ["r", "r", "lam"], "cap_height": ["r", "rb"],
    "lens_cap_height": ["r", "r", "gap"], "equivalent_diameter": ["r", "r"], "slenderness": ["gap", "bw"],
    "diameter_ratio": ["D", "bw"], "bond_geometry": ["r", "r", "gap", "lam"], "bond_volume": ["r", "r", "gap", "lam"],
    "hydrate_volume": ["r", "r", "gap", "lam"], "forms_bond": ["r", "r", "gap", "lam", "mcri"],
    "bond_stiffness": ["E", "nu", "r", "r", "gap", "lam", "floor"], "normal_stiffness_factor": ["n", "mm"],
    "rolling_stiffness_factor": ["n", "mm"], "bond_shear_stiffness": ["k", "nu"],
    "bond_twisting_stiffness": ["k", "nu"], "bond_resistances": ["st", "sc", "rb"],
}
ENVELOPE = ["envelope_discriminant", "shear_resistance", "rolling_resistance", "twisting_resistance"]
ENVELOPE_LOADS = ["is_broken", "envelope_check"]
OPTIONS = {"normalisation": ["published", "exact", "geometric", "euclid", thmc.Normalisation.exact, 7, None],
           "curve": ["paper", "moridis", "nist", thmc.EquilibriumCurve.moridis, 3],
           "solver": ["closed_form", "newton", "bisection", "brent", "secant", thmc.TensileSolver.brent, -1],
           "tensile_solver": ["closed_form", "newton", "brent", "guess"]}
TAKES = {"stability": ["normalisation"], "stability_distance": ["normalisation"],
         "compressive_strength": ["normalisation"], "tensile_strength": ["normalisation"],
         "solve_tensile_strength": ["normalisation", "solver"], "equilibrium_pressure": ["curve"],
         "equilibrium_temperature": ["curve"], "hydrate_properties": ["normalisation", "tensile_solver"]}
MODELS = ["full", "particle_only", "all", "bonded", "", 3]
INF_OK = {"envelope_check.utilisation", "critical_time_step"}


class Finding(Exception):
    pass


class Gen:
    """Random arguments from one numpy Generator."""

    def __init__(self, rng):
        self.rng = rng

    def plausible(self, lo, hi, shape=()):
        u = self.rng.random(shape)
        if lo > 0 and hi > lo and self.rng.random() < 0.5:
            return lo * (hi / lo) ** u
        return lo + (hi - lo) * u

    def special(self, shape=()):
        values = np.array([0.0, -0.0, np.nan, np.inf, -np.inf, 5e-324, -5e-324, 2.2e-308, 1.8e308, -1.8e308, 1e300,
                           1e-300, 3.4e38, 1.0, -1.0])
        return self.rng.choice(values, size=shape)

    def bits(self, shape=()):
        n = int(np.prod(shape)) if shape else 1
        raw = np.frombuffer(self.rng.bytes(8 * n), dtype=np.float64).copy()
        return raw.reshape(shape) if shape else float(raw[0])

    def shape(self):
        return [(), (0,), (1,), (3,), (4,), (3, 1), (1, 4), (2, 3), (2, 0), (2, 1, 3), (5,)][self.rng.integers(11)]

    def view(self, a):
        """Sometimes a non-contiguous, transposed, big-endian or differently typed copy of a."""
        a = np.asarray(a)
        c = self.rng.integers(10)
        if c == 0 and a.ndim >= 1:  # strided: every other element of a doubled array
            b = np.repeat(a, 2, axis=-1)
            return b[..., ::2]
        if c == 1 and a.ndim >= 2:
            return np.ascontiguousarray(a.T).T
        if c == 2:
            return a.astype(">f8")
        if c == 3:
            return a.astype(np.float32)
        if c == 4:
            return a.astype(np.float16)
        if c == 5:
            with np.errstate(all="ignore"):
                return a.astype(np.int64) if np.all(np.isfinite(a)) else a
        if c == 6 and a.ndim >= 1:
            return a[::-1]
        return a

    def junk(self):
        choices = [None, "3.0", "abc", b"\x00\x01", [1.0, "x"], [[1.0], [2.0, 3.0]], {"a": 1}, object(), 1j,
                   np.array([1 + 2j]), np.array(["1.0", "2.0"]), np.array([1.0, 2.0], dtype=object),
                   np.array([True, False]), np.zeros((2, 2, 2, 2, 2, 2)), np.datetime64("2020-01-01"),
                   np.array([1, 2], dtype=np.uint8), 10 ** 400, -(10 ** 30), np.empty((0, 3)),
                   np.zeros(3, dtype=[("a", "f8")])]
        return choices[self.rng.integers(len(choices))]

    def argument(self, kind):
        lo, hi = RANGES[kind]
        c = self.rng.random()
        if c < 0.45:
            return float(self.plausible(lo, hi))
        if c < 0.75:
            return self.view(self.plausible(lo, hi, self.shape()))
        if c < 0.85:
            a = self.plausible(lo, hi, self.shape())
            if a.size:
                a.flat[self.rng.integers(a.size)] = self.special()
            return self.view(a)
        if c < 0.92:
            return self.special(self.shape()) if self.rng.random() < 0.5 else float(self.special())
        if c < 0.96:
            return self.bits(self.shape())
        return self.junk()


def check_finite(what, value, strict=True):
    """Every float in a result finite; returns normally or raises Finding."""
    if isinstance(value, tuple):
        fields = getattr(value, "_fields", None)
        for i, v in enumerate(value):
            name = f"{what}.{fields[i]}" if fields else f"{what}[{i}]"
            check_finite(name, v, strict)
        return
    if isinstance(value, (bool, int, str, type(None))) or isinstance(value, np.dtype):
        return
    a = np.asarray(value)
    if a.dtype.names:
        for name in a.dtype.names:
            check_finite(f"{what}.{name}", a[name], strict)
        return
    if a.dtype.kind in "fc":
        bad = ~np.isfinite(a)
        if what in INF_OK or what.split("[")[0] in INF_OK:
            bad = np.isnan(a)
        if np.any(bad) and strict:
            raise Finding(f"{what}: non-finite result {a[bad].ravel()[:4]}")
    elif a.dtype.kind == "O":
        raise Finding(f"{what}: object array in a result")


def moderate(*arrays):
    """Every number of the arrays (fields of structured ones, nested included) moderate in magnitude."""
    for a in arrays:
        a = np.asarray(a)
        if a.dtype.names:
            if not moderate(*(a[n] for n in a.dtype.names)):
                return False
            continue
        if a.dtype.kind not in "fiu":
            continue
        x = np.abs(a.astype(np.float64))
        if np.any(x > MODERATE_MAX) or np.any((x > 0) & (x < MODERATE_MIN)):
            return False
    return True


class Harness:
    def __init__(self, seed, strict=False, trace=False):
        self.seed = seed
        self.strict = strict
        self.trace = trace
        self.counts = {"calls": 0, "raised": 0, "returned": 0, "overflow_skipped": 0}
        self.findings = []
        R = thmc.bond_resistances(5e6, 400e6, 9e-5)
        self.resistances = R
        self.hydrate = thmc.hydrate_properties(278.0, 10e6, 3.0)

    # ---- one case: a description and a thunk ----
    def case(self, index):
        rng = np.random.default_rng([self.seed, index])
        g = Gen(rng)
        c = rng.integers(10)
        if c < 5:
            name = list(FUNCTIONS)[rng.integers(len(FUNCTIONS))]
            args = [g.argument(k) for k in FUNCTIONS[name]]
            if rng.random() < 0.05 and args:  # a missing or an extra argument
                args = args[:-1] if rng.random() < 0.5 else args + [1.0]
            kwargs = {}
            for opt in TAKES.get(name, []):
                if rng.random() < 0.5:
                    kwargs[opt] = OPTIONS[opt][rng.integers(len(OPTIONS[opt]))]
            if name == "hydrate_properties" and rng.random() < 0.3:
                kwargs["size_effect"] = self.size_effect(g)
                kwargs["bond_volume"] = g.argument("v")
            return name, (lambda: getattr(thmc, name)(*args, **kwargs)), (args, kwargs)
        if c == 5:
            return self.envelope_case(g)
        if c == 6:
            return self.saturation_case(g)
        if c == 7:
            return self.parameter_case(g)
        return self.law_case(g)

    def size_effect(self, g):
        c = g.rng.integers(5)
        if c == 0:
            return None
        if c == 1:
            return float(g.plausible(0.1, 100))
        try:
            if c == 2:
                return thmc.constant_size_effect(g.argument("alpha") if g.rng.random() < 0.3 else 30.0)
            if c == 3:
                return thmc.weibull_size_effect(float(g.plausible(0.5, 50)))
        except ALLOWED:
            return None
        return g.junk()

    def resistances_arg(self, g):
        c = g.rng.integers(5)
        if c == 0:
            return self.resistances
        if c == 1:
            return (g.argument("Fs"), g.argument("Fs"), g.argument("rb"))
        if c == 2:
            return thmc.BondResistances(g.argument("Fs"), g.argument("Fs"), g.argument("rb"))
        if c == 3:
            return g.junk()
        return (1.0, 2.0)

    def envelope_case(self, g):
        names = ENVELOPE + ENVELOPE_LOADS
        name = names[g.rng.integers(len(names))]
        r = self.resistances_arg(g)
        if name in ENVELOPE:
            args = [g.argument("Fn"), r]
        else:
            args = [g.argument("Fn"), g.argument("Fs"), g.argument("M"), g.argument("M"), r]
        return name, (lambda: getattr(thmc, name)(*args)), (args, {})

    def saturation_case(self, g):
        name = ["hydrate_saturation", "solve_radius_multiplier"][g.rng.integers(2)]
        shape = g.shape()
        r1, r2 = g.view(g.plausible(1e-5, 1e-3, shape)), g.view(g.plausible(1e-5, 1e-3, shape))
        gap = g.argument("gap") if g.rng.random() < 0.3 else g.view(g.plausible(-1e-4, 1e-4, shape))
        vv = g.argument("vv") if g.rng.random() < 0.2 else float(g.plausible(1e-13, 1e-8))
        if name == "hydrate_saturation":
            args = [r1, r2, gap, vv, float(g.plausible(0.01, 1.0)) if g.rng.random() < 0.8 else g.argument("lam")]
            kwargs = {"m_cri": g.argument("mcri")} if g.rng.random() < 0.3 else {}
        else:
            args = [r1, r2, gap, vv, float(g.plausible(0.0, 1.0)) if g.rng.random() < 0.8 else g.argument("S")]
            kwargs = {}
            if g.rng.random() < 0.3:
                kwargs["tolerance"] = float(g.plausible(1e-12, 1e-2)) if g.rng.random() < 0.7 else g.argument("S")
            if g.rng.random() < 0.3:
                kwargs["max_iterations"] = [0, 1, 5, 200, -3, 2 ** 40, 1.5][g.rng.integers(7)]
        return name, (lambda: getattr(thmc, name)(*args, **kwargs)), (args, kwargs)

    def parameter_case(self, g):
        c = g.rng.integers(6)
        value = g.argument("E") if g.rng.random() < 0.5 else float(g.special())
        if c == 0:
            key = ["youngs_modulus", "stiffness_ratio", "rolling_coefficient", "crushing_coefficient", "friction",
                   "bogus"][g.rng.integers(6)]
            return "ParticleParameters", (lambda: thmc.ParticleParameters(**{key: value}).validate()), ({key: value},)
        if c == 1:
            return "ContactParameters", (lambda: thmc.ContactParameters(
                bond=thmc.BondParameters(poisson_ratio=value)).validate()), (value,)
        if c == 2:
            key = ["radius_multiplier", "critical_slenderness", "slenderness_floor", "poisson_ratio"][g.rng.integers(4)]
            return "BondParameters", (lambda: thmc.BondParameters(**{key: value}).validate()), ({key: value},)
        if c == 3:
            kind = ["constant", "weibull", "power", thmc.SizeEffectKind.weibull, 5][g.rng.integers(5)]
            return "SizeEffect", (lambda: thmc.SizeEffect(kind=kind, alpha=value, weibull_modulus=value).validate()), (
                kind, value)
        if c == 4:
            r1, r2, gap = g.argument("r"), g.argument("r"), g.argument("gap")
            hydrate = self.hydrate if g.rng.random() < 0.7 else self.hydrate._replace(
                youngs_modulus=g.argument("E"), tensile_strength=g.argument("st"))
            bond = None if g.rng.random() < 0.5 else self.bond_parameters(g)
            return "bond_properties", (lambda: thmc.bond_properties(r1, r2, gap, hydrate, bond)), (r1, r2, gap, bond)
        return "alpha_s", (lambda: thmc.alpha_s(self.size_effect(g), g.argument("v"))), ()

    def bond_parameters(self, g):
        try:
            return thmc.BondParameters(radius_multiplier=float(g.plausible(0.01, 1.0)),
                                       critical_slenderness=float(g.plausible(0.0, 0.5)),
                                       slenderness_floor=float(g.plausible(1e-3, 1.0)))
        except ALLOWED:
            return None

    # ---- the contact law ----
    def fill_fields(self, g, a):
        """Random values in some fields of a structured array (nested structs included)."""
        for name in a.dtype.names:
            field = a[name]
            if field.dtype.names:
                self.fill_fields(g, field)
                continue
            if g.rng.random() < 0.6:
                continue
            if field.dtype.kind == "f":
                c = g.rng.random()
                if c < 0.6:
                    field[...] = g.plausible(-1e-3, 1e-3, field.shape)
                elif c < 0.8:
                    field[...] = g.special(field.shape)
                else:
                    field[...] = g.bits(field.shape)
            else:
                info = np.iinfo(field.dtype)
                field[...] = g.rng.integers(max(info.min, -4), min(info.max, 8), size=field.shape)

    def random_state(self, g, model, shape):
        s = thmc.contact_state(model, shape)
        self.fill_fields(g, s)
        return s

    def random_kinematics(self, g, shape):
        full = shape + (3,)
        ri, rj = g.plausible(2e-5, 1e-3, shape), g.plausible(2e-5, 1e-3, shape)
        d = g.rng.normal(size=full)
        d /= np.linalg.norm(d, axis=-1, keepdims=True) + 1e-300
        xi = g.plausible(-1e-3, 1e-3, full)
        xj = xi + d * ((ri + rj) * (1 + g.plausible(-0.3, 0.3, shape)))[..., None]
        vals = [xi, xj, ri, rj, g.plausible(-1, 1, full), g.plausible(-1, 1, full), g.plausible(-1e3, 1e3, full),
                g.plausible(-1e3, 1e3, full)]
        if g.rng.random() < 0.2:
            i = g.rng.integers(len(vals))
            vals[i] = np.asarray(vals[i]).copy()
            if vals[i].size:
                vals[i].flat[g.rng.integers(vals[i].size)] = g.special()
        if g.rng.random() < 0.2:
            vals = [g.view(v) for v in vals]
        try:
            return thmc.make_kinematics(*vals)
        except ALLOWED:  # refused at packing (a special value): packed unchecked, for the step to refuse
            return pack_unchecked(vals)

    def law_case(self, g):
        model = MODELS[g.rng.integers(3)] if g.rng.random() < 0.95 else MODELS[g.rng.integers(len(MODELS))]
        shape = [(), (3,), (2, 2), (0,)][g.rng.integers(4)]
        params = thmc.ContactParameters()
        if g.rng.random() < 0.2:
            try:
                params = thmc.ContactParameters(
                    particle=thmc.ParticleParameters(youngs_modulus=float(g.plausible(1e6, 1e11)),
                                                     friction=float(g.plausible(0.0, 1.0))),
                    bond=thmc.BondParameters(poisson_ratio=float(g.plausible(-0.9, 0.5))))
            except ALLOWED:
                pass
        c = g.rng.integers(9)
        try:
            states = self.random_state(g, model, shape)
        except ALLOWED:
            return "contact_state", (lambda: thmc.contact_state(model, shape)), (model, shape)
        if model in ("full", "all") and g.rng.random() < 0.5:
            try:
                props = thmc.bond_properties(1e-4, 1e-4, 0.0, self.hydrate)
                states = thmc.create_bond(states, props, self.hydrate.youngs_modulus)
            except ALLOWED:
                pass
        kin = self.random_kinematics(g, shape)
        if g.rng.random() < 0.1:  # a look-alike dtype: same names, float32 fields
            kin = np.zeros(kin.shape, [(n, "f4", kin.dtype[n].shape) for n in kin.dtype.names])
        if g.rng.random() < 0.05:  # same names, every field a float64 scalar
            states = np.zeros(states.shape, [(n, "f8") for n in states.dtype.names])
        dt = float(g.plausible(1e-9, 1e-6)) if g.rng.random() < 0.8 else g.argument("T")
        skip = not moderate(states, kin)
        if c == 0:
            thunk = lambda: thmc.step(params, states[()] if shape == () else states, kin[()] if shape == () else kin,
                                      dt, int(g.rng.integers(0, 100)))
            return "step", thunk, (model, shape), skip
        if c in (1, 2):
            return "step_batch", (lambda: thmc.step_batch(params, np.atleast_1d(states), np.atleast_1d(kin), dt)), (
                model, shape), skip
        if c == 3:
            props = thmc.bond_properties(1e-4, 1e-4, 0.0, self.hydrate)
            if g.rng.random() < 0.3:
                props = props._replace(normal_stiffness=g.argument("k"), tensile_resistance=g.argument("Fs"))
            return "create_bond", (lambda: thmc.create_bond(states, props, g.argument("E"))), (model, shape), skip
        if c == 4:
            hydrate = self.hydrate if g.rng.random() < 0.5 else thmc.hydrate_properties(
                float(g.plausible(250, 300)), float(g.plausible(1e5, 3e7)), float(g.plausible(0, 26.4)))
            return "update_environment", (lambda: thmc.update_environment(states, hydrate)), (model, shape), skip
        if c == 5:
            return "bonded", (lambda: thmc.bonded(states)), (model, shape)
        if c == 6:
            gap = g.argument("gap")
            return "contact_stiffness", (lambda: thmc.contact_stiffness(params, states, g.argument("r"),
                                                                        g.argument("r"), gap)), (model, shape), skip
        if c == 7:
            ri, rj = g.argument("r"), g.argument("r")
            return "particle_stiffness", (lambda: thmc.particle_stiffness(params.particle, ri, rj)), (ri, rj)
        k = thmc.ContactStiffness(g.argument("k"), g.argument("k"), g.argument("k"), g.argument("k"))
        bodies = [g.argument(n) for n in ("mass", "inertia", "lever", "mass", "inertia", "lever")]
        return "critical_time_step", (lambda: thmc.critical_time_step(k, *bodies)), (k, bodies)

    # ---- running ----
    def run_case(self, index):
        made = self.case(index)
        name, thunk, described = made[0], made[1], made[2]
        skip = len(made) > 3 and made[3]
        if self.trace:
            print(f"case {index}: {name} {described!r:.2000}", file=sys.stderr, flush=True)
        self.counts["calls"] += 1
        try:
            with np.errstate(all="ignore"):
                result = thunk()
        except ALLOWED as e:
            self.counts["raised"] += 1
            if isinstance(e, thmc.InvalidArgument) and not str(e).startswith("thmc: invalid "):
                raise Finding(f"{name}: InvalidArgument message not 'thmc: invalid ...': {e}")
            return
        except Finding:
            raise
        except Exception as e:  # noqa: BLE001 - anything else is a finding
            raise Finding(f"{name}: {type(e).__name__}: {e}\n{traceback.format_exc()}")
        self.counts["returned"] += 1
        if name == "critical_time_step":
            check_finite(name, result)
            return
        try:
            check_finite(name, result)
        except Finding:
            if skip and not self.strict:
                self.counts["overflow_skipped"] += 1
                return
            raise

    def run(self, seconds=None, cases=None, first=0):
        start = time.monotonic()
        index = first
        while True:
            if cases is not None and index >= first + cases:
                break
            if seconds is not None and time.monotonic() - start >= seconds:
                break
            try:
                self.run_case(index)
            except Finding as f:
                self.findings.append((index, str(f)))
            index += 1
        return self.findings


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("--seconds", type=float, default=10.0)
    p.add_argument("--seed", type=int, default=1)
    p.add_argument("--case", type=int, default=None, help="run only this case")
    p.add_argument("--cases", type=int, default=None, help="run cases 0 .. N-1 (instead of --seconds)")
    p.add_argument("--strict", action="store_true", help="overflow of extreme contact states is a finding too")
    p.add_argument("--trace", action="store_true", help="print every call before making it")
    a = p.parse_args(argv)
    warnings.simplefilter("ignore", RuntimeWarning)  # casts of random values overflow on purpose
    h = Harness(a.seed, strict=a.strict, trace=a.trace)
    if a.case is not None:
        findings = h.run(cases=1, first=a.case)
    elif a.cases is not None:
        findings = h.run(cases=a.cases)
    else:
        findings = h.run(seconds=a.seconds)
    c = h.counts
    print(f"fuzz_bindings: seed {a.seed}: {c['calls']} calls, {c['raised']} raised, {c['returned']} returned, "
          f"{c['overflow_skipped']} overflow results of extreme contact states skipped, {len(findings)} findings")
    for index, text in findings[:20]:
        print(f"  case {index}: {text}")
    if findings:
        print(f"replay: python {sys.argv[0]} --seed {a.seed} --case N --trace")
    return 1 if findings else 0


if __name__ == "__main__":
    sys.exit(main())
