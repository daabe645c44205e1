//! The Radau pseudospectral transcription of a phase into model systems.
//!
//! States live at every node (the LGR nodes of each segment plus its end), the ODE is
//! evaluated once at every node, and the defects `D x - (dt/dstau) f` are enforced at the
//! LGR (collocation) nodes. Controls are design values at the LGR nodes, interpolated to
//! every node (including segment ends, for boundary constraints), with value and rate
//! continuity across segment boundaries.

use super::build::{Build, flat, rate_units};
use super::{Method, Transcribed};
use crate::error::DymosError;
use crate::grid::GridData;
use crate::ode_system::{OdeSignature, OdeSystem};
use crate::paths;
use crate::phase::Phase;
use crate::transcription::{RadauDefects, SegmentMaps};

/// The Radau pseudospectral method (Dymos' `Radau`).
pub(crate) struct Radau;

impl Method for Radau {
    fn name(&self) -> &'static str {
        "Radau"
    }
    fn key(&self) -> &'static str {
        "radau"
    }
    fn transcribe<O: OdeSystem>(
        &self,
        ph: &Phase<O>,
        sig: &OdeSignature,
        grid: GridData,
    ) -> Result<Transcribed, DymosError> {
        transcribe(ph, sig, grid)
    }
    fn supports_solve_segments(&self) -> bool {
        true
    }
    /// A balance needs every state solved by `solve_segments` (and forward for a final
    /// state's balance).
    fn balance_refusal<O: OdeSystem>(
        &self,
        ph: &Phase<O>,
        b: &crate::phase::BoundaryBalance,
    ) -> Option<String> {
        super::solve_segments::balance_refusal(ph, b)
    }
    fn costate(&self, grid: &GridData, mu: &[f64]) -> Option<Result<Vec<f64>, crate::GridError>> {
        Some(crate::costate::radau_costate(grid, mu))
    }
}

fn transcribe<O: OdeSystem>(
    ph: &Phase<O>,
    sig: &OdeSignature,
    grid: GridData,
) -> Result<Transcribed, DymosError> {
    let n = grid.num_nodes();
    let all: Vec<usize> = (0..n).collect();
    let mut input_of_node = vec![0usize; n];
    for (k, &node) in grid.state_disc_indices().iter().enumerate() {
        input_of_node[node] = grid.state_input_map()[k];
    }
    let col = grid.col_indices().to_vec();
    let mut col_row = vec![usize::MAX; n];
    for (r, &node) in col.iter().enumerate() {
        col_row[node] = r;
    }
    let tu = ph.time.units.clone();
    let mut b = Build::new(ph, sig, grid, input_of_node.clone(), false);
    b.indep_and_time();
    b.controls(true)?;
    b.polynomial_controls()?;
    b.solved_states()?;

    // The ODE at every node, fed by name.
    ph.ode.add_instance(&mut b.g, paths::RHS, n);
    let ion = input_of_node.clone();
    b.connect_ode_inputs(paths::RHS, &all, |s, o| {
        (paths::state(s), flat(ion.iter().copied(), o.size))
    });

    // Defects per state, and state continuity when uncompressed.
    for (s, o) in &ph.states {
        let ru = rate_units(&o.units, &tu);
        let name = paths::collocation(s);
        let maps = SegmentMaps::new(&b.grid, &all, &col).map_err(|e| b.grid_err(e))?;
        let d = RadauDefects::new(
            maps,
            n,
            col_row.clone(),
            col.len(),
            o.size,
            o.units.clone(),
            ru,
        );
        b.g.add_explicit(&name, d, &[]);
        b.g.connect_indices(
            &paths::state(s),
            &format!("{name}.x"),
            flat(input_of_node.iter().copied(), o.size),
        );
        let rs = &o.rate_source;
        let f = format!("{name}.f");
        if sig.output(rs).is_some() {
            b.g.connect_indices(
                &paths::ode_output(rs),
                &f,
                flat(col.iter().copied(), o.size),
            );
        } else if ph.states.iter().any(|(m, _)| m == rs) {
            b.g.connect_indices(
                &paths::state(rs),
                &f,
                flat(col.iter().map(|&k| input_of_node[k]), o.size),
            );
        } else if ph.controls.iter().any(|(m, _)| m == rs) {
            b.g.connect_indices(
                &paths::control_value(rs),
                &f,
                flat(col.iter().copied(), o.size),
            );
        } else if let Some(src) = crate::phase::polynomial::rate_source(ph, rs, o.size) {
            b.g.connect_indices(&src, &f, flat(col.iter().copied(), o.size));
        } else if ph.params.iter().any(|(m, _)| m == rs) {
            // A parameter rate: the same value at every collocation node.
            let idx = col.iter().flat_map(|_| 0..o.size).collect();
            b.g.connect_indices(&paths::parameter(rs), &f, idx);
        } else {
            b.g.connect_indices(paths::TIME, &f, col.clone());
        }
        b.g.connect_indices(paths::DT_DSTAU, &format!("{name}.dt_dstau"), col.clone());
        b.defects(s, o, &format!("{name}.defect"));
        b.state_dvs_and_continuity(s, o);
    }
    // Quantities given as `name = expression`, from every node's values.
    b.expressions()?;
    b.time_and_parameter_dvs();
    b.boundary_constraints()?;
    // States once per design value (shared boundary nodes only once); the rest everywhere.
    let state_nodes: Vec<usize> = (0..n)
        .filter(|&k| k == 0 || input_of_node[k] != input_of_node[k - 1])
        .collect();
    b.path_constraints(&state_nodes, &all)?;
    b.boundary_balances()?;
    let mut t = b.finish()?;
    t.warnings.extend(super::solve_segments::warnings(ph));
    Ok(t)
}
