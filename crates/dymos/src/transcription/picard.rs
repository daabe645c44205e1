//! The Picard shooting transcription of a phase (Dymos' `PicardShooting`).
//!
//! Each segment has `nodes_per_seg` LGL or CGL nodes. The states at every node are not
//! design values: they are the outputs of a group solved inside the model (`picard`, with a
//! Newton or Gauss-Seidel solver) that holds
//! * `rhs`, the ODE at every node, fed by the states `state_all.<s>`;
//! * `state_all` ([`PicardUpdate`]): every node's state from the integral form of its
//!   segment, $X = x_0 + A\,(dt/d\sigma)\,f$ (forward from the segment's start, backward
//!   from its end);
//! * `seg_x0` ([`SegmentStarts`]): each segment's $x_0$, the phase's design value for the
//!   first segment (forward) or the last (backward), else the neighbouring segment's end,
//!   so the segments join by construction (no continuity constraints).
//!
//! The design variables are the phase's initial states (forward; `fix_initial` fixes them)
//! or final states (backward; `fix_final`), the controls at every node, time and the
//! parameters. The optimizer's totals (and Hessian) are the model's exact ones through the
//! solved group. A state's bounds bound its design value and, as path constraints, the
//! solved states at the other nodes. Options the transcription cannot honour are refused.

use super::build::{Build, rate_units};
use super::{Method, Refusal, Transcribed, refuse};
use crate::error::DymosError;
use crate::grid::{BirkhoffGrid, GridData, Matrix, PicardDirection, PicardOptions, PicardSolver};
use crate::ode_system::{OdeSignature, OdeSystem};
use crate::paths;
use crate::phase::Phase;
use crate::transcription::{PicardUpdate, PicardVar, SegmentStarts};
use dymos_model::{Constraint, DesignVar, Group, NewtonOptions, NlbgsOptions, NonlinearSolver};

/// The transcription's name in messages.
const NAME: &str = "Picard shooting";

/// The options of a phase Picard shooting cannot honour: refused, never ignored.
fn refuse_unsupported<O: OdeSystem>(
    ph: &Phase<O>,
    sig: &OdeSignature,
    opts: PicardOptions,
) -> Result<(), DymosError> {
    let refuse = |option: String, fix: &str| refuse::refuse(ph, NAME, option, fix);
    refuse::polynomial_controls_and_rate2(
        ph,
        sig,
        NAME,
        "declare it as a control (add_control), or use a Radau or Gauss-Lobatto grid",
    )?;
    let forward = opts.direction == PicardDirection::Forward;
    let (solved, fix) = if forward {
        (
            "final",
            "solving forward, the final state is integrated, not a design value: constrain it with add_boundary_constraint(name, Loc::Final, Bound::equals(..)), or solve backward (with_direction(PicardDirection::Backward))",
        )
    } else {
        (
            "initial",
            "solving backward, the initial state is integrated, not a design value: constrain it with add_boundary_constraint(name, Loc::Initial, Bound::equals(..)), or solve forward (PicardDirection::Forward)",
        )
    };
    for (s, o) in &ph.states {
        let fixed = (0..o.size).any(|e| {
            if forward {
                o.final_fixed(e)
            } else {
                o.initial_fixed(e)
            }
        });
        let bounded = if forward {
            o.final_bounds.is_some()
        } else {
            o.initial_bounds.is_some()
        };
        if fixed {
            return Err(refuse(format!("fix_{solved} on state '{s}'"), fix));
        }
        if bounded {
            return Err(refuse(format!("{solved}_bounds on state '{s}'"), fix));
        }
        if !forward && o.input_initial {
            return Err(refuse(format!("input_initial on state '{s}'"), fix));
        }
    }
    Ok(())
}

/// The integration matrix of a segment of `m` nodes: `B` forward, `B - 1 w^T` backward.
fn segment_matrix(opts: PicardOptions, m: usize) -> Result<Matrix, crate::GridError> {
    let bg = BirkhoffGrid::new(opts.nodes, m)?;
    let mut a = bg.b;
    if opts.direction == PicardDirection::Backward {
        for i in 0..m {
            for (v, w) in a.row_mut(i).iter_mut().zip(&bg.weights) {
                *v -= w;
            }
        }
    }
    Ok(a)
}

