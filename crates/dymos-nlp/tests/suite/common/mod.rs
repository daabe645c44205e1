//! Helpers shared by the integration tests.
#![allow(dead_code)]

use dymos_nlp::test_problems::{KnownSolution, TestProblem};
use dymos_nlp::{EvalError, IterationStats, Nlp, NlpSettings, NlpSolution, NlpSolver};

/// Solve `p` with default settings and check it against its published optimum:
/// objective to 1e-6 relative, `x` to 1e-5 (absolute, or relative for large entries).
pub fn check_known(solver: &dyn NlpSolver, p: &mut dyn TestProblem) -> NlpSolution {
    let known: KnownSolution = p.known_solution().expect("problem has a known solution");
    let sol = solver
        .solve(p.as_nlp_mut(), &NlpSettings::default())
        .expect("solve returned Err");
    assert_solution(&sol, &known, p.name());
    sol
}

/// The checks of [`check_known`] on a solution.
pub fn assert_solution(sol: &NlpSolution, known: &KnownSolution, name: &str) {
    assert!(
        sol.status.is_success(),
        "{name} on {}: status {} ({}) after {} iterations",
        sol.solver,
        sol.status,
        sol.message,
        sol.iterations
    );
    let rel = (sol.objective - known.objective).abs() / known.objective.abs().max(1.0);
    assert!(
        rel <= 1e-6,
        "{name} on {}: f = {:.12} but f* = {:.12} (rel err {rel:.2e})",
        sol.solver,
        sol.objective,
        known.objective
    );
    if let Some(xs) = &known.x {
        assert_eq!(sol.x.len(), xs.len());
        for (i, (a, b)) in sol.x.iter().zip(xs).enumerate() {
            assert!(
                (a - b).abs() <= 1e-5 * b.abs().max(1.0),
                "{name} on {}: x[{i}] = {a:.10} but x*[{i}] = {b:.10}",
                sol.solver
            );
        }
    }
    assert_eq!(sol.g.len(), sol.lambda.len());
    assert_eq!(sol.z_l.len(), sol.x.len());
    assert_eq!(sol.z_u.len(), sol.x.len());
    assert!(sol.iterations > 0 || sol.history.is_empty());
}

/// Forwards everything to `inner`, with hooks to alter one behaviour at a time.
pub struct Wrap<P> {
    /// The wrapped problem.
    pub inner: P,
    /// Stop (return false from `intermediate`) at this iteration.
    pub stop_at: Option<usize>,
    /// The iteration records seen by `intermediate`.
    pub seen: Vec<IterationStats>,
    /// Make the objective fail everywhere.
    pub fail_objective: bool,
    /// Make the objective NaN everywhere.
    pub nan_objective: bool,
    /// Panic in the gradient.
    pub panic_gradient: bool,
    /// Override the variable bounds.
    pub bounds: Option<(Vec<f64>, Vec<f64>)>,
    /// Override the Jacobian structure.
    pub jac: Option<Vec<(usize, usize)>>,
    /// Override the Hessian structure.
    pub hess: Option<Vec<(usize, usize)>>,
}

impl<P> Wrap<P> {
    /// A pass-through wrapper.
    pub fn new(inner: P) -> Self {
        Wrap {
            inner,
            stop_at: None,
            seen: Vec::new(),
            fail_objective: false,
            nan_objective: false,
            panic_gradient: false,
            bounds: None,
            jac: None,
            hess: None,
        }
    }
}

impl<P: Nlp> Nlp for Wrap<P> {
    fn n_vars(&self) -> usize {
        self.inner.n_vars()
    }
    fn n_cons(&self) -> usize {
        self.inner.n_cons()
    }
    fn var_bounds(&self, x_l: &mut [f64], x_u: &mut [f64]) {
        match &self.bounds {
            Some((l, u)) => {
                x_l.copy_from_slice(l);
                x_u.copy_from_slice(u);
            }
            None => self.inner.var_bounds(x_l, x_u),
        }
    }
    fn con_bounds(&self, g_l: &mut [f64], g_u: &mut [f64]) {
        self.inner.con_bounds(g_l, g_u)
    }
    fn initial_point(&self, x0: &mut [f64]) {
        self.inner.initial_point(x0)
    }
    fn objective(&mut self, x: &[f64]) -> Result<f64, EvalError> {
        if self.fail_objective {
            return Err(EvalError::new("objective refuses to evaluate"));
        }
        if self.nan_objective {
            return Ok(f64::NAN);
        }
        self.inner.objective(x)
    }
    fn gradient(&mut self, x: &[f64], g: &mut [f64]) -> Result<(), EvalError> {
        if self.panic_gradient {
            panic!("gradient exploded");
        }
        self.inner.gradient(x, g)
    }
    fn constraints(&mut self, x: &[f64], g: &mut [f64]) -> Result<(), EvalError> {
        self.inner.constraints(x, g)
    }
    fn jacobian_structure(&self) -> Vec<(usize, usize)> {
        self.jac
            .clone()
            .unwrap_or_else(|| self.inner.jacobian_structure())
    }
    fn jacobian_values(&mut self, x: &[f64], v: &mut [f64]) -> Result<(), EvalError> {
        self.inner.jacobian_values(x, v)
    }
    fn hessian_structure(&self) -> Option<Vec<(usize, usize)>> {
        match &self.hess {
            Some(h) => Some(h.clone()),
            None => self.inner.hessian_structure(),
        }
    }
    fn hessian_values(
        &mut self,
        x: &[f64],
        s: f64,
        l: &[f64],
        v: &mut [f64],
    ) -> Result<(), EvalError> {
        self.inner.hessian_values(x, s, l, v)
    }
    fn intermediate(&mut self, stats: &IterationStats) -> bool {
        self.seen.push(stats.clone());
        !matches!(self.stop_at, Some(k) if stats.iter >= k)
    }
}
