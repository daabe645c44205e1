//! The solver trait (the registry of compiled-in backends is in `registry.rs`).

use crate::{Nlp, NlpError, NlpSettings, NlpSolution};

/// A sparse NLP solver backend.
pub trait NlpSolver: Send + Sync {
    /// The backend's name as used by [`crate::solver_by_name`] (`"pounce"`, `"ripopt"`, `"ipopt"`).
    fn name(&self) -> &'static str;
    /// Solve `nlp` from its initial point.
    ///
    /// Returns `Err` only for misuse (settings the backend rejects); every other ending,
    /// including infeasibility and failed evaluations, is an `Ok` solution whose
    /// [`crate::Status`] says what happened. Never panics on a problem's values.
    ///
    /// Every backend first checks the problem (bounds, start, structures; a malformed one
    /// gives a [`crate::Status::InvalidProblem`] solution naming the entry) and the settings,
    /// and catches panics (the solution then has [`crate::Status::SolverError`] and the
    /// panic message). The returned `x` always has length `n` (the starting point when the
    /// backend returned no point) and `g`, `lambda`, `z_l`, `z_u` their lengths.
    fn solve(&self, nlp: &mut dyn Nlp, settings: &NlpSettings) -> Result<NlpSolution, NlpError>;
}
