"""The problem (set up by :meth:`Problem.setup`), ``run_problem`` and ``load``."""

import numpy as np

from . import _core
from .phase import _Interp
from .trajectory import Trajectory


class _Model:
    """``problem.model``: holds the one trajectory, as ``p.model.add_subsystem('traj', traj)``."""

    def __init__(self, problem):
        self._problem = problem

    def add_subsystem(self, name, subsys=None, **kwargs):
        """Add the trajectory under ``name`` (the first part of every path: ``traj.phase0...``)."""
        if kwargs:
            raise TypeError(f"add_subsystem got unknown option(s) {sorted(kwargs)}")
        if not isinstance(subsys, Trajectory):
            raise NotImplementedError(
                "dymos_rs models hold one dymos_rs.Trajectory; other OpenMDAO systems are not supported"
            )
        if self._problem._traj is not None:
            raise ValueError("the model already holds a trajectory")
        self._problem._traj, self._problem._traj_name = subsys, name
        return subsys


class RunResult:
    """How the last solve ended: ``status`` (``'optimal'``, ``'iteration_limit'``, ...),
    ``success``, ``objective``, ``iterations``, ``message``, ``solver``, and the files of
    ``make_plots`` (``plots``)."""

    def __init__(self, d):
        self.plots = []
        self.__dict__.update(d)

    def __repr__(self):
        return (f"RunResult(status={self.status!r}, objective={self.objective!r}, "
                f"iterations={self.iterations})")


