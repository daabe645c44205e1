//! The Birkhoff pseudospectral transcription of a phase (Dymos' `Birkhoff`).
//!
//! One segment of $n$ LGL or CGL nodes (Dymos' `Birkhoff(num_nodes, grid_type)`), or
//! several: each segment integrates from its own first node with its own Birkhoff matrix
//! (see [`BirkhoffStateDefects`]), and the states are continuous across segment boundaries
//! (one shared design value on a compressed grid, a continuity constraint otherwise). The
//! Dymos source (1.15) carries the block-diagonal matrices for several segments in its
//! defect component but builds its Birkhoff grid with one segment only; several segments
//! keep the linear part's Jacobian at `sum k_s^2` entries instead of `n^2`. The design values of each state are its values $X$
//! and its rates in phase tau $V$ at every node, and its initial and final values $x_a$,
//! $x_b$; the ODE is evaluated once at every node. The constraints are
//! * the state defect $X - x_a - B V = 0$ and $x_b - x_a - w^T V = 0$ (linear, constant
//!   Jacobian: [`BirkhoffStateDefects`]), with $B$ the Birkhoff matrix and $w$ the
//!   quadrature weights of the nodes ([`BirkhoffGrid`]);
//! * the rate defect $V - (dt/d\tau) f(X, u, t) = 0$ at every node ([`BirkhoffRateDefects`]),
//!   local to each node: the nonlinear part of the Jacobian has a bounded number of colors
//!   however many nodes there are.
//!
//! Row 0 of $B$ is zero and its last row is $w$, so the defects make $X_0 = x_a$ and
//! $X_{n-1} = x_b$. The state options (bounds, `fix_initial` / `fix_final`, initial and final
//! bounds, a connected initial value) act on $X$ as under Radau, through the shared
//! [`Build`] helpers, and so do boundary constraints and the objective (on $X_0$ and
//! $X_{n-1}$): the same solution as Dymos, which puts them on $x_a$ and $x_b$. Controls are
//! design values at every node. Options the transcription does not implement are refused.

use super::build::{Build, flat, rate_units};
use super::{Method, Refusal, Transcribed};
use crate::error::DymosError;
use crate::grid::{BirkhoffGrid, BirkhoffNodes, GridData, Transcription};
use crate::ode_system::{OdeSignature, OdeSystem};
use crate::paths;
use crate::phase::Phase;
use crate::phase::states::state_default_values;
use crate::transcription::{BirkhoffRateDefects, BirkhoffSegment, BirkhoffStateDefects};
use dymos_model::{Constraint, DesignVar, IndepVarComp, VarSpec};

fn with_units(v: &mut VarSpec, u: &Option<String>) {
    if let Some(u) = u {
        v.units(u);
    }
}

/// A refusal of `option` under Birkhoff, with the fix.
fn refuse<O: OdeSystem>(ph: &Phase<O>, option: &str, fix: &str) -> DymosError {
    DymosError::UnsupportedByTranscription {
        phase: ph.name.clone(),
        option: option.into(),
        transcription: "Birkhoff",
        fix: fix.into(),
    }
}

/// The Birkhoff pseudospectral method (Dymos' `Birkhoff`); its node family is read from
/// the grid.
pub(crate) struct Birkhoff;

impl Method for Birkhoff {
    fn name(&self) -> &'static str {
        "Birkhoff"
    }
    fn key(&self) -> &'static str {
        "birkhoff"
    }
    fn transcribe<O: OdeSystem>(
        &self,
        ph: &Phase<O>,
        sig: &OdeSignature,
        grid: GridData,
    ) -> Result<Transcribed, DymosError> {
        transcribe(ph, sig, grid)
    }
    /// Costates are estimated from collocation-defect multipliers; the Birkhoff defects
    /// have other multipliers (not derived here yet), so the estimate is refused rather
    /// than wrong.
    fn costate_refusal(&self) -> Option<Refusal> {
        Some(Refusal {
            option: "costate estimates (costates)",
            fix: "solve the phase under Radau or Gauss-Lobatto to estimate its costates",
        })
    }
    /// Refinement of a Birkhoff grid (more nodes, or more segments) is not implemented:
    /// refused by name rather than done wrong.
    fn refine_refusal(&self) -> Option<Refusal> {
        Some(Refusal {
            option: "grid refinement (refine)",
            fix: "give the Birkhoff grid more nodes (GridSpec::birkhoff(n)), or refine under Radau or Gauss-Lobatto",
        })
    }
}

