//! Initial guesses: set on a phase before the problem is built (applied when
//! [`OptimalControlProblem::new`] or [`ProblemBuilder::build`](crate::ProblemBuilder::build)
//! sets the problem up), or on the problem afterwards; in the variable's own units, as two
//! end values (a straight line in time) or as `(time, value)` samples interpolated linearly
//! or by a cubic spline (what Dymos' `phase.interp(kind='linear' | 'cubic')` gives).
//!
//! A state, control or polynomial control that gets no guess starts at 0, or at the bound
//! nearest to 0 when 0 is outside its bounds. Dymos starts such a variable at its `val`
//! option (default 0) and leaves it to the optimizer to push it inside its bounds; starting
//! at the nearest bound is the same point after IPOPT's bound push, without depending on it.
//! Time starts at the time options' `initial` and `duration`.

use crate::error::DymosError;
use crate::ode_system::OdeSystem;
use crate::phase::Phase;
use crate::problem::OptimalControlProblem;

/// How `(time, value)` samples of a guess are interpolated onto the nodes.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Interp {
    /// Straight lines between the samples, extended beyond the first and last sample.
    #[default]
    Linear,
    /// The not-a-knot cubic spline through the samples (scipy's `interp1d(kind='cubic')`,
    /// which Dymos' `phase.interp(kind='cubic')` calls), extended beyond the ends by its end
    /// cubics; it needs at least 4 samples, and reproduces a cubic polynomial exactly.
    Cubic,
}

/// A guess of one variable, as set on a phase.
#[derive(Debug, Clone, PartialEq)]
pub(crate) enum Guess {
    /// A straight line from the first value (phase start) to the second (phase end).
    Ends(Vec<f64>, Vec<f64>),
    /// Samples at absolute times, point-major values.
    Samples {
        times: Vec<f64>,
        values: Vec<f64>,
        kind: Interp,
    },
}

/// Why samples cannot be interpolated, or `Ok`.
pub(crate) fn check_samples(
    times: &[f64],
    values: &[f64],
    size: usize,
    kind: Interp,
) -> Result<(), String> {
    if times.is_empty() || values.len() != times.len() * size {
        return Err(format!(
            "the guess needs {size} value(s) per time point: {} times but {} values",
            times.len(),
            values.len()
        ));
    }
    if let Some(k) = times.iter().position(|t| !t.is_finite()) {
        return Err(format!(
            "guess time {k} is {}; give finite, strictly increasing times",
            times[k]
        ));
    }
    if times.windows(2).any(|w| w[1] <= w[0]) {
        return Err(
            "guess times must be finite and strictly increasing; sort them and drop repeats".into(),
        );
    }
    check_finite(values)?;
    if kind == Interp::Cubic && times.len() < 4 {
        return Err(format!(
            "a cubic guess needs at least 4 (time, value) points, got {}; give more points or use Interp::Linear",
            times.len()
        ));
    }
    Ok(())
}

/// Why guess values are not all finite, or `Ok`.
pub(crate) fn check_finite(values: &[f64]) -> Result<(), String> {
    match values.iter().position(|v| !v.is_finite()) {
        Some(k) => Err(format!(
            "guess value {k} is {}; give finite values",
            values[k]
        )),
        None => Ok(()),
    }
}

/// The samples (checked with [`check_samples`]) interpolated at the times `at`:
/// node-major, `size` entries per time.
pub(crate) fn interpolate(
    times: &[f64],
    values: &[f64],
    size: usize,
    kind: Interp,
    at: &[f64],
) -> Vec<f64> {
    let mut out = vec![0.0; at.len() * size];
    for e in 0..size {
        let y: Vec<f64> = (0..times.len()).map(|k| values[k * size + e]).collect();
        let m = match kind {
            Interp::Linear => None,
            Interp::Cubic => Some(not_a_knot_curvatures(times, &y)),
        };
        for (j, &t) in at.iter().enumerate() {
            out[j * size + e] = match &m {
                None => linear(times, &y, t),
                Some(m) => cubic(times, &y, m, t),
            };
        }
    }
    out
}