class Problem:
    """An optimal-control problem: ``Problem()`` then ``p.model.add_subsystem('traj', traj)``,
    or ``Problem(traj)``; then :meth:`setup`, guesses, and ``dm.run_problem(p)``."""

    def __init__(self, model=None, **options):
        if options:
            raise TypeError(f"Problem() got unknown option(s) {sorted(options)}")
        self._traj, self._traj_name = None, "traj"
        self.model = _Model(self)
        if model is not None:
            self.model.add_subsystem("traj", model)
        self._core = None
        self._file_settings = None
        self.result = None

    def setup(self, check=False, force_alloc_complex=False, **kwargs):
        """Transcribe the phases and build the NLP (errors from the core are
        :class:`DymosError` with its message), then apply the guesses already given."""
        if kwargs:
            raise TypeError(f"setup got unknown option(s) {sorted(kwargs)}")
        if self._core is not None:
            raise RuntimeError("the problem is already set up")
        if self._traj is None:
            raise RuntimeError("the problem has no trajectory: p.model.add_subsystem('traj', traj)")
        self._core = _core.build(self._traj._spec())
        for name, phase in self._traj._phases:
            phase._problem = self
            pending, phase._pending = phase._pending, []
            for g in pending:
                self._apply_guess(name, g)
        self._traj._problem = self
        return self

    def run_model(self):
        """Evaluate the model once at the current values (the timeseries then show the guess)."""
        self._need("run_model").run_model()

    def final_setup(self):
        """Accepted for Dymos scripts: set-up is complete after :meth:`setup`."""

    def _need(self, what):
        if self._core is None:
            raise RuntimeError(f"{what} needs the problem set up first: call p.setup()")
        return self._core

    # --- values --------------------------------------------------------------------------

    def _model_path(self, path):
        """A Dymos path ``traj.phase0.t_initial`` as the core names it (``phase0.t_initial``)."""
        prefix = self._traj_name + "."
        if not path.startswith(prefix):
            raise KeyError(f"'{path}' does not start with the trajectory's name '{self._traj_name}.'")
        rest = path[len(prefix):]
        if rest.startswith("parameters:"):
            return "traj." + rest
        return rest

    def get_val(self, path, units=None):
        """A value as a numpy array: ``traj.phase0.timeseries.x`` (shape ``(nodes, size)``),
        ``traj.phase0.t_initial``, ``traj.phase0.states:x``, ``traj.phase0.parameters:g``, ...
        in ``units`` when given (converted as OpenMDAO does, offsets included)."""
        core = self._need("get_val")
        rest = self._model_path(path)
        parts = rest.split(".")
        if len(parts) == 3 and parts[1] == "timeseries":
            phase, _, var = parts
            vals, size, have = core.timeseries(phase, var)
            a = np.asarray(vals, dtype=float).reshape(-1, size)
            if units is not None:
                factor, offset = _core.unit_conversion(have, units)
                a = (a + offset) * factor
            return a
        a = np.asarray(core.get_model_val(rest), dtype=float)
        if units is not None:
            factor, offset = _core.unit_conversion(core.model_units(rest), units)
            a = (a + offset) * factor
        return a

    def set_val(self, path, val, units=None):
        """Set a value by path, given in ``units`` when not in the variable's own (converted
        as OpenMDAO does); ``phase.interp(...)`` guesses a state or control."""
        core = self._need("set_val")
        rest = self._model_path(path)
        if isinstance(val, _Interp):
            phase, _, var = rest.partition(".")
            var = var.split(":", 1)[-1]
            if val.name is not None and val.name != var:
                raise ValueError(f"set_val('{path}') was given the interp of '{val.name}'")
            self._apply_guess(phase, ("var", var, val.rows, val.xs, val.kind, units))
            return
        v = np.atleast_1d(np.asarray(val, dtype=float)).reshape(-1)
        if units is not None:
            factor, offset = _core.unit_conversion(units, core.model_units(rest))
            v = (v + offset) * factor
        core.set_model_val(rest, [float(x) for x in v])

    def timeseries(self):
        """Every phase's timeseries as ``{'phase0.x': array, ...}`` (``phase0.time`` first)."""
        return {k: np.asarray(v) for k, v in self._need("timeseries").timeseries_table()}

    def simulation(self):
        """The explicit simulation of the last ``run_problem(..., simulate=True)``, as
        ``{'phase0.time': array, 'phase0.x': array, ...}``; empty without one."""
        return {k: np.asarray(v) for k, v in self._need("simulation").simulation_table()}

    def _convert(self, path, vals, units):
        """``vals`` (numbers) given in ``units`` as the units of the model variable ``path``."""
        if units is None:
            return vals
        factor, offset = _core.unit_conversion(units, self._core.model_units(path))
        return [(float(v) + offset) * factor for v in vals]

    def _var_path(self, phase, name):
        """The model path of a phase's state or control ``name`` (for its units)."""
        core = self._core
        for kind in ("states", "controls", "polynomial_controls", "parameters"):
            path = f"{phase}.{kind}:{name}"
            try:
                core.model_units(path)
                return path
            except _core.DymosError:
                continue
        raise KeyError(f"phase '{phase}' has no state, control or parameter '{name}'")

    def _apply_guess(self, phase, g):
        core = self._need("a guess")
        if g[0] == "time":
            _, t0, dt, units = g
            if t0 is not None:
                t0 = self._convert(f"{phase}.t_initial", [t0], units)[0]
            if dt is not None:
                dt = self._convert(f"{phase}.t_duration", [dt], units)[0]
            if t0 is None:
                t0 = core.get_model_val(f"{phase}.t_initial")[0]
            if dt is None:
                dt = core.get_model_val(f"{phase}.t_duration")[0]
            core.set_time(phase, t0, dt)
        elif g[0] == "parameter":
            _, name, val, units = g
            if units is not None:
                val = self._convert(self._var_path(phase, name), val, units)
            core.set_parameter(phase, name, val)
        else:
            _, name, rows, times, kind, units = g
            if units is not None:
                path = self._var_path(phase, name)
                rows = [self._convert(path, r, units) for r in rows]
            if times is None and len(rows) == 2 and kind == "linear":
                core.set_linear_guess(phase, name, rows[0], rows[1])
                return
            if times is None:
                t0 = core.get_model_val(f"{phase}.t_initial")[0]
                dt = core.get_model_val(f"{phase}.t_duration")[0]
                times = list(np.linspace(t0, t0 + dt, len(rows)))
            if len(times) != len(rows):
                raise ValueError(f"guess of '{name}': {len(rows)} values at {len(times)} times")
            core.set_guess(phase, name, [float(t) for t in times],
                           [x for r in rows for x in r], kind)


