//! The minimum-time climb's ODE as expressions: the atmosphere, aerodynamics, propulsion and
//! flight-path equations of [`super::MinTimeClimbOde`] written in the language of
//! `dymos-expr`, with the atmosphere and thrust read from the repository's CSV files as
//! tables (Akima and natural cubic, as the Rust ODE interpolates them). The benchmark
//! `expr_ode` solves both on the same grid.

use super::aero::S_REF;
use super::propulsion::{G0, ISP};
use dymos::expr::{ExprError, Method, Table};
use dymos::{DymosError, ExprOde};

/// The data folder of the thrust table.
const CLIMB_DATA: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/data/min_time_climb");
/// The data folder of the atmosphere table.
const ATM_DATA: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/../dymos-components/data");

/// The tables: atmosphere temperature (degR) and density (slug/ft^3) of the altitude (ft),
/// and the maximum thrust (lbf) of altitude (ft) and Mach.
pub fn tables() -> Result<[Table; 3], ExprError> {
    let atm = format!("{ATM_DATA}/us1976_atmosphere_dymos.csv");
    Ok([
        Table::from_csv(&atm, &["alt_ft"], "temp_degR", Method::Akima)?,
        Table::from_csv(&atm, &["alt_ft"], "rho_slug_per_ft3", Method::Akima)?,
        Table::from_csv_wide(
            format!("{CLIMB_DATA}/max_thrust_dymos_table.csv"),
            Method::NaturalCubic,
        )?,
    ])
}

/// The ODE: inputs `h` (m), `v` (m/s), `gam` (rad), `m` (kg), `alpha` (rad); outputs the
/// rates `r_dot`, `h_dot`, `v_dot`, `gam_dot`, `m_dot` and `mach`, `thrust`, `f_drag`,
/// `f_lift`, as [`super::MinTimeClimbOde`] declares them.
pub fn expr_ode() -> Result<ExprOde, DymosError> {
    let table_err = |error| DymosError::Expr {
        context: "min-time-climb tables".into(),
        error: Box::new(error),
    };
    let [temp, rho, thrust] = tables().map_err(table_err)?;
    let slug_ft3 = dymos_model::units::conversion(Some("slug/ft**3"), Some("kg/m**3"))
        .expect("known units")
        .0;
    ExprOde::new()
        .input("h", Some("m"))
        .input("v", Some("m/s"))
        .input("gam", Some("rad"))
        .input("m", Some("kg"))
        .input("alpha", Some("rad"))
        .table("atm_temp", temp)
        .table("atm_rho", rho)
        .table("max_thrust", thrust)
        .constant("ft", 0.3048)
        .constant("lbf", 4.4482216152605)
        .constant("slug_ft3", slug_ft3)
        .constant("s_ref", S_REF)
        .constant("g0", G0)
        .constant("isp", ISP)
        .local("h_ft", "h / ft")
        .local("rho", "atm_rho(h_ft) * slug_ft3")
        .local("sos", "sqrt(atm_temp(h_ft) * (1.4 * 1716.49)) * ft")
        .output("mach", "v / sos", None)
        // Dymos' tanh fits of Bryson's aero tables, linear above Mach 1.15.
        .local(
            "cla",
            "where(mach < 1.15, 1 - tanh((mach - 1) / 0.06)^2 + 3.44,
                   -(mach - 1.15) * (0.96 / 0.63) + 3.44 + 1 - tanh(0.15 / 0.06)^2)",
        )
        .local(
            "cd0",
            "where(mach < 1.15, (tanh((mach - 0.98) / 0.06) + 1) * 0.0144 + 0.013,
                   -(mach - 1.15) * 0.011 + 0.013 + 0.0144 * (1 + tanh(0.17 / 0.06)))",
        )
        .local(
            "kappa",
            "where(mach < 1.15, (tanh((mach - 0.9) / 0.06) + 1) * 0.15 + 0.54,
                   (mach - 1.15) * 0.14 + 0.54 + 0.15 * (1 + tanh(0.25 / 0.06)))",
        )
        .local("qs", "rho * v * v * (0.5 * s_ref)")
        .output("f_lift", "qs * cla * alpha", Some("N"))
        .output(
            "f_drag",
            "qs * (cd0 + kappa * cla * alpha * alpha)",
            Some("N"),
        )
        .output("thrust", "max_thrust(h_ft, mach) * lbf", Some("N"))
        .output("m_dot", "-thrust / (g0 * isp)", Some("kg/s"))
        .output("r_dot", "v * cos(gam)", Some("m/s"))
        .output("h_dot", "v * sin(gam)", Some("m/s"))
        .output(
            "v_dot",
            "(thrust * cos(alpha) - f_drag) / m - sin(gam) * g0",
            Some("m/s**2"),
        )
        .output(
            "gam_dot",
            "(thrust * sin(alpha) + f_lift) / (m * v) - cos(gam) * g0 / v",
            Some("rad/s"),
        )
        .build()
}
