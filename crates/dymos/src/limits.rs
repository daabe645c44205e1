//! What bounds each timeseries column: the bounds of states and controls and the limits of
//! path constraints (for plots and reports), and a short description of every phase's grid.

use crate::grid::SegmentOrders;
use crate::ode_system::OdeSystem;
use crate::phase::Phase;
use crate::problem::OptimalControlProblem;

/// Where a limit comes from.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum LimitKind {
    /// A state's or control's bound (on its design values).
    Bound,
    /// A path constraint (at the constrained nodes).
    PathConstraint,
}

impl LimitKind {
    /// `"bound"` or `"path constraint"`.
    pub fn as_str(self) -> &'static str {
        match self {
            LimitKind::Bound => "bound",
            LimitKind::PathConstraint => "path constraint",
        }
    }
}

/// One limit of a timeseries column: `lower <= value <= upper`, either side possibly
/// infinite (absent).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Limit {
    /// Bound or path constraint.
    pub kind: LimitKind,
    /// Lower limit (`-inf` for none).
    pub lower: f64,
    /// Upper limit (`+inf` for none).
    pub upper: f64,
}

/// The limits of one column of [`OptimalControlProblem::timeseries_table`].
#[derive(Debug, Clone, PartialEq)]
pub struct ColumnLimits {
    /// The column's label (`<phase>.<variable>` or `<phase>.<variable>[k]`).
    pub column: String,
    /// Its limits (empty when unlimited).
    pub limits: Vec<Limit>,
}

impl ColumnLimits {
    /// The limits as the labelled horizontal lines of a plot (`"lower bound"`, `"upper path
    /// constraint"`, `"bound (equals)"`, ...; infinite sides left out): what `dymos run
    /// --plot` and the Python package's `make_plots` draw.
    pub fn plot_lines(&self) -> Vec<(String, f64)> {
        let mut lines = Vec::new();
        for l in &self.limits {
            let kind = l.kind.as_str();
            if l.lower == l.upper {
                lines.push((format!("{kind} (equals)"), l.lower));
                continue;
            }
            if l.lower.is_finite() {
                lines.push((format!("lower {kind}"), l.lower));
            }
            if l.upper.is_finite() {
                lines.push((format!("upper {kind}"), l.upper));
            }
        }
        lines
    }
}

/// A phase's transcription and grid, for summaries.
#[derive(Debug, Clone, PartialEq)]
pub struct PhaseSummary {
    /// The phase.
    pub phase: String,
    /// The transcription's name ([`Transcription::name`](crate::grid::Transcription::name))
    /// with what sets it apart: `"Radau"`, `"Gauss-Lobatto with solve_segments forward"`,
    /// `"Birkhoff (LGL nodes)"`, `"explicit shooting (RK4, 10 steps per segment)"`,
    /// `"Picard shooting (CGL nodes, forward)"`.
    pub transcription: String,
    /// Number of segments.
    pub segments: usize,
    /// The order of every segment.
    pub orders: Vec<usize>,
    /// Number of nodes of the timeseries.
    pub nodes: usize,
    /// States.
    pub states: Vec<String>,
    /// Controls.
    pub controls: Vec<String>,
    /// Parameters.
    pub parameters: Vec<String>,
}

/// What a phase declares, type-erased for the trajectory.
#[derive(Debug, Clone, PartialEq)]
pub struct PhaseLimits {
    /// Per variable name (`x`, `theta`, an ODE output): its limits.
    pub limits: Vec<(String, Limit)>,
    /// The grid: transcription, segments, orders.
    pub transcription: String,
    /// Number of segments.
    pub segments: usize,
    /// Orders per segment.
    pub orders: Vec<usize>,
}

impl<O: OdeSystem> Phase<O> {
    /// The bounds and path-constraint limits the phase declares, and its grid.
    pub(crate) fn declared_limits(&self) -> PhaseLimits {
        let mut limits = Vec::new();
        let bounded = |lo: f64, hi: f64| lo > f64::NEG_INFINITY || hi < f64::INFINITY;
        for (name, o) in &self.states {
            if bounded(o.lower, o.upper) {
                limits.push((name.clone(), limit(LimitKind::Bound, o.lower, o.upper)));
            }
        }
        for (name, o) in &self.controls {
            if o.opt && bounded(o.lower, o.upper) {
                limits.push((name.clone(), limit(LimitKind::Bound, o.lower, o.upper)));
            }
        }
        for (name, b) in &self.path {
            let l = limit(LimitKind::PathConstraint, b.lower, b.upper);
            match b.indices.as_deref() {
                // Only the constrained entries' columns (`name[k]`) of a shaped variable.
                Some(ix) if self.per_node_size(name) > 1 => {
                    limits.extend(ix.iter().map(|k| (format!("{name}[{k}]"), l)));
                }
                _ => limits.push((name.clone(), l)),
            }
        }
        let n = self.grid.num_segments;
        let orders = match &self.grid.orders {
            SegmentOrders::Uniform(k) => vec![*k; n],
            SegmentOrders::PerSegment(v) => v.clone(),
        };
        PhaseLimits {
            limits,
            transcription: transcription_label(&self.grid),
            segments: n,
            orders,
        }
    }
}

