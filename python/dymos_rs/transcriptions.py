"""The transcriptions a phase is given, named and keyed as in Dymos 1.16.

Each records its options; the core builds the grid at ``Problem.setup()``. A keyword Dymos
has and dymos_rs cannot honour is an error at the call, never ignored.
"""

import numpy as np


def _count(cls, name, v, least=1):
    if isinstance(v, bool) or int(v) != v or v < least:
        raise ValueError(f"{cls}: {name} must be an integer >= {least}, got {v!r}")
    return int(v)


def _choice(cls, name, v, allowed):
    if v not in allowed:
        raise ValueError(f"{cls}: {name} must be one of {list(allowed)}, got {v!r}")
    return v


def _unknown(cls, options, accepted):
    if options:
        raise TypeError(f"{cls}() got unknown option(s) {sorted(options)}; "
                        f"dymos_rs accepts {', '.join(accepted)}")


def _ends(v):
    return None if v is None else [float(x) for x in np.asarray(v, dtype=float).reshape(-1)]


def _solve_segments(cls, v):
    """Dymos' ``solve_segments``: ``False``, ``'forward'`` or ``'backward'``."""
    if v is False or v is None:
        return None
    return _choice(cls, "solve_segments", v, ("forward", "backward"))


class _Transcription:
    """Every transcription: its options as the dict the core reads."""

    def _spec(self):
        d = {"kind": type(self).__name__}
        d.update({k: v for k, v in self._options.items() if v is not None})
        return d

    def __repr__(self):
        args = ", ".join(f"{k}={v!r}" for k, v in self._options.items() if v is not None)
        return f"{type(self).__name__}({args})"

    def __getattr__(self, name):
        opts = self.__dict__.get("_options", {})
        if name in opts:
            return opts[name]
        raise AttributeError(name)


class _Collocation(_Transcription):
    """A collocation grid: ``num_segments`` segments of polynomial ``order`` (one, or one
    per segment), at ``segment_ends`` (phase tau in [-1, 1]; default uniform)."""

    def __init__(self, num_segments=10, order=3, compressed=True, segment_ends=None,
                 solve_segments=False, **options):
        cls = type(self).__name__
        _unknown(cls, options, ["num_segments", "order", "compressed", "segment_ends",
                                "solve_segments"])
        if np.ndim(order) != 0:
            raise NotImplementedError(f"{cls}: one order per segment is not supported; give one order")
        self._options = {
            "num_segments": _count(cls, "num_segments", num_segments),
            "order": _count(cls, "order", order),
            "compressed": bool(compressed),
            "segment_ends": _ends(segment_ends),
            "solve_segments": _solve_segments(cls, solve_segments),
        }


class Radau(_Collocation):
    """Radau pseudospectral collocation on flipped Legendre-Gauss-Radau nodes (Dymos' default)."""


class GaussLobatto(_Collocation):
    """Gauss-Lobatto collocation: states at the discretization nodes, Hermite-interpolated defects."""


class Birkhoff(_Transcription):
    """Birkhoff pseudospectral collocation on one segment of ``num_nodes`` nodes of
    ``grid_type`` ``'cgl'`` (Chebyshev-Gauss-Lobatto, Dymos' default) or ``'lgl'``."""

    def __init__(self, num_nodes=3, grid_type="cgl", solve_segments=False, **options):
        _unknown("Birkhoff", options, ["num_nodes", "grid_type"])
        if solve_segments not in (False, None):
            raise NotImplementedError("Birkhoff: solve_segments is not supported by dymos_rs")
        self._options = {
            "num_nodes": _count("Birkhoff", "num_nodes", num_nodes, 2),
            "grid_type": _choice("Birkhoff", "grid_type", grid_type, ("cgl", "lgl")),
        }


