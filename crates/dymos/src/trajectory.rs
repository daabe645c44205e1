//! A trajectory: phases, the linkages between them, and parameters shared by them.

use crate::error::DymosError;
use crate::handle::PhaseHandle;
use crate::ode_system::OdeSystem;
use crate::paths;
use crate::phase::{Bound, Loc, ParameterOptions, Phase, PhaseLayout, Transcribed};
use crate::transcription::add_linkage_systems;
use dymos_model::{Constraint, DesignVar, Group, IndepVarComp};

/// A phase whose ODE type is erased, as a trajectory holds it.
pub trait AnyPhase {
    /// The phase's name.
    fn phase_name(&self) -> &str;
    #[doc(hidden)]
    fn transcribe_any(&self) -> Result<TranscribedPhase, DymosError>;
    #[doc(hidden)]
    fn connect_parameter(&mut self, name: &str, opts: &ParameterOptions) -> bool;
    #[doc(hidden)]
    fn state_names(&self) -> Vec<String>;
    #[doc(hidden)]
    fn sim_model(&self) -> Result<crate::simulate::SimModel, DymosError>;
    #[doc(hidden)]
    fn connect_initial(&mut self, var: &str) -> Result<(), String>;
    /// The phase's grid.
    fn grid_spec(&self) -> &crate::grid::GridSpec;
    /// The bounds and path-constraint limits the phase declares, and its grid.
    fn limits(&self) -> crate::limits::PhaseLimits;
    #[doc(hidden)]
    fn clone_phase(&self) -> Box<dyn AnyPhase>;
    #[doc(hidden)]
    fn set_grid_spec(&mut self, grid: crate::grid::GridSpec);
    #[doc(hidden)]
    fn memory_size(&self) -> Result<crate::memory::PhaseSize, DymosError>;
    #[doc(hidden)]
    fn free_default_initial_time(&mut self, linked: bool) -> bool;
}

/// A transcribed phase (opaque).
pub struct TranscribedPhase(pub(crate) Transcribed);

impl<O: OdeSystem> AnyPhase for Phase<O> {
    fn phase_name(&self) -> &str {
        &self.name
    }
    fn transcribe_any(&self) -> Result<TranscribedPhase, DymosError> {
        self.transcribe().map(TranscribedPhase)
    }
    fn connect_parameter(&mut self, name: &str, opts: &ParameterOptions) -> bool {
        self.take_parameter(name, opts)
    }
    fn state_names(&self) -> Vec<String> {
        self.states.iter().map(|s| s.0.clone()).collect()
    }
    fn grid_spec(&self) -> &crate::grid::GridSpec {
        &self.grid
    }
    fn sim_model(&self) -> Result<crate::simulate::SimModel, DymosError> {
        Phase::sim_model(self)
    }
    fn limits(&self) -> crate::limits::PhaseLimits {
        self.declared_limits()
    }
    fn clone_phase(&self) -> Box<dyn AnyPhase> {
        Box::new(self.clone())
    }
    fn set_grid_spec(&mut self, grid: crate::grid::GridSpec) {
        self.grid = grid;
    }
    fn memory_size(&self) -> Result<crate::memory::PhaseSize, DymosError> {
        self.memory_size()
    }
    fn free_default_initial_time(&mut self, linked: bool) -> bool {
        self.time.free_default_initial(linked)
    }
    fn connect_initial(&mut self, var: &str) -> Result<(), String> {
        if var == "time" {
            if self.time.fix_initial {
                return Err("has a fixed initial time; a connected linkage sets it, so set fix_initial = false".into());
            }
            self.time.input_initial = true;
            return Ok(());
        }
        match self.state_mut(var) {
            Some(o) if o.fix_initial => Err("is fixed at the start; a connected linkage sets it, so drop fix_initial".into()),
            Some(o) => {
                o.input_initial = true;
                Ok(())
            }
            None => Err("is not a state of this phase (connected linkages carry time and states; use a linkage constraint for other variables)".into()),
        }
    }
}

