//! What is recorded and read back.

/// The run a recording belongs to.
#[derive(Debug, Clone, PartialEq)]
pub struct RunInfo {
    /// The problem's name.
    pub problem: String,
    /// The solver backend.
    pub solver: String,
    /// The total-derivative mode.
    pub deriv_mode: String,
    /// The options of the run, `(name, value)`.
    pub options: Vec<(String, String)>,
    /// The dymos-rs version that recorded it.
    pub dymos_version: String,
    /// When the run started, in seconds since the Unix epoch.
    pub started_unix_s: f64,
    /// The names of the NLP variables (one per entry of [`IterationCase::x`]).
    pub x_names: Vec<String>,
    /// The names of the NLP constraints (one per entry of [`IterationCase::g`]).
    pub g_names: Vec<String>,
}

/// One solver iteration.
#[derive(Debug, Clone, PartialEq)]
pub struct IterationCase {
    /// The solve of the run it belongs to (0: the first; a recovery retry counts its
    /// iterations from 0 again; see [`AttemptRecord`]).
    pub attempt: usize,
    /// Iteration number within its attempt (0 is the attempt's starting point).
    pub iter: usize,
    /// Objective (unscaled).
    pub objective: f64,
    /// Primal infeasibility.
    pub inf_pr: f64,
    /// Dual infeasibility.
    pub inf_du: f64,
    /// Barrier parameter.
    pub mu: f64,
    /// Primal step size.
    pub alpha_pr: f64,
    /// Seconds since the solve started.
    pub elapsed_s: f64,
    /// The design variables at this iteration, in model units, when available.
    pub x: Option<Vec<f64>>,
    /// The constraints at this iteration, in model units, when available.
    pub g: Option<Vec<f64>>,
}

/// The start of one solve of a run: the first attempt, or a retry of the recovery with
/// what it changed.
#[derive(Debug, Clone, PartialEq)]
pub struct AttemptRecord {
    /// Its number in the recording, from 0 (the [`IterationCase::attempt`] of its
    /// iterations).
    pub attempt: usize,
    /// What it is: `first attempt`, `mu_strategy monotone from the guess`, ...
    pub description: String,
    /// The backend.
    pub backend: String,
}

/// A named column of values at every node (a timeseries variable), with its units.
#[derive(Debug, Clone, PartialEq)]
pub struct Column {
    /// The column's name, `<phase>.<variable>` (vector entries `name[k]`).
    pub name: String,
    /// Units, when the variable has any.
    pub units: Option<String>,
    /// One value per node.
    pub values: Vec<f64>,
}

/// The final case: how the solve ended and the solution.
#[derive(Debug, Clone, PartialEq)]
pub struct FinalCase {
    /// The solver's status, as text (for example `success`).
    pub status: String,
    /// Whether the status counts as converged.
    pub success: bool,
    /// The objective at the solution.
    pub objective: f64,
    /// Number of solver iterations.
    pub iterations: usize,
    /// Named results (for example `t_f`).
    pub values: Vec<(String, f64)>,
    /// The solution's timeseries (empty for a plain NLP).
    pub timeseries: Vec<Column>,
}

/// Which case: an iteration or the final one.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum CaseId {
    /// The `n`-th recorded iteration of the run (from 0, over all attempts in order; the
    /// iteration number itself when the run solved once).
    Iteration(usize),
    /// The final case.
    Final,
}

impl std::fmt::Display for CaseId {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            CaseId::Iteration(n) => write!(f, "{n}"),
            CaseId::Final => f.write_str("final"),
        }
    }
}

impl std::str::FromStr for CaseId {
    type Err = String;
    fn from_str(s: &str) -> Result<Self, String> {
        if s.eq_ignore_ascii_case("final") {
            return Ok(CaseId::Final);
        }
        s.parse()
            .map(CaseId::Iteration)
            .map_err(|_| format!("case '{s}': expected an iteration number or 'final'"))
    }
}

/// One line of a case listing.
#[derive(Debug, Clone, PartialEq)]
pub struct CaseSummary {
    /// Which case.
    pub id: CaseId,
    /// The attempt of an iteration (0 for the final case).
    pub attempt: usize,
    /// The iteration number within its attempt (0 for the final case).
    pub iter: usize,
    /// Its objective.
    pub objective: f64,
    /// Primal infeasibility (`NaN` for the final case, which does not store it).
    pub inf_pr: f64,
    /// Dual infeasibility (`NaN` for the final case).
    pub inf_du: f64,
}
