//! What `run_problem` writes and reads besides the solve, as Dymos' `run_problem` does: the
//! solution recording (`solution_record_file`, the final case with its timeseries and the
//! simulation, in the SQLite format of `dymos run --record`), the restart from such a
//! recording (`restart=`), and the timeseries plots (`make_plots=True`, the PNG and SVG
//! files of `dymos run --plot`).

use dymos::RunResult;
use dymos::run::RestartGuess;
use dymos_recorder::{CaseReader, CaseRecorder, Column, FinalCase, RunInfo};
use std::path::Path;

/// An error of this module as a `DymosError` naming the keyword and the file.
fn fail(what: &str, path: &Path, e: impl std::fmt::Display) -> pyo3::PyErr {
    crate::dymos_err(format!("run_problem({what}='{}'): {e}", path.display()))
}

/// The final case of the recording at `path` as the initial guess (Dymos reads the case
/// named `final`).
pub fn restart_guess(path: &Path) -> pyo3::PyResult<RestartGuess> {
    let r = CaseReader::open(path).map_err(|e| fail("restart", path, e))?;
    let fin = r.final_case().map_err(|e| fail("restart", path, e))?;
    let Some(fin) = fin else {
        return Err(fail(
            "restart",
            path,
            "the recording has no final case (the run did not finish); restart from a finished recording",
        ));
    };
    if fin.timeseries.is_empty() {
        return Err(fail("restart", path, "the final case has no timeseries"));
    }
    Ok(RestartGuess {
        columns: fin
            .timeseries
            .into_iter()
            .map(|c| (c.name, c.values))
            .collect(),
    })
}

/// The columns of `table` with the units of the result's timeseries.
fn columns(r: &RunResult, table: &[(String, Vec<f64>)]) -> Vec<Column> {
    let units = |name: &str| {
        r.timeseries
            .iter()
            .position(|(n, _)| n == name)
            .and_then(|k| r.timeseries_units.get(k).cloned().flatten())
    };
    table
        .iter()
        .map(|(name, values)| Column {
            name: name.clone(),
            units: units(name),
            values: values.clone(),
        })
        .collect()
}

/// Write the recording of `r` to `path` (replacing an old one): the final case and, after
/// `simulate=True`, the simulation.
pub fn write_solution(path: &Path, r: &RunResult) -> pyo3::PyResult<()> {
    let err = |e| fail("solution_record_file", path, e);
    let started_unix_s = std::time::SystemTime::now()
        .duration_since(std::time::UNIX_EPOCH)
        .map_or(0.0, |d| d.as_secs_f64());
    let info = RunInfo {
        problem: "dymos_rs".into(),
        solver: r.solver.clone(),
        deriv_mode: r.deriv_mode.as_str().into(),
        options: Vec::new(),
        dymos_version: env!("CARGO_PKG_VERSION").into(),
        started_unix_s,
        x_names: Vec::new(),
        g_names: Vec::new(),
    };
    let mut rec = CaseRecorder::create_for_run(path, &info).map_err(err)?;
    rec.record_final(&FinalCase {
        status: r.status.to_string(),
        success: r.is_success(),
        objective: r.objective,
        iterations: r.iterations,
        values: Vec::new(),
        timeseries: columns(r, &r.timeseries),
    })
    .map_err(err)?;
    let sim = r.simulation_table();
    if !sim.is_empty() {
        rec.record_simulation(&columns(r, &sim)).map_err(err)?;
    }
    Ok(())
}

/// Write the timeseries plots of `r` (with the bounds, path-constraint limits and the
/// simulation, as `dymos run --plot`) into `dir`; returns the files written.
pub fn write_plots(dir: &Path, r: &RunResult) -> pyo3::PyResult<Vec<String>> {
    let limits: Vec<(String, Vec<(String, f64)>)> = r
        .timeseries_limits
        .iter()
        .map(|c| (c.column.clone(), c.plot_lines()))
        .collect();
    let sim = r.simulation_table();
    let data = dymos_plot::PlotData {
        columns: &r.timeseries,
        units: &r.timeseries_units,
        limits: &limits,
        simulation: &sim,
    };
    let files = data.write(dir).map_err(|e| fail("plot_dir", dir, e))?;
    Ok(files.iter().map(|p| p.display().to_string()).collect())
}
