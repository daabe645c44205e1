//! Solver options shared by every backend.

/// How the solver gets second derivatives.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum HessianMode {
    /// Use [`crate::Nlp::hessian_values`] when the problem provides a structure,
    /// otherwise fall back to limited memory.
    #[default]
    Exact,
    /// Limited-memory quasi-Newton (L-BFGS) approximation.
    LimitedMemory,
}

/// A value of a pass-through option.
#[derive(Debug, Clone, PartialEq)]
pub enum OptionValue {
    /// A numeric option, e.g. `acceptable_tol`.
    Num(f64),
    /// An integer option, e.g. `max_iter`.
    Int(i64),
    /// A string option, e.g. `mu_strategy = adaptive`.
    Str(String),
}

/// Options for a solve. Every backend honours the typed fields; `options` passes
/// IPOPT-named options through to backends that understand them (unknown names are
/// reported as an error by [`crate::NlpSolver::solve`]'s validation, never ignored silently).
#[derive(Debug, Clone, PartialEq)]
pub struct NlpSettings {
    /// Convergence tolerance (IPOPT `tol`). Default `1e-8`.
    pub tol: f64,
    /// Iteration limit. Default 500.
    pub max_iter: usize,
    /// 0 is silent; 5 is IPOPT's usual iteration table. Default 0.
    pub print_level: i32,
    /// Exact Hessian or limited memory. Default exact.
    pub hessian: HessianMode,
    /// Wall-time limit in seconds (`None`: no limit).
    pub max_wall_time_s: Option<f64>,
    /// Extra IPOPT-named options, passed through.
    pub options: Vec<(String, OptionValue)>,
}

impl Default for NlpSettings {
    fn default() -> Self {
        NlpSettings {
            tol: 1e-8,
            max_iter: 500,
            print_level: 0,
            hessian: HessianMode::Exact,
            max_wall_time_s: None,
            options: Vec::new(),
        }
    }
}
