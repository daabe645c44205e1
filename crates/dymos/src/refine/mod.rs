//! Grid refinement: estimate the error of every segment of a solved problem, refine the
//! grid where it exceeds the tolerance (and, with `hp`, coarsen where it is well met),
//! re-transcribe, warm-start from the previous solution, solve again; until every segment
//! meets the tolerance or a limit is hit.
//!
//! * The error estimate ([`estimate_errors`]) follows Patterson, Hager and Rao (2015) and
//!   Dymos: the solution's states and controls are interpolated onto a grid with one more
//!   node per segment, the ODE is evaluated there, the rates are integrated from the segment
//!   start with the higher-order quadrature, and the result is compared with the
//!   interpolated states; relative to $1 + \max |x|$ over the segment.
//! * The strategies ([`RefineMethod`], [`refine_segments`]) are p-, h- and ph-refinement
//!   after Patterson, Hager and Rao (2015), and hp-refinement after Liu, Hager and Rao (2015).
//! * Each pass is built by [`OptimalControlProblem::regrid`] (the phase definitions kept
//!   by [`OptimalControlProblem::new`] and [`ProblemBuilder`](crate::ProblemBuilder)s
//!   without systems, re-transcribed) and warm-started by
//!   [`OptimalControlProblem::warm_start_from`]: time and parameters carried over, states
//!   and controls from the old segment polynomials. The NLP layer has no multiplier warm
//!   start, so multipliers start afresh.
//!
//! ```no_run
//! # fn f(mut oc: dymos::OptimalControlProblem) -> Result<(), dymos::DymosError> {
//! use dymos::refine::{RefineOptions, SolveInfo, refine};
//! let solver = dymos_nlp::solver_by_name("default").unwrap();
//! let settings = dymos_nlp::NlpSettings::default();
//! let report = refine(
//!     &mut oc,
//!     |p| Ok(SolveInfo::from(&p.run_driver(&*solver, &settings)?)),
//!     &RefineOptions::default(),
//! )?;
//! println!("{}", report.table());
//! # Ok(()) }
//! ```

mod estimate;
mod regrid;
mod strategy;

pub use estimate::{PhaseErrors, estimate_errors, integration_matrix};
pub use strategy::{Segments, order_increase, refine_segments};

use crate::error::DymosError;
use crate::grid::GridSpec;
use crate::problem::OptimalControlProblem;
use std::time::Instant;

/// A refinement strategy.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum RefineMethod {
    /// Raise the order where the error exceeds the tolerance (capped at the maximum order).
    P,
    /// Split such segments, keeping their order.
    H,
    /// Raise the order, or split into segments of the minimum order when the new order
    /// would exceed the maximum (Patterson, Hager and Rao 2015).
    Ph,
    /// `Ph`, and also merge adjacent segments and lower orders where the error is well
    /// below the tolerance (after Liu, Hager and Rao 2015).
    Hp,
}

impl std::str::FromStr for RefineMethod {
    type Err = String;
    fn from_str(s: &str) -> Result<Self, String> {
        match s {
            "p" => Ok(Self::P),
            "h" => Ok(Self::H),
            "ph" => Ok(Self::Ph),
            "hp" => Ok(Self::Hp),
            other => Err(format!(
                "unknown refinement method '{other}'; use p, h, ph or hp"
            )),
        }
    }
}

/// The limits and strategy of a refinement.
#[derive(Debug, Clone, PartialEq)]
pub struct RefineOptions {
    /// The largest relative error allowed in any segment.
    pub tol: f64,
    /// The strategy.
    pub method: RefineMethod,
    /// The smallest segment order (raised to the transcription's minimum, odd for
    /// Gauss-Lobatto); split segments get this order.
    pub min_order: usize,
    /// The largest segment order.
    pub max_order: usize,
    /// The largest number of segments of a phase.
    pub max_segments: usize,
    /// The largest number of refinement passes after the first solve.
    pub max_passes: usize,
}

impl Default for RefineOptions {
    /// Dymos' defaults where it has them: tol 1e-6, hp, orders 3 to 10, 200 segments,
    /// 10 passes.
    fn default() -> Self {
        RefineOptions {
            tol: 1e-6,
            method: RefineMethod::Hp,
            min_order: 3,
            max_order: 10,
            max_segments: 200,
            max_passes: 10,
        }
    }
}