/// Picard shooting (Dymos' `PicardShooting`) with its node family, direction and solver.
pub(crate) struct PicardShooting(pub PicardOptions);

impl Method for PicardShooting {
    fn name(&self) -> &'static str {
        NAME
    }
    fn key(&self) -> &'static str {
        "picard-shooting"
    }
    fn transcribe<O: OdeSystem>(
        &self,
        ph: &Phase<O>,
        sig: &OdeSignature,
        grid: GridData,
    ) -> Result<Transcribed, DymosError> {
        transcribe(ph, sig, grid, self.0)
    }
    fn costate_refusal(&self) -> Option<Refusal> {
        Some(refuse::SHOOTING_COSTATES)
    }
    fn refine_refusal(&self) -> Option<Refusal> {
        Some(refuse::SHOOTING_REFINE)
    }
    /// The states are integrated inside the model, so a balance is solvable, except on a
    /// final state integrated backward (then the final state is the design value).
    fn balance_refusal<O: OdeSystem>(
        &self,
        ph: &Phase<O>,
        b: &crate::phase::BoundaryBalance,
    ) -> Option<String> {
        match self.0.direction {
            PicardDirection::Forward => None,
            PicardDirection::Backward => refuse::balance_on_backward_final_state(ph, b),
        }
    }
}

fn transcribe<O: OdeSystem>(
    ph: &Phase<O>,
    sig: &OdeSignature,
    grid: GridData,
    opts: PicardOptions,
) -> Result<Transcribed, DymosError> {
    refuse_unsupported(ph, sig, opts)?;
    let forward = opts.direction == PicardDirection::Forward;
    let (n, nseg) = (grid.num_nodes(), grid.num_segments());
    let all: Vec<usize> = (0..n).collect();
    let segments: Vec<_> = (0..nseg).map(|s| grid.segment_nodes(s)).collect();
    let mats = segments
        .iter()
        .map(|r| segment_matrix(opts, r.len()))
        .collect::<Result<Vec<_>, _>>()
        .map_err(|e| DymosError::Grid {
            phase: ph.name.clone(),
            source: e,
        })?;
    let design_node = if forward { 0 } else { n - 1 };
    let value_continuity = !grid.compressed() && nseg > 1;
    let tu = ph.time.units.clone();
    let mut b = Build::new(ph, sig, grid, vec![0; n], true);
    b.integrated_states = true;
    b.indep_and_time();
    b.controls(value_continuity)?;

    // The solved group: segment starts, the ODE at every node, the integral form.
    let mut sub = Group::new();
    let vars3: Vec<(String, usize, Option<String>)> = ph
        .states
        .iter()
        .map(|(s, o)| (s.clone(), o.size, o.units.clone()))
        .collect();
    if !ph.states.is_empty() {
        sub.add_explicit(
            "seg_x0",
            SegmentStarts {
                segments: segments.clone(),
                forward,
                vars: vars3,
            },
            &[],
        );
    }
    ph.ode.add_instance(&mut sub, paths::RHS, n);
    if !ph.states.is_empty() {
        let vars = ph
            .states
            .iter()
            .map(|(s, o)| PicardVar {
                name: s.clone(),
                size: o.size,
                units: o.units.clone(),
                rate_units: rate_units(&o.units, &tu),
            })
            .collect();
        sub.add_explicit(
            paths::STATE_ALL,
            PicardUpdate {
                segments: segments.clone(),
                mats,
                vars,
            },
            &[],
        );
        sub.nonlinear_solver(match opts.solver {
            PicardSolver::Newton => NonlinearSolver::Newton(NewtonOptions {
                max_iter: 50,
                sweep_on_failed_line_search: true,
                ..NewtonOptions::default()
            }),
            // Tighter than the solver's default: the change of one sweep understates the
            // error of a slowly contracting iteration.
            PicardSolver::GaussSeidel => NonlinearSolver::Nlbgs(NlbgsOptions {
                max_iter: 500,
                atol: 1e-13,
                rtol: 1e-13,
                ..NlbgsOptions::default()
            }),
        });
    }
    b.g.add_group("picard", sub, &["*"]);
    b.connect_ode_inputs(paths::RHS, &all, |s, o| {
        (paths::state_all(s), (0..n * o.size).collect())
    });
    if !ph.states.is_empty() {
        b.g.connect(paths::DT_DSTAU, &paths::state_all(paths::DT_DSTAU));
    }
    for (s, o) in &ph.states {
        b.g.connect(
            &paths::state(s),
            &format!("seg_x0.{}", SegmentStarts::design_input(s)),
        );
        if nseg > 1 {
            b.g.connect(
                &paths::state_all(s),
                &format!("seg_x0.{}", SegmentStarts::nodes_input(s)),
            );
        }
        b.g.connect(
            &format!("seg_x0.{s}"),
            &paths::state_all(&PicardUpdate::start_input(s)),
        );
        let f = paths::state_all(&PicardUpdate::rate_input(s));
        b.connect_rate_at_every_node(&o.rate_source, o.size, paths::state_all, &f);
    }
    // Path constraints (and state bounds) at every node once: a segment's first node equals
    // the previous segment's last.
    let seg = b.grid.node_segment().to_vec();
    let path_nodes: Vec<usize> = (0..n)
        .filter(|&k| !(k > 0 && seg[k] != seg[k - 1]))
        .collect();
    for (s, o) in &ph.states {
        design_var(&mut b, s, o, forward);
        bound_solved_states(&mut b, s, o, &path_nodes, design_node);
    }
    b.expressions()?;
    b.time_and_parameter_dvs();
    b.boundary_constraints()?;
    b.path_constraints(&path_nodes, &path_nodes)?;
    b.boundary_balances()?;
    let mut t = b.finish()?;
    // The ODE's components sit at `<phase>.picard.rhs...`: a fault there names its node.
    t.layout.ode_nodes = vec![("picard", all)];
    t.layout.state_input_ptau = vec![t.layout.ptau[design_node]];
    Ok(t)
}

