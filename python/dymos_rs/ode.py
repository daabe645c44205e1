"""The ODE of a phase as a Python class (the other ways: :class:`~dymos_rs.ExprODE` in
``expr.py``, and a problem file, ``dm.load``).

* :class:`ODE`: a Python class in the manner of an OpenMDAO ``ExplicitComponent``: ``setup``
  declares per-node inputs and outputs with ``add_input``/``add_output``, and a vectorized
  ``compute(inputs, outputs)`` fills numpy arrays over all nodes at once. Partials come from
  complex step (default) or finite differences, one evaluation per input column: the nodes
  are independent, so perturbing one input entry at every node at once gives that column of
  every node's Jacobian block.
"""

import numpy as np


class _Options(dict):
    """``self.options`` of an :class:`ODE`: ``declare(name, default=..., types=...)`` then
    read and set by key, as OpenMDAO's options dictionary (the subset an ODE uses)."""

    def __init__(self):
        super().__init__()
        self._declared = {}

    def declare(self, name, default=None, types=None, desc="", values=None, **_):
        self._declared[name] = (types, values)
        if name not in self:
            super().__setitem__(name, default)

    def __setitem__(self, name, value):
        if name not in self._declared:
            raise KeyError(
                f"option '{name}' was not declared; declare it in initialize() with "
                f"self.options.declare('{name}', ...)"
            )
        types, values = self._declared[name]
        if types is not None and value is not None and not isinstance(value, types):
            raise TypeError(f"option '{name}' must be of type {types}, got {value!r}")
        if values is not None and value not in values:
            raise ValueError(f"option '{name}' must be one of {values}, got {value!r}")
        super().__setitem__(name, value)


class ODE:
    """A Python ODE evaluated at all nodes at once with numpy.

    Subclass it and write ``setup`` (declare the variables with :meth:`add_input` and
    :meth:`add_output`, per node: ``shape=(nn,)`` or ``val=np.zeros(nn)`` is a scalar per
    node, ``shape=(nn, 3)`` a 3-vector; ``self.options['num_nodes']`` is ``nn``), and
    ``compute(inputs, outputs)`` (``inputs['v']`` is an array of shape ``(nn,)`` or
    ``(nn, 3)``; assign ``outputs['xdot'] = ...``). ``initialize`` may declare more options,
    set by the keyword arguments of the constructor (``ode_init_kwargs`` in Dymos).
    ``declare_partials(of, wrt, method=...)`` says which outputs depend on which inputs
    (default: every output on every input) and how: by your ``compute_partials`` (the
    default when the class defines one, as in OpenMDAO), by complex step (the default
    otherwise; ``compute`` must then accept complex arrays: numpy's functions do, ``abs``
    and comparisons do not) or by central differences (``method='fd'``).
    """

    def __init__(self, **kwargs):
        self.options = _Options()
        self.options.declare("num_nodes", default=1, types=int)
        self.initialize()
        for k, v in kwargs.items():
            self.options[k] = v
        self._inputs = []
        self._outputs = []
        self._partials = []

    def initialize(self):
        """Declare options (``self.options.declare``); called by the constructor."""

    def setup(self):
        """Declare inputs, outputs and partials."""
        raise NotImplementedError(f"{type(self).__name__} must define setup()")

    def compute(self, inputs, outputs):
        """Fill ``outputs`` from ``inputs`` at every node."""
        raise NotImplementedError(f"{type(self).__name__} must define compute(inputs, outputs)")

    def compute_partials(self, inputs, partials):
        """Optional: fill ``partials[of, wrt]`` by hand for the pairs declared with
        ``method='exact'`` (the values at the declared ``rows``/``cols``, as in OpenMDAO)."""
        raise NotImplementedError(f"{type(self).__name__} defines no compute_partials")

    def add_input(self, name, val=1.0, shape=None, units=None, desc="", tags=None, **_):
        """Declare an input; its per-node shape is ``shape`` (or ``val``'s shape) without
        the leading ``num_nodes``."""
        self._inputs.append((name, self._per_node(name, val, shape), units))

    def add_output(self, name, val=1.0, shape=None, units=None, desc="", tags=None, **_):
        """Declare an output (see :meth:`add_input` for the shape)."""
        self._outputs.append((name, self._per_node(name, val, shape), units))

    def declare_partials(self, of, wrt, method=None, rows=None, cols=None, val=None, **_):
        """Declare that outputs ``of`` depend on inputs ``wrt`` (names, lists or ``'*'``),
        computed by ``method``: ``'exact'`` (your ``compute_partials``; the default when the
        class defines one, as in OpenMDAO), ``'cs'`` (complex step; the default otherwise)
        or ``'fd'`` (central differences). ``rows``/``cols`` index the flattened output and
        input as in OpenMDAO (default: dense); each entry must couple a node to itself."""
        if method is None:
            method = "exact" if _has_partials(self) else "cs"
        if method not in ("cs", "fd", "exact"):
            raise ValueError(
                f"declare_partials method must be 'exact', 'cs' or 'fd', got {method!r}")
        if method == "exact" and not _has_partials(self):
            raise ValueError(
                f"declare_partials(method='exact') but {type(self).__name__} defines no "
                "compute_partials; define it or use method='cs'")
        if val is not None:
            raise NotImplementedError("declare_partials: constant val= is not supported")
        if (rows is None) != (cols is None):
            raise ValueError("declare_partials: give both rows and cols, or neither")
        pattern = None if rows is None else (np.asarray(rows, dtype=int).reshape(-1),
                                             np.asarray(cols, dtype=int).reshape(-1))
        self._partials.append((of, wrt, method, pattern))

    def declare_coloring(self, *args, **kwargs):
        """Accepted for Dymos scripts: the partials are always colored per node."""

    def _per_node(self, name, val, shape):
        nn = self.options["num_nodes"]
        if shape is None:
            shape = np.shape(val)
        shape = (shape,) if isinstance(shape, int) else tuple(shape)
        if len(shape) == 0 or (len(shape) == 1 and shape[0] == 1 and nn != 1):
            raise ValueError(
                f"{type(self).__name__} variable '{name}' has shape {shape} without the node "
                f"dimension num_nodes = {nn}; declare it with shape=(nn,) or val=np.zeros(nn) "
                "(static, once-per-phase inputs are not supported yet)"
            )
        if shape[0] != nn:
            raise ValueError(
                f"{type(self).__name__} variable '{name}' has shape {shape}; its first "
                f"dimension must be num_nodes = {nn}"
            )
        return shape[1:]


