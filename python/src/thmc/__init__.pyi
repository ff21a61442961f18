# Type stubs of the thmc package (the API is the C++ extension thmc._core, re-exported here).
# Array arguments accept anything numpy converts to real numbers and broadcast together; results are
# Python scalars when every argument is a scalar, float64 arrays (uint8 codes for enums, bool for
# flags) otherwise. SI units (Pa, K, m, N, N/m, N m/rad); salinity w in wt% NaCl.
import enum
from typing import Any, NamedTuple, Optional, Tuple, Union

import numpy as np
import numpy.typing as npt

__version__: str
paper_alpha_s: float  # the paper's constant size-effect factor alpha_s [-] (eq. 23), every default

_Array = npt.ArrayLike
_Float = Union[float, npt.NDArray[np.float64]]
_Bool = Union[bool, npt.NDArray[np.bool_]]
_Int = Union[int, npt.NDArray[np.int32]]

class InvalidArgument(ValueError):
    """Invalid input: the message names the parameter, its value and unit and the requirement."""
    parameter: str
    value: Optional[float]
    index: Optional[Tuple[int, ...]]

class FittedRangeWarning(UserWarning):
    """An accepted input outside the data the correlations were fitted on (docs/physics.md 17)."""

# ---- enums (arrays of them are uint8 codes) ----
class Zone(enum.IntEnum):
    I = 0
    II = 1
    III = 2

class Normalisation(enum.IntEnum):
    published = 0
    exact = 1
    geometric = 2

class TensileSolver(enum.IntEnum):
    closed_form = 0
    newton = 1
    bisection = 2
    brent = 3

class SizeEffectKind(enum.IntEnum):
    constant = 0
    weibull = 1

class FailureSide(enum.IntEnum):
    tension = 0
    compression = 1

class FailureTerm(enum.IntEnum):
    normal = 0
    shear = 1
    rolling = 2
    twisting = 3

class BondStatus(enum.IntEnum):
    none = 0
    intact = 1
    broken = 2

class RootStatus(enum.IntEnum):
    converged = 0
    max_iterations = 1
    not_bracketed = 2

class RadiusMultiplierStatus(enum.IntEnum):
    converged = 0
    inside_jump = 1
    resolution_limit = 2
    max_iterations = 3
    unreachable = 4

class Caveat(enum.IntEnum):
    salinity_above_data = 0
    saline_ice_branch = 1

class EquilibriumCurve(enum.IntEnum):
    paper = 0
    moridis = 1

_Normalisation = Union[str, Normalisation]
_Curve = Union[str, EquilibriumCurve]
_Solver = Union[str, TensileSolver]
_ZoneOut = Union[Zone, npt.NDArray[np.uint8]]

# ---- result types (named tuples of scalars or arrays) ----
class Stability(NamedTuple):
    distance: _Float  # L [-]
    zone: _ZoneOut

class TensileSolution(NamedTuple):
    tensile_strength: _Float  # sigma_t [Pa]
    failure_stress: _Float  # s [Pa]
    zone: _ZoneOut
    iterations: _Int
    status: Union[RootStatus, npt.NDArray[np.uint8]]

class HydrateProperties(NamedTuple):
    youngs_modulus: _Float  # E_b [Pa]
    compressive_strength: _Float  # sigma_c [Pa]
    tensile_strength: _Float  # sigma_t [Pa]
    stability_distance: _Float  # L [-]
    zone: _ZoneOut

class BondGeometry(NamedTuple):
    bond_radius: _Float  # [m]
    bond_width: _Float  # [m]
    cap_height_1: _Float  # [m]
    cap_height_2: _Float  # [m]
    lens_cap_height_1: _Float  # [m]
    lens_cap_height_2: _Float  # [m]
    centre_distance: _Float  # [m]
    rim_height: _Float  # [m]
    equivalent_diameter: _Float  # [m]
    slenderness: _Float  # [-]
    diameter_ratio: _Float  # [-]