fn transcribe<O: OdeSystem>(
    ph: &Phase<O>,
    sig: &OdeSignature,
    grid: GridData,
) -> Result<Transcribed, DymosError> {
    if let Some((c, _)) = ph.polynomial_controls.first() {
        return Err(refuse(
            ph,
            &format!("polynomial control '{c}' (add_polynomial_control)"),
            "declare it as a control (add_control) under Birkhoff, or use Radau or Gauss-Lobatto",
        ));
    }
    let family = match grid.transcription() {
        Transcription::Birkhoff(f) => f,
        _ => BirkhoffNodes::Lgl,
    };
    let n = grid.num_nodes();
    // One Birkhoff matrix per segment (built once per distinct number of nodes).
    let mut by_order: Vec<(usize, BirkhoffGrid)> = Vec::new();
    let mut segments = Vec::with_capacity(grid.num_segments());
    for s in 0..grid.num_segments() {
        let nodes = grid.segment_nodes(s);
        let k = nodes.len();
        let bg = match by_order.iter().find(|(m, _)| *m == k) {
            Some((_, g)) => g.clone(),
            None => {
                let g = BirkhoffGrid::new(family, k).map_err(|e| DymosError::Grid {
                    phase: ph.name.clone(),
                    source: e,
                })?;
                by_order.push((k, g.clone()));
                g
            }
        };
        segments.push((nodes, bg));
    }
    // The state design value of every node (a boundary node of a compressed grid shares
    // one with the next segment's first node).
    let mut input_of_node = vec![0usize; n];
    for (k, &node) in grid.state_disc_indices().iter().enumerate() {
        input_of_node[node] = grid.state_input_map()[k];
    }
    let all: Vec<usize> = (0..n).collect();
    let tu = ph.time.units.clone();
    let mut b = Build::new(ph, sig, grid, input_of_node.clone(), false);
    b.indep_and_time();
    // V, x_a and x_b of every state, beside the shared independent variables.
    let mut ivc = IndepVarComp::new();
    for (s, o) in &ph.states {
        let v = ivc.add_output(&format!("state_rates:{s}"), n * o.size);
        with_units(v.val(&vec![0.0; n * o.size]), &o.units);
        for end in ["initial_states", "final_states"] {
            let v = ivc.add_output(&format!("{end}:{s}"), o.size);
            with_units(v.val(&state_default_values(o, 1)), &o.units);
        }
    }
    b.g.add_ivc("birkhoff_indep", ivc, &["*"]);
    b.controls(true)?;

    // The ODE at every node, fed by name.
    ph.ode.add_instance(&mut b.g, paths::RHS, n);
    let ion = input_of_node.clone();
    b.connect_ode_inputs(paths::RHS, &all, |s, o| {
        (paths::state(s), flat(ion.iter().copied(), o.size))
    });

    for (s, o) in &ph.states {
        let ru = rate_units(&o.units, &tu);
        let sc = o.scaling();
        // The linear part: X - x_a - B V and x_b - x_a - w V.
        let lin = format!("birkhoff_{s}");
        b.g.add_explicit(
            &lin,
            BirkhoffStateDefects {
                segments: segments
                    .iter()
                    .map(|(nodes, g)| BirkhoffSegment {
                        nodes: nodes.clone(),
                        b: g.b.clone(),
                        weights: g.weights.clone(),
                    })
                    .collect(),
                size: o.size,
                units: o.units.clone(),
            },
            &[],
        );
        b.g.connect_indices(
            &paths::state(s),
            &format!("{lin}.x"),
            flat(input_of_node.iter().copied(), o.size),
        );
        b.g.connect(&format!("state_rates:{s}"), &format!("{lin}.v"));
        b.g.connect(&format!("initial_states:{s}"), &format!("{lin}.x_a"));
        b.g.connect(&format!("final_states:{s}"), &format!("{lin}.x_b"));
        b.cons.push((
            format!("{lin}.defect"),
            Constraint::equals(0.0)
                .scaler(o.defect_multiplier(), 0.0)
                .linear(),
        ));
        // The nonlinear part: V - (dt/dtau) f at every node.
        let name = paths::collocation(s);
        b.g.add_explicit(
            &name,
            BirkhoffRateDefects {
                n,
                size: o.size,
                units: o.units.clone(),
                rate_units: ru,
            },
            &[],
        );
        b.g.connect(&format!("state_rates:{s}"), &format!("{name}.v"));
        let rs = &o.rate_source;
        let f = format!("{name}.f");
        if sig.output(rs).is_some() {
            b.g.connect(&paths::ode_output(rs), &f);
        } else if ph.states.iter().any(|(m, _)| m == rs) {
            b.g.connect_indices(
                &paths::state(rs),
                &f,
                flat(input_of_node.iter().copied(), o.size),
            );
        } else if ph.controls.iter().any(|(m, _)| m == rs) {
            b.g.connect(&paths::control_value(rs), &f);
        } else if ph.params.iter().any(|(m, _)| m == rs) {
            // A parameter rate: the same value at every node.
            let idx = all.iter().flat_map(|_| 0..o.size).collect();
            b.g.connect_indices(&paths::parameter(rs), &f, idx);
        } else {
            b.g.connect(paths::TIME, &f);
        }
        b.g.connect(paths::DT_DSTAU, &format!("{name}.dt_dstau"));
        b.cons.push((
            format!("{name}.defect"),
            Constraint::equals(0.0).scaler(o.defect_multiplier(), 0.0),
        ));
        // X through the shared state options; V, x_a and x_b free, scaled like the state
        // (V is a change of the state over the phase: no offset).
        b.state_dvs_and_continuity(s, o);
        b.dvs.push((
            format!("state_rates:{s}"),
            DesignVar::new().scaler(sc.scaler, 0.0),
        ));
        for end in ["initial_states", "final_states"] {
            b.dvs.push((
                format!("{end}:{s}"),
                DesignVar::new().scaler(sc.scaler, sc.adder),
            ));
        }
    }
    b.expressions()?;
    b.time_and_parameter_dvs();
    b.boundary_constraints()?;
    // States once per design value (shared boundary nodes only once); the rest everywhere.
    let state_nodes: Vec<usize> = (0..n)
        .filter(|&k| k == 0 || input_of_node[k] != input_of_node[k - 1])
        .collect();
    b.path_constraints(&state_nodes, &all)?;
    b.finish()
}
