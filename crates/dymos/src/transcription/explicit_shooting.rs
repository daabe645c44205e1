//! The explicit (multiple) shooting transcription of a phase into model systems.
//!
//! The design variables are each segment's initial states (`states:<s>`, one value per
//! segment; the first fixed by `fix_initial`), time, the controls at each segment's LGL
//! control nodes and the parameters. Each segment is integrated by `steps` equal steps of a
//! fixed-step Runge-Kutta method, written as model systems chained in the phase's group:
//! for step `j` and stage `k`,
//!
//! * `stage<j>_<k>` ([`RkCombine`]) forms the stage states `x_j + h sum_l a_kl f_l`
//!   (stage 0 is `x_j` itself),
//! * `ode<j>_<k>`, the ODE evaluated at that stage of every segment at once
//!   (`num_nodes = num_segments`), gives the stage rates `f_k`,
//! * `step<j+1>` ([`RkCombine`]) forms `x_{j+1} = x_j + h sum_k b_k f_k`.
//!
//! So the integrated states are outputs of the model, and the optimizer's totals and
//! Hessians are the model's exact ones (no sensitivity equations of our own). The step
//! points of every segment are the grid's nodes: `state_all` ([`StepGather`]) holds the
//! states there, the ODE instance `rhs` evaluates the outputs there (timeseries, path
//! constraints, boundary constraints and the objective read them as in the collocation
//! transcriptions), and `continuity_<s>` constrains the end of segment `i` to equal the
//! initial value of segment `i + 1` (scaled by the state's `defect_ref`).

use super::build::{Build, flat, rate_units};
use super::explicit_shooting_controls::{ControlPlan, stage_point};
use super::{Method, Refusal, Transcribed, refuse};
use crate::error::DymosError;
use crate::grid::{GridData, ShootingOptions};
use crate::ode_system::{OdeSignature, OdeSystem};
use crate::paths;
use crate::phase::Phase;
use crate::transcription::{Difference, RkCombine, RkVar, StepGather, TimeComp};
use dymos_model::Constraint;

/// The transcription's name in messages.
const NAME: &str = "explicit shooting";

/// The path of a state's values after `j` steps of every segment.
fn step_path(j: usize, s: &str) -> String {
    if j == 0 {
        paths::state(s)
    } else {
        format!("step{j}.{s}")
    }
}

/// The path of a state's values at stage `k` of step `j`.
fn stage_path(j: usize, k: usize, s: &str) -> String {
    if k == 0 {
        step_path(j, s)
    } else {
        format!("stage{j}_{k}.{s}")
    }
}

/// The options of a phase that explicit shooting cannot honour yet: refused, never ignored.
fn refuse_unsupported<O: OdeSystem>(ph: &Phase<O>, sig: &OdeSignature) -> Result<(), DymosError> {
    let refuse = |option: String, fix: &str| refuse::refuse(ph, NAME, option, fix);
    refuse::polynomial_controls_and_rate2(
        ph,
        sig,
        NAME,
        "use a control (add_control) with the segment order you need, or a Radau or Gauss-Lobatto grid",
    )?;
    for (s, o) in &ph.states {
        let fix = "the final state is integrated, not a design value: constrain it with add_boundary_constraint(name, Loc::Final, Bound::equals(..)) (or Bound::new(lower, upper))";
        if (0..o.size).any(|e| o.final_fixed(e)) {
            return Err(refuse(format!("fix_final on state '{s}'"), fix));
        }
        if o.final_bounds.is_some() {
            return Err(refuse(format!("final_bounds on state '{s}'"), fix));
        }
    }
    Ok(())
}

/// Multiple explicit shooting (Dymos' `ExplicitShooting`) with its Runge-Kutta options.
pub(crate) struct ExplicitShooting(pub ShootingOptions);

impl Method for ExplicitShooting {
    fn name(&self) -> &'static str {
        NAME
    }
    fn key(&self) -> &'static str {
        "explicit-shooting"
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
    /// The states are integrated forward inside the model: every balance is solvable.
    fn balance_refusal<O: OdeSystem>(
        &self,
        _ph: &Phase<O>,
        _b: &crate::phase::BoundaryBalance,
    ) -> Option<String> {
        None
    }
    fn refine_refusal(&self) -> Option<Refusal> {
        Some(refuse::SHOOTING_REFINE)
    }
}

