//! The analytic transcription of a phase (Dymos' `AnalyticPhase`): no dynamics to
//! transcribe, because the ODE is a closed-form solution. Its outputs at the grid's LGL
//! nodes are the states: a state `s` declared with `StateOptions::new(source)` takes the
//! values of the ODE output `source` (Dymos' `add_state(name)`, whose name is the state's
//! source in the solution component). The solution reads time and the parameters (as in
//! Dymos; controls are refused, and so is a state fed back into the solution).
//!
//! The systems: `indep` (time, parameters), `time`, the solution `rhs` at every node, and
//! `state_all` gathering every state from its source, so that timeseries, boundary and
//! path constraints, the objective, linkages and boundary balances read the states where
//! they read the integrated states of explicit shooting. The states are no design values:
//! the optimizer sees the time and the parameters only.

use super::build::Build;
use super::build::flat;
use super::{Method, Refusal, Transcribed, refuse};
use crate::error::DymosError;
use crate::grid::GridData;
use crate::ode_system::{OdeSignature, OdeSystem};
use crate::paths;
use crate::phase::Phase;
use crate::transcription::StepGather;

/// The transcription's name in messages.
const NAME: &str = "analytic";

/// What an analytic phase cannot have: refused, never ignored.
fn refuse_unsupported<O: OdeSystem>(ph: &Phase<O>, sig: &OdeSignature) -> Result<(), DymosError> {
    let refuse = |option: String, fix: &str| refuse::refuse(ph, NAME, option, fix);
    if let Some((c, _)) = ph.controls.first() {
        return Err(refuse(
            format!("the control '{c}'"),
            "an analytic solution is a function of time and parameters (as in Dymos' AnalyticPhase): make the control a parameter, or pose the ODE on a Radau, Gauss-Lobatto or shooting grid",
        ));
    }
    if let Some((c, _)) = ph.polynomial_controls.first() {
        return Err(refuse(
            format!("the polynomial control '{c}'"),
            "an analytic solution is a function of time and parameters: make its coefficients parameters",
        ));
    }
    for (s, o) in &ph.states {
        if sig.output(&o.rate_source).is_none() {
            return Err(refuse(
                format!("state '{s}' with source '{}'", o.rate_source),
                "a state of an analytic phase is an output of the solution: name that output in StateOptions::new(source)",
            ));
        }
        let bounded = o.lower.is_finite()
            || o.upper.is_finite()
            || o.bounds_per_element.is_some()
            || o.initial_bounds.is_some()
            || o.final_bounds.is_some();
        let fixed = (0..o.size).any(|e| o.initial_fixed(e) || o.final_fixed(e));
        if fixed || bounded || o.input_initial {
            return Err(refuse(
                format!("fix_initial, fix_final, bounds or input_initial on state '{s}'"),
                "the states are outputs of the solution, no design values: bound or fix them with add_boundary_constraint or add_path_constraint",
            ));
        }
        let feeds = |inp: &str| {
            o.targets
                .as_ref()
                .map_or(inp == s, |t| t.iter().any(|x| x == inp))
        };
        if let Some(inp) = sig.inputs.iter().find(|v| feeds(&v.name)) {
            return Err(refuse(
                format!("state '{s}' feeding the solution's input '{}'", inp.name),
                "a closed-form solution reads time and parameters only (a state fed back is a cycle): rename the input, or give the state targets(&[])",
            ));
        }
    }
    Ok(())
}

/// An analytic phase (Dymos' `AnalyticPhase`): the ODE is the closed-form solution.
pub(crate) struct Analytic;

impl Method for Analytic {
    fn name(&self) -> &'static str {
        NAME
    }
    fn key(&self) -> &'static str {
        "analytic"
    }
    fn transcribe<O: OdeSystem>(
        &self,
        ph: &Phase<O>,
        sig: &OdeSignature,
        grid: GridData,
    ) -> Result<Transcribed, DymosError> {
        transcribe(ph, sig, grid)
    }
    fn costate_refusal(&self) -> Option<Refusal> {
        Some(Refusal {
            option: "costate estimation",
            fix: "an analytic phase has no collocation defects whose multipliers estimate the costates; pose the ODE on a Radau or Gauss-Lobatto grid for them",
        })
    }
    /// The states are the closed form's outputs, functions of time and the parameters: every balance is solvable.
    fn balance_refusal<O: OdeSystem>(
        &self,
        _ph: &Phase<O>,
        _b: &crate::phase::BoundaryBalance,
    ) -> Option<String> {
        None
    }
    fn refine_refusal(&self) -> Option<Refusal> {
        Some(refuse::SHOOTING_REFINE)
    }
    fn simulate_refusal(&self) -> Option<Refusal> {
        Some(Refusal {
            option: "simulation",
            fix: "the states of an analytic phase are its closed-form solution already; there are no rates to integrate (Dymos gives an AnalyticPhase no simulate options)",
        })
    }
}

fn transcribe<O: OdeSystem>(
    ph: &Phase<O>,
    sig: &OdeSignature,
    grid: GridData,
) -> Result<Transcribed, DymosError> {
    refuse_unsupported(ph, sig)?;
    let n = grid.num_nodes();
    let all: Vec<usize> = (0..n).collect();
    let input_of_node = grid.node_segment().to_vec();
    let mut b = Build::new(ph, sig, grid, input_of_node, true);
    b.integrated_states = true;
    b.indep_and_time();
    ph.ode.add_instance(&mut b.g, paths::RHS, n);
    b.connect_ode_inputs(paths::RHS, &all, |s, o| {
        (paths::state_all(s), (0..n * o.size).collect())
    });
    if !ph.states.is_empty() {
        // Every node as a "step" of one segment: `state_all.<s>` node-major.
        let gather = StepGather {
            segments: 1,
            steps: n - 1,
            vars: ph
                .states
                .iter()
                .map(|(s, o)| (s.clone(), o.size, o.units.clone()))
                .collect(),
        };
        b.g.add_explicit(paths::STATE_ALL, gather, &[]);
        for (s, o) in &ph.states {
            for k in 0..n {
                b.g.connect_indices(
                    &paths::ode_output(&o.rate_source),
                    &paths::state_all(&StepGather::input(k, s)),
                    flat([k], o.size),
                );
            }
        }
    }
    b.expressions()?;
    b.time_and_parameter_dvs();
    b.boundary_constraints()?;
    b.path_constraints(&all, &all)?;
    b.boundary_balances()?;
    let mut t = b.finish()?;
    t.layout.ode_nodes = vec![(paths::RHS, all)];
    Ok(t)
}
