//! One case of a batch, the result of its solve, and where results go.

use super::BatchError;

/// One case of a batch: its row in the case table and the value of each swept name (an
/// option, parameter, bound or guess of the problem), as text so that a table read from a
/// CSV file reaches the problem exactly as written; [`Case::value`] reads one as a number.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Case {
    index: usize,
    values: Vec<(String, String)>,
}

impl Case {
    /// Case `index` with `values` as `(name, value)` pairs.
    pub fn new<N: Into<String>, V: ToString>(
        index: usize,
        values: impl IntoIterator<Item = (N, V)>,
    ) -> Self {
        Case {
            index,
            values: values
                .into_iter()
                .map(|(n, v)| (n.into(), v.to_string()))
                .collect(),
        }
    }

    /// The case's row in the table (results carry it, so that they can arrive in any order).
    pub fn index(&self) -> usize {
        self.index
    }

    /// The `(name, value)` pairs, in column order.
    pub fn values(&self) -> &[(String, String)] {
        &self.values
    }

    /// The value of `name` as written, or `None` when the case does not set it.
    pub fn text(&self, name: &str) -> Option<&str> {
        self.values
            .iter()
            .find(|(n, _)| n == name)
            .map(|(_, v)| v.as_str())
    }

    /// The value of `name` as a finite number; an absent name or a value that is not a
    /// finite number is an error naming the case, the name and the value.
    pub fn value(&self, name: &str) -> Result<f64, BatchError> {
        let Some(text) = self.text(name) else {
            return Err(BatchError::MissingValue {
                case: self.index,
                name: name.to_string(),
                names: self.values.iter().map(|(n, _)| n.clone()).collect(),
            });
        };
        match text.trim().parse::<f64>() {
            Ok(x) if x.is_finite() => Ok(x),
            _ => Err(BatchError::NotANumber {
                case: self.index,
                name: name.to_string(),
                value: text.to_string(),
            }),
        }
    }

    /// The case as `name=value` joined by spaces, for messages.
    pub fn label(&self) -> String {
        self.values
            .iter()
            .map(|(n, v)| format!("{n}={v}"))
            .collect::<Vec<_>>()
            .join(" ")
    }
}

/// The result of one case, as a sink records it.
#[derive(Debug, Clone, PartialEq)]
pub struct CaseResult {
    /// The case's row in the table.
    pub index: usize,
    /// How it ended: the solver's status (`optimal`, `iteration_limit`, ...), or `error`
    /// when the problem could not be built or solved, or `panic`.
    pub status: String,
    /// Whether the solve converged.
    pub success: bool,
    /// The objective at the end of the solve (`None` when there was no solve).
    pub objective: Option<f64>,
    /// Solver iterations, all attempts of a recovery together (`None` when there was no
    /// solve).
    pub iterations: Option<usize>,
    /// Wall-clock seconds of the case.
    pub seconds: f64,
    /// The solver's message, or the error.
    pub message: String,
    /// Named results (for example `t_f`).
    pub outputs: Vec<(String, f64)>,
    /// The solved timeseries as named columns (what a warm start of a neighbour starts
    /// from); empty when the case failed or nobody asked for it.
    pub timeseries: Vec<(String, Vec<f64>)>,
    /// The case whose solution this one started from, when warm-started.
    pub warm_from: Option<usize>,
}

impl CaseResult {
    /// The result of a case that did not reach a solve: status `error` (or `panic`) and
    /// the reason.
    pub fn failed(index: usize, status: &str, seconds: f64, message: String) -> Self {
        CaseResult {
            index,
            status: status.to_string(),
            success: false,
            objective: None,
            iterations: None,
            seconds,
            message,
            outputs: Vec::new(),
            timeseries: Vec::new(),
            warm_from: None,
        }
    }

    /// The result of case `index` from its run `r`, which took `seconds`: the status, its
    /// success, objective, iterations (all attempts of a recovery together, as the run
    /// counts them) and message; as outputs the last value of every timeseries column;
    /// and the timeseries itself (a neighbour's warm start). A caller with named results
    /// of its own (a built-in's `t_f`) sets [`outputs`](Self::outputs), one that keeps no
    /// timeseries clears it, and a warm-started case sets [`warm_from`](Self::warm_from).
    /// The one conversion of a run into a case result, for the library's batch and the
    /// CLI's sweeps (threads and MPI).
    pub fn from_run(index: usize, r: crate::run::RunResult, seconds: f64) -> Self {
        let outputs = r
            .timeseries
            .iter()
            .filter_map(|(n, v)| v.last().map(|x| (n.clone(), *x)))
            .collect();
        CaseResult {
            index,
            status: r.status.as_str().to_string(),
            success: r.is_success(),
            objective: Some(r.objective),
            iterations: Some(r.iterations),
            seconds,
            message: r.message,
            outputs,
            timeseries: r.timeseries,
            warm_from: None,
        }
    }
}

/// The error a sink returns (the batch stops starting cases and returns it).
pub type SinkError = Box<dyn std::error::Error + Send + Sync>;

/// Where the results of a batch go, one at a time, on one thread, as the cases finish
/// (in any order): a results file, a table in memory, a progress display. Because one
/// thread calls it, a sink that writes a file is the file's only writer.
pub trait ResultSink: Send {
    /// Record one finished case. An error stops the batch: no further case starts, and
    /// [`Batch::run`](super::Batch::run) returns it as [`BatchError::Sink`].
    fn record(&mut self, result: CaseResult) -> Result<(), SinkError>;
}

/// A closure is a sink: `|r| { results.push(r); Ok(()) }` keeps them in memory.
impl<F> ResultSink for F
where
    F: FnMut(CaseResult) -> Result<(), SinkError> + Send,
{
    fn record(&mut self, result: CaseResult) -> Result<(), SinkError> {
        self(result)
    }
}