def _names(pattern, names):
    if isinstance(pattern, str):
        pattern = [pattern]
    out = []
    for p in pattern:
        if p == "*":
            out.extend(names)
        elif p.endswith("*"):
            out.extend(n for n in names if n.startswith(p[:-1]))
        elif p in names:
            out.append(p)
        else:
            raise ValueError(f"declare_partials names '{p}', which is not one of {names}")
    return out


class _PyOdeEvaluator:
    """The ODE class instantiated for ``n`` nodes, evaluated on the flat node-major vectors
    the Rust component passes (little-endian float64 bytes in and out)."""

    def __init__(self, ode_class, kwargs, n):
        self.ode = ode_class(num_nodes=n, **kwargs)
        self.ode.setup()
        self.n = n
        self.inputs = [(name, tuple(shape)) for name, shape, _ in self.ode._inputs]
        self.outputs = [(name, tuple(shape)) for name, shape, _ in self.ode._outputs]
        in_names = [v[0] for v in self.inputs]
        out_names = [v[0] for v in self.outputs]
        default = "exact" if _has_partials(self.ode) else "cs"
        decl = self.ode._partials or [("*", "*", default, None)]
        self.methods, self.patterns = {}, {}
        for of, wrt, method, pattern in decl:
            for o in _names(of, out_names):
                for w in _names(wrt, in_names):
                    self.methods[(o, w)] = method
                    self.patterns[(o, w)] = pattern
        # The partial blocks in output order, then input order (the Rust side declares them
        # in the same order, from `pairs()`).
        self.pairs = [(o, w) for o in out_names for w in in_names if (o, w) in self.methods]

    @staticmethod
    def _size(shape):
        return int(np.prod(shape, dtype=int)) if shape else 1

    def _split(self, x):
        out, k = {}, 0
        for name, shape in self.inputs:
            m = self.n * self._size(shape)
            out[name] = x[k:k + m].reshape((self.n,) + shape)
            k += m
        return out

    def _eval(self, inputs, dtype):
        outputs = {name: np.zeros((self.n,) + shape, dtype=dtype) for name, shape in self.outputs}
        self.ode.compute(inputs, outputs)
        return outputs

    def _flat_outputs(self, outputs):
        parts = []
        for name, shape in self.outputs:
            v = np.asarray(outputs[name])
            parts.append(np.broadcast_to(v, (self.n,) + shape).reshape(-1))
        return np.concatenate(parts) if parts else np.zeros(0)

    def _exact(self, base):
        """The blocks of ``compute_partials``, per node ``(n, out entries, in entries)``."""
        n, outs, ins = self.n, dict(self.outputs), dict(self.inputs)
        sizes = {}
        for (o, w), m in self.methods.items():
            if m == "exact":
                pat = self.patterns[(o, w)]
                so, si = self._size(outs[o]), self._size(ins[w])
                sizes[(o, w)] = (n * so, n * si) if pat is None else (len(pat[0]),)
        jac = _Jacobian(sizes)
        self.ode.compute_partials(base, jac)
        out = {}
        for (o, w) in sizes:
            so, si = self._size(outs[o]), self._size(ins[w])
            vals = np.asarray(jac.get((o, w), np.zeros(sizes[(o, w)])), dtype=float)
            pat = self.patterns[(o, w)]
            if pat is None:  # dense, row-major over the flattened variables
                vals = np.broadcast_to(vals, (n * so, n * si)).reshape(n * so, n * si)
                rows, cols = np.nonzero(np.ones((n * so, n * si), dtype=bool))
                vals = vals.reshape(-1)
            else:
                rows, cols = pat
                vals = np.broadcast_to(vals.reshape(-1), rows.shape)
            node = rows // so
            coupled = (cols // si != node) & (vals != 0)
            if np.any(coupled):
                raise ValueError(
                    f"partials of '{o}' wrt '{w}' couple different nodes; an ODE's nodes are "
                    "independent (each output at a node depends on inputs at that node)")
            b = np.zeros((n, so, si))
            keep = cols // si == node
            np.add.at(b, (node[keep], rows[keep] % so, cols[keep] % si), vals[keep])
            out[(o, w)] = b
        return out

    def compute(self, data):
        x = np.frombuffer(data, dtype="<f8").copy()
        y = self._flat_outputs(self._eval(self._split(x), float))
        return np.ascontiguousarray(y, dtype="<f8").tobytes()

    def partials(self, data):
        """Every declared block, per node ``(out entries) x (in entries)`` row-major, in the
        order of ``pairs``, node by node."""
        x = np.frombuffer(data, dtype="<f8").copy()
        base = self._split(x)
        n = self.n
        exact = self._exact(base) if "exact" in self.methods.values() else {}
        blocks = {p: np.zeros((n, self._size(dict(self.outputs)[p[0]]),
                               self._size(dict(self.inputs)[p[1]]))) for p in self.pairs}
        for w, wshape in self.inputs:
            methods = {self.methods[(o, w)] for o, _ in self.outputs if (o, w) in self.methods}
            for o, _ in self.outputs:
                if self.methods.get((o, w)) == "exact":
                    blocks[(o, w)][:] = exact[(o, w)]
            methods.discard("exact")
            if not methods:
                continue
            for e in range(self._size(wshape)):
                cols = {}
                if "cs" in methods:
                    h = 1e-30
                    inp = {k: v.astype(complex) for k, v in base.items()}
                    inp[w].reshape(n, -1)[:, e] += 1j * h
                    out = self._eval(inp, complex)
                    cols["cs"] = {o: np.imag(np.asarray(out[o])).reshape(n, -1) / h
                                  for o, _ in self.outputs}
                if "fd" in methods:
                    xw = base[w].reshape(n, -1)[:, e]
                    h = 1e-6 * np.maximum(1.0, np.abs(xw))
                    plus = {k: v.copy() for k, v in base.items()}
                    minus = {k: v.copy() for k, v in base.items()}
                    plus[w].reshape(n, -1)[:, e] += h
                    minus[w].reshape(n, -1)[:, e] -= h
                    op, om = self._eval(plus, float), self._eval(minus, float)
                    cols["fd"] = {o: ((np.asarray(op[o]) - np.asarray(om[o])).reshape(n, -1)
                                      / (2.0 * h[:, None])) for o, _ in self.outputs}
                for o, _ in self.outputs:
                    if self.methods.get((o, w)) in cols:
                        blocks[(o, w)][:, :, e] = cols[self.methods[(o, w)]][o]
        flat = [blocks[p].reshape(-1) for p in self.pairs]
        y = np.concatenate(flat) if flat else np.zeros(0)
        return np.ascontiguousarray(y, dtype="<f8").tobytes()


def _has_partials(ode):
    """Whether the ODE class defines its own ``compute_partials``."""
    return getattr(type(ode), "compute_partials", None) is not getattr(ODE, "compute_partials")


class _Jacobian(dict):
    """The ``partials`` dict given to ``compute_partials``: ``J['xdot', 'v'] = values``."""

    def __init__(self, allowed):
        super().__init__()
        self._allowed = allowed

    def __setitem__(self, key, value):
        if key not in self._allowed:
            raise KeyError(
                f"partials[{key!r}] was not declared with method='exact' in setup "
                f"(declared: {sorted(self._allowed)})")
        super().__setitem__(key, np.asarray(value, dtype=float))

    def __getitem__(self, key):
        if key not in self:
            self[key] = np.zeros(self._allowed[key])
        return super().__getitem__(key)


def _python_ode_spec(ode, kwargs):
    """The signature of an ODE class (instantiated once with 2 nodes to read it) and the
    factory the Rust side calls for each node count."""
    probe = _PyOdeEvaluator(ode, kwargs, 2)
    sig = lambda vs: [(name, shape, units) for name, shape, units in vs]  # noqa: E731
    inputs = [(name, _PyOdeEvaluator._size(s), u) for name, s, u in sig(probe.ode._inputs)]
    outputs = [(name, _PyOdeEvaluator._size(s), u) for name, s, u in sig(probe.ode._outputs)]
    for name, _, u in probe.ode._inputs + probe.ode._outputs:
        if u is not None and not isinstance(u, str):
            raise TypeError(f"units of '{name}' must be a string or None, got {u!r}")

    def factory(n):
        return _PyOdeEvaluator(ode, kwargs, n)

    pairs = probe.pairs
    return ("python", factory, inputs, outputs, pairs)
