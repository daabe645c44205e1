//! The phase group's nonlinear solver, set in one place for everything that needs one:
//! `solve_segments` (the solved states' defects are residuals) and boundary balances (the
//! balanced duration or parameter is an implicit output). Both converge the whole phase
//! group by one Newton solve, as Dymos puts one Newton solver on the phase when either is
//! used; setting it twice would let the last caller's options win silently.

use crate::ode_system::OdeSystem;
use crate::transcription::build::Build;
use dymos_model::{NewtonOptions, NonlinearSolver};

/// The Newton iteration limit on a phase with solved segments (Dymos sets 100).
const SOLVED_MAX_ITER: usize = 100;

/// The Newton iteration limit of a phase with boundary balances only: Dymos' example gives
/// its Newton 100 iterations; from a poor guess of the event time the bounded steps may
/// need more than the default 20.
const BALANCE_MAX_ITER: usize = 50;

/// The tolerance on the residual 2-norm of a phase with solved segments, relative to the
/// largest defect reference of its solved states: the defects are then converged to about
/// 1e-10 of the scale the optimizer sees them in.
const SOLVED_TOL: f64 = 1e-10;

impl<O: OdeSystem> Build<'_, O> {
    /// Put Newton on the phase group when a state is solved or a boundary balance exists,
    /// with options that serve both (the larger iteration limit, the solved defects'
    /// tolerance). Called once, after every component is added.
    pub fn phase_solver(&mut self) {
        let ph = self.ph;
        let solved: Vec<f64> = ph
            .states
            .iter()
            .filter(|(_, o)| self.solved(o).is_on())
            .map(|(_, o)| 1.0 / o.defect_multiplier().abs())
            .collect();
        if solved.is_empty() && ph.balances.is_empty() {
            return;
        }
        let mut o = NewtonOptions {
            max_iter: BALANCE_MAX_ITER,
            // Where a step fails, a sweep re-runs the children: a nested solved group
            // (Picard's segments) converges for the current balanced value, as OpenMDAO's
            // `solve_subsystems` does under Dymos' phase Newton.
            sweep_on_failed_line_search: true,
            // A failed solve (an optimizer's trial point too far: the balanced duration
            // stalled at its bound on its way to the wrong root) leaves the phase at its
            // last solution, so the next trial, closer to the last good point, starts
            // from there. The failure still reaches the optimizer as an evaluation error.
            restore_on_failure: true,
            ..NewtonOptions::default()
        };
        if !solved.is_empty() {
            let scale = solved.iter().copied().fold(1.0_f64, f64::max);
            o.max_iter = SOLVED_MAX_ITER;
            o.atol = SOLVED_TOL * scale;
            o.rtol = SOLVED_TOL;
        }
        self.g.nonlinear_solver(NonlinearSolver::Newton(o));
    }
}