class ExplicitShooting(_Transcription):
    """Multiple shooting: each of ``num_segments`` segments integrated from its initial
    state by ``num_steps_per_segment`` fixed steps (default 10) of the Runge-Kutta
    ``method`` (``'rk4'`` default; ``'euler'``, ``'midpoint'``, ``'ralston'``, ``'rk3'``),
    the controls given at ``order`` LGL nodes per segment.

    Dymos 1.16 integrates adaptively (``method='DOP853'``, ``atol``, ``rtol``); dymos_rs
    integrates with fixed steps (Dymos' former ``num_steps_per_segment``), so those are
    refused rather than ignored."""

    _METHODS = ("rk4", "rk3", "ralston", "midpoint", "euler")

    def __init__(self, num_segments=1, order=3, compressed=True, segment_ends=None,
                 method="rk4", num_steps_per_segment=None, grid="gauss-lobatto", **options):
        cls = "ExplicitShooting"
        adaptive = sorted(set(options) & {"atol", "rtol", "first_step", "max_step"})
        if adaptive:
            raise NotImplementedError(
                f"{cls}: {adaptive} are options of adaptive integration; dymos_rs integrates "
                "with fixed steps: give num_steps_per_segment=N and method='rk4'")
        _unknown(cls, options, ["num_segments", "order", "compressed", "segment_ends", "method",
                                "num_steps_per_segment", "grid"])
        if method not in self._METHODS:
            raise NotImplementedError(
                f"{cls}: method={method!r} is not available (dymos_rs integrates with fixed "
                f"steps of one of {list(self._METHODS)}; give num_steps_per_segment=N)")
        grid_name = grid if isinstance(grid, str) else type(grid).__name__
        if grid_name not in ("gauss-lobatto", "GaussLobattoGrid"):
            raise NotImplementedError(
                f"{cls}: grid={grid!r}: the controls are given at LGL nodes (grid='gauss-lobatto')")
        self._options = {
            "num_segments": _count(cls, "num_segments", num_segments),
            "order": _count(cls, "order", order, 2),
            "compressed": bool(compressed),
            "segment_ends": _ends(segment_ends),
            "method": method,
            "num_steps_per_segment": None if num_steps_per_segment is None
            else _count(cls, "num_steps_per_segment", num_steps_per_segment),
        }


class PicardShooting(_Transcription):
    """Picard shooting: ``num_segments`` segments of ``nodes_per_seg`` nodes of
    ``grid_type`` (``'cgl'`` default, or ``'lgl'``), each state solved from its initial
    value (``solve_segments='forward'``, default) or final value (``'backward'``).

    ``ode_nonlinear_solver``: ``'newton'`` (dymos_rs' default) or ``'gauss-seidel'`` (the
    plain Picard iteration of Dymos' default ``om.NonlinearBlockGS``; an OpenMDAO solver
    object of either class is read by its class name)."""

    def __init__(self, num_segments=1, nodes_per_seg=10, grid_type="cgl",
                 solve_segments="forward", ode_nonlinear_solver=None, compressed=True,
                 segment_ends=None, **options):
        cls = "PicardShooting"
        _unknown(cls, options, ["num_segments", "nodes_per_seg", "grid_type", "solve_segments",
                                "ode_nonlinear_solver", "compressed", "segment_ends"])
        solver = ode_nonlinear_solver
        if solver is not None and not isinstance(solver, str):
            solver = {"NonlinearBlockGS": "gauss-seidel", "NewtonSolver": "newton"}.get(
                type(solver).__name__, type(solver).__name__)
        self._options = {
            "num_segments": _count(cls, "num_segments", num_segments),
            "nodes_per_seg": _count(cls, "nodes_per_seg", nodes_per_seg, 2),
            "grid_type": _choice(cls, "grid_type", grid_type, ("cgl", "lgl")),
            "solve_segments": _choice(cls, "solve_segments", solve_segments,
                                      ("forward", "backward")),
            "ode_nonlinear_solver": None if solver is None else _choice(
                cls, "ode_nonlinear_solver", solver, ("newton", "gauss-seidel")),
            "compressed": bool(compressed),
            "segment_ends": _ends(segment_ends),
        }