class BondStiffness(NamedTuple):
    kn: _Float  # K_nb [N/m]
    ks: _Float  # K_sb [N/m]
    kr: _Float  # K_rb [N m/rad]
    kt: _Float  # K_tb [N m/rad]

class BondResistances(NamedTuple):
    tensile: _Float  # R_nt [N]
    compressive: _Float  # R_nc [N]
    bond_radius: _Float  # R_b [m]

class EnvelopeResult(NamedTuple):
    utilisation: _Float  # [-]
    broken: _Bool
    side: Union[FailureSide, npt.NDArray[np.uint8]]
    dominant: Union[FailureTerm, npt.NDArray[np.uint8]]

class SaturationResult(NamedTuple):
    saturation: float  # S_MH [-]
    hydrate_volume: float  # [m^3]
    bonded_pairs: int

class RadiusMultiplierResult(NamedTuple):
    lambda_: float
    achieved_saturation: float
    bonded_pairs: int
    iterations: int
    status: RadiusMultiplierStatus
    lambda_below: float
    saturation_below: float
    lambda_above: float
    saturation_above: float

class BondProperties(NamedTuple):
    normal_stiffness: _Float  # K_nb [N/m]
    rolling_stiffness: _Float  # K_rb [N m/rad]
    tensile_resistance: _Float  # R_nt [N]
    compressive_resistance: _Float  # R_nc [N]
    bond_radius: _Float  # R_b [m]

class ParticleStiffness(NamedTuple):
    normal: _Float  # [N/m]
    shear: _Float  # [N/m]
    rolling: _Float  # [N m/rad]
    twisting: _Float  # [N m/rad]
    contact_radius: _Float  # [m]

class ContactStiffness(NamedTuple):
    normal: _Float  # [N/m]
    shear: _Float  # [N/m]
    rolling: _Float  # [N m/rad]
    twisting: _Float  # [N m/rad]

class ContactForces(NamedTuple):
    force_i: npt.NDArray[np.float64]  # [N], shape (..., 3)
    bond_force_i: npt.NDArray[np.float64]  # [N]
    torque_i: npt.NDArray[np.float64]  # [N m]
    torque_j: npt.NDArray[np.float64]  # [N m]

# ---- phase equilibrium and stability (eqs. 15-22) ----
def salinity_factor(w: _Array) -> _Float:
    """f(w) [-] (eqs. 19/20)."""
def kink_temperature(w: _Array) -> _Float:
    """T0(w) = 273 K / f(w) [K]."""
def equilibrium_pressure(T: _Array, w: _Array, curve: _Curve = "paper") -> _Float:
    """P_eq [Pa] at T [K], w [wt%] (eqs. 15/18; curve 'paper' or 'moridis')."""
def equilibrium_temperature(P: _Array, w: _Array, curve: _Curve = "paper") -> _Float:
    """T_eq [K] at P [Pa], w [wt%]."""
def zone_boundary_pressure(T: _Array, w: _Array) -> _Float:
    """Pressure [Pa] on the Zone I / II boundary at T [K]."""
def stability_zone(T: _Array, P: _Array, w: _Array) -> _ZoneOut:
    """Zone of (T [K], P [Pa], w [wt%]) (eqs. 21/22)."""
def stability(T: _Array, P: _Array, w: _Array, normalisation: _Normalisation = "geometric") -> Stability:
    """L [-] and zone (eqs. 21/22)."""
def stability_distance(T: _Array, P: _Array, w: _Array, normalisation: _Normalisation = "geometric") -> _Float:
    """L [-] (eqs. 21/22); normalisation 'geometric' (default), 'published' or 'exact'."""

# ---- strength and modulus (eqs. 16, 17, 23, 24) ----
def peak_deviator_stress(L: _Array) -> _Float:
    """q_max = 69.38 MPa L [Pa] (eq. 16)."""