impl<O: OdeSystem> Phase<O> {
    /// Entries per node of a state, control, parameter or ODE output (1 when unknown).
    fn per_node_size(&self, name: &str) -> usize {
        if let Some((_, o)) = self.states.iter().find(|(n, _)| n == name) {
            return o.size;
        }
        if let Some((_, o)) = self.controls.iter().find(|(n, _)| n == name) {
            return o.size;
        }
        if let Some((_, o)) = self.params.iter().find(|(n, _)| n == name) {
            return o.val.len();
        }
        self.ode.ode_signature().output(name).map_or(1, |v| v.size)
    }
}

/// The transcription of `g` as summaries name it: the method and the options that change
/// the NLP (node family, direction, Runge-Kutta method, solved segments).
fn transcription_label(g: &crate::grid::GridSpec) -> String {
    use crate::grid::Transcription as T;
    let t = g.transcription;
    match t {
        T::Birkhoff(n) => format!("{} ({} nodes)", t.name(), n.name().to_uppercase()),
        T::ExplicitShooting(o) => format!(
            "{} ({}, {} steps per segment)",
            t.name(),
            o.method.name(),
            o.steps
        ),
        T::PicardShooting(o) => format!(
            "{} ({} nodes, {})",
            t.name(),
            o.nodes.name().to_uppercase(),
            o.direction.name()
        ),
        T::Radau | T::GaussLobatto if g.solve_segments.is_on() => {
            format!(
                "{} with solve_segments {}",
                t.name(),
                g.solve_segments.key()
            )
        }
        _ => t.name().to_string(),
    }
}

fn limit(kind: LimitKind, lower: f64, upper: f64) -> Limit {
    Limit { kind, lower, upper }
}

impl OptimalControlProblem {
    /// The limits of every column of [`timeseries_table`](Self::timeseries_table), in the
    /// same order: the bounds of states and controls, and the limits of path constraints
    /// (a vector variable's limits apply to each of its columns `name[k]`).
    pub fn timeseries_limits(&self) -> Result<Vec<ColumnLimits>, crate::DymosError> {
        let declared: Vec<(String, PhaseLimits)> = self
            .phases
            .iter()
            .map(|p| (p.phase_name().to_string(), p.limits()))
            .collect();
        let mut out = Vec::new();
        for (label, _) in self.timeseries_table()? {
            let (phase, rest) = label.split_once('.').unwrap_or(("", label.as_str()));
            let name = rest.split('[').next().unwrap_or(rest);
            let limits = declared
                .iter()
                .find(|(p, _)| p == phase)
                .map(|(_, d)| {
                    d.limits
                        .iter()
                        .filter(|(n, _)| n == name || n == rest)
                        .map(|(_, l)| *l)
                        .collect()
                })
                .unwrap_or_default();
            out.push(ColumnLimits {
                column: label.clone(),
                limits,
            });
        }
        Ok(out)
    }

    /// Every phase's transcription, grid and variables.
    pub fn phase_summaries(&self) -> Vec<PhaseSummary> {
        self.phases
            .iter()
            .zip(&self.layouts)
            .map(|(p, l)| {
                let d = p.limits();
                PhaseSummary {
                    phase: l.name.clone(),
                    transcription: d.transcription,
                    segments: d.segments,
                    orders: d.orders,
                    nodes: l.ptau.len(),
                    states: l.states.iter().map(|s| s.0.clone()).collect(),
                    controls: l.controls.iter().map(|s| s.0.clone()).collect(),
                    parameters: l.params.iter().map(|s| s.0.clone()).collect(),
                }
            })
            .collect()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn plot_lines_label_each_finite_side_and_equalities() {
        let c = ColumnLimits {
            column: "phase0.h".into(),
            limits: vec![
                Limit {
                    kind: LimitKind::Bound,
                    lower: 0.0,
                    upper: f64::INFINITY,
                },
                Limit {
                    kind: LimitKind::PathConstraint,
                    lower: 100.0,
                    upper: 20_000.0,
                },
                Limit {
                    kind: LimitKind::PathConstraint,
                    lower: 5.0,
                    upper: 5.0,
                },
            ],
        };
        let want: Vec<(String, f64)> = vec![
            ("lower bound".into(), 0.0),
            ("lower path constraint".into(), 100.0),
            ("upper path constraint".into(), 20_000.0),
            ("path constraint (equals)".into(), 5.0),
        ];
        assert_eq!(c.plot_lines(), want);
    }
}
