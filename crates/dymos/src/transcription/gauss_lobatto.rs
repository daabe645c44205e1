//! The Gauss-Lobatto transcription of a phase into model systems.
//!
//! Each segment of order `k` has the `k` LGL nodes. States are design values at the
//! discretization nodes (even local indices), where one ODE instance (`rhs_disc`) evaluates
//! the rates. The Hermite interpolant through those values and rates gives the states at the
//! collocation nodes (odd local indices), where a second ODE instance (`rhs_col`) evaluates the
//! rates that the defects `A_d x_d + (dt/dstau) (B_d f_d - f_c)` compare against. Controls
//! are design values at every node; when compressed, the boundary values are shared between
//! segments, so only rate continuity is constrained. Linear interleaving components put every
//! state (`state_all.<s>`) and every ODE output (`rhs.<o>`) at all nodes.

use super::build::{Build, flat, rate_units};
use super::{Method, Transcribed};
use crate::error::DymosError;
use crate::grid::GridData;
use crate::ode_system::{OdeSignature, OdeSystem};
use crate::paths;
use crate::phase::{Phase, StateOptions};
use crate::transcription::{GlDefects, GlStateInterp, Interleave, gl_segments};

/// Gauss-Lobatto collocation (Dymos' `GaussLobatto`).
pub(crate) struct GaussLobatto;

impl Method for GaussLobatto {
    fn name(&self) -> &'static str {
        "Gauss-Lobatto"
    }
    fn key(&self) -> &'static str {
        "gauss-lobatto"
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
        Some(crate::costate::gl_costate(grid, mu))
    }
}