def secant_modulus(L: _Array) -> _Float:
    """E50 = 888.78 MPa L + 150.49 MPa [Pa] (eq. 17)."""
def compressive_strength(T: _Array, P: _Array, w: _Array, alpha_s: _Array = 30.0,
                         normalisation: _Normalisation = "geometric") -> _Float:
    """sigma_c [Pa] (eq. 23)."""
def tensile_strength(T: _Array, P: _Array, w: _Array, alpha_s: _Array = 30.0,
                     normalisation: _Normalisation = "geometric") -> _Float:
    """sigma_t [Pa] (eq. 23)."""
def solve_tensile_strength(T: _Array, P: _Array, w: _Array, alpha_s: _Array = 30.0,
                           normalisation: _Normalisation = "geometric",
                           solver: _Solver = "closed_form") -> TensileSolution:
    """sigma_t, s, zone, iterations, status (eq. 23)."""
def wright_omega(xi: _Array) -> _Float:
    """omega with omega + ln omega = xi [-]."""
def reference_cylinder_volume() -> float:
    """50 mm x 75 mm cylinder [m^3] (eq. 24)."""
def weibull_strength_ratio(reference_volume: _Array, volume: _Array, weibull_modulus: _Array) -> _Float:
    """(v_ref / v)^(1/m) [-] (eq. 24)."""
def weibull_modulus_from_ratio(ratio: _Array, reference_volume: _Array, volume: _Array) -> _Float:
    """m = ln(v_ref / v) / ln(ratio) [-]."""

class SizeEffect:
    """alpha_s of eq. 23: constant or Weibull (eq. 24)."""
    kind: SizeEffectKind
    alpha: float  # [-]
    weibull_modulus: float  # [-]
    reference_volume: float  # [m^3]
    def __init__(self, kind: Union[str, SizeEffectKind] = "constant", alpha: float = 30.0,
                 weibull_modulus: float = 0.0, reference_volume: float = ...) -> None: ...
    def validate(self) -> None: ...

def constant_size_effect(alpha: float = 30.0) -> SizeEffect: ...
def weibull_size_effect(weibull_modulus: float, reference_volume: float = ...) -> SizeEffect: ...
def alpha_s(size_effect: Union[SizeEffect, float, None], bond_volume: _Array = 0.0) -> _Float:
    """alpha_s [-] for a bond of volume [m^3]."""
def hydrate_properties(T: _Array, P: _Array, w: _Array, normalisation: _Normalisation = "geometric",
                       size_effect: Union[SizeEffect, float, None] = None, tensile_solver: _Solver = "closed_form",
                       bond_volume: _Array = 0.0) -> HydrateProperties:
    """E_b, sigma_c, sigma_t [Pa], L, zone from T [K], P [Pa], w [wt%] (eqs. 17, 21-24)."""

# ---- bond geometry, volume, creation, saturation (eqs. 10-14) ----
def bond_radius(r1: _Array, r2: _Array, lam: _Array) -> _Float:
    """R_b = lambda min(r1, r2) [m]."""
def bond_width(r1: _Array, r2: _Array, lam: _Array) -> _Float:
    """w_MH = 2 R_b [m]."""
def cap_height(r: _Array, bond_radius: _Array) -> _Float:
    """h = r - sqrt(r^2 - R_b^2) [m] (eq. 11)."""
def lens_cap_height(r_own: _Array, r_other: _Array, gap: _Array) -> _Float:
    """Cap height in the overlap lens [m] (eq. 13)."""
def equivalent_diameter(r1: _Array, r2: _Array) -> _Float:
    """D_b = 4 r1 r2 / (r1 + r2) [m]."""
def slenderness(gap: _Array, bond_width: _Array) -> _Float:
    """m = g / w_MH [-]."""
def diameter_ratio(equivalent_diameter: _Array, bond_width: _Array) -> _Float:
    """n = D_b / w_MH [-]."""
