"""The ODE of a phase as expressions (:class:`ExprODE`) in the language of problem files,
compiled by the Rust core (exact first and second derivatives, Rust speed), with the
interpolation tables (:class:`Table`) its expressions call."""

import numpy as np


_TABLE_METHODS = ("linear", "slinear", "cubic", "natural-cubic", "akima")


class Table:
    """An interpolation table that the expressions of an :class:`ExprODE` call as
    ``name(x, y, ...)`` (one argument per axis, in axis order; exact first and second
    derivatives, polynomial extrapolation outside the grid, as OpenMDAO's
    ``MetaModelStructuredComp``).

    ``Table(axes, values, method)``: ``axes`` is a list of 1-D arrays (strictly increasing),
    ``values`` an array of shape ``(len(axes[0]), len(axes[1]), ...)``. Or read from CSV as
    problem files do: :meth:`from_csv` (long form: one column per input and one for the
    output) and :meth:`from_csv_wide` (2-D: the first column is the first axis, the header's
    other cells ``M=0.4``-style values of the second). ``method``: ``'linear'`` (or
    OpenMDAO's ``'slinear'``), ``'cubic'`` (not-a-knot), ``'natural-cubic'`` (OpenMDAO's
    ``'cubic'``), ``'akima'``. Units are the caller's: pass each argument in its axis'
    units and convert the value in the expression.
    """

    def __init__(self, axes, values, method="cubic"):
        axes = [np.asarray(a, dtype=float).reshape(-1) for a in axes]
        values = np.asarray(values, dtype=float)
        shape = tuple(len(a) for a in axes)
        if values.shape != shape:
            raise ValueError(
                f"Table: values have shape {values.shape}, the axes need {shape} "
                "(one value per grid point, axis 0 first)")
        self._spec = {"kind": "grid", "axes": [list(map(float, a)) for a in axes],
                      "values": [float(v) for v in values.reshape(-1)],
                      "method": _table_method(method)}

    @classmethod
    def from_csv(cls, path, inputs, output, method="cubic"):
        """A table read from a long-form CSV file: the columns ``inputs`` (the axes, in
        the order of the call's arguments) and ``output`` (the values)."""
        t = cls.__new__(cls)
        inputs = [inputs] if isinstance(inputs, str) else [str(i) for i in inputs]
        t._spec = {"kind": "csv", "path": str(path), "inputs": inputs, "output": str(output),
                   "method": _table_method(method)}
        return t

    @classmethod
    def from_csv_wide(cls, path, method="cubic"):
        """A 2-D table read from a wide-form CSV file (rows: the first axis; columns headed
        ``name=value``: the second)."""
        t = cls.__new__(cls)
        t._spec = {"kind": "wide", "path": str(path), "method": _table_method(method)}
        return t

    def __repr__(self):
        return f"Table({self._spec['kind']}, method={self._spec['method']!r})"


def _table_method(method):
    if method not in _TABLE_METHODS:
        raise ValueError(f"Table method must be one of {list(_TABLE_METHODS)}, got {method!r}")
    return "linear" if method == "slinear" else method


class ExprODE:
    """An ODE given as expressions.

    ``inputs`` maps each input to the units the expressions want it in (``None`` for none),
    or to ``(units, size)`` for a vector input read as ``name[0]``, ... . ``outputs`` lists
    the outputs in order, each ``(name, expr, units)``, a dict with keys ``name``, ``expr``,
    ``units`` (as in a problem file) and ``local`` (``True``: an intermediate the later
    outputs read, not an output of the ODE: no timeseries, no derivatives to carry), or an
    equation string ``"name = expr"`` (unitless); an output may read the outputs before it.
    ``constants`` maps names to numbers; ``tables`` maps names to :class:`Table` objects
    the expressions call as functions.

    >>> ode = ExprODE(inputs={'v': 'm/s', 'theta': 'rad', 'g': 'm/s**2'},
    ...               outputs=[('xdot', 'v * sin(theta)', 'm/s'),
    ...                        ('ydot', '-v * cos(theta)', 'm/s'),
    ...                        ('vdot', 'g * cos(theta)', 'm/s**2')])
    """

    def __init__(self, inputs, outputs, constants=None, tables=None):
        self.inputs = []
        for name, u in dict(inputs).items():
            if isinstance(u, (tuple, list)):
                units, size = u
            else:
                units, size = u, 1
            self.inputs.append((str(name), None if units is None else str(units), int(size)))
        self.outputs = []
        for k, o in enumerate(outputs):
            if isinstance(o, str):
                if "=" not in o:
                    raise ValueError(
                        f"ExprODE output {k} {o!r} is not an equation 'name = expr'; "
                        "give 'name = expr', (name, expr, units) or a dict"
                    )
                name, expr = o.split("=", 1)
                self.outputs.append((name.strip(), expr.strip(), None, False))
            elif isinstance(o, dict):
                unknown = set(o) - {"name", "expr", "units", "local"}
                if unknown or "name" not in o or "expr" not in o:
                    raise ValueError(
                        f"ExprODE output {k} {o!r}: give the keys name, expr and optionally "
                        "units and local"
                    )
                if o.get("local") and o.get("units") is not None:
                    raise ValueError(f"ExprODE local '{o['name']}' has units; a local has none")
                self.outputs.append((str(o["name"]), str(o["expr"]), o.get("units"),
                                     bool(o.get("local", False))))
            else:
                name, expr, units = o
                self.outputs.append((str(name), str(expr), units, False))
        self.constants = [(str(n), float(v)) for n, v in dict(constants or {}).items()]
        self.tables = []
        for n, t in dict(tables or {}).items():
            if not isinstance(t, Table):
                raise TypeError(f"ExprODE table '{n}' must be a dymos_rs.Table, got {t!r}")
            self.tables.append((str(n), dict(t._spec)))

    def _spec(self):
        return ("expr", self.inputs, self.outputs, self.constants, self.tables)
