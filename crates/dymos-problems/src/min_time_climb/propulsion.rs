//! Propulsion: the maximum thrust of the two J79 engines from Dymos' thrust table (Bryson's
//! polynomial fit on a 10 x 10 Mach-altitude grid, `data/min_time_climb/`), interpolated by
//! a natural cubic spline (tensor product) with extrapolation, as Dymos'
//! `MetaModelStructuredComp(method='cubic', extrapolate=True)` does (OpenMDAO's `cubic` is a
//! natural spline), and the fuel flow from the specific impulse.

use dymos_components::interp::{GridInterp, Method};
use dymos_model::{AdFunction, AdSetup, AdVals, AdValsMut, Scalar};
use std::sync::{Arc, OnceLock};

const THRUST_TABLE: &str = include_str!("../../data/min_time_climb/max_thrust_dymos_table.csv");

/// Specific impulse, s.
pub const ISP: f64 = 1600.0;
/// Standard gravity, m/s^2.
pub const G0: f64 = 9.80665;
const LBF: f64 = 4.4482216152605;
const FT: f64 = 0.3048;

/// The maximum-thrust table over (Mach, altitude in ft), values in lbf.
pub fn thrust_table() -> Arc<GridInterp> {
    static T: OnceLock<Arc<GridInterp>> = OnceLock::new();
    T.get_or_init(|| {
        let mut lines = THRUST_TABLE.lines().filter(|l| !l.trim().is_empty());
        let header = lines.next().expect("embedded table has a header");
        let mach: Vec<f64> = header
            .split(',')
            .skip(1)
            .map(|c| c.trim_start_matches("M=").parse().expect("numeric Mach"))
            .collect();
        let rows: Vec<Vec<f64>> = lines
            .map(|l| l.split(',').map(|v| v.parse().expect("numeric")).collect())
            .collect();
        let h: Vec<f64> = rows.iter().map(|r| r[0]).collect();
        // row-major over (mach, h): the file is (h, mach)
        let vals: Vec<f64> = (0..mach.len())
            .flat_map(|j| rows.iter().map(move |r| r[j + 1]))
            .collect();
        Arc::new(GridInterp::new(vec![mach, h], &vals, Method::NaturalCubic).expect("valid table"))
    })
    .clone()
}

/// Maximum thrust (N) at `mach` and altitude `h` (m), from `table` ([`thrust_table`]).
pub fn max_thrust<D: Scalar>(table: &GridInterp, mach: D, h: D) -> D {
    table.eval(&[mach, h / FT]).unwrap_or(D::from(f64::NAN)) * LBF
}

/// Fuel flow (kg/s, negative: the mass rate) of thrust `t` (N).
pub fn mass_rate<D: Scalar>(t: D) -> D {
    -t / (G0 * ISP)
}

/// The propulsion discipline as a component over `n` nodes: inputs `mach`, `h` (m),
/// `throttle`; outputs `thrust` (N) and `m_dot` (kg/s).
#[derive(Clone)]
pub struct PropulsionComp {
    /// Number of nodes.
    pub n: usize,
    table: Arc<GridInterp>,
}

impl PropulsionComp {
    /// The component at `n` nodes.
    pub fn new(n: usize) -> Self {
        PropulsionComp {
            n,
            table: thrust_table(),
        }
    }
}

impl AdFunction for PropulsionComp {
    fn setup(&mut self, s: &mut AdSetup) {
        s.nodes(self.n);
        s.add_input("mach", 1);
        s.add_input("h", 1).units("m");
        s.add_input("throttle", 1).val(&[1.0]);
        s.add_output("thrust", 1).units("N");
        s.add_output("m_dot", 1).units("kg/s");
    }
    fn compute<D: Scalar>(&self, i: &AdVals<D>, o: &mut AdValsMut<D>) {
        let t = max_thrust(&self.table, i.scalar("mach"), i.scalar("h")) * i.scalar("throttle");
        o.set("thrust", t);
        o.set("m_dot", mass_rate(t));
    }
}
