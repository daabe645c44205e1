//! `solve_segments` on Radau and Gauss-Lobatto phases (Dymos' option of that name): the
//! states inside each segment are outputs of an implicit component whose residuals are the
//! collocation defects, converged by a Newton solver on the phase's group from the first
//! (`Forward`) or last (`Backward`) value of each segment, which stay the optimizer's.
//!
//! As in Dymos: on a compressed grid the optimizer sees one value per state (the phase's
//! first or last), on an uncompressed grid one per segment, and the segments are then tied
//! by the (now nonlinear) state continuity constraints; the defects of a solved state are
//! not constraints. A fixed value at the solved end (`fix_final` under `Forward`,
//! `fix_initial` or a connected initial value under `Backward`) cannot be honoured and is
//! refused, as Dymos refuses it; bounds at the solved nodes are not enforced (a warning
//! says so, as Dymos warns).

use super::build::Build;
use crate::error::DymosError;
use crate::grid::SolveSegments;
use crate::ode_system::OdeSystem;
use crate::paths;
use crate::phase::{BoundaryBalance, Phase, StateOptions};
use crate::transcription::SolvedStates;
use dymos_model::Constraint;

impl<O: OdeSystem> Build<'_, O> {
    /// The effective `solve_segments` of a state: its own option, else the grid's.
    pub fn solved(&self, o: &StateOptions) -> SolveSegments {
        o.solve_segments.unwrap_or(self.ph.grid.solve_segments)
    }

    /// The independent variable of a state's design values: `free_states:<s>` when its
    /// initial value is connected or it is solved (then `states:<s>` is computed), else
    /// `states:<s>`.
    pub fn design_name(&self, s: &str, o: &StateOptions) -> String {
        if o.input_initial || self.solved(o).is_on() {
            paths::free_state(s)
        } else {
            paths::state(s)
        }
    }

    /// The state inputs the optimizer moves under `solve`: the first (forward) or last
    /// (backward) of the phase and, on an uncompressed grid, of every segment.
    fn indep_inputs(&self, solve: SolveSegments) -> Vec<usize> {
        let seg = self.grid.node_segment();
        let n = self.n;
        let mut v: Vec<usize> = (0..n)
            .filter(|&k| match solve {
                SolveSegments::Off => true,
                SolveSegments::Forward => {
                    k == 0 || (!self.grid.compressed() && seg[k] != seg[k - 1])
                }
                SolveSegments::Backward => {
                    k == n - 1 || (!self.grid.compressed() && seg[k] != seg[k + 1])
                }
            })
            .map(|k| self.input_of_node[k])
            .collect();
        v.dedup();
        v
    }

    /// Per state input, whether the optimizer may move it (every input unless solved).
    pub fn design_inputs(&self, o: &StateOptions) -> Vec<bool> {
        let mut d = vec![false; self.grid.num_state_inputs()];
        for k in self.indep_inputs(self.solved(o)) {
            d[k] = true;
        }
        d
    }

    /// The implicit components of the solved states (`solve_<s>`, output `states:<s>`),
    /// added right after the independent variables, before anything reads the states (the
    /// Newton solver on the phase group is set by [`Build::phase_solver`]).
    pub fn solved_states(&mut self) -> Result<(), DymosError> {
        let ph = self.ph;
        let n_si = self.grid.num_state_inputs();
        let n_col = self.grid.num_col_nodes();
        for (s, o) in &ph.states {
            let solve = self.solved(o);
            if !solve.is_on() {
                continue;
            }
            let indep = self.indep_inputs(solve);
            let solved: Vec<usize> = (0..n_si).filter(|k| !indep.contains(k)).collect();
            if solved.len() != n_col {
                return Err(self.err(
                    s,
                    format!(
                        "solve_segments: {} solved state values for {n_col} defects (a grid this option cannot pair); use solve_segments off",
                        solved.len()
                    ),
                ));
            }
            let (free, out) = (self.design_name(s, o), paths::state(s));
            let comp = SolvedStates {
                n: n_si,
                size: o.size,
                units: o.units.clone(),
                indep,
                solved,
                n_defects: n_col,
                free: free.clone(),
                out: out.clone(),
                seen: None,
            };
            self.g
                .add_implicit(&format!("solve_{s}"), comp, &[out.as_str(), free.as_str()]);
        }
        Ok(())
    }

    /// The defects `defect` of state `s`: residuals of its solved values when it is
    /// solved, else equality constraints.
    pub fn defects(&mut self, s: &str, o: &StateOptions, defect: &str) {
        if self.solved(o).is_on() {
            self.g.connect(defect, &format!("solve_{s}.defect"));
        } else {
            self.cons.push((
                defect.to_string(),
                Constraint::equals(0.0).scaler(o.defect_multiplier(), 0.0),
            ));
        }
    }
}

