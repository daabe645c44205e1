//! Problem files written from the format documentation alone, for problems that are not
//! among the built-ins (issue 15's last acceptance item): `examples/problems/field/`. Each
//! is solved with the file's own settings and checked against the answer of the
//! literature, a closed form, or an independent scipy calculation whose script sits beside
//! the file (`*.py`); the source of each answer is in the file's `.md`. The tolerances are
//! what the file's grid allows (the discretization error measured against the answer,
//! with a margin), tight where the collocation is exact.

use dymos_file::ProblemFile;
use dymos_model::DerivMode;
use std::path::Path;

/// Solve `examples/problems/field/<name>` with its own settings; the solved problem and
/// the file.
fn solve_file(name: &str) -> (dymos::OptimalControlProblem, ProblemFile) {
    let path = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../../examples/problems/field")
        .join(name);
    let f = ProblemFile::load(&path, &[]).unwrap_or_else(|e| panic!("{e}"));
    let mut oc = f.pose(DerivMode::Auto).unwrap_or_else(|e| panic!("{e}"));
    let settings = f.run_settings().expect("settings");
    let r = dymos::run_problem(&mut oc, &settings).expect("the solve runs");
    assert!(r.status.is_success(), "{name}: {}", r.status);
    (oc, f)
}

/// Solve `examples/problems/field/<name>`; the solved problem.
fn solve(name: &str) -> dymos::OptimalControlProblem {
    solve_file(name).0
}

/// `value` is within the relative tolerance `rel` of `expected`.
fn near(what: &str, value: f64, expected: f64, rel: f64) {
    assert!(
        (value / expected - 1.0).abs() < rel,
        "{what} = {value}, expected {expected} within {rel:e} (relative)"
    );
}

#[test]
fn bryson_denham_reaches_4_over_9l() {
    // Bryson, Denham & Dreyfus 1963: J = 4 / (9 l) = 4 for l = 1/9.
    let oc = solve("bryson_denham.toml");
    near("J", oc.final_value("phase0", "J").unwrap(), 4.0, 1e-4);
    // The state limit holds at every node.
    let x = oc.timeseries("phase0", "x").unwrap();
    assert!(x.iter().all(|&v| v <= 1.0 / 9.0 + 1e-8), "x over the limit");
}

#[test]
fn moon_lander_reaches_two_root_17() {
    // Bang-bang closed form (moon_lander.md): J = 2 sqrt(17); the switch lies inside a
    // segment, so the grid is good to about 1e-4.
    let oc = solve("moon_lander.toml");
    near(
        "J",
        oc.final_value("descent", "fuel").unwrap(),
        2.0 * 17f64.sqrt(),
        2e-4,
    );
}

#[test]
fn two_phase_moon_lander_is_exact_at_the_switch() {
    // The coast and burn arcs are polynomials that the collocation represents exactly:
    // J = 2 sqrt(17), switch at h = 17/3, v = -sqrt(17), t = (sqrt(17) - 2) / 1.5.
    let oc = solve("moon_lander_two_phase.toml");
    let r17 = 17f64.sqrt();
    near(
        "J",
        oc.final_value("burn", "fuel").unwrap(),
        2.0 * r17,
        1e-8,
    );
    near(
        "h_s",
        oc.final_value("coast", "h").unwrap(),
        17.0 / 3.0,
        1e-8,
    );
    near(
        "t_s",
        oc.final_value("coast", "time").unwrap(),
        (r17 - 2.0) / 1.5,
        1e-8,
    );
    // The linkage constraint on v and link_phases on time and h hold.
    for v in ["v", "h", "time"] {
        let (a, b) = (
            oc.final_value("coast", v).unwrap(),
            oc.initial_value("burn", v).unwrap(),
        );
        assert!((a - b).abs() < 1e-8, "{v}: {a} vs {b}");
    }
}

#[test]
fn orbit_raising_reaches_bryson_and_ho() {
    // Bryson & Ho 1975 sec. 2.5: r_f = 1.525; orbit_raising.py (solve_bvp): 1.5252777.
    let oc = solve("orbit_raising.toml");
    near(
        "r_f",
        oc.final_value("transfer", "r").unwrap(),
        1.5252777,
        1e-4,
    );
    // Circular at the end.
    let (r, v) = (
        oc.final_value("transfer", "r").unwrap(),
        oc.final_value("transfer", "v").unwrap(),
    );
    assert!((v - 1.0 / r.sqrt()).abs() < 1e-8, "v_f = {v}, r_f = {r}");
}

#[test]
fn goddard_rocket_reaches_cops() {
    // COPS 3.0 (Dolan, More & Munson 2004) and Betts: h_f = 1.01283 (given to 6 digits).
    let oc = solve("goddard.toml");
    near("h_f", oc.final_value("ascent", "h").unwrap(), 1.01283, 1e-5);
}

#[test]
fn free_flying_robot_reaches_betts() {
    // Betts, Practical Methods, 2nd ed., sec. 6.13: J = 7.910154. Bang-bang controls with
    // several switches: Radau 60 x 3 is within 0.02%.
    let oc = solve("free_flying_robot.toml");
    near("J", oc.final_value("phase0", "J").unwrap(), 7.910154, 5e-4);
    // The jet-pair limits u1 + u2 <= 1 hold (an expression path constraint).
    let s = oc.timeseries("phase0", "jets1").unwrap();
    assert!(s.iter().all(|&v| v <= 1.0 + 1e-8), "u1 + u2 over 1");
}