def bond_geometry(r1: _Array, r2: _Array, gap: _Array, lam: _Array) -> BondGeometry: ...
def bond_volume(r1: _Array, r2: _Array, gap: _Array, lam: _Array) -> _Float:
    """Hydrate volume of a bond [m^3] (eqs. 10-13); gap = centre distance - r1 - r2 [m]."""
def hydrate_volume(r1: _Array, r2: _Array, gap: _Array, lam: _Array) -> _Float:
    """Same as bond_volume [m^3]."""
def forms_bond(r1: _Array, r2: _Array, gap: _Array, lam: _Array, m_cri: _Array = 0.05) -> _Bool:
    """g <= m_cri w_MH."""
def hydrate_saturation(r1: _Array, r2: _Array, gap: _Array, void_volume: float, lam: float,
                       m_cri: float = 0.05) -> SaturationResult:
    """S_MH (eq. 14) of the pairs (r1, r2, gap) [m] in a void volume [m^3]."""
def solve_radius_multiplier(r1: _Array, r2: _Array, gap: _Array, void_volume: float, target_saturation: float,
                            m_cri: float = 0.05, tolerance: float = 1e-9,
                            max_iterations: int = 200) -> RadiusMultiplierResult:
    """lambda for a target S_MH (eq. 14)."""

# ---- bond stiffness (Table 2 bottom) ----
def bond_stiffness(E_b: _Array, nu_b: _Array, r1: _Array, r2: _Array, gap: _Array, lam: _Array,
                   m_floor: _Array = 0.05) -> BondStiffness:
    """kn, ks [N/m], kr, kt [N m/rad]; E_b [Pa], radii and gap [m]."""
def normal_stiffness_factor(n: _Array, m: _Array) -> _Float:
    """K_nb / (E_b w_MH) for equal spheres [-]."""
def rolling_stiffness_factor(n: _Array, m: _Array) -> _Float:
    """K_rb / (E_b w_MH^3) for equal spheres [-]."""
def bond_shear_stiffness(normal_stiffness: _Array, nu_b: _Array) -> _Float:
    """K_sb = K_nb / (2 (1 + nu_b)) [N/m]."""
def bond_twisting_stiffness(rolling_stiffness: _Array, nu_b: _Array) -> _Float:
    """K_tb = K_rb / (1 + nu_b) [N m/rad]."""

# ---- failure envelope (eqs. 5-9) ----
_Resistances = Union[BondResistances, Tuple[Any, Any, Any], Any]
def bond_resistances(tensile_strength: _Array, compressive_strength: _Array, bond_radius: _Array) -> BondResistances:
    """R_nt, R_nc [N] (eqs. 6a,b)."""
def envelope_discriminant(normal_force: _Array, resistances: _Resistances) -> _Float:
    """S [N^2] (eqs. 7-9)."""
def shear_resistance(normal_force: _Array, resistances: _Resistances) -> _Float:
    """R_s [N] (eq. 7)."""
def rolling_resistance(normal_force: _Array, resistances: _Resistances) -> _Float:
    """R_r [N m] (eq. 8)."""
def twisting_resistance(normal_force: _Array, resistances: _Resistances) -> _Float:
    """R_t [N m] (eq. 9)."""
def is_broken(normal_force: _Array, shear_force: _Array, rolling_moment: _Array, twisting_moment: _Array,
              resistances: _Resistances) -> _Bool:
    """Eq. 5."""
def envelope_check(normal_force: _Array, shear_force: _Array, rolling_moment: _Array, twisting_moment: _Array,
                   resistances: _Resistances) -> EnvelopeResult:
    """Eq. 5 with utilisation, side and dominant term."""