/// A state's design variable: its one design value (the initial state forward, the final
/// backward), unless fixed or connected, with the state's bounds (the end's bounds first).
fn design_var<O: OdeSystem>(
    b: &mut Build<'_, O>,
    s: &str,
    o: &crate::phase::StateOptions,
    forward: bool,
) {
    let free = |e: usize| {
        if forward {
            !(o.input_initial || o.initial_fixed(e))
        } else {
            !o.final_fixed(e)
        }
    };
    let entries: Vec<usize> = (0..o.size).filter(|&e| free(e)).collect();
    if entries.is_empty() {
        return;
    }
    let end = if forward {
        &o.initial_bounds
    } else {
        &o.final_bounds
    };
    let sc = o.scaling();
    let dv = DesignVar::new()
        .bounds(o.lower, o.upper)
        .scaler(sc.scaler, sc.adder)
        .bounds_per_index(
            entries
                .iter()
                .map(|&e| end.as_ref().map_or_else(|| o.bounds_of(e), |b| b.at(e)))
                .collect(),
        );
    b.dvs
        .push((super::build::state_design_name(s, o), dv.indices(entries)));
}

/// A state's bounds at the solved nodes (all but the design node): one path constraint per
/// bounded element, scaled like the state.
fn bound_solved_states<O: OdeSystem>(
    b: &mut Build<'_, O>,
    s: &str,
    o: &crate::phase::StateOptions,
    nodes: &[usize],
    design_node: usize,
) {
    let sc = o.scaling();
    for e in 0..o.size {
        let (lo, hi) = o.bounds_of(e);
        if lo == f64::NEG_INFINITY && hi == f64::INFINITY {
            continue;
        }
        let idx: Vec<usize> = nodes
            .iter()
            .filter(|&&k| k != design_node)
            .map(|&k| k * o.size + e)
            .collect();
        if idx.is_empty() {
            continue;
        }
        b.cons.push((
            paths::state_all(s),
            Constraint::new()
                .lower(lo)
                .upper(hi)
                .scaler(sc.scaler, sc.adder)
                .indices(idx),
        ));
    }
}