/// `a_mult * a(loc_a) + b_mult * b(loc_b)` bounded, between two phases' variables
/// (`time`, states, controls, control rates, parameters, ODE outputs; a parameter has one
/// value, so its `loc` does not matter). The bound's entries, scaling and
/// [`linear`](Bound::linear) flag apply to the combination.
#[derive(Debug, Clone, PartialEq)]
pub struct LinkageConstraint {
    /// First phase.
    pub phase_a: String,
    /// Its variable.
    pub var_a: String,
    /// Where in the first phase.
    pub loc_a: Loc,
    /// Second phase.
    pub phase_b: String,
    /// Its variable.
    pub var_b: String,
    /// Where in the second phase.
    pub loc_b: Loc,
    /// Multiplier of `a` (default 1).
    pub a_mult: f64,
    /// Multiplier of `b` (default -1: the difference).
    pub b_mult: f64,
    /// The bound on the combination (default equals 0).
    pub bound: Bound,
}

impl LinkageConstraint {
    /// `a(end of phase_a) - b(start of phase_b) = 0`.
    pub fn continuity(phase_a: &str, var_a: &str, phase_b: &str, var_b: &str) -> Self {
        LinkageConstraint {
            phase_a: phase_a.into(),
            var_a: var_a.into(),
            loc_a: Loc::Final,
            phase_b: phase_b.into(),
            var_b: var_b.into(),
            loc_b: Loc::Initial,
            a_mult: 1.0,
            b_mult: -1.0,
            bound: Bound::equals(0.0),
        }
    }
    /// Choose the locations.
    pub fn at(mut self, loc_a: Loc, loc_b: Loc) -> Self {
        self.loc_a = loc_a;
        self.loc_b = loc_b;
        self
    }
    /// Choose the multipliers.
    pub fn mults(mut self, a_mult: f64, b_mult: f64) -> Self {
        self.a_mult = a_mult;
        self.b_mult = b_mult;
        self
    }
    /// Choose the bound.
    pub fn bound(mut self, bound: Bound) -> Self {
        self.bound = bound;
        self
    }
}

/// A parameter of the trajectory, fanned out to every phase that uses it.
#[derive(Clone)]
pub(crate) struct TrajParameter {
    pub name: String,
    pub opts: ParameterOptions,
}

/// One or more phases, linked, with shared parameters.
///
/// Two phases of the double integrator `x'' = u`, `|u| <= 1`: `accel` on `[0, 0.5]` from
/// rest at 0, `brake` on `[0.5, 1]` ending at rest, linked end to start in `x` and `v`,
/// maximizing the distance. Without the linkage `brake` could start anywhere; with it the
/// two phases are one trajectory whose optimum is bang-bang with the switch on the phase
/// boundary: full thrust, then full braking, `x(1) = 0.25`.
///
/// ```
/// use dymos::prelude::*;
/// #[derive(Clone)]
/// struct DoubleIntegrator;
/// impl Ode for DoubleIntegrator {
///     fn setup(&mut self, s: &mut AdSetup) {
///         s.add_input("u", 1);
///         s.add_output("u_sq", 1);
///     }
///     fn compute<D: Scalar>(&self, i: &AdVals<D>, o: &mut AdValsMut<D>) {
///         o.set("u_sq", i.scalar("u") * i.scalar("u"));
///     }
/// }
/// // `first`: the start is fixed (at rest at 0); otherwise the end is (at rest).
/// let phase = |name: &str, first: bool| {
///     let mut p = Phase::new(name, DoubleIntegrator, GridSpec::radau(2, 3));
///     p.set_time_options(TimeOptions::new().fix_duration(true));
///     p.add_state("x", StateOptions::new("v").fix_initial(first));
///     p.add_state("v", StateOptions::new("u").fix_initial(first).fix_final(!first));
///     p.add_control("u", ControlOptions::new().bounds(-1.0, 1.0));
///     p
/// };
/// let mut brake = phase("brake", false);
/// brake.add_objective("x", Loc::Final, -1.0);
///
/// let mut traj = Trajectory::new();
/// let (a, b) = (traj.add_phase(phase("accel", true)), traj.add_phase(brake));
/// traj.link_phases(&[&a, &b], &["x", "v"]);
/// let mut p = OptimalControlProblem::new(traj, DerivMode::Auto)?;
/// p.set_time(&a, 0.0, 0.5)?;
/// p.set_time(&b, 0.5, 0.5)?;
/// for (ph, x, v) in [(&a, [0.0, 0.1], [0.0, 0.4]), (&b, [0.1, 0.2], [0.4, 0.0])] {
///     p.set_linear_guess(ph, "x", &x[..1], &x[1..])?;
///     p.set_linear_guess(ph, "v", &v[..1], &v[1..])?;
/// }
/// let r = p.run_driver(&*default_solver(), &NlpSettings::default())?;
///
/// assert_eq!(r.solution.status, Status::Optimal);
/// assert!((p.final_value(&b, "x")? - 0.25).abs() < 1e-6);
/// assert!((p.final_value(&a, "v")? - 0.5).abs() < 1e-6); // full thrust for 0.5 s
/// // The linkage: the brake phase starts where the first one ends.
/// for v in ["x", "v"] {
///     assert!((p.initial_value(&b, v)? - p.final_value(&a, v)?).abs() < 1e-9);
/// }
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
#[derive(Default)]
pub struct Trajectory {
    pub(crate) phases: Vec<Box<dyn AnyPhase>>,
    pub(crate) linkages: Vec<LinkageConstraint>,
    /// Constraints on expressions of boundary values (`add_linkage_expression`).
    pub(crate) link_exprs: Vec<crate::LinkageExpression>,
    /// `(phases, vars)` of `link_phases` calls, expanded at transcription.
    pub(crate) links: Vec<(Vec<String>, Vec<String>)>,
    /// `(phase_a, phase_b, var)` carried by connection (the end of `a` is the start of `b`).
    pub(crate) connected: Vec<(String, String, String)>,
    pub(crate) params: Vec<TrajParameter>,
}

