"""A phase, with Dymos' method names and keyword arguments.

The calls are recorded and handed to the Rust core when the problem is set up
(:meth:`dymos_rs.Problem.setup`); a keyword Dymos has and dymos_rs does not is a
``TypeError`` at the call, never ignored.
"""

import numpy as np

from .expr import ExprODE
from .ode import ODE, _python_ode_spec
from .transcriptions import Radau, _Transcription
from ._options import (_UNSET, _as_list, _bound, _bounds, _drop_none, _flags, _num,
                       _ode_output_units, _parameter_options)

class Phase:
    """One phase: ``Phase(ode_class=MyODE, transcription=dm.Radau(num_segments=10))``.

    ``ode_class`` (or ``ode``) is an :class:`~dymos_rs.ODE` subclass, an
    :class:`~dymos_rs.ExprODE`; ``ode_init_kwargs`` are passed to the ODE class's
    constructor.
    """

    def __init__(self, ode_class=None, transcription=None, ode_init_kwargs=None, ode=None,
                 **options):
        if options:
            raise TypeError(f"Phase() got unknown option(s) {sorted(options)}")
        if ode is not None and ode_class is not None:
            raise TypeError("give the ODE once: ode_class= or ode=, not both")
        ode = ode if ode is not None else ode_class
        if ode is None:
            raise TypeError("Phase() needs an ODE: ode_class=MyODE or ode=dm.ExprODE(...)")
        if isinstance(ode, ODE):
            raise TypeError(
                "give the ODE class itself (ode_class=MyODE), not an instance: dymos_rs builds "
                "it once per node count with num_nodes set"
            )
        if isinstance(ode, ExprODE):
            self._ode = ode._spec()
        elif isinstance(ode, type) and issubclass(ode, ODE):
            self._ode = _python_ode_spec(ode, dict(ode_init_kwargs or {}))
        else:
            raise TypeError(
                f"the ODE must be a dymos_rs.ODE subclass or a dymos_rs.ExprODE, got {ode!r}"
            )
        transcription = transcription if transcription is not None else Radau()
        if not isinstance(transcription, _Transcription):
            raise TypeError(
                "transcription must be dm.Radau, dm.GaussLobatto, dm.Birkhoff, "
                f"dm.ExplicitShooting or dm.PicardShooting, got {transcription!r}"
            )
        self.transcription = transcription
        self.name = None
        self._problem = None
        self._time = {}
        self._states = []
        self._controls = []
        self._polynomial_controls = []
        self._parameters = []
        self._boundary = []
        self._path = []
        self._objectives = []
        self._timeseries = []
        # Guesses given before set-up, applied right after it.
        self._pending = []

    # --- options -------------------------------------------------------------------------

    def _check_open(self, call):
        if self._problem is not None:
            raise RuntimeError(
                f"phase '{self.name}': {call} after Problem.setup(); add options before setup"
            )

    def set_time_options(self, fix_initial=None, fix_duration=None, initial_val=None,
                         duration_val=None, initial_bounds=None, duration_bounds=None,
                         initial_ref=None, initial_ref0=None, duration_ref=None,
                         duration_ref0=None, units=None, targets=None, input_initial=None,
                         name=None):
        """Time options (Dymos' names). ``*_bounds`` are ``(lower, upper)`` pairs."""
        self._check_open("set_time_options")
        if name not in (None, "time"):
            raise NotImplementedError("a time variable named other than 'time' is not supported")
        if isinstance(targets, str):
            targets = [targets]
        self._time.update(_drop_none(dict(
            fix_initial=fix_initial, fix_duration=fix_duration,
            initial_val=_num("initial_val", initial_val),
            duration_val=_num("duration_val", duration_val),
            initial_bounds=_bounds("initial_bounds", initial_bounds),
            duration_bounds=_bounds("duration_bounds", duration_bounds),
            initial_ref=initial_ref, initial_ref0=initial_ref0, duration_ref=duration_ref,
            duration_ref0=duration_ref0, units=units,
            targets=None if targets is None else list(targets), input_initial=input_initial)))

    def add_state(self, name, rate_source=None, units=_UNSET, shape=None, targets=None,
                  fix_initial=False, fix_final=False, lower=None, upper=None, ref=None,
                  ref0=None, scaler=None, adder=None, defect_ref=None, defect_scaler=None,
                  initial_bounds=None, final_bounds=None, input_initial=False, opt=True,
                  solve_segments=False):
        """A state whose rate is the ODE output (or any phase variable) ``rate_source``."""
        self._check_open("add_state")
        if rate_source is None:
            raise TypeError(f"add_state('{name}') needs rate_source=")
        if not opt:
            raise NotImplementedError(f"state '{name}': opt=False is not supported")
        if solve_segments:
            raise NotImplementedError(f"state '{name}': solve_segments is not supported")
        self._states.append((name, _drop_none(dict(
            rate_source=rate_source, units=None if units is _UNSET else units,
            shape=None if shape is None else [int(s) for s in np.atleast_1d(shape)],
            targets=None if targets is None else list(np.atleast_1d(targets)),
            fix_initial=_flags(fix_initial), fix_final=_flags(fix_final),
            lower=_num("lower", lower), upper=_num("upper", upper), ref=ref, ref0=ref0,
            scaler=scaler, adder=adder, defect_ref=defect_ref, defect_scaler=defect_scaler,
            initial_bounds=_bounds("initial_bounds", initial_bounds),
            final_bounds=_bounds("final_bounds", final_bounds),
            input_initial=input_initial or None))))

    def add_control(self, name, units=_UNSET, shape=None, opt=True, fix_initial=False,
                    fix_final=False, lower=None, upper=None, ref=None, ref0=None, scaler=None,
                    adder=None, targets=None, rate_targets=None, rate2_targets=None,
                    continuity=True, rate_continuity=True, rate2_continuity=False,
                    continuity_scaler=None, rate_continuity_scaler=None,
                    rate2_continuity_scaler=None, control_type="full", order=None):
        """A control, with its value at the nodes as design variables."""
        self._check_open("add_control")
        if control_type not in ("full", "polynomial"):
            raise ValueError(f"control '{name}': control_type must be 'full' or 'polynomial'")
        if rate2_targets is not None:
            raise NotImplementedError(f"control '{name}': rate2_targets is not supported")
        if control_type == "polynomial":
            extra = {k: v for k, v in dict(
                scaler=scaler, adder=adder, continuity_scaler=continuity_scaler,
                rate_continuity_scaler=rate_continuity_scaler,
                rate2_continuity_scaler=rate2_continuity_scaler).items() if v is not None}
            if extra:
                raise NotImplementedError(
                    f"polynomial control '{name}': {sorted(extra)} not supported")
            return self.add_polynomial_control(
                name, order=order, units=units, shape=shape, opt=opt, fix_initial=fix_initial,
                fix_final=fix_final, lower=lower, upper=upper, ref=ref, ref0=ref0,
                targets=targets, rate_targets=rate_targets)
        if order is not None:
            raise ValueError(f"control '{name}': order= is for control_type='polynomial'")
        lst = lambda t: None if t is None else list(np.atleast_1d(t))  # noqa: E731
        self._controls.append((name, _drop_none(dict(
            units=None if units is _UNSET else units,
            shape=None if shape is None else [int(s) for s in np.atleast_1d(shape)],
            opt=opt, fix_initial=fix_initial, fix_final=fix_final,
            lower=_num("lower", lower), upper=_num("upper", upper), ref=ref, ref0=ref0,
            scaler=scaler, adder=adder, targets=lst(targets), rate_targets=lst(rate_targets),
            continuity=continuity,
            rate_continuity=rate_continuity, rate2_continuity=rate2_continuity,
            continuity_scaler=continuity_scaler, rate_continuity_scaler=rate_continuity_scaler,
            rate2_continuity_scaler=rate2_continuity_scaler))))

    def add_polynomial_control(self, name, order, units=_UNSET, shape=None, opt=True,
                               fix_initial=False, fix_final=False, lower=None, upper=None,
                               ref=None, ref0=None, targets=None, rate_targets=None,
                               rate2_targets=None):
        """A control that is one polynomial of ``order`` over the whole phase (its values
        at ``order + 1`` LGL nodes are the design variables)."""
        self._check_open("add_polynomial_control")
        if order is None or int(order) != order or order < 1:
            raise ValueError(f"polynomial control '{name}': order must be a positive integer")
        lst = lambda t: None if t is None else list(np.atleast_1d(t))  # noqa: E731
        self._polynomial_controls.append((name, _drop_none(dict(
            order=int(order), units=None if units is _UNSET else units,
            shape=None if shape is None else [int(s) for s in np.atleast_1d(shape)],
            opt=opt, fix_initial=fix_initial, fix_final=fix_final,
            lower=_num("lower", lower), upper=_num("upper", upper), ref=ref, ref0=ref0,
            targets=lst(targets), rate_targets=lst(rate_targets),
            rate2_targets=lst(rate2_targets)))))

    def add_parameter(self, name, val=0.0, units=_UNSET, opt=True, lower=None, upper=None,
                      ref=None, ref0=None, scaler=None, adder=None, targets=None,
                      static_target=False, include_timeseries=False, shape=None):
        """A parameter: one value for the whole phase, a design variable unless ``opt=False``
        (Dymos' default is ``opt=True``)."""
        self._check_open("add_parameter")
        self._parameters.append((name, _parameter_options(
            name, val, units, opt, lower, upper, ref, ref0, scaler, adder, targets,
            static_target, include_timeseries, shape)))

    def add_boundary_constraint(self, name, loc, lower=None, upper=None, equals=None,
                                indices=None, ref=None, ref0=None, scaler=None, adder=None,
                                linear=False, units=None, shape=None):
        """Constrain a variable (or ``"name = expr"``) at ``loc`` = ``'initial'`` or ``'final'``."""
        self._check_open("add_boundary_constraint")
        if loc not in ("initial", "final"):
            raise ValueError(f"boundary constraint '{name}': loc must be 'initial' or 'final', got {loc!r}")
        self._boundary.append((name, loc, _bound(name, lower, upper, equals, indices, ref,
                                                 ref0, scaler, adder, linear), units))

    def add_path_constraint(self, name, lower=None, upper=None, equals=None, indices=None,
                            ref=None, ref0=None, scaler=None, adder=None, units=None,
                            shape=None):
        """Constrain a variable (or ``"name = expr"``) at every node."""
        self._check_open("add_path_constraint")
        self._path.append((name, _bound(name, lower, upper, equals, indices, ref, ref0,
                                        scaler, adder, False), units))

    def add_objective(self, name, loc="final", index=None, ref=None, ref0=None, scaler=None,
                      adder=None, shape=None):
        """Minimize a variable (or ``"name = expr"``) at ``loc``; a negative ``scaler`` or
        ``ref`` maximizes."""
        self._check_open("add_objective")
        if loc not in ("initial", "final"):
            raise ValueError(f"objective '{name}': loc must be 'initial' or 'final', got {loc!r}")
        self._objectives.append((name, loc, _drop_none(dict(
            index=index, ref=ref, ref0=ref0, scaler=scaler, adder=adder))))

    def add_timeseries_output(self, name, output_name=None, units=None, shape=None):
        """Add an ODE output or an expression ``"name = expr"`` to the timeseries (every ODE
        output is already there)."""
        self._check_open("add_timeseries_output")
        if output_name is not None or units is not None:
            raise NotImplementedError("add_timeseries_output: output_name/units are not supported")
        self._timeseries.append(name)

    # --- guesses (Dymos 1.10 names) ------------------------------------------------------

    def set_time_val(self, initial=None, duration=None, units=None):
        """Guess (or fix, with ``fix_initial``/``fix_duration``) the initial time and duration."""
        self._guess(("time", None if initial is None else float(initial),
                     None if duration is None else float(duration), units))

    def set_state_val(self, name, vals=None, time_vals=None, units=None,
                      interpolation_kind="linear"):
        """Guess a state: ``vals`` from the phase's start to its end (two values: a line), or
        at ``time_vals``; in ``units`` when not in the state's own."""
        self._guess_var("set_state_val", name, vals, time_vals, units, interpolation_kind)

    def set_control_val(self, name, vals=None, time_vals=None, units=None,
                        interpolation_kind="linear"):
        """Guess a control, as :meth:`set_state_val`."""
        self._guess_var("set_control_val", name, vals, time_vals, units, interpolation_kind)

    def set_polynomial_control_val(self, name, vals=None, time_vals=None, units=None,
                                   interpolation_kind="linear"):
        """Guess a polynomial control, as :meth:`set_state_val`."""
        self._guess_var("set_polynomial_control_val", name, vals, time_vals, units,
                        interpolation_kind)

    def set_parameter_val(self, name, val=None, units=None):
        """Set a parameter's value (given in ``units`` when not in the parameter's own)."""
        self._guess(("parameter", name, _as_list(val), units))

    def interp(self, name=None, ys=None, xs=None, nodes=None, kind="linear", axis=0):
        """A guess for ``problem.set_val('traj.<phase>.states:<name>', ...)``: ``ys`` at
        ``xs`` (times; default: evenly from the phase's start to its end), interpolated onto
        the nodes when it is set. (Unlike Dymos, it is not an array.)"""
        if nodes is not None:
            raise NotImplementedError("interp: nodes= is not supported (the nodes are chosen by the variable)")
        return _Interp(self, name, ys, xs, kind)

    def _guess_var(self, call, name, vals, time_vals, units, kind):
        if vals is None:
            raise TypeError(f"{call}('{name}') needs vals")
        if kind not in ("linear", "cubic"):
            raise ValueError(f"{call}: interpolation_kind must be 'linear' or 'cubic', got {kind!r}")
        vals = np.asarray(vals, dtype=float)
        rows = vals.reshape(vals.shape[0], -1) if vals.ndim > 0 else vals.reshape(1, 1)
        times = None if time_vals is None else [float(t) for t in np.asarray(time_vals).reshape(-1)]
        self._guess(("var", name, [list(map(float, r)) for r in rows], times, kind, units))

    def _guess(self, g):
        if self._problem is None:
            self._pending.append(g)
        else:
            self._problem._apply_guess(self.name, g)

    def _units_of(self, name):
        """The units of a phase variable or ODE output by name (``KeyError`` when unknown)."""
        if name in ("time", "t"):
            return self._time.get("units", "s")
        if name == "time_phase":
            return self._time.get("units", "s")
        for group in (self._states, self._controls, self._polynomial_controls,
                      self._parameters):
            for n, opts in group:
                if n == name:
                    return opts.get("units")
        for n, units in _ode_output_units(self._ode):
            if n == name:
                return units
        raise KeyError(name)

    def _in_own_units(self, name, bound, units):
        """A constraint given in ``units`` as bounds in its variable's own units (Dymos'
        ``units=`` of a constraint: its values and ``ref``/``ref0`` are in those units)."""
        if units is None:
            return bound
        try:
            have = self._units_of(name)
        except KeyError:
            raise NotImplementedError(
                f"phase '{self.name}' constraint '{name}': units= needs a state, control, "
                "parameter, time or ODE output with declared units") from None
        from ._core import unit_conversion
        factor, offset = unit_conversion(units, have)
        if factor == 1.0 and offset == 0.0:
            return bound
        out = dict(bound)
        for k in ("lower", "upper", "equals", "ref", "ref0"):
            if k in out:
                out[k] = (out[k] + offset) * factor
        if "scaler" in out or "adder" in out:
            raise NotImplementedError(
                f"phase '{self.name}' constraint '{name}': scaler/adder with units= in units "
                f"other than the variable's ({have}); give ref/ref0")
        return out

    def _parameter_spec(self, name, opts):
        """A parameter's options as the core takes them: in the timeseries when
        add_timeseries_output names it (Dymos' parameter timeseries); without
        ``static_target`` when the ODE is an ExprODE, whose inputs all take a value per node
        (the static value, broadcast, is the same input; Dymos' flag says how the ODE
        declared the input, and an ExprODE declares none static)."""
        opts = dict(opts)
        if name in self._timeseries:
            opts["include_timeseries"] = True
        if self._ode[0] == "expr":
            opts.pop("static_target", None)
        return opts

    def _spec(self):
        return {
            "name": self.name,
            "ode": self._ode,
            "transcription": self.transcription._spec(),
            "time": dict(self._time),
            "states": list(self._states),
            "controls": list(self._controls),
            "polynomial_controls": list(self._polynomial_controls),
            # A parameter named by add_timeseries_output is in the timeseries by its
            # include_timeseries option (Dymos' parameter timeseries).
            "parameters": [(n, self._parameter_spec(n, o)) for n, o in self._parameters],
            "boundary": [(n, loc, self._in_own_units(n, b, u)) for n, loc, b, u in self._boundary],
            "path": [(n, self._in_own_units(n, b, u)) for n, b, u in self._path],
            "objectives": list(self._objectives),
            "timeseries": [n for n in self._timeseries
                           if n not in {p for p, _ in self._parameters}],
        }


class _Interp:
    """What :meth:`Phase.interp` returns: samples interpolated onto the nodes by ``set_val``."""

    def __init__(self, phase, name, ys, xs, kind):
        if ys is None:
            raise TypeError("interp needs ys")
        if kind not in ("linear", "cubic"):
            raise ValueError(f"interp: kind must be 'linear' or 'cubic', got {kind!r}")
        self.phase, self.name, self.kind = phase, name, kind
        ys = np.asarray(ys, dtype=float)
        self.rows = [list(map(float, r)) for r in ys.reshape(ys.shape[0], -1)]
        self.xs = None if xs is None else [float(x) for x in np.asarray(xs).reshape(-1)]