# ---- bond parameters and properties ----
class BondParameters:
    """The hydrate bond part's parameters: lambda, m_cri, m_floor, nu_b (paper Table 3 defaults)."""
    radius_multiplier: float  # lambda [-]
    critical_slenderness: float  # m_cri [-]
    slenderness_floor: float  # m_floor [-]
    poisson_ratio: float  # nu_b [-]
    def __init__(self, radius_multiplier: float = 0.9, critical_slenderness: float = 0.05,
                 slenderness_floor: float = 0.05, poisson_ratio: float = 0.32) -> None: ...
    def validate(self) -> None: ...

def bond_properties(r1: _Array, r2: _Array, gap: _Array, hydrate: HydrateProperties,
                    bond: Optional[BondParameters] = None) -> BondProperties: ...

# ---- contact law (eqs. 1-9, Table 2) ----
class ParticleParameters:
    """E_p [Pa], xi, beta, zeta_c, mu [-] (paper Table 3 defaults)."""
    youngs_modulus: float
    stiffness_ratio: float
    rolling_coefficient: float
    crushing_coefficient: float
    friction: float
    def __init__(self, youngs_modulus: float = 7e8, stiffness_ratio: float = 5.0, rolling_coefficient: float = 0.25,
                 crushing_coefficient: float = 4.0, friction: float = 0.5) -> None: ...
    def validate(self) -> None: ...

class ContactParameters:
    """The parameters of each part: particle (the grains) and bond (the hydrate bond)."""
    particle: ParticleParameters
    bond: BondParameters
    def __init__(self, particle: ParticleParameters = ..., bond: BondParameters = ...) -> None: ...
    def validate(self) -> None: ...

kinematics_dtype: np.dtype

def make_kinematics(position_i: _Array, position_j: _Array, radius_i: _Array, radius_j: _Array,
                    velocity_i: _Array = 0.0, velocity_j: _Array = 0.0, angular_velocity_i: _Array = 0.0,
                    angular_velocity_j: _Array = 0.0) -> np.ndarray:
    """Structured array of kinematics_dtype; vectors (..., 3) [m, m/s, rad/s], radii [m]; checked."""
def validate_kinematics(kinematics: Any) -> None:
    """Raises InvalidArgument naming the field, value and index of the first invalid element."""
def state_dtype(model: str = "full") -> np.dtype:
    """Structured dtype of a model's per-contact state ('full', 'particle_only', 'all')."""
def contact_state(model: str = "full", shape: Union[int, Tuple[int, ...], None] = ()) -> np.ndarray:
    """New, unbonded contact states."""
def step(params: ContactParameters, state: Any, kinematics: Any, dt: float,
         step_index: int = 0) -> Tuple[ContactForces, Any]:
    """One pure step of one contact: (forces, new_state); dt [s]."""
def step_batch(params: ContactParameters, states: np.ndarray, kinematics: np.ndarray, dt: float,
               step_index: int = 0, *, out: Optional[np.ndarray] = None) -> Tuple[ContactForces, np.ndarray]:
    """The step over arrays of contacts; pure, or writing the new states into out (states itself allowed)."""
def create_bond(states: Any, properties: BondProperties, youngs_modulus: _Array = 0.0) -> np.ndarray:
    """States with an intact bond (models 'full', 'all')."""
def update_environment(states: Any, hydrate: HydrateProperties) -> np.ndarray:
    """States following new hydrate properties (model 'all')."""
def bonded(states: Any) -> _Bool: ...
def contact_stiffness(params: ContactParameters, states: Any, radius_i: _Array, radius_j: _Array,
                      gap: _Array) -> ContactStiffness: ...
def particle_stiffness(particle: ParticleParameters, radius_i: _Array, radius_j: _Array) -> ParticleStiffness: ...
def critical_time_step(stiffness: ContactStiffness, mass_i: _Array, inertia_i: _Array, lever_i: _Array,
                       mass_j: _Array, inertia_j: _Array, lever_j: _Array) -> _Float:
    """2 / w_max [s]; masses [kg], inertias [kg m^2], levers [m]."""