impl Clone for Trajectory {
    /// A copy with every phase's definition (its ODE, grid, variables and constraints),
    /// linkages and parameters: what re-transcription on a new grid starts from.
    fn clone(&self) -> Self {
        Trajectory {
            phases: self.phases.iter().map(|p| p.clone_phase()).collect(),
            linkages: self.linkages.clone(),
            link_exprs: self.link_exprs.clone(),
            links: self.links.clone(),
            connected: self.connected.clone(),
            params: self.params.clone(),
        }
    }
}

impl Trajectory {
    /// An empty trajectory.
    pub fn new() -> Self {
        Self::default()
    }
    /// Add a phase; the returned [`PhaseHandle`] holds its name, for every later call that
    /// names the phase (`p.set_time(&ph, ..)`, `p.final_value(&ph, "x")`, linkages).
    pub fn add_phase(&mut self, phase: impl AnyPhase + 'static) -> PhaseHandle {
        let handle = PhaseHandle::new(phase.phase_name());
        self.phases.push(Box::new(phase));
        handle
    }
    /// Link each phase's end to the next one's start in `vars` (`"*"` for time and every
    /// state the two phases share), as equality constraints for the optimizer. Branching is
    /// two calls from the same phase.
    pub fn link_phases(&mut self, phases: &[&str], vars: &[&str]) -> &mut Self {
        self.links.push((
            phases.iter().map(|s| s.to_string()).collect(),
            vars.iter().map(|s| s.to_string()).collect(),
        ));
        self
    }
    /// Link each phase's end to the next one's start in `vars` (`"*"` for time and every
    /// state the two phases share) by connection: the next phase's initial time and states
    /// are not design variables but the previous phase's final values, so the NLP is smaller
    /// than with [`link_phases`](Self::link_phases). The phases are transcribed in order.
    pub fn link_phases_connected(
        &mut self,
        phases: &[&str],
        vars: &[&str],
    ) -> Result<&mut Self, DymosError> {
        for w in phases.windows(2) {
            let (a, b) = (w[0], w[1]);
            let find = |n: &str| self.phases.iter().position(|p| p.phase_name() == n);
            let (Some(ia), Some(ib)) = (find(a), find(b)) else {
                return Err(DymosError::UnknownLinkedPhase {
                    phase: if find(a).is_none() { a } else { b }.into(),
                    linkage: "link_phases_connected",
                    known: self
                        .phases
                        .iter()
                        .map(|p| p.phase_name())
                        .collect::<Vec<_>>()
                        .join(", "),
                });
            };
            if ia == ib {
                return Err(DymosError::Phase {
                    phase: a.into(),
                    variable: "linkage".into(),
                    reason: "a phase cannot be connected to itself".into(),
                });
            }
            let mut names = Vec::new();
            for v in vars {
                if *v == "*" {
                    names.push("time".to_string());
                    let sb = self.phases[ib].state_names();
                    names.extend(
                        self.phases[ia]
                            .state_names()
                            .into_iter()
                            .filter(|s| sb.contains(s)),
                    );
                } else {
                    names.push(v.to_string());
                }
            }
            for v in names {
                if self.connected.iter().any(|(_, pb, pv)| pb == b && *pv == v) {
                    return Err(DymosError::Phase {
                        phase: b.into(),
                        variable: v,
                        reason: "already receives its initial value from a connected linkage; a phase start has one source".into(),
                    });
                }
                self.phases[ib]
                    .connect_initial(&v)
                    .map_err(|reason| DymosError::Phase {
                        phase: b.into(),
                        variable: v.clone(),
                        reason,
                    })?;
                self.connected.push((a.into(), b.into(), v));
            }
        }
        self.check_connected_cycles()?;
        Ok(self)
    }