#[test]
fn zermelo_crossing_reaches_the_linear_tangent_law() {
    // zermelo.py (shooting on tan(theta) = tan(theta0) - c t): t_f = 1.0327479.
    let oc = solve("zermelo.toml");
    near(
        "t_f",
        oc.final_value("crossing", "time").unwrap(),
        1.0327479,
        1e-6,
    );
    // The heading, given in deg, starts at 105.4193 deg.
    let th = oc.timeseries("crossing", "theta").unwrap();
    assert!((th[0] - 105.4193).abs() < 0.05, "theta0 = {}", th[0]);
}

#[test]
fn zermelo_crossing_with_the_current_from_a_csv_table_is_the_same() {
    // The current w = 0.5 y tabulated every 0.1 m, interpolated linearly (exact).
    let oc = solve("zermelo_table.toml");
    near(
        "t_f",
        oc.final_value("crossing", "time").unwrap(),
        1.0327479,
        1e-6,
    );
}

#[test]
fn lq_regulator_reaches_the_riccati_value() {
    // lq_riccati.py (backward Riccati integration): J = 0.8654253.
    let oc = solve("lq_riccati.toml");
    near("J", oc.final_value("phase0", "J").unwrap(), 0.8654253, 5e-5);
}

#[test]
fn rayleigh_with_a_control_bound_reaches_the_indirect_value() {
    // rayleigh.py (solve_bvp on the necessary conditions): J = 44.617879.
    let oc = solve("rayleigh.toml");
    near("J", oc.final_value("phase0", "J").unwrap(), 44.617879, 2e-4);
    let u = oc.timeseries("phase0", "u").unwrap();
    assert!(u.iter().all(|&v| v.abs() <= 1.0 + 1e-8), "|u| over 1");
}

#[test]
fn van_der_pol_refined_by_the_files_refine_table_reaches_the_indirect_value() {
    // van_der_pol.py (solve_bvp on the necessary conditions): J = 5.2780544. The first
    // Gauss-Lobatto 25 x 3 grid is 0.19% off; the file's [refine] (hp, tol 1e-5) brings
    // it within 1e-5.
    let oc = solve("van_der_pol.toml");
    near("J", oc.final_value("phase0", "J").unwrap(), 5.2780544, 1e-5);
}

#[test]
fn planar_transfer_with_vector_states_is_exact() {
    // Closed form J = 6 |d|^2 / T^3 = 18.75; the optimal states are cubics (exact).
    let oc = solve("planar_min_energy.toml");
    near("J", oc.final_value("move", "J").unwrap(), 18.75, 1e-8);
}

#[test]
fn linear_tangent_by_optimized_parameters_reaches_the_shooting_answer() {
    // linear_tangent.py: t_f = 1.6331379 and tan(theta0) = 1.6771493; the steering law
    // is exact in the parameters, so only the state collocation errs.
    let (oc, f) = solve_file("linear_tangent.toml");
    near(
        "t_f",
        oc.final_value("ascent", "time").unwrap(),
        1.6331379,
        1e-6,
    );
    // theta = atan(b_ctrl - a_ctrl t) is an ODE output: at t = 0 it gives b_ctrl.
    let theta = oc.timeseries("ascent", "theta").unwrap();
    near("tan(theta0)", theta[0].tan(), 1.6771493, 1e-4);
    // The run reports the optimized parameters (the law's intercept and slope).
    let values = f.values(&oc).unwrap();
    let get = |k: &str| {
        values
            .iter()
            .find(|(n, _)| n == k)
            .unwrap_or_else(|| panic!("no '{k}' in {values:?}"))
            .1
    };
    near("b_ctrl", get("ascent.b_ctrl"), 1.6771493, 1e-4);
    near("a_ctrl", get("ascent.a_ctrl"), 1.4139044, 1e-4);
}

#[test]
fn linear_tangent_by_a_polynomial_control_reaches_the_shooting_answer() {
    let oc = solve("linear_tangent_polynomial.toml");
    near(
        "t_f",
        oc.final_value("ascent", "time").unwrap(),
        1.6331379,
        1e-6,
    );
    let p = oc.timeseries("ascent", "tan_theta").unwrap();
    near("tan(theta0)", p[0], 1.6771493, 1e-4);
}

#[test]
fn a_shaped_variable_read_but_not_declared_is_an_input_of_its_size() {
    // The planar transfer without its `inputs` line: `acc[0]` and `acc[1]` are read from
    // the shape-[2] control, found in the expression (it was a scalar input, so the index
    // was refused). Same closed form, J = 18.75.
    let path = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../../examples/problems/field/planar_min_energy.toml");
    let text = std::fs::read_to_string(&path).unwrap();
    let line = "inputs = { acc = { units = \"m/s**2\", size = 2 } }\n";
    assert!(text.contains(line));
    let f =
        ProblemFile::parse(&text.replace(line, ""), &path, &[]).unwrap_or_else(|e| panic!("{e}"));
    let mut oc = f.pose(DerivMode::Auto).unwrap_or_else(|e| panic!("{e}"));
    let r = dymos::run_problem(&mut oc, &f.run_settings().unwrap()).unwrap();
    assert!(r.status.is_success(), "{}", r.status);
    near("J", oc.final_value("move", "J").unwrap(), 18.75, 1e-8);
}
