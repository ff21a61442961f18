"""thmc: the THMC bond contact model for methane-hydrate-bearing sediments.

Python bindings of the header-only C++ library: every value is computed by the C++ headers
(no physics is re-implemented here). SI units everywhere (Pa, K, m, N, N/m, N m/rad); the one
exception is salinity w, in wt% NaCl. Functions accept scalars or numpy arrays and broadcast
like numpy ufuncs (scalars in, scalar out); the loops run in C++. Invalid input raises
thmc.InvalidArgument, a ValueError whose message names the parameter and its value.
"""

import numpy as _np

from . import _core
from ._core import *  # noqa: F401,F403  (the public API lives in the C++ module)

__version__ = _core.__version__

_VECTOR_FIELDS = ("position_i", "position_j", "velocity_i", "velocity_j",
                  "angular_velocity_i", "angular_velocity_j")


def make_kinematics(position_i, position_j, radius_i, radius_j, velocity_i=0.0, velocity_j=0.0,
                    angular_velocity_i=0.0, angular_velocity_j=0.0):
    """Pack pair kinematics into a structured array of thmc.kinematics_dtype.

    position_i, position_j [m], velocity_i, velocity_j [m/s], angular_velocity_i,
    angular_velocity_j [rad/s]: arrays of shape (..., 3) (a scalar 0 means the zero vector);
    radius_i, radius_j [m]: arrays of shape (...). All broadcast together; the result has the
    broadcast shape (0-d for one contact). Every element is checked (thmc.validate_kinematics):
    a negative radius or a non-finite value raises thmc.InvalidArgument naming the field, its
    value and the element's index.
    """
    vectors = {}
    for name, value in zip(_VECTOR_FIELDS, (position_i, position_j, velocity_i, velocity_j,
                                            angular_velocity_i, angular_velocity_j)):
        v = _np.asarray(value, dtype=float)
        if v.ndim == 0:
            v = _np.broadcast_to(v, (3,))
        if v.shape[-1] != 3:
            raise ValueError(f"thmc: {name} must have shape (..., 3), got {v.shape}")
        vectors[name] = v
    radii = {"radius_i": _np.asarray(radius_i, dtype=float), "radius_j": _np.asarray(radius_j, dtype=float)}
    shape = _np.broadcast_shapes(*(v.shape[:-1] for v in vectors.values()), *(r.shape for r in radii.values()))
    out = _np.empty(shape, dtype=kinematics_dtype)  # noqa: F405
    for name, v in vectors.items():
        out[name] = _np.broadcast_to(v, shape + (3,))
    for name, r in radii.items():
        out[name] = _np.broadcast_to(r, shape)
    validate_kinematics(out)  # noqa: F405
    return out


__all__ = [name for name in dir(_core) if not name.startswith("_")] + ["make_kinematics"]