    /// A cycle of connected phases (a's end feeds b's start ... feeds a's start) has no
    /// evaluation order.
    fn check_connected_cycles(&self) -> Result<(), DymosError> {
        for (start, _, _) in &self.connected {
            let mut frontier = vec![start.clone()];
            let mut seen: Vec<String> = Vec::new();
            while let Some(p) = frontier.pop() {
                for (a, b, _) in &self.connected {
                    if *a == p {
                        if b == start {
                            return Err(DymosError::Phase {
                                phase: start.clone(),
                                variable: "linkage".into(),
                                reason: "connected linkages form a cycle of phases; make one of them a linkage constraint (link_phases)".into(),
                            });
                        }
                        if !seen.contains(b) {
                            seen.push(b.clone());
                            frontier.push(b.clone());
                        }
                    }
                }
            }
        }
        Ok(())
    }

    /// Add a general linkage constraint.
    pub fn add_linkage_constraint(&mut self, c: LinkageConstraint) -> &mut Self {
        self.linkages.push(c);
        self
    }
    /// A parameter of the whole trajectory (fixed, or optimized with
    /// [`ParameterOptions::optimize`]), connected to the parameter or ODE input of that name
    /// in every phase that has one.
    pub fn add_parameter(&mut self, name: &str, opts: ParameterOptions) -> &mut Self {
        self.params.push(TrajParameter {
            name: name.into(),
            opts,
        });
        self
    }

    /// Optimize the initial time of every phase that left `fix_initial` at its default and
    /// whose options ask for it optimized (initial-time bounds, or a linkage to its start
    /// time: [`TimeOptions::fix_initial`](crate::TimeOptions::fix_initial)), as Dymos,
    /// whose default is an optimized initial time, builds them. The phases freed.
    pub(crate) fn free_default_initial_times(&mut self) -> Vec<String> {
        let mut linked: Vec<String> = Vec::new();
        for (phases, vars) in &self.links {
            if vars.iter().any(|v| v == "time" || v == "*") {
                linked.extend(phases.iter().skip(1).cloned());
            }
        }
        for l in &self.linkages {
            for (phase, var, loc) in [
                (&l.phase_a, &l.var_a, l.loc_a),
                (&l.phase_b, &l.var_b, l.loc_b),
            ] {
                if var == "time" && loc == Loc::Initial {
                    linked.push(phase.clone());
                }
            }
        }
        let mut freed = Vec::new();
        for ph in &mut self.phases {
            let is_linked = linked.iter().any(|n| n == ph.phase_name());
            if ph.free_default_initial_time(is_linked) {
                freed.push(ph.phase_name().to_string());
            }
        }
        freed
    }

    /// Fan the trajectory parameters out (each phase takes the ones it uses); returns, per
    /// parameter, the phases that took it.
    pub(crate) fn fan_out_parameters(&mut self) -> Result<Vec<Vec<String>>, DymosError> {
        let mut users = Vec::new();
        for p in &self.params {
            p.opts.check().map_err(|reason| DymosError::Phase {
                phase: "(trajectory)".into(),
                variable: p.name.clone(),
                reason,
            })?;
            let mut took = Vec::new();
            for ph in &mut self.phases {
                if ph.connect_parameter(&p.name, &p.opts) {
                    took.push(ph.phase_name().to_string());
                }
            }
            if took.is_empty() {
                return Err(DymosError::Phase {
                    phase: "(trajectory)".into(),
                    variable: p.name.clone(),
                    reason: "trajectory parameter is used by no phase (no phase parameter or ODE input has this name); remove it or rename it".into(),
                });
            }
            users.push(took);
        }
        Ok(users)
    }

