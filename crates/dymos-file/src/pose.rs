//! Posing the problem: every phase with its ODE, variables, constraints and guesses; the
//! trajectory's parameters and linkages; the design system before the trajectory; the
//! objective; then the phase API builds it. An error of the phase API is wrapped with the
//! file, the line and the key of the part it refuses.

use crate::error::FileError;
use crate::flex::{NumOrVec, OrTable};
use crate::locate::{KeyPath, Seg};
use crate::options;
use crate::parse::Parsed;
use crate::path;
use crate::schema::{GuessSpec, InterpSpec, LinkageSpec, LocSpec, PhaseSpec, Sense};
use crate::validate::split_end;
use dymos::grid::{
    BirkhoffNodes, GridSpec, PicardDirection, RungeKutta, ShootingOptions, Transcription,
};
use dymos::{
    DymosError, Interp, LinkageConstraint, LinkageExpression, Loc, OptimalControlProblem, Phase,
};
use dymos::{ExprOde, ProblemBuilder, Trajectory};
use dymos_model::DerivMode;

/// The loc of the schema as the phase API's.
pub(crate) fn loc(l: LocSpec) -> Loc {
    match l {
        LocSpec::Initial => Loc::Initial,
        LocSpec::Final => Loc::Final,
    }
}

/// The phase's grid.
fn grid(ph: &PhaseSpec) -> GridSpec {
    let t = match ph.transcription.unwrap_or_default() {
        crate::schema::Method::Radau => Transcription::Radau,
        crate::schema::Method::GaussLobatto => Transcription::GaussLobatto,
        crate::schema::Method::ExplicitShooting => {
            use crate::schema::RkSpec;
            let method = match ph.method.unwrap_or_default() {
                RkSpec::Euler => RungeKutta::Euler,
                RkSpec::Midpoint => RungeKutta::Midpoint,
                RkSpec::Ralston => RungeKutta::Ralston,
                RkSpec::Rk3 => RungeKutta::Rk3,
                RkSpec::Rk4 => RungeKutta::Rk4,
            };
            let o = ShootingOptions::new().method(method);
            Transcription::ExplicitShooting(ph.steps.map_or(o, |n| o.steps(n)))
        }
        crate::schema::Method::Birkhoff => {
            let mut g =
                GridSpec::birkhoff_segments(ph.segments.unwrap_or(1), ph.nodes.unwrap_or(25));
            if let Some(t) = ph.grid_type {
                g = g.with_birkhoff_nodes(nodes(t));
            }
            if let Some(e) = &ph.segment_ends {
                g = g.with_segment_ends(e.clone());
            }
            if let Some(c) = ph.compressed {
                g = g.with_compressed(c);
            }
            return g;
        }
        crate::schema::Method::PicardShooting => {
            let mut g =
                GridSpec::picard_shooting(ph.segments.unwrap_or(10), ph.nodes_per_seg.unwrap_or(5));
            if let Some(t) = ph.grid_type {
                g = g.with_grid_type(nodes(t));
            }
            if ph.solve_segments == Some(crate::schema::SolveSpec::Backward) {
                g = g.with_direction(PicardDirection::Backward);
            }
            if let Some(e) = &ph.segment_ends {
                g = g.with_segment_ends(e.clone());
            }
            if let Some(c) = ph.compressed {
                g = g.with_compressed(c);
            }
            return g.into();
        }
    };
    let mut g = GridSpec::new(t, ph.segments.unwrap_or(10), 3);
    match &ph.order {
        Some(crate::flex::OneOrMany::One(k)) => g = g.with_orders(*k),
        Some(crate::flex::OneOrMany::Many(v)) => g = g.with_orders(v.clone()),
        None => {}
    }
    if let Some(e) = &ph.segment_ends {
        g = g.with_segment_ends(e.clone());
    }
    if let Some(c) = ph.compressed {
        g = g.with_compressed(c);
    }
    if let Some(s) = ph.solve_segments {
        g = g.with_solve_segments(s.option());
    }
    g
}

/// The node family of `grid_type`.
fn nodes(t: crate::schema::GridTypeSpec) -> BirkhoffNodes {
    match t {
        crate::schema::GridTypeSpec::Lgl => BirkhoffNodes::Lgl,
        crate::schema::GridTypeSpec::Cgl => BirkhoffNodes::Cgl,
    }
}