/// The interval `[x[k-1], x[k]]` that `t` falls in (the end ones beyond the samples).
fn interval(x: &[f64], t: f64) -> usize {
    x.partition_point(|&v| v <= t).clamp(1, x.len() - 1)
}

fn linear(x: &[f64], y: &[f64], t: f64) -> f64 {
    if x.len() == 1 {
        return y[0];
    }
    let k = interval(x, t);
    y[k - 1] + (y[k] - y[k - 1]) * (t - x[k - 1]) / (x[k] - x[k - 1])
}

/// The spline through `(x, y)` at `t`, from its second derivatives `m` at the samples.
fn cubic(x: &[f64], y: &[f64], m: &[f64], t: f64) -> f64 {
    let k = interval(x, t);
    let (a, b) = (x[k - 1], x[k]);
    let h = b - a;
    let (p, q) = (b - t, t - a);
    m[k - 1] * p.powi(3) / (6.0 * h)
        + m[k] * q.powi(3) / (6.0 * h)
        + (y[k - 1] / h - m[k - 1] * h / 6.0) * p
        + (y[k] / h - m[k] * h / 6.0) * q
}

/// Second derivatives at the samples of the not-a-knot cubic spline (`x.len() >= 4`): the
/// usual continuity of the first derivative at the interior samples, and a continuous
/// third derivative at the second and the second-to-last samples.
fn not_a_knot_curvatures(x: &[f64], y: &[f64]) -> Vec<f64> {
    let n = x.len();
    let h: Vec<f64> = (0..n - 1).map(|i| x[i + 1] - x[i]).collect();
    // Dense n x n system with right-hand side in the last column.
    let mut a = vec![vec![0.0; n + 1]; n];
    a[0][0] = -1.0 / h[0];
    a[0][1] = 1.0 / h[0] + 1.0 / h[1];
    a[0][2] = -1.0 / h[1];
    for i in 1..n - 1 {
        a[i][i - 1] = h[i - 1];
        a[i][i] = 2.0 * (h[i - 1] + h[i]);
        a[i][i + 1] = h[i];
        a[i][n] = 6.0 * ((y[i + 1] - y[i]) / h[i] - (y[i] - y[i - 1]) / h[i - 1]);
    }
    let (p, q) = (h[n - 3], h[n - 2]);
    a[n - 1][n - 3] = -1.0 / p;
    a[n - 1][n - 2] = 1.0 / p + 1.0 / q;
    a[n - 1][n - 1] = -1.0 / q;
    // Gaussian elimination with partial pivoting (the system is small: one row a sample).
    for c in 0..n {
        let piv = (c..n)
            .max_by(|&i, &j| a[i][c].abs().total_cmp(&a[j][c].abs()))
            .unwrap_or(c);
        a.swap(c, piv);
        let (top, rest) = a.split_at_mut(c + 1);
        let pivot = &top[c];
        for row in rest.iter_mut() {
            let f = row[c] / pivot[c];
            for (x, p) in row.iter_mut().zip(pivot).skip(c) {
                *x -= f * p;
            }
        }
    }
    let mut m = vec![0.0; n];
    for r in (0..n).rev() {
        let s: f64 = (r + 1..n).map(|k| a[r][k] * m[k]).sum();
        m[r] = (a[r][n] - s) / a[r][r];
    }
    m
}

impl<O: OdeSystem> Phase<O> {
    /// Guess the initial time and the duration (in the time units), applied when the
    /// problem is set up. Without it, time starts at the time options' `initial` and
    /// `duration`. Sampled guesses ([`set_guess`](Self::set_guess)) are placed on the time
    /// this gives.
    pub fn set_time_guess(&mut self, t_initial: f64, duration: f64) -> &mut Self {
        self.time_guess = Some((t_initial, duration));
        self
    }

