"""A trajectory: phases in order, their linkages and the trajectory's parameters."""

from ._options import _UNSET, _parameter_options
from .phase import Phase


class Trajectory:
    """Phases added by :meth:`add_phase`, linked by :meth:`link_phases`."""

    def __init__(self, **options):
        if options:
            raise TypeError(f"Trajectory() got unknown option(s) {sorted(options)}")
        self._phases = []
        self._links = []
        self._parameters = []
        self._problem = None

    def add_phase(self, name, phase, **kwargs):
        """Add ``phase`` under ``name``; returns the phase."""
        if kwargs:
            raise TypeError(f"add_phase got unknown option(s) {sorted(kwargs)}")
        if not isinstance(phase, Phase):
            raise TypeError(f"add_phase('{name}', ...) needs a dymos_rs.Phase, got {phase!r}")
        if any(n == name for n, _ in self._phases):
            raise ValueError(f"the trajectory already has a phase named '{name}'")
        if phase.name is not None:
            raise ValueError(f"this phase is already in a trajectory as '{phase.name}'")
        phase.name = name
        self._phases.append((name, phase))
        return phase

    @property
    def phases(self):
        """The phases by name."""
        return dict(self._phases)

    def link_phases(self, phases, vars=None, locs=("final", "initial"), connected=False):
        """Make each phase's end continuous with the next one's start in ``vars`` (``'*'``:
        time and every state the phases share), by constraint or, with ``connected=True``,
        by connection."""
        if tuple(locs) != ("final", "initial"):
            raise NotImplementedError("link_phases: only locs=('final', 'initial') is supported")
        vars = ["*"] if vars is None else ([vars] if isinstance(vars, str) else list(vars))
        self._links.append((list(phases), vars, bool(connected)))

    def add_parameter(self, name, val=0.0, units=_UNSET, opt=True, lower=None, upper=None,
                      ref=None, ref0=None, scaler=None, adder=None, targets=None,
                      static_target=False, include_timeseries=False, shape=None):
        """A parameter shared by the phases: each phase whose ODE has an input of that name
        takes it, or as ``targets`` says per phase, as in Dymos: ``{'climb': ['m_fuel'],
        'cruise': None}`` feeds the ODE inputs listed in that phase (``None``: not that
        phase); a phase left out of the dict takes it by name. A list (not a dict) names
        the ODE inputs in every phase."""
        per_phase = None
        if isinstance(targets, dict):
            per_phase = {str(k): v for k, v in targets.items()}
            targets = None
        self._parameters.append((name, _parameter_options(
            name, val, units, opt, lower, upper, ref, ref0, scaler, adder, targets,
            static_target, include_timeseries, shape), per_phase))

    def _spec(self):
        phases = {n: p._spec() for n, p in self._phases}
        for name, opts, per_phase in self._parameters:
            for phase, tgts in (per_phase or {}).items():
                if phase not in phases:
                    raise ValueError(
                        f"trajectory parameter '{name}': targets name phase '{phase}', which "
                        f"is not in the trajectory (phases: {list(phases)})")
                spec = phases[phase]
                if tgts is None:
                    if name in _ode_inputs(spec["ode"]):
                        raise NotImplementedError(
                            f"trajectory parameter '{name}': targets[{phase!r}] = None, but "
                            f"that phase's ODE has an input '{name}', which dymos_rs connects "
                            "by name; rename the input or give the targets")
                    continue
                if isinstance(tgts, str):
                    if tgts != name:
                        raise NotImplementedError(
                            f"trajectory parameter '{name}': targets[{phase!r}] = {tgts!r} "
                            "names a phase parameter of another name; give the ODE inputs "
                            f"as a list, e.g. [{tgts!r}]")
                    continue
                # Dymos adds a phase parameter, never optimized, feeding these inputs; the
                # trajectory's value and design variable govern it.
                local = dict(opts, targets=[str(t) for t in tgts], opt=False)
                for k in ("lower", "upper", "ref", "ref0", "scaler", "adder"):
                    local.pop(k, None)
                params = [(n, o) for n, o in spec["parameters"] if n != name]
                spec["parameters"] = params + [(name, local)]
        return {
            "phases": [phases[n] for n, _ in self._phases],
            "links": list(self._links),
            "parameters": [(n, o) for n, o, _ in self._parameters],
        }


def _ode_inputs(ode_spec):
    """The input names of a phase's ODE spec (an ExprODE's or a Python class's)."""
    if ode_spec[0] == "expr":
        return [name for name, _, _ in ode_spec[1]]
    return [name for name, _, _ in ode_spec[2]]