/// Refuse `solve_segments` where it cannot be honoured: on transcriptions other than
/// Radau and Gauss-Lobatto, and with a fixed, bounded or connected value at the solved end
/// of a state (Dymos refuses the fixed and connected ends too).
/// Radau's and Gauss-Lobatto's refusal of a boundary balance (see
/// [`Method::balance_refusal`](super::Method::balance_refusal)): every state must be solved
/// by `solve_segments` (an unsolved state is a design value at every node, independent of
/// the balanced variable), and solved backward a final state is a design value.
pub(crate) fn balance_refusal<O: OdeSystem>(ph: &Phase<O>, b: &BoundaryBalance) -> Option<String> {
    let solve = |o: &StateOptions| o.solve_segments.unwrap_or(ph.grid.solve_segments);
    if let Some((s, _)) = ph.states.iter().find(|(_, o)| !solve(o).is_on()) {
        return Some(format!(
            "the state '{s}' is a design value at every node, independent of the balanced variable (the Newton matrix is singular): solve the states by Newton (GridSpec::with_solve_segments(SolveSegments::Forward), Dymos' solve_segments='forward'), use explicit or Picard shooting (GridSpec::explicit_shooting, GridSpec::picard_shooting), or use a boundary constraint (add_boundary_constraint) with the variable free"
        ));
    }
    if ph
        .states
        .iter()
        .any(|(_, o)| solve(o) == SolveSegments::Backward)
    {
        return super::refuse::balance_on_backward_final_state(ph, b);
    }
    None
}

pub(crate) fn check<O: OdeSystem>(ph: &Phase<O>) -> Result<(), DymosError> {
    let t = ph.grid.transcription;
    let refuse = |option: String, transcription: &'static str, fix: &str| {
        DymosError::UnsupportedByTranscription {
            phase: ph.name.clone(),
            option,
            transcription,
            fix: fix.into(),
        }
    };
    let pseudospectral = t.supports_solve_segments();
    if !pseudospectral && ph.grid.solve_segments.is_on() {
        return Err(refuse(
            format!("solve_segments {}", ph.grid.solve_segments.key()),
            t.name(),
            "use a Radau or Gauss-Lobatto grid, or leave solve_segments off",
        ));
    }
    for (s, o) in &ph.states {
        let solve = o.solve_segments.unwrap_or(ph.grid.solve_segments);
        let opt = |what: &str| format!("{what} of state '{s}' with solve_segments {}", solve.key());
        if !solve.is_on() {
            continue;
        }
        if !pseudospectral {
            return Err(refuse(
                opt("solve_segments"),
                t.name(),
                "use a Radau or Gauss-Lobatto grid, or leave solve_segments off",
            ));
        }
        let any = |f: &dyn Fn(usize) -> bool| (0..o.size).any(f);
        match solve {
            SolveSegments::Forward if any(&|e| o.final_fixed(e)) => {
                return Err(refuse(
                    opt("fix_final"),
                    t.name(),
                    "the final value is solved: constrain it with a final boundary constraint, or use solve_segments backward",
                ));
            }
            SolveSegments::Forward if o.final_bounds.is_some() => {
                return Err(refuse(
                    opt("final_bounds"),
                    t.name(),
                    "the final value is solved: bound it with a final boundary constraint (lower/upper)",
                ));
            }
            SolveSegments::Backward if any(&|e| o.initial_fixed(e)) => {
                return Err(refuse(
                    opt("fix_initial"),
                    t.name(),
                    "the initial value is solved: constrain it with an initial boundary constraint, or use solve_segments forward",
                ));
            }
            SolveSegments::Backward if o.initial_bounds.is_some() => {
                return Err(refuse(
                    opt("initial_bounds"),
                    t.name(),
                    "the initial value is solved: bound it with an initial boundary constraint (lower/upper)",
                ));
            }
            _ => {}
        }
        if o.input_initial {
            return Err(refuse(
                opt("input_initial"),
                t.name(),
                "link the phases by a linkage constraint instead of a connection, or leave solve_segments off for this state",
            ));
        }
    }
    Ok(())
}

/// Warnings for bounds that a solved state cannot honour at its solved nodes (the Newton
/// solve does not see them; Dymos warns the same way).
pub(crate) fn warnings<O: OdeSystem>(ph: &Phase<O>) -> Vec<String> {
    ph.states
        .iter()
        .filter(|(_, o)| o.solve_segments.unwrap_or(ph.grid.solve_segments).is_on())
        .filter(|(_, o)| {
            o.bounds_per_element.is_some() || o.lower.is_finite() || o.upper.is_finite()
        })
        .map(|(s, _)| {
            format!(
                "phase '{}', variable '{s}': its bounds are not enforced at the nodes solved by solve_segments; add a path constraint on '{s}' to enforce them",
                ph.name
            )
        })
        .collect()
}
