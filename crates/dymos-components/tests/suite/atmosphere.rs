//! The atmosphere against the 1976 US Standard Atmosphere's own layer formulas (an
//! independent calculation: the table is not used for the expected values).
//!
//! The table's altitude column (Dymos' `USatm1976Comp` data) agrees with the standard's
//! *geopotential* altitude: at 5,000 m it gives p = 54,020 Pa, the standard's value at
//! H = 5,000 m (at geometric z = 5,000 m the standard gives 54,048 Pa). Dymos feeds the
//! altitude straight into the table, and so do we, so the formulas below take the altitude
//! as geopotential.

use dymos_components::atmosphere::UsAtmosphere1976;
use num_dual::second_derivative;

const G0: f64 = 9.80665;
const R: f64 = 287.052_87; // J/(kg K), R* / M0 of the 1976 standard

/// The standard's temperature, pressure, density and speed of sound at geopotential
/// altitude `h` (m), for the first two layers (0 to 20 km).
fn standard(h: f64) -> (f64, f64, f64, f64) {
    let (t, p) = if h <= 11_000.0 {
        let t = 288.15 - 0.0065 * h;
        (t, 101_325.0 * (t / 288.15).powf(G0 / (R * 0.0065)))
    } else {
        let t = 216.65;
        (t, 22_632.06 * (-G0 * (h - 11_000.0) / (R * t)).exp())
    };
    (t, p, p / (R * t), (1.4 * R * t).sqrt())
}

#[test]
fn atmosphere_matches_the_standard_formulas() {
    let atm = UsAtmosphere1976::standard();
    for z in [
        0.0, 1_000.0, 5_000.0, 9_144.0, 10_500.0, 12_000.0, 15_000.0, 20_000.0,
    ] {
        let a = atm.eval(z);
        let (t, p, rho, sos) = standard(z);
        // the table has about 6 significant digits and is sampled every 1,000 ft
        let close = |x: f64, y: f64, tol: f64| (x - y).abs() <= tol * y.abs();
        assert!(close(a.temp, t, 2e-4), "T({z}) = {} vs {t}", a.temp);
        assert!(close(a.pres, p, 5e-4), "p({z}) = {} vs {p}", a.pres);
        assert!(close(a.rho, rho, 5e-4), "rho({z}) = {} vs {rho}", a.rho);
        assert!(close(a.sos, sos, 2e-4), "a({z}) = {} vs {sos}", a.sos);
    }
}

#[test]
fn atmosphere_density_gradient_matches_hydrostatics() {
    // hydrostatics: d(ln p)/dh = -g / (R T); the Akima fit of the table must give it to
    // about 0.5% (derivatives good enough for an optimizer)
    let atm = UsAtmosphere1976::standard();
    for z in [2_000.0_f64, 8_000.0, 12_500.0, 16_000.0, 19_000.0] {
        let (p, dp, _) = second_derivative(|h| atm.eval(h).pres, z);
        let t = standard(z).0;
        let expect = -G0 / (R * t);
        assert!(
            ((dp / p) - expect).abs() < 5e-3 * expect.abs(),
            "{z}: {} vs {expect}",
            dp / p
        );
    }
}