fn transcribe<O: OdeSystem>(
    ph: &Phase<O>,
    sig: &OdeSignature,
    grid: GridData,
    opts: ShootingOptions,
) -> Result<Transcribed, DymosError> {
    refuse_unsupported(ph, sig)?;
    let tab = opts.method.tableau();
    let (nseg, steps, ns) = (grid.num_segments(), opts.steps, tab.stages());
    let n = grid.num_nodes();
    let all: Vec<usize> = (0..n).collect();
    let seg_first: Vec<usize> = (0..nseg).map(|s| grid.segment_nodes(s).start).collect();
    let plan = ControlPlan::new(&grid, steps, &tab).map_err(|e| DymosError::Grid {
        phase: ph.name.clone(),
        source: e,
    })?;
    // Stage-point times: every step, stage and segment (see `stage_point`).
    let ends = grid.segment_ends().to_vec();
    let mut stage_ptau = vec![0.0; plan.n_stage_points];
    let mut stage_dptau = vec![0.0; plan.n_stage_points];
    for j in 0..steps {
        for (k, c) in tab.c.iter().enumerate() {
            for s in 0..nseg {
                let q = stage_point(j, k, s, ns, nseg);
                let stau = -1.0 + 2.0 * (j as f64 + c) / steps as f64;
                stage_ptau[q] = ends[s] + (stau + 1.0) * (ends[s + 1] - ends[s]) / 2.0;
                stage_dptau[q] = (ends[s + 1] - ends[s]) / 2.0;
            }
        }
    }
    let input_of_node = grid.node_segment().to_vec();
    let tu = ph.time.units.clone();
    let mut b = Build::new(ph, sig, grid, input_of_node, true);
    b.integrated_states = true;
    b.n_control_inputs = plan.n_inputs;
    b.indep_and_time();
    b.g.add_explicit(
        "stage_time",
        TimeComp {
            ptau: stage_ptau,
            dptau_dstau: stage_dptau,
            units: tu.clone(),
        },
        &[],
    );
    b.g.connect(paths::T_INITIAL, &paths::of("stage_time", paths::T_INITIAL));
    b.g.connect(
        paths::T_DURATION,
        &paths::of("stage_time", paths::T_DURATION),
    );
    b.shooting_controls(&plan)?;

    let vars: Vec<RkVar> = ph
        .states
        .iter()
        .map(|(s, o)| RkVar {
            name: s.clone(),
            size: o.size,
            units: o.units.clone(),
            rate_units: rate_units(&o.units, &tu),
        })
        .collect();
    let stage_idx = |j: usize, k: usize, size: usize| {
        flat((0..nseg).map(|s| stage_point(j, k, s, ns, nseg)), size)
    };
    // The rate of every state at stage `l` of step `j`: (source, indices).
    let rate_src = |j: usize, l: usize, rs: &str, size: usize| -> (String, Vec<usize>) {
        if sig.output(rs).is_some() {
            (format!("ode{j}_{l}.{rs}"), (0..nseg * size).collect())
        } else if ph.states.iter().any(|(m, _)| m == rs) {
            (stage_path(j, l, rs), (0..nseg * size).collect())
        } else if ph.controls.iter().any(|(m, _)| m == rs) {
            (paths::stage_control_value(rs), stage_idx(j, l, size))
        } else if ph.params.iter().any(|(m, _)| m == rs) {
            let idx = (0..nseg).flat_map(|_| 0..size).collect();
            (paths::parameter(rs), idx)
        } else {
            ("stage_time.t".into(), stage_idx(j, l, 1))
        }
    };
    let combine = |b: &mut Build<'_, O>, name: &str, j: usize, weights: Vec<(usize, f64)>| {
        let comp = RkCombine {
            n: nseg,
            scale: 2.0 / steps as f64,
            weights: weights.clone(),
            vars: vars
                .iter()
                .map(|v| RkVar {
                    name: v.name.clone(),
                    size: v.size,
                    units: v.units.clone(),
                    rate_units: v.rate_units.clone(),
                })
                .collect(),
        };
        b.g.add_explicit(name, comp, &[]);
        b.g.connect_indices(
            paths::DT_DSTAU,
            &format!("{name}.dt_dstau"),
            seg_first.clone(),
        );
        for (s, o) in &ph.states {
            b.g.connect(
                &step_path(j, s),
                &format!("{name}.{}", RkCombine::value_input(s)),
            );
            for &(l, _) in &weights {
                let (src, idx) = rate_src(j, l, &o.rate_source, o.size);
                b.g.connect_indices(
                    &src,
                    &format!("{name}.{}", RkCombine::rate_input(l, s)),
                    idx,
                );
            }
        }
    };
    let nonzero = |w: &[f64]| -> Vec<(usize, f64)> {
        w.iter()
            .enumerate()
            .filter(|(_, w)| **w != 0.0)
            .map(|(l, w)| (l, *w))
            .collect()
    };
    if !ph.states.is_empty() {
        for j in 0..steps {
            for k in 0..ns {
                if k > 0 {
                    combine(&mut b, &format!("stage{j}_{k}"), j, nonzero(&tab.a[k]));
                }
                let ode = format!("ode{j}_{k}");
                ph.ode.add_instance(&mut b.g, &ode, nseg);
                connect_stage_inputs(&mut b, &ode, &stage_idx, j, k);
            }
            combine(&mut b, &format!("step{}", j + 1), j, nonzero(&tab.b));
        }
        // Every state at the step points of every segment.
        let gather = StepGather {
            segments: nseg,
            steps,
            vars: vars
                .iter()
                .map(|v| (v.name.clone(), v.size, v.units.clone()))
                .collect(),
        };
        b.g.add_explicit(paths::STATE_ALL, gather, &[]);
        for (s, _) in &ph.states {
            for j in 0..=steps {
                b.g.connect(
                    &step_path(j, s),
                    &paths::state_all(&StepGather::input(j, s)),
                );
            }
        }
    }
    // The ODE's outputs at every node, for timeseries and constraints.
    ph.ode.add_instance(&mut b.g, paths::RHS, n);
    b.connect_ode_inputs(paths::RHS, &all, |s, o| {
        (paths::state_all(s), (0..n * o.size).collect())
    });
    // State continuity between segments, and the segments' initial states as design values.
    for (s, o) in &ph.states {
        if !b.boundaries.is_empty() {
            let d = Difference {
                n,
                size: o.size,
                pairs: b.boundaries.clone(),
                units: o.units.clone(),
            };
            b.g.add_explicit(&paths::continuity(s), d, &[]);
            b.g.connect(&paths::state_all(s), &paths::of(&paths::continuity(s), "a"));
            b.cons.push((
                paths::of(&paths::continuity(s), "diff"),
                Constraint::equals(0.0).scaler(o.defect_multiplier(), 0.0),
            ));
        }
        b.shooting_state_dvs(s, o);
    }
    b.expressions()?;
    b.time_and_parameter_dvs();
    b.boundary_constraints()?;
    // Path constraints at every step point; a segment's initial point (equal to the previous
    // segment's end once continuity holds) only in the first segment.
    let seg = b.grid.node_segment().to_vec();
    let path_nodes: Vec<usize> = (0..n)
        .filter(|&k| !(k > 0 && seg[k] != seg[k - 1]))
        .collect();
    b.path_constraints(&path_nodes, &path_nodes)?;
    b.boundary_balances()?;
    let mut t = b.finish()?;
    t.layout.control_input_ptau = plan.input_ptau;
    t.layout.ode_nodes = vec![(paths::RHS, all)];
    Ok(t)
}

