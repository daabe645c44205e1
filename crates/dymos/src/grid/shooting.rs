//! Explicit shooting's grid options: the fixed-step Runge-Kutta method ([`RungeKutta`],
//! its Butcher tableau), the steps per segment ([`ShootingOptions`]) and the labelled
//! constructor [`GridSpec::explicit_shooting`].
//!
//! A shooting grid has `num_segments` segments; in each, the controls are given at the
//! `order` Legendre-Gauss-Lobatto nodes (as Dymos' `ExplicitShooting` lays its control
//! inputs on a Gauss-Lobatto grid), and the states are integrated from the segment's
//! initial value by `steps` equal Runge-Kutta steps. The grid's nodes (where timeseries,
//! path constraints and boundary values live) are the `steps + 1` step points of every
//! segment.

use super::method_grid::MethodGrid;
use super::spec::{GridSpec, Transcription};

/// A fixed-step explicit Runge-Kutta method, given by its Butcher tableau.
///
/// The step of size `h` from `x_n` is `k_i = f(t_n + c_i h, x_n + h sum_j a_ij k_j)`,
/// `x_{n+1} = x_n + h sum_i b_i k_i`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
pub enum RungeKutta {
    /// Explicit (forward) Euler: one stage, first order.
    Euler,
    /// The explicit midpoint rule: two stages, second order.
    Midpoint,
    /// Ralston's second-order method (`c_2 = 2/3`, the smallest error bound of the
    /// two-stage second-order family).
    Ralston,
    /// Kutta's third-order method: three stages.
    Rk3,
    /// The classical fourth-order Runge-Kutta method: four stages (the default).
    #[default]
    Rk4,
}

/// A Butcher tableau: `a` (strictly lower triangular, row `i` has `i` entries), `b`, `c`.
#[derive(Debug, Clone, PartialEq)]
pub struct Tableau {
    /// The stage coefficients: `a[i][j]` for `j < i`.
    pub a: Vec<Vec<f64>>,
    /// The weights of the stage rates in the step.
    pub b: Vec<f64>,
    /// The stage times as fractions of the step.
    pub c: Vec<f64>,
}

impl Tableau {
    /// The number of stages.
    pub fn stages(&self) -> usize {
        self.b.len()
    }
}

impl RungeKutta {
    /// The method's Butcher tableau.
    pub fn tableau(self) -> Tableau {
        let (a, b, c): (Vec<Vec<f64>>, Vec<f64>, Vec<f64>) = match self {
            Self::Euler => (vec![vec![]], vec![1.0], vec![0.0]),
            Self::Midpoint => (vec![vec![], vec![0.5]], vec![0.0, 1.0], vec![0.0, 0.5]),
            Self::Ralston => (
                vec![vec![], vec![2.0 / 3.0]],
                vec![0.25, 0.75],
                vec![0.0, 2.0 / 3.0],
            ),
            Self::Rk3 => (
                vec![vec![], vec![0.5], vec![-1.0, 2.0]],
                vec![1.0 / 6.0, 2.0 / 3.0, 1.0 / 6.0],
                vec![0.0, 0.5, 1.0],
            ),
            Self::Rk4 => (
                vec![vec![], vec![0.5], vec![0.0, 0.5], vec![0.0, 0.0, 1.0]],
                vec![1.0 / 6.0, 1.0 / 3.0, 1.0 / 3.0, 1.0 / 6.0],
                vec![0.0, 0.5, 0.5, 1.0],
            ),
        };
        Tableau { a, b, c }
    }

    /// The order of accuracy: the global error falls like `h^order`.
    pub fn order(self) -> usize {
        match self {
            Self::Euler => 1,
            Self::Midpoint | Self::Ralston => 2,
            Self::Rk3 => 3,
            Self::Rk4 => 4,
        }
    }

    /// The method of a short name, as the CLI and problem files spell it: `euler`,
    /// `midpoint`, `ralston`, `rk3`, `rk4` (`None` for another name).
    pub fn from_key(key: &str) -> Option<Self> {
        Some(match key {
            "euler" => Self::Euler,
            "midpoint" => Self::Midpoint,
            "ralston" => Self::Ralston,
            "rk3" => Self::Rk3,
            "rk4" => Self::Rk4,
            _ => return None,
        })
    }

    /// The human-readable name used in messages.
    pub fn name(self) -> &'static str {
        match self {
            Self::Euler => "explicit Euler",
            Self::Midpoint => "explicit midpoint",
            Self::Ralston => "Ralston",
            Self::Rk3 => "RK3",
            Self::Rk4 => "RK4",
        }
    }
}

/// How explicit shooting integrates each segment: `steps` equal steps of `method`.
///
/// The default is Dymos' former fixed-step default: 10 steps of RK4 per segment.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub struct ShootingOptions {
    /// Runge-Kutta steps per segment, at least 1.
    pub steps: usize,
    /// The Runge-Kutta method.
    pub method: RungeKutta,
}

impl Default for ShootingOptions {
    fn default() -> Self {
        ShootingOptions {
            steps: 10,
            method: RungeKutta::Rk4,
        }
    }
}

impl ShootingOptions {
    /// 10 steps of RK4 per segment.
    pub fn new() -> Self {
        Self::default()
    }
    /// Sets the steps per segment.
    pub fn steps(mut self, steps: usize) -> Self {
        self.steps = steps;
        self
    }
    /// Sets the Runge-Kutta method.
    pub fn method(mut self, method: RungeKutta) -> Self {
        self.method = method;
        self
    }
}

/// An explicit-shooting grid being specified (see [`MethodGrid`]): the shooting-only
/// settings (steps, method) cannot be given to a collocation grid.
pub type ShootingGrid = MethodGrid<ShootingOptions>;

impl ShootingGrid {
    /// Sets the Runge-Kutta steps per segment (at least 1; default 10).
    pub fn with_steps(mut self, steps: usize) -> Self {
        self.opts.steps = steps;
        self
    }
    /// Sets the Runge-Kutta method (default [`RungeKutta::Rk4`]).
    pub fn with_method(mut self, method: RungeKutta) -> Self {
        self.opts.method = method;
        self
    }
}

impl From<ShootingOptions> for Transcription {
    fn from(o: ShootingOptions) -> Self {
        Transcription::ExplicitShooting(o)
    }
}

impl GridSpec {
    /// Multiple explicit shooting over `segments` segments with the controls given at
    /// `order` LGL nodes in each (at least 2; Dymos' `ExplicitShooting(num_segments,
    /// order)`), integrated by 10 RK4 steps per segment unless
    /// [`with_steps`](ShootingGrid::with_steps) / [`with_method`](ShootingGrid::with_method)
    /// say otherwise.
    ///
    /// ```
    /// use dymos::grid::{GridSpec, RungeKutta};
    /// let g: GridSpec = GridSpec::explicit_shooting(10, 3).with_steps(20).into();
    /// let data = g.build().unwrap();
    /// assert_eq!(data.num_nodes(), 10 * 21); // the step points of every segment
    /// assert_eq!(data.num_state_inputs(), 10); // one initial value per segment
    /// let euler: GridSpec = GridSpec::explicit_shooting(4, 2)
    ///     .with_method(RungeKutta::Euler)
    ///     .into();
    /// assert!(euler.build().is_ok());
    /// ```
    pub fn explicit_shooting(segments: usize, order: usize) -> ShootingGrid {
        MethodGrid::new(segments, order, ShootingOptions::default())
    }
}