    /// The linkage constraints of `link_phases` calls and `add_linkage_constraint`.
    pub(crate) fn all_linkages(
        &self,
        layouts: &[PhaseLayout],
    ) -> Result<Vec<LinkageConstraint>, DymosError> {
        let find = |name: &str| {
            layouts
                .iter()
                .find(|l| l.name == name)
                .ok_or_else(|| DymosError::UnknownLinkedPhase {
                    phase: name.into(),
                    linkage: "link_phases",
                    known: layouts
                        .iter()
                        .map(|l| l.name.as_str())
                        .collect::<Vec<_>>()
                        .join(", "),
                })
        };
        let mut out = Vec::new();
        for (phases, vars) in &self.links {
            for w in phases.windows(2) {
                let (a, b) = (find(&w[0])?, find(&w[1])?);
                let mut names: Vec<String> = Vec::new();
                for v in vars {
                    if v == "*" {
                        names.push("time".into());
                        names.extend(
                            a.states
                                .iter()
                                .filter(|s| b.states.iter().any(|t| t.0 == s.0))
                                .map(|s| s.0.clone()),
                        );
                    } else {
                        names.push(v.clone());
                    }
                }
                for v in names {
                    out.push(LinkageConstraint::continuity(&w[0], &v, &w[1], &v));
                }
            }
        }
        out.extend(self.linkages.iter().cloned());
        Ok(out)
    }
}

type NamedDvs = Vec<(String, DesignVar)>;
type NamedCons = Vec<(String, Constraint)>;

/// Add the trajectory's parameters (an independent-variable component `traj`) and
/// linkages (components `link_<k>`) to the root group; returns design variables and
/// constraints (root paths).
pub(crate) fn add_trajectory_systems(
    traj: &Trajectory,
    users: &[Vec<String>],
    layouts: &[PhaseLayout],
    root: &mut Group,
) -> Result<(NamedDvs, NamedCons), DymosError> {
    let mut dvs = Vec::new();
    let mut cons = Vec::new();
    if traj.params.iter().any(|p| !p.opts.connected) {
        let mut ivc = IndepVarComp::new();
        for p in traj.params.iter().filter(|p| !p.opts.connected) {
            let v = ivc
                .add_output(&paths::parameter(&p.name), p.opts.val.len())
                .val(&p.opts.val);
            if let Some(u) = &p.opts.units {
                v.units(u);
            }
        }
        root.add_ivc("traj", ivc, &[]);
    }
    for (p, took) in traj.params.iter().zip(users) {
        if !p.opts.connected {
            for ph in took {
                root.connect(
                    &format!("traj.parameters:{}", p.name),
                    &format!("{ph}.param_{}.val", p.name),
                );
            }
        }
        if p.opts.opt && !p.opts.connected {
            dvs.push((format!("traj.parameters:{}", p.name), p.opts.design_var()));
        }
    }
    for (a, b, v) in &traj.connected {
        let la = layouts
            .iter()
            .find(|l| &l.name == a)
            .ok_or_else(|| DymosError::UnknownPhase(a.clone()))?;
        let lb = layouts
            .iter()
            .find(|l| &l.name == b)
            .ok_or_else(|| DymosError::UnknownPhase(b.clone()))?;
        let (path, idx) =
            la.locate(v, Some(la.ptau.len() - 1))
                .ok_or_else(|| DymosError::Phase {
                    phase: a.clone(),
                    variable: v.clone(),
                    reason:
                        "is not a state of this phase, so it cannot be connected to the next phase"
                            .into(),
                })?;
        if la.size_of(v) != lb.size_of(v) {
            return Err(DymosError::Phase {
                phase: b.clone(),
                variable: v.clone(),
                reason: format!(
                    "has a different size than in phase '{a}'; connect variables of the same shape"
                ),
            });
        }
        let tgt = if v == "time" {
            format!("{b}.tin.val")
        } else {
            format!("{b}.sx_{v}.initial")
        };
        root.connect_indices(&format!("{a}.{path}"), &tgt, idx);
    }
    cons.extend(add_linkage_systems(
        &traj.all_linkages(layouts)?,
        layouts,
        root,
    )?);
    cons.extend(crate::transcription::add_linkage_expressions(
        &traj.link_exprs,
        layouts,
        root,
    )?);
    Ok((dvs, cons))
}