/// What one solve reports to the refinement.
#[derive(Debug, Clone, PartialEq)]
pub struct SolveInfo {
    /// Whether the solver converged.
    pub success: bool,
    /// Its iterations.
    pub iterations: usize,
    /// Its status, as text.
    pub status: String,
}

impl From<&dymos_model::DriverResult> for SolveInfo {
    fn from(r: &dymos_model::DriverResult) -> Self {
        SolveInfo {
            success: r.solution.status.is_success(),
            iterations: r.solution.iterations,
            status: r.solution.status.to_string(),
        }
    }
}

/// How a refinement ended.
#[derive(Debug, Clone, PartialEq)]
pub enum RefineStatus {
    /// Every segment meets the tolerance.
    Converged,
    /// The pass limit was reached first.
    MaxPasses,
    /// The next grid would exceed the segment limit.
    MaxSegments,
    /// Every segment over the tolerance is at the maximum order (the `p` method cannot
    /// refine further).
    MaxOrder,
    /// A solve failed.
    SolveFailed {
        /// The pass (0 is the first solve).
        pass: usize,
        /// The solver's status.
        status: String,
    },
}

/// One pass: a solve and its error estimate.
#[derive(Debug, Clone, PartialEq)]
pub struct PassRow {
    /// 0 for the first solve, then 1, 2, ...
    pub pass: usize,
    /// Segments over all phases.
    pub segments: usize,
    /// Nodes over all phases.
    pub nodes: usize,
    /// The largest segment error (infinite when the solve failed).
    pub max_error: f64,
    /// Solver iterations.
    pub iterations: usize,
    /// Seconds building (from the second pass) and solving.
    pub solve_s: f64,
    /// The solver's status.
    pub status: String,
}

/// What a refinement did.
#[derive(Debug, Clone, PartialEq)]
pub struct RefineReport {
    /// Every pass.
    pub passes: Vec<PassRow>,
    /// How it ended.
    pub status: RefineStatus,
    /// The pass whose grid and solution were kept: the converged one, otherwise the
    /// successful solve with the smallest error.
    pub best_pass: usize,
    /// The kept grids, per phase.
    pub grids: Vec<(String, GridSpec)>,
    /// The kept solution's segment errors.
    pub errors: Vec<PhaseErrors>,
}

impl RefineReport {
    /// The passes as a text table.
    pub fn table(&self) -> String {
        let mut s = format!(
            "{:>4} {:>8} {:>6} {:>10} {:>6} {:>9}  status\n",
            "pass", "segments", "nodes", "max error", "iter", "time (s)"
        );
        for r in &self.passes {
            s += &format!(
                "{:>4} {:>8} {:>6} {:>10.2e} {:>6} {:>9.3}  {}\n",
                r.pass, r.segments, r.nodes, r.max_error, r.iterations, r.solve_s, r.status
            );
        }
        s += &format!(
            "refinement: {:?} (kept pass {})\n",
            self.status, self.best_pass
        );
        s
    }
}

/// Refine `oc` (already set up with its guesses) under `opts`: solve with `solve`, estimate
/// the errors, re-transcribe on refined grids (see [`OptimalControlProblem::regrid`]) and
/// repeat. `oc` ends as the kept pass's problem.
///
/// # Errors
/// As [`OptimalControlProblem::regrid`] (a problem with systems beside the trajectory cannot
/// be re-transcribed: use [`refine_with`]), and errors of `solve` or of the estimate.
pub fn refine(
    oc: &mut OptimalControlProblem,
    solve: impl FnMut(&mut OptimalControlProblem) -> Result<SolveInfo, DymosError>,
    opts: &RefineOptions,
) -> Result<RefineReport, DymosError> {
    if oc.source().is_none() {
        // Fails with the reason (before any solve).
        oc.regrid(&[])?;
    }
    refine_with(oc, |old, grids| old.regrid(grids), solve, opts)
}