/// Feed the stage ODE instance `ode` (stage `k` of step `j` of every segment) by name, as
/// [`Build::connect_ode_inputs`] feeds the node instances.
fn connect_stage_inputs<O: OdeSystem>(
    b: &mut Build<'_, O>,
    ode: &str,
    stage_idx: &impl Fn(usize, usize, usize) -> Vec<usize>,
    j: usize,
    k: usize,
) {
    let ph = b.ph;
    let nseg = b.grid.num_segments();
    for inp in &b.sig.inputs {
        let is_static = inp.is_static;
        let inp = &inp.name;
        let tgt = format!("{ode}.{inp}");
        let feeds = |own: &str, targets: &Option<Vec<String>>| {
            targets.as_ref().map_or(own == inp, |t| t.contains(inp))
        };
        if let Some((s, o)) = ph.states.iter().find(|(s, o)| feeds(s, &o.targets)) {
            b.g.connect_indices(&stage_path(j, k, s), &tgt, (0..nseg * o.size).collect());
        } else if let Some((c, o)) = ph.controls.iter().find(|(c, o)| feeds(c, &o.targets)) {
            b.g.connect_indices(
                &paths::stage_control_value(c),
                &tgt,
                stage_idx(j, k, o.size),
            );
        } else if let Some((c, o)) = ph.controls.iter().find(|(c, o)| {
            o.rate_targets
                .as_ref()
                .map_or(inp == &format!("{c}_rate"), |t| t.contains(inp))
        }) {
            b.g.connect_indices(&paths::stage_control_rate(c), &tgt, stage_idx(j, k, o.size));
        } else if let Some((p, o)) = ph.params.iter().find(|(p, o)| feeds(p, &o.targets)) {
            let sz = o.val.len();
            let copies = if is_static { 1 } else { nseg };
            b.g.connect_indices(
                &paths::parameter(p),
                &tgt,
                (0..copies).flat_map(|_| 0..sz).collect(),
            );
        } else if inp == &ph.time.target {
            b.g.connect_indices("stage_time.t", &tgt, stage_idx(j, k, 1));
        }
    }
}