/// Set a variable's guess on the phase (applied when the problem is set up).
fn guess(ph: &mut Phase<ExprOde>, name: &str, g: &Option<GuessSpec>, size: usize) {
    let flat = |v: &[NumOrVec]| -> Vec<f64> { v.iter().flat_map(|e| e.values(size)).collect() };
    match g {
        None => {}
        Some(OrTable::Plain(ends)) => {
            let (a, b) = (ends[0].values(size), ends[1].values(size));
            ph.set_linear_guess(name, &a, &b);
        }
        Some(OrTable::Table(s)) => {
            let kind = match s.method {
                Some(InterpSpec::Cubic) => Interp::Cubic,
                _ => Interp::Linear,
            };
            ph.set_guess(name, &s.time, &flat(&s.value), kind);
        }
    }
}

/// The phase `i` of the file, with ODE `ode`.
fn phase(p: &Parsed, i: usize, ode: ExprOde) -> Phase<ExprOde> {
    let spec = &p.spec.phase[i];
    let mut ph = Phase::new(&spec.name, ode, grid(spec));
    ph.set_time_options(options::time(&spec.time));
    for (n, s) in spec.states.iter() {
        ph.add_state(n, options::state(s));
        guess(&mut ph, n, &s.guess, options::size_of(&s.shape));
    }
    for (n, c) in spec.controls.iter() {
        ph.add_control(n, options::control(c));
        guess(&mut ph, n, &c.guess, options::size_of(&c.shape));
    }
    for (n, c) in spec.polynomial_controls.iter() {
        ph.add_polynomial_control(n, options::polynomial(c));
        guess(&mut ph, n, &c.guess, options::size_of(&c.shape));
    }
    for (n, par) in spec.parameters.iter() {
        let targets = match &par.targets {
            Some(OrTable::Plain(t)) => Some(t.as_slice()),
            _ => None,
        };
        ph.add_parameter(n, options::parameter(par, targets));
    }
    for c in &spec.boundary_constraints {
        let at = loc(c.loc.unwrap_or_default());
        ph.add_boundary_constraint(&c.name, at, options::bound(c), None);
    }
    for c in &spec.path_constraints {
        ph.add_path_constraint(&c.name, options::bound(c));
    }
    for t in &spec.timeseries_outputs {
        ph.add_timeseries_output(&t.name, t.units.as_deref());
    }
    for b in &spec.boundary_balances {
        let mut bal = dymos::BoundaryBalance::new(&b.param, &b.name)
            .target(b.target.unwrap_or(0.0))
            .loc(loc(b.loc.unwrap_or_default()))
            .index(b.index.unwrap_or(0))
            .res_ref(b.res_ref.unwrap_or(1.0));
        // One bound given leaves the other open (the phase's bounds apply when neither is).
        if b.lower.is_some() || b.upper.is_some() {
            bal = bal.bounds(
                b.lower.unwrap_or(f64::NEG_INFINITY),
                b.upper.unwrap_or(f64::INFINITY),
            );
        }
        ph.add_boundary_balance(bal);
    }
    if let Some(o) = &p.spec.objective
        && let Some((phn, var)) = o.name.split_once('.')
        && phn == spec.name
    {
        let max = o.sense == Some(Sense::Maximize);
        let s = options::objective_scaling(o.scaler, o.adder, o.ref_, o.ref0, max);
        let at = loc(o.loc.unwrap_or_default());
        ph.add_objective_with(var, at, options::objective(s, o.index));
    }
    ph
}

