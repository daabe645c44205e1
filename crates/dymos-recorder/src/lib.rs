//! The case recorder of dymos-rs: a run's solver iterations (statistics, design variables
//! and constraints), its final case with the timeseries, and the simulation, in an SQLite
//! file that survives the process being killed at any moment.
//!
//! ```no_run
//! use dymos_recorder::{CaseReader, CaseRecorder, IterationCase};
//! # fn main() -> Result<(), dymos_recorder::RecorderError> {
//! let mut rec = CaseRecorder::create("cases.db")?;
//! rec.record_iteration(&IterationCase {
//!     attempt: 0, iter: 0, objective: 1.0, inf_pr: 0.1, inf_du: 0.2, mu: 0.1, alpha_pr: 0.0,
//!     elapsed_s: 0.0, x: Some(vec![1.0, 2.0]), g: None,
//! })?;
//! let reader = CaseReader::open("cases.db")?;
//! assert_eq!(reader.iterations()?.len(), 1);
//! # Ok(()) }
//! ```
//!
//! The file layout is documented in [`schema`].

mod error;
mod reader;
pub mod schema;
mod types;
mod writer;

pub use error::{RecorderError, Result};
pub use reader::CaseReader;
pub use types::{AttemptRecord, CaseId, CaseSummary, Column, FinalCase, IterationCase, RunInfo};
pub use writer::CaseRecorder;
