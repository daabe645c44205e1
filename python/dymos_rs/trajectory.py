"""A trajectory: phases in order, their linkages and the trajectory's parameters."""

from .phase import Phase, _UNSET, _parameter_options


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
        """A parameter shared by the phases (each phase whose ODE has an input of that name,
        or its ``targets``)."""
        self._parameters.append((name, _parameter_options(
            name, val, units, opt, lower, upper, ref, ref0, scaler, adder, targets,
            static_target, include_timeseries, shape)))

    def _spec(self):
        return {
            "phases": [p._spec() for _, p in self._phases],
            "links": list(self._links),
            "parameters": list(self._parameters),
        }
