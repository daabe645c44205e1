//! The phase's expressions as one component after the ODE (`exprs`): every quantity
//! `name = expression` evaluated at every node from where the phase keeps its values (the
//! same sources the boundary and path constraints read), so that constraints, the
//! objective and the timeseries find it at `exprs.<name>`. The component is an
//! `ExprComponent` of the compiled program (`expression_program.rs`): first and second derivatives are exact
//! (dual numbers through the tape), and each quantity depends only on the inputs it reads.

use super::expression_error::ExpressionProblem;
use super::expression_error::nearest;
use super::expression_program::readable;
use super::expressions::is_name;
use crate::error::DymosError;
use crate::ode_system::OdeSystem;
use crate::transcription::build::Build;

/// The component's name in the phase group.
pub(crate) const COMPONENT: &str = "exprs";

impl<O: OdeSystem> Build<'_, O> {
    fn expr_err(&self, text: &str, problem: ExpressionProblem) -> DymosError {
        self.ph.expr_err(text, problem)
    }

    /// The error for a constraint or objective on a name the phase does not have: an
    /// expression without `name = ` is told so; a name keeps the usual message, with the
    /// nearest names.
    pub(crate) fn unknown_name(&self, name: &str) -> DymosError {
        if !is_name(name.trim()) {
            return self.expr_err(name, ExpressionProblem::NotAnEquation);
        }
        let vars = readable(self.ph, self.sig);
        let known = vars.iter().map(|v| v.name.as_str());
        let near = nearest(name, known);
        let hint = if near.is_empty() {
            String::new()
        } else {
            format!(" (nearest: {})", near.join(", "))
        };
        self.err(
            name,
            format!("is not a state, control, control rate, parameter, ODE output, expression quantity or 'time' of this phase{hint}"),
        )
    }

    /// Check the plain timeseries outputs and the expressions, and add the component that
    /// evaluates the expressions at every node.
    pub fn expressions(&mut self) -> Result<(), DymosError> {
        let Some(pp) = self.ph.expression_program(self.sig)? else {
            return Ok(());
        };
        self.g
            .add_explicit(COMPONENT, pp.component(self.ph, self.n)?, &[]);
        for (name, _) in &pp.inputs {
            let (path, idx) = self.at_every_node(name)?;
            self.g
                .connect_indices(&path, &format!("{COMPONENT}.{name}"), idx);
        }
        Ok(())
    }

    /// Whether the quantity `name` reads (itself or through other quantities) only states,
    /// parameters and time: values that a shared segment-boundary node holds once, so that
    /// a path constraint on it takes that node once (as on a state), not as two equal rows.
    pub(crate) fn reads_node_values_only(&self, name: &str) -> bool {
        let ph = self.ph;
        let mut todo = vec![name.to_string()];
        let mut seen: Vec<String> = Vec::new();
        while let Some(q) = todo.pop() {
            if seen.contains(&q) {
                continue;
            }
            let Some(d) = ph.exprs.defs.iter().find(|d| d.name == q) else {
                return false;
            };
            let Ok(names) = dymos_expr::names(&d.rhs) else {
                return false;
            };
            for n in names {
                let plain = ph.states.iter().any(|(s, _)| s == &n)
                    || ph.params.iter().any(|(p, _)| p == &n)
                    || ["time", "time_phase", "t_initial", "t_duration"].contains(&n.as_str());
                if !plain {
                    todo.push(n);
                }
            }
            seen.push(q);
        }
        true
    }

    /// The source and indices of a variable's values at every node, node-major (a value
    /// the phase holds once, such as a parameter or `t_initial`, repeated).
    fn at_every_node(&self, name: &str) -> Result<(String, Vec<usize>), DymosError> {
        if name == "t_initial" || name == "t_duration" {
            return Ok((name.into(), vec![0; self.n]));
        }
        let mut path = String::new();
        let mut idx = Vec::new();
        for node in 0..self.n {
            let (p, i) = self.locate(name, node, None, false)?;
            path = p;
            idx.extend(i);
        }
        Ok((path, idx))
    }
}
