"""The option values of the phase and trajectory calls as the plain dicts and lists the
core reads (numbers as floats, flags as bools, absent options left out)."""

import math

import numpy as np

_UNSET = object()


def _num(name, v):
    if v is None:
        return None
    a = np.asarray(v, dtype=float)
    if a.ndim == 0:
        return float(a)
    return [float(x) for x in a.reshape(-1)]


def _bounds(name, pair):
    if pair is None:
        return None
    lo, hi = pair
    return (-math.inf if lo is None else float(lo), math.inf if hi is None else float(hi))


def _drop_none(d):
    return {k: v for k, v in d.items() if v is not None}


def _ode_output_units(ode_spec):
    """``(name, units)`` of an ODE spec's outputs (an ExprODE's or a Python class's)."""
    if ode_spec[0] == "expr":
        return [(name, units) for name, _, units, local in ode_spec[2] if not local]
    return [(name, units) for name, _, units in ode_spec[3]]


def _as_list(v):
    return [float(x) for x in np.atleast_1d(np.asarray(v, dtype=float)).reshape(-1)]


def _flags(v):
    a = np.asarray(v)
    if a.ndim == 0:
        return bool(a)
    return [bool(x) for x in a.reshape(-1)]


def _bound(name, lower, upper, equals, indices, ref, ref0, scaler, adder, linear):
    if equals is not None and (lower is not None or upper is not None):
        raise ValueError(f"constraint '{name}': give equals, or lower/upper, not both")
    if equals is None and lower is None and upper is None:
        raise ValueError(f"constraint '{name}': give equals, lower or upper")
    for k, v in (("equals", equals), ("lower", lower), ("upper", upper)):
        if v is not None and np.ndim(v) != 0:
            raise NotImplementedError(f"constraint '{name}': {k} must be a scalar")
    return _drop_none(dict(
        lower=None if lower is None else float(lower),
        upper=None if upper is None else float(upper),
        equals=None if equals is None else float(equals),
        indices=None if indices is None else [int(i) for i in np.atleast_1d(indices)],
        ref=ref, ref0=ref0, scaler=scaler, adder=adder, linear=linear or None))


def _parameter_options(name, val, units, opt, lower, upper, ref, ref0, scaler, adder, targets,
                       static_target, include_timeseries, shape):
    if shape is not None and int(np.prod(shape)) != np.size(val):
        val = np.full(shape, val)
    if isinstance(targets, dict):
        raise TypeError(
            f"parameter '{name}': per-phase targets (a dict) are for traj.add_parameter; "
            "a phase parameter's targets are the ODE inputs it feeds")
    return _drop_none(dict(
        val=_as_list(val), units=None if units is _UNSET else units, opt=bool(opt),
        lower=None if lower is None else float(lower),
        upper=None if upper is None else float(upper),
        ref=ref, ref0=ref0, scaler=scaler, adder=adder,
        targets=None if targets is None else list(np.atleast_1d(targets)),
        static_target=static_target or None, include_timeseries=include_timeseries or None))