def run_problem(problem, refine_method="hp", refine_iteration_limit=0, run_driver=True,
                simulate=False, restart=None, solution_record_file="dymos_solution.db",
                simulation_record_file="dymos_simulation.db", make_plots=False,
                plot_dir="plots", case_prefix=None, reset_iter_counts=True,
                simulate_kwargs=None, plot_kwargs=None, optimizer=None, tol=None, max_iter=None, hessian=None,
                print_level=None, options=None, recovery=True):
    """Solve ``problem`` as Dymos' ``run_problem`` does; returns ``failed`` (``True`` when
    the solve did not converge), with the details in ``problem.result``.

    As in Dymos: the solution (the final case, and the simulation after ``simulate=True``)
    is recorded to ``solution_record_file`` (``None``: not recorded), ``restart`` names
    such a recording to start from (its timeseries interpolated onto this problem's grid,
    which may differ), and ``make_plots=True`` writes a PNG and an SVG of every timeseries
    variable into ``plot_dir`` (the plots of ``dymos run --plot``; their paths are in
    ``problem.result.plots``). Unlike Dymos the simulation goes into the solution's file,
    not into ``simulation_record_file``. ``reset_iter_counts`` is accepted (every run counts
    from 0); ``simulate_kwargs`` are ignored without ``simulate=True``, as in Dymos.

    Solver settings: ``optimizer`` (``'pounce'``, ``'ripopt'``, ``'ipopt'`` when compiled
    in; default the library's), ``tol``, ``max_iter``, ``hessian`` (``'exact'`` or
    ``'lbfgs'``), ``print_level`` (0 silent, 5 the iteration table), ``options`` (backend
    options by name, e.g. ``{'mu_strategy': 'monotone'}``), ``recovery`` (retry a failed
    solve with other settings). A problem from :func:`load` starts from its file's settings.
    """
    import os

    core = problem._need("run_problem")
    if restart is not None and not isinstance(restart, (str, os.PathLike)):
        raise TypeError(
            "run_problem: restart must be the path of a recording written by run_problem "
            f"(solution_record_file) or `dymos run --record`, got {restart!r}")
    if simulation_record_file != "dymos_simulation.db":
        raise NotImplementedError(
            "run_problem: the simulation is recorded in solution_record_file; "
            "simulation_record_file cannot name another file")
    if not run_driver:
        raise NotImplementedError("run_problem: run_driver=False is not supported")
    # Dymos ignores simulate_kwargs without simulate=True; with it they would change the
    # simulation, which dymos_rs does not take from Python yet.
    if simulate and simulate_kwargs:
        raise NotImplementedError(
            f"run_problem: simulate_kwargs {sorted(simulate_kwargs)} are not supported")
    if make_plots and plot_kwargs:
        raise NotImplementedError(f"run_problem: plot_kwargs {sorted(plot_kwargs)} are not supported")
    if case_prefix is not None:
        raise NotImplementedError("run_problem: case_prefix is not supported")
    if refine_method not in ("hp", "ph", "p", "h"):
        raise ValueError(f"refine_method must be 'hp', 'ph', 'p' or 'h', got {refine_method!r}")
    if hessian not in (None, "exact", "lbfgs"):
        raise ValueError(f"hessian must be 'exact' or 'lbfgs', got {hessian!r}")
    settings = {
        "optimizer": optimizer, "tol": tol, "max_iter": max_iter, "hessian": hessian,
        "print_level": print_level, "simulate": bool(simulate),
        "refine_iteration_limit": int(refine_iteration_limit), "refine_method": refine_method,
        "options": dict(options or {}), "recovery": bool(recovery),
        "restart": None if restart is None else os.fspath(restart),
        "solution_record_file": None if solution_record_file is None
        else os.fspath(solution_record_file),
        "make_plots": bool(make_plots), "plot_dir": os.fspath(plot_dir),
    }
    problem.result = RunResult(core.run({k: v for k, v in settings.items() if v is not None}))
    return not problem.result.success


def load(path, set=None):
    """A problem file (``docs/problem-files.md``), set up with the file's guesses and run
    settings: ``p = dm.load('brachistochrone.toml'); dm.run_problem(p)``. ``set`` holds
    overrides ``['phases.phase0.segments=20']`` as ``dymos run --set`` takes them."""
    p = Problem()
    p._core = _core.load(str(path), list(set or []))
    return p