/// A linkage of the file on the trajectory.
fn link(p: &Parsed, k: usize, l: &LinkageSpec, traj: &mut Trajectory) -> Result<(), FileError> {
    if let Some(phases) = &l.phases {
        let list: Vec<&str> = phases.iter().map(String::as_str).collect();
        let star = vec!["*".to_string()];
        let vars: Vec<&str> = l
            .vars
            .as_ref()
            .unwrap_or(&star)
            .iter()
            .map(String::as_str)
            .collect();
        if l.connected == Some(true) {
            traj.link_phases_connected(&list, &vars)
                .map_err(|e| pose_err(p, path!["linkage", k], e))?;
        } else {
            traj.link_phases(&list, &vars);
        }
        return Ok(());
    }
    if let Some(expr) = &l.expr {
        let c = linkage_bound(l);
        traj.add_linkage_expression(LinkageExpression::new(expr).bound(options::bound(&c)));
        return Ok(());
    }
    let (Some(a), Some(b)) = (&l.a, &l.b) else {
        return Ok(());
    };
    let (Some((pa, va, la)), Some((pb, vb, lb))) = (split_end(a), split_end(b)) else {
        return Ok(());
    };
    let at = |s: Option<&str>, default: Loc| match s {
        Some("initial") => Loc::Initial,
        Some("final") => Loc::Final,
        _ => default,
    };
    if l.connected == Some(true) {
        if va != vb || la.is_some_and(|x| x != "final") || lb.is_some_and(|x| x != "initial") {
            let at = path!["linkage", k, "connected"];
            return Err(FileError::Invalid {
                at: p.at(&at),
                key: p.key(&at),
                message: "a connected linkage carries one variable from the end of a to the start of b (a = \"P.x@final\", b = \"Q.x@initial\"); use a linkage constraint otherwise".into(),
            });
        }
        traj.link_phases_connected(&[pa, pb], &[va])
            .map_err(|e| pose_err(p, path!["linkage", k], e))?;
        return Ok(());
    }
    let c = linkage_bound(l);
    let lc = LinkageConstraint::continuity(pa, va, pb, vb)
        .at(at(la, Loc::Final), at(lb, Loc::Initial))
        .mults(l.a_mult.unwrap_or(1.0), l.b_mult.unwrap_or(-1.0))
        .bound(options::bound(&c));
    traj.add_linkage_constraint(lc);
    Ok(())
}

/// The bound of a linkage constraint or expression (default: equals 0), as a constraint's.
fn linkage_bound(l: &LinkageSpec) -> crate::schema::ConstraintSpec {
    crate::schema::ConstraintSpec {
        name: String::new(),
        loc: None,
        lower: l.lower,
        upper: l.upper,
        equals: l
            .equals
            .or((l.lower.is_none() && l.upper.is_none()).then_some(0.0)),
        ref_: l.ref_,
        ref0: l.ref0,
        scaler: l.scaler,
        adder: l.adder,
        indices: None,
        linear: l.linear,
    }
}

/// The problem the file describes, built (transcribed and set up) in derivative mode
/// `mode`.
pub(crate) fn pose(
    p: &Parsed,
    odes: Vec<ExprOde>,
    design: Option<crate::design::Design>,
    mode: DerivMode,
) -> Result<OptimalControlProblem, FileError> {
    let mut traj = Trajectory::new();
    let spec = &p.spec;
    for (i, ode) in odes.into_iter().enumerate() {
        let mut ph = phase(p, i, ode);
        // Trajectory parameters with targets per phase become phase parameters of that
        // name (the trajectory connects them), feeding the targets listed.
        for (n, t) in spec.trajectory.parameters.iter() {
            if let Some(OrTable::Table(per)) = &t.targets
                && let Some(list) = per.get(&spec.phase[i].name)
            {
                ph.add_parameter(n, options::parameter(t, Some(list)).connected());
            }
        }
        traj.add_phase(ph);
    }
    for (n, t) in spec.trajectory.parameters.iter() {
        let targets = match &t.targets {
            Some(OrTable::Plain(list)) => Some(list.as_slice()),
            _ => None,
        };
        traj.add_parameter(n, options::parameter(t, targets));
    }
    for (k, l) in spec.linkage.iter().enumerate() {
        link(p, k, l, &mut traj)?;
    }
    let mut b = ProblemBuilder::new(traj);
    if let Some(d) = design {
        d.attach(p, &mut b)?;
    }
    if let Some(o) = &spec.objective
        && let Some(("design", var)) = o.name.split_once('.')
    {
        let max = o.sense == Some(Sense::Maximize);
        let (s, _) = options::objective_scaling(o.scaler, o.adder, o.ref_, o.ref0, max);
        let obj = dymos_model::Objective::new()
            .scaler(s)
            .index(o.index.unwrap_or(0));
        b.add_objective(&format!("design.{var}"), obj);
    }
    b.build(mode).map_err(|e| pose_err(p, Vec::new(), e))
}