fn transcribe<O: OdeSystem>(
    ph: &Phase<O>,
    sig: &OdeSignature,
    grid: GridData,
) -> Result<Transcribed, DymosError> {
    let n = grid.num_nodes();
    let disc = grid.state_disc_indices().to_vec();
    let col = grid.col_indices().to_vec();
    let (nd, nc) = (disc.len(), col.len());
    let smap = grid.state_input_map().to_vec();
    // State design value of every node; a collocation node takes its preceding
    // discretization node's (used only to place guesses, which visit the first node of each).
    let mut input_of_node = vec![0usize; n];
    for (k, &node) in disc.iter().enumerate() {
        input_of_node[node] = smap[k];
    }
    for &node in &col {
        input_of_node[node] = input_of_node[node - 1];
    }
    let seg = grid.node_segment().to_vec();
    let compressed = grid.compressed();
    let value_continuity = grid.num_control_value_continuity_constraints() > 0;
    let tu = ph.time.units.clone();
    let mut b = Build::new(ph, sig, grid, input_of_node.clone(), true);
    b.indep_and_time();
    b.controls(value_continuity)?;
    b.polynomial_controls()?;
    b.solved_states()?;

    // Rates (`f`) of a state at the disc or col nodes, from the ODE instance `ode` there,
    // as (source, src_indices); `interp_<s>.x_c` gives the collocation-node states.
    let rate_src = |o: &StateOptions, ode: &str, at_col: bool| -> (String, Vec<usize>) {
        let rs = &o.rate_source;
        let nodes: &[usize] = if at_col { &col } else { &disc };
        if sig.output(rs).is_some() {
            (format!("{ode}.{rs}"), (0..nodes.len() * o.size).collect())
        } else if ph.states.iter().any(|(m, _)| m == rs) {
            if at_col {
                (
                    paths::of(&paths::state_interp(rs), "x_c"),
                    (0..nc * o.size).collect(),
                )
            } else {
                (paths::state(rs), flat(smap.iter().copied(), o.size))
            }
        } else if ph.controls.iter().any(|(m, _)| m == rs) {
            (
                paths::control_value(rs),
                flat(nodes.iter().copied(), o.size),
            )
        } else if let Some(src) = crate::phase::polynomial::rate_source(ph, rs, o.size) {
            (src, flat(nodes.iter().copied(), o.size))
        } else if ph.params.iter().any(|(m, _)| m == rs) {
            // A parameter rate: the same value at every node.
            let idx = nodes.iter().flat_map(|_| 0..o.size).collect();
            (paths::parameter(rs), idx)
        } else {
            (paths::TIME.into(), nodes.to_vec())
        }
    };

    // The ODE at the discretization nodes and at the collocation nodes, fed by name.
    ph.ode.add_instance(&mut b.g, paths::RHS_DISC, nd);
    b.connect_ode_inputs(paths::RHS_DISC, &disc, |s, o| {
        (paths::state(s), flat(smap.iter().copied(), o.size))
    });
    // State interpolation to the collocation nodes (needs the disc rates).
    for (s, o) in &ph.states {
        let ru = rate_units(&o.units, &tu);
        let name = paths::state_interp(s);
        b.g.add_explicit(
            &name,
            GlStateInterp::new(
                gl_segments(&b.grid).map_err(|e| b.grid_err(e))?,
                nd,
                nc,
                o.size,
                o.units.clone(),
                ru,
            ),
            &[],
        );
        b.g.connect_indices(
            &paths::state(s),
            &format!("{name}.x_d"),
            flat(smap.iter().copied(), o.size),
        );
        let (src, idx) = rate_src(o, paths::RHS_DISC, false);
        b.g.connect_indices(&src, &format!("{name}.f_d"), idx);
        b.g.connect_indices(paths::DT_DSTAU, &format!("{name}.dt_dstau"), col.clone());
    }
    ph.ode.add_instance(&mut b.g, paths::RHS_COL, nc);
    b.connect_ode_inputs(paths::RHS_COL, &col, |s, o| {
        (
            paths::of(&paths::state_interp(s), "x_c"),
            (0..nc * o.size).collect(),
        )
    });

    // Defects per state, and state continuity when uncompressed.
    for (s, o) in &ph.states {
        let ru = rate_units(&o.units, &tu);
        let name = paths::collocation(s);
        b.g.add_explicit(
            &name,
            GlDefects::new(
                gl_segments(&b.grid).map_err(|e| b.grid_err(e))?,
                nd,
                nc,
                o.size,
                o.units.clone(),
                ru,
            ),
            &[],
        );
        b.g.connect_indices(
            &paths::state(s),
            &format!("{name}.x_d"),
            flat(smap.iter().copied(), o.size),
        );
        let (src, idx) = rate_src(o, paths::RHS_DISC, false);
        b.g.connect_indices(&src, &format!("{name}.f_d"), idx);
        let (src, idx) = rate_src(o, paths::RHS_COL, true);
        b.g.connect_indices(&src, &format!("{name}.f_c"), idx);
        b.g.connect_indices(paths::DT_DSTAU, &format!("{name}.dt_dstau"), col.clone());
        b.defects(s, o, &format!("{name}.defect"));
        b.state_dvs_and_continuity(s, o);
    }

    // Every state and every ODE output at all nodes (for path constraints and timeseries).
    if !ph.states.is_empty() {
        let vars = ph
            .states
            .iter()
            .map(|(s, o)| (s.clone(), o.size, o.units.clone()))
            .collect();
        let il = Interleave {
            n,
            disc: disc.clone(),
            col: col.clone(),
            vars,
        };
        b.g.add_explicit(paths::STATE_ALL, il, &[]);
        for (s, o) in &ph.states {
            b.g.connect_indices(
                &paths::state(s),
                &paths::state_all(&format!("disc:{s}")),
                flat(smap.iter().copied(), o.size),
            );
            b.g.connect(
                &paths::of(&paths::state_interp(s), "x_c"),
                &paths::state_all(&format!("col:{s}")),
            );
        }
    }
    if !sig.outputs.is_empty() {
        let vars = sig
            .outputs
            .iter()
            .map(|v| (v.name.clone(), v.size, v.units.clone()))
            .collect();
        let il = Interleave {
            n,
            disc: disc.clone(),
            col: col.clone(),
            vars,
        };
        b.g.add_explicit(paths::RHS, il, &[]);
        for v in &sig.outputs {
            let out = &v.name;
            b.g.connect(
                &paths::of(paths::RHS_DISC, out),
                &paths::ode_output(&format!("disc:{out}")),
            );
            b.g.connect(
                &paths::of(paths::RHS_COL, out),
                &paths::ode_output(&format!("col:{out}")),
            );
        }
    }

    // Quantities given as `name = expression`, from every node's values.
    b.expressions()?;
    b.time_and_parameter_dvs();
    b.boundary_constraints()?;
    // Path constraints at every node; a compressed grid's shared boundary nodes only once.
    let path_nodes: Vec<usize> = (0..n)
        .filter(|&k| !(compressed && k > 0 && seg[k] != seg[k - 1]))
        .collect();
    b.path_constraints(&path_nodes, &path_nodes)?;
    b.boundary_balances()?;
    let mut t = b.finish()?;
    t.warnings.extend(super::solve_segments::warnings(ph));
    Ok(t)
}
