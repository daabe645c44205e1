//! Nonlinear solvers for coupled groups, and the sparse direct linear solver.

mod block;
pub(crate) mod linear;
mod newton;
mod nlbgs;
mod run;

pub(crate) use block::SparseScratch;
pub(crate) use run::run_group;

/// Options of the Newton solver.
#[derive(Debug, Clone, PartialEq)]
pub struct NewtonOptions {
    /// Iteration limit (default 20).
    pub max_iter: usize,
    /// Absolute tolerance on the residual 2-norm (default 1e-10).
    pub atol: f64,
    /// Tolerance on the residual norm relative to the first (default 1e-10).
    pub rtol: f64,
    /// Armijo backtracking line search (with bounds enforcement); `false` takes full steps
    /// (bounds are still enforced). Default true.
    pub line_search: bool,
    /// Maximum backtracking steps (default 10).
    pub max_backtracks: usize,
    /// Run the children once in order before the first Newton step (default true).
    pub initial_run: bool,
    /// Return an error when not converged (default true), so an optimizer sees a failed
    /// evaluation rather than a wrong value.
    pub err_on_non_converge: bool,
    /// Print residual norms per iteration.
    pub iprint: bool,
    /// When the line search finds no step that reduces the residual, run the group's
    /// children once in order (one block Gauss-Seidel sweep, as OpenMDAO's
    /// `solve_subsystems`) and keep the result if it reduces the residual, instead of
    /// taking the smallest step regardless. For a group of explicit components closed by a
    /// cycle (a fixed point `u = G(u)`, such as Picard iteration) the sweep is one
    /// fixed-point iteration: it contracts where Newton's model of the residual is poor
    /// (far from the solution), and Newton converges from where it leads. Default false.
    pub sweep_on_failed_line_search: bool,
    /// Keep the group's outputs after each converged solve, and put them back when a
    /// later solve fails (the error is still returned), so that the next solve starts from
    /// the last solution rather than from where the failed one stopped. An optimizer whose
    /// trial point failed steps back towards its last good point, where the kept solution
    /// is a good start; without this, a Newton that stalled at an output's bound on its way
    /// to another root (a balanced duration heading for the negative root of h(T) = 0)
    /// leaves every later solve to start from there, and they fail too. OpenMDAO's
    /// `restart_from_successful` keeps the same cache (and re-solves from it at once);
    /// here the cost of a failure is unchanged. Default false.
    pub restore_on_failure: bool,
}

impl Default for NewtonOptions {
    fn default() -> Self {
        NewtonOptions {
            max_iter: 20,
            atol: 1e-10,
            rtol: 1e-10,
            line_search: true,
            max_backtracks: 10,
            initial_run: true,
            err_on_non_converge: true,
            iprint: false,
            sweep_on_failed_line_search: false,
            restore_on_failure: false,
        }
    }
}

/// Options of nonlinear block Gauss-Seidel.
#[derive(Debug, Clone, PartialEq)]
pub struct NlbgsOptions {
    /// Iteration limit (default 100).
    pub max_iter: usize,
    /// Absolute tolerance on the 2-norm of the change of the outputs in one sweep (default 1e-10).
    pub atol: f64,
    /// Tolerance relative to the first sweep's change (default 1e-10).
    pub rtol: f64,
    /// Aitken acceleration (default true).
    pub aitken: bool,
    /// Return an error when not converged (default true).
    pub err_on_non_converge: bool,
    /// Print the norms per iteration.
    pub iprint: bool,
}

impl Default for NlbgsOptions {
    fn default() -> Self {
        NlbgsOptions {
            max_iter: 100,
            atol: 1e-10,
            rtol: 1e-10,
            aitken: true,
            err_on_non_converge: true,
            iprint: false,
        }
    }
}

/// A nonlinear solver attached to a group.
#[derive(Debug, Clone, PartialEq)]
pub enum NonlinearSolver {
    /// Newton's method on all outputs of the group, with the sparse direct solver.
    Newton(NewtonOptions),
    /// Nonlinear block Gauss-Seidel over the group's children.
    Nlbgs(NlbgsOptions),
}

impl NonlinearSolver {
    /// Newton with default options.
    pub fn newton() -> Self {
        NonlinearSolver::Newton(NewtonOptions::default())
    }
    /// Gauss-Seidel with Aitken acceleration and default options.
    pub fn nlbgs() -> Self {
        NonlinearSolver::Nlbgs(NlbgsOptions::default())
    }
}
