//! The 1976 US Standard Atmosphere: temperature, pressure, density, speed of sound and
//! dynamic viscosity versus geometric altitude, in SI units, smooth for gradient-based
//! optimization (Akima interpolation of the 1,000 ft table that Dymos' `USatm1976Comp` uses,
//! -15,000 to 250,000 ft; `data/us1976_atmosphere_dymos.csv`, from NASA-TM-X-74335).
//!
//! As in Dymos, the speed of sound is `sqrt(gamma R T)` from the interpolated temperature
//! (gamma = 1.4, R = 1716.49 ft lbf/(slug degR)), not an interpolation of the table's
//! rounded speed-of-sound column.

use crate::interp::{Interp1d, Method};
use dymos_model::units::conversion;
use dymos_model::{AdFunction, AdSetup, AdVals, AdValsMut, Scalar};
use std::sync::{Arc, OnceLock};

const TABLE: &str = include_str!("../data/us1976_atmosphere_dymos.csv");

/// The atmosphere's properties at one altitude (SI).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct AtmosphereState<D> {
    /// Temperature, K.
    pub temp: D,
    /// Pressure, Pa.
    pub pres: D,
    /// Density, kg/m^3.
    pub rho: D,
    /// Speed of sound, m/s.
    pub sos: D,
    /// Dynamic viscosity, Pa s.
    pub viscosity: D,
}

/// The 1976 US Standard Atmosphere table, interpolated (Akima by default) in altitude.
///
/// ```
/// use dymos_components::atmosphere::UsAtmosphere1976;
/// let a = UsAtmosphere1976::standard().eval(0.0_f64);
/// assert!((a.temp - 288.15).abs() < 0.01 && (a.pres - 101325.0).abs() < 5.0);
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct UsAtmosphere1976 {
    temp: Interp1d,
    pres: Interp1d,
    rho: Interp1d,
    visc: Interp1d,
    /// SI factors of the table's units (degR, psi, slug/ft^3, ft/s, lbf s/ft^2).
    factors: [f64; 5],
}

impl UsAtmosphere1976 {
    /// The table interpolated by `method` (Dymos uses Akima).
    pub fn with_method(method: Method) -> Self {
        let rows: Vec<Vec<f64>> = TABLE
            .lines()
            .skip(1)
            .filter(|l| !l.trim().is_empty())
            .map(|l| {
                l.split(',')
                    .map(|v| v.trim().parse().expect("embedded table is numeric"))
                    .collect()
            })
            .collect();
        let col = |k: usize| rows.iter().map(|r| r[k]).collect::<Vec<f64>>();
        let h = col(0);
        let mk = |k: usize| Interp1d::new(&h, &col(k), method).expect("embedded table is valid");
        let f = |u: &str, si: &str| conversion(Some(u), Some(si)).expect("known units").0;
        UsAtmosphere1976 {
            temp: mk(1),
            pres: mk(2),
            rho: mk(3),
            visc: mk(5),
            factors: [
                f("degR", "K"),
                f("psi", "Pa"),
                f("slug/ft**3", "kg/m**3"),
                f("ft/s", "m/s"),
                f("lbf*s/ft**2", "Pa*s"),
            ],
        }
    }
    /// The shared Akima-interpolated table (built once).
    pub fn standard() -> &'static UsAtmosphere1976 {
        static ATM: OnceLock<UsAtmosphere1976> = OnceLock::new();
        ATM.get_or_init(|| UsAtmosphere1976::with_method(Method::Akima))
    }
    /// The table's altitudes, ft.
    pub fn altitudes_ft(&self) -> &[f64] {
        self.temp.x()
    }
    /// The properties at geometric altitude `h` (m); extrapolated polynomially outside
    /// -4,572 m to 76,200 m.
    pub fn eval<D: Scalar>(&self, h: D) -> AtmosphereState<D> {
        let h_ft = h / 0.3048;
        let f = &self.factors;
        let temp_r = self.temp.eval(h_ft);
        AtmosphereState {
            temp: temp_r * f[0],
            pres: self.pres.eval(h_ft) * f[1],
            rho: self.rho.eval(h_ft) * f[2],
            sos: (temp_r * (1.4 * 1716.49)).sqrt() * f[3],
            viscosity: self.visc.eval(h_ft) * f[4],
        }
    }
}

/// The atmosphere as a component over `n` nodes: input `h` (m); outputs `temp` (K),
/// `pres` (Pa), `rho` (kg/m**3), `sos` (m/s), `viscosity` (Pa*s).
#[derive(Debug, Clone)]
pub struct AtmosphereComp {
    atm: Arc<UsAtmosphere1976>,
    n: usize,
}

impl AtmosphereComp {
    /// The Akima-interpolated standard atmosphere at `n` nodes.
    pub fn new(n: usize) -> Self {
        AtmosphereComp {
            atm: Arc::new(UsAtmosphere1976::standard().clone()),
            n,
        }
    }
}

impl AdFunction for AtmosphereComp {
    fn setup(&mut self, s: &mut AdSetup) {
        s.nodes(self.n);
        s.add_input("h", 1).units("m");
        s.add_output("temp", 1).units("K");
        s.add_output("pres", 1).units("Pa");
        s.add_output("rho", 1).units("kg/m**3");
        s.add_output("sos", 1).units("m/s");
        s.add_output("viscosity", 1).units("Pa*s");
    }
    fn compute<D: Scalar>(&self, i: &AdVals<D>, o: &mut AdValsMut<D>) {
        let a = self.atm.eval(i.scalar("h"));
        o.set("temp", a.temp);
        o.set("pres", a.pres);
        o.set("rho", a.rho);
        o.set("sos", a.sos);
        o.set("viscosity", a.viscosity);
    }
}