    /// Guess a state, control or polynomial control as a straight line from `start` (at
    /// the phase's start) to `end` (at its end), each the variable's per-node size, in its
    /// own units; applied when the problem is set up (a later guess of the same variable
    /// replaces it). A variable with no guess starts at 0 or the bound nearest to 0.
    pub fn set_linear_guess(&mut self, name: &str, start: &[f64], end: &[f64]) -> &mut Self {
        self.guesses.retain(|g| g.0 != name);
        self.guesses
            .push((name.into(), Guess::Ends(start.to_vec(), end.to_vec())));
        self
    }

    /// Guess a state, control or polynomial control from `(time, value)` samples:
    /// absolute, strictly increasing `times` (on the guessed time, see
    /// [`set_time_guess`](Self::set_time_guess)) and the variable's per-node size of values
    /// per time, point-major, in its own units, interpolated by `kind` onto every node;
    /// applied when the problem is set up (a later guess of the same variable replaces it).
    pub fn set_guess(
        &mut self,
        name: &str,
        times: &[f64],
        values: &[f64],
        kind: Interp,
    ) -> &mut Self {
        self.guesses.retain(|g| g.0 != name);
        self.guesses.push((
            name.into(),
            Guess::Samples {
                times: times.to_vec(),
                values: values.to_vec(),
                kind,
            },
        ));
        self
    }

    /// Check the guesses set on the phase: known variables, sizes, finite values.
    pub(crate) fn check_guesses(&self) -> Result<(), DymosError> {
        let err = |variable: &str, reason: String| DymosError::Phase {
            phase: self.name.clone(),
            variable: variable.to_string(),
            reason,
        };
        if let Some((t0, dt)) = self.time_guess {
            if !t0.is_finite() || !dt.is_finite() {
                return Err(err(
                    "time",
                    format!(
                        "time guess (initial {t0}, duration {dt}) is not finite; give finite values to set_time_guess"
                    ),
                ));
            }
            if dt == 0.0 {
                return Err(err(
                    "time",
                    "time guess has duration 0, where the rates are infinite; guess a nonzero duration".into(),
                ));
            }
        }
        let vars: Vec<(&str, usize)> = self
            .states
            .iter()
            .map(|(n, o)| (n.as_str(), o.size))
            .chain(self.controls.iter().map(|(n, o)| (n.as_str(), o.size)))
            .chain(
                self.polynomial_controls
                    .iter()
                    .map(|(n, o)| (n.as_str(), o.size)),
            )
            .collect();
        for (name, g) in &self.guesses {
            let Some(&(_, size)) = vars.iter().find(|v| v.0 == name) else {
                let names: Vec<&str> = vars.iter().map(|v| v.0).collect();
                return Err(err(
                    name,
                    format!(
                        "has a guess but is not a state or control (nor a polynomial control) of this phase; guess one of: {} (time with set_time_guess)",
                        names.join(", ")
                    ),
                ));
            };
            match g {
                Guess::Ends(a, b) => {
                    if a.len() != size || b.len() != size {
                        return Err(err(
                            name,
                            format!(
                                "linear guess has {} and {} end values; it needs {size} at each end",
                                a.len(),
                                b.len()
                            ),
                        ));
                    }
                    check_finite(a)
                        .and_then(|_| check_finite(b))
                        .map_err(|r| err(name, format!("linear guess: {r}")))?;
                }
                Guess::Samples {
                    times,
                    values,
                    kind,
                } => check_samples(times, values, size, *kind).map_err(|r| err(name, r))?,
            }
        }
        Ok(())
    }
}

impl OptimalControlProblem {
    /// Apply the guesses set on the phases (time first, then each variable's).
    pub(crate) fn apply_phase_guesses(&mut self) -> Result<(), DymosError> {
        let layouts = self.layouts.clone();
        for l in &layouts {
            if let Some((t0, dt)) = l.time_guess {
                self.set_time(&l.name, t0, dt)?;
            }
            for (name, g) in &l.guesses {
                match g {
                    Guess::Ends(a, b) => self.set_linear_guess(&l.name, name, a, b)?,
                    Guess::Samples {
                        times,
                        values,
                        kind,
                    } => self.set_guess_with(&l.name, name, times, values, *kind)?,
                }
            }
        }
        Ok(())
    }
}