/// [`refine`] with the problem on new grids built by `build(previous, grids)` (grids per
/// phase, in trajectory order); [`refine`] passes [`OptimalControlProblem::regrid`]. A
/// closure that builds from scratch can warm-start with
/// [`OptimalControlProblem::warm_start_from`].
pub fn refine_with(
    oc: &mut OptimalControlProblem,
    mut build: impl FnMut(
        &OptimalControlProblem,
        &[GridSpec],
    ) -> Result<OptimalControlProblem, DymosError>,
    mut solve: impl FnMut(&mut OptimalControlProblem) -> Result<SolveInfo, DymosError>,
    opts: &RefineOptions,
) -> Result<RefineReport, DymosError> {
    check(opts)?;
    // Refinement needs a collocation error estimate and segments to split: a transcription
    // without them (Birkhoff's one segment, shooting, analytic) is refused by name, not run.
    for (phase, g) in oc.grids() {
        if let Some(r) = g.transcription.refine_refusal() {
            return Err(r.error(&phase, g.transcription.name()));
        }
    }
    let mut passes = Vec::new();
    // (pass, error, problem (None: `oc` itself), errors) of the best solve so far.
    type Best = (usize, f64, Option<OptimalControlProblem>, Vec<PhaseErrors>);
    let mut best: Option<Best> = None;
    let mut cur: Option<OptimalControlProblem> = None;
    let mut status = RefineStatus::MaxPasses;
    let mut started = Instant::now();
    for pass in 0..=opts.max_passes {
        let p: &mut OptimalControlProblem = match cur.as_mut() {
            Some(p) => p,
            None => &mut *oc,
        };
        let info = solve(p)?;
        let grids = p.grids();
        let built: Vec<_> = grids.iter().map(|g| g.1.build()).collect();
        let segments = built.iter().flatten().map(|g| g.num_segments()).sum();
        let nodes = built.iter().flatten().map(|g| g.num_nodes()).sum();
        let errors = if info.success {
            estimate_errors(p)?
        } else {
            Vec::new()
        };
        let max_error = if info.success {
            errors.iter().map(PhaseErrors::max).fold(0.0, f64::max)
        } else {
            f64::INFINITY
        };
        passes.push(PassRow {
            pass,
            segments,
            nodes,
            max_error,
            iterations: info.iterations,
            solve_s: started.elapsed().as_secs_f64(),
            status: info.status.clone(),
        });
        if !info.success {
            status = RefineStatus::SolveFailed {
                pass,
                status: info.status,
            };
            break;
        }
        let next = refined_grids(&grids, &errors, opts);
        status = if max_error <= opts.tol {
            RefineStatus::Converged
        } else if next.iter().zip(&grids).all(|(n, g)| *n == g.1) {
            RefineStatus::MaxOrder
        } else if next.iter().any(|g| g.num_segments > opts.max_segments) {
            RefineStatus::MaxSegments
        } else {
            RefineStatus::MaxPasses
        };
        let done = status != RefineStatus::MaxPasses || pass == opts.max_passes;
        started = Instant::now();
        let new = if done { None } else { Some(build(p, &next)?) };
        if best.as_ref().is_none_or(|b| max_error < b.1) {
            best = Some((pass, max_error, cur.take(), errors));
        }
        if done {
            break;
        }
        cur = new;
    }
    let (best_pass, errors) = match best {
        Some((pass, _, kept, errors)) => {
            if let Some(p) = kept {
                *oc = p;
            }
            (pass, errors)
        }
        // The first solve failed: `oc` is still that problem.
        None => (0, Vec::new()),
    };
    Ok(RefineReport {
        passes,
        status,
        best_pass,
        grids: oc.grids(),
        errors,
    })
}

/// The next grid of every phase.
fn refined_grids(
    grids: &[(String, GridSpec)],
    errors: &[PhaseErrors],
    opts: &RefineOptions,
) -> Vec<GridSpec> {
    grids
        .iter()
        .zip(errors)
        .map(|((_, g), e)| {
            let cur = Segments::of(g);
            if e.max() <= opts.tol {
                return g.clone();
            }
            refine_segments(g.transcription, &cur, &e.segments, opts).to_spec(g)
        })
        .collect()
}

/// Checks the options.
fn check(opts: &RefineOptions) -> Result<(), DymosError> {
    let bad = |reason: String| DymosError::Phase {
        phase: "(refinement)".into(),
        variable: "options".into(),
        reason,
    };
    if !(opts.tol.is_finite() && opts.tol > 0.0) {
        return Err(bad(format!(
            "tol must be a positive number, got {}",
            opts.tol
        )));
    }
    if opts.min_order > opts.max_order {
        return Err(bad(format!(
            "min_order {} > max_order {}; swap them",
            opts.min_order, opts.max_order
        )));
    }
    if opts.max_segments == 0 {
        return Err(bad("max_segments must be at least 1".into()));
    }
    Ok(())
}