/// A phase API error at the key of what it names: the phase's state, control,
/// parameter or constraint called `variable`, else the phase, else `fallback`.
pub(crate) fn pose_err(p: &Parsed, fallback: KeyPath, e: DymosError) -> FileError {
    let phase = match &e {
        DymosError::Phase { phase, .. }
        | DymosError::Grid { phase, .. }
        | DymosError::OdeSetup { phase, .. }
        | DymosError::OdeSetupPanicked { phase, .. }
        | DymosError::TooLarge { phase, .. }
        | DymosError::UnknownLinkedPhase { phase, .. }
        | DymosError::PhaseExpression { phase, .. } => Some(phase.clone()),
        _ => None,
    };
    let variable = match &e {
        DymosError::Phase { variable, .. } => Some(variable.clone()),
        DymosError::PhaseExpression { expression, .. } => Some(expression.clone()),
        _ => None,
    };
    let mut path = fallback;
    if let DymosError::LinkageExpression { expression, .. } = &e
        && let Some(k) = p
            .spec
            .linkage
            .iter()
            .position(|l| l.expr.as_ref() == Some(expression))
    {
        path = path!["linkage", k, "expr"];
    }
    if let Some(i) = phase
        .as_ref()
        .and_then(|n| p.spec.phase.iter().position(|ph| &ph.name == n))
    {
        path = path!["phase", i];
        let ph = &p.spec.phase[i];
        if matches!(e, DymosError::Grid { .. }) {
            path.push(Seg::Key("segments".into()));
        }
        if let Some(v) = &variable {
            let kinds = [
                ("states", ph.states.get(v).is_some()),
                ("controls", ph.controls.get(v).is_some()),
                (
                    "polynomial_controls",
                    ph.polynomial_controls.get(v).is_some(),
                ),
                ("parameters", ph.parameters.get(v).is_some()),
            ];
            if let Some((kind, _)) = kinds.iter().find(|(_, has)| *has) {
                path.extend([Seg::Key(kind.to_string()), Seg::Key(v.clone())]);
            } else if v == "time" {
                path.push(Seg::Key("time".into()));
            } else if let Some(k) = ph.boundary_constraints.iter().position(|c| &c.name == v) {
                path.extend(path!["boundary_constraints", k]);
            } else if let Some(k) = ph.path_constraints.iter().position(|c| &c.name == v) {
                path.extend(path!["path_constraints", k]);
            } else if let Some(k) = ph.timeseries_outputs.iter().position(|t| &t.name == v) {
                path.extend(path!["timeseries_outputs", k]);
            } else if let Some(at) = linkage_naming(p, &ph.name, v) {
                path = at;
            } else if p
                .spec
                .objective
                .as_ref()
                .and_then(|o| o.name.split_once('.'))
                == Some((ph.name.as_str(), v.as_str()))
            {
                path = path!["objective", "name"];
            }
        }
    } else if let Some(v) = &variable
        && phase.as_deref() == Some("(trajectory)")
        && p.spec.trajectory.parameters.get(v).is_some()
    {
        path = path!["trajectory", "parameters", v];
    }
    FileError::Pose {
        at: p.at(&path),
        key: p.key(&path),
        source: Box::new(e),
    }
}

/// The key of the first linkage that names variable `var` of phase `phase` (its `a` or
/// `b`, or the `vars` of a `phases` linkage through that phase), so that a refusal of the
/// linkage points at the linkage rather than at the phase.
fn linkage_naming(p: &Parsed, phase: &str, var: &str) -> Option<KeyPath> {
    p.spec.linkage.iter().enumerate().find_map(|(k, l)| {
        let names = |end: &Option<String>| {
            end.as_deref()
                .and_then(split_end)
                .is_some_and(|(ph, v, _)| ph == phase && v == var)
        };
        if names(&l.a) {
            return Some(path!["linkage", k, "a"]);
        }
        if names(&l.b) {
            return Some(path!["linkage", k, "b"]);
        }
        let through = l
            .phases
            .as_ref()
            .is_some_and(|ps| ps.iter().any(|x| x == phase));
        let listed = l
            .vars
            .as_ref()
            .is_some_and(|vs| vs.iter().any(|x| x == var));
        (through && listed).then(|| path!["linkage", k, "vars"])
    })
}
