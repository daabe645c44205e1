//! The supersonic minimum time to climb (paper III.A): solved on the paper's grid (GL 15x3)
//! and on Radau 50x3, the final conditions, an independent RK4 integration of the ODE with
//! the optimal control and the library's explicit simulation, and the disciplines' partials (the XDSM of the paper's Figure 4).

use dymos::grid::{GridSpec, Transcription};
use dymos::{SimStatus, SimulateOptions};
use dymos_components::atmosphere::UsAtmosphere1976;
use dymos_model::{DerivMode, DesignVar, Objective, Problem};
use dymos_nlp::{NlpSettings, Status, default_solver};
use dymos_problems::min_time_climb::aero::lift_drag;
use dymos_problems::min_time_climb::eom::flight_path_rates;
use dymos_problems::min_time_climb::propulsion::{mass_rate, max_thrust, thrust_table};
use dymos_problems::min_time_climb::{problem, xdsm_group};

/// The known answer's window (known-answers.md: the paper about 321 s, Dymos 1.15.1 on this
/// data 325.26 s GL 15x3 and 324.65 s Radau 50x3; the spread comes from the interpolation).
const T_F_RANGE: (f64, f64) = (318.0, 327.0);

fn solve(t: Transcription, segments: usize) -> dymos::OptimalControlProblem {
    let mut oc = problem(GridSpec::new(t, segments, 3), DerivMode::Auto).unwrap();
    let r = oc
        .run_driver(&*default_solver(), &NlpSettings::default())
        .unwrap();
    assert_eq!(
        r.status(),
        Status::Optimal,
        "{t:?}: {:?}",
        r.solution.message
    );
    oc
}

fn final_of(oc: &dymos::OptimalControlProblem, n: &str) -> f64 {
    oc.final_value("phase0", n).unwrap()
}

/// Status, t_f window, final conditions to 1e-6, then the RK4 check.
fn check(t: Transcription, segments: usize) {
    let oc = solve(t, segments);
    let t_f = final_of(&oc, "time");
    println!("{t:?} {segments}x3: t_f = {t_f:.3} s");
    assert!(t_f > T_F_RANGE.0 && t_f < T_F_RANGE.1, "{t:?}: t_f = {t_f}");
    let (h, mach, gam) = (
        final_of(&oc, "h"),
        final_of(&oc, "mach"),
        final_of(&oc, "gam"),
    );
    assert!((h - 20_000.0).abs() <= 1e-6 * 20_000.0, "h_f = {h}");
    assert!((mach - 1.0).abs() <= 1e-6, "mach_f = {mach}");
    assert!(gam.abs() <= 1e-6, "gam_f = {gam}");
    // path constraints hold at every node
    for m in oc.timeseries("phase0", "mach").unwrap() {
        assert!((0.1 - 1e-6..=1.8 + 1e-6).contains(&m), "mach {m}");
    }
    for h in oc.timeseries("phase0", "h").unwrap() {
        assert!((100.0 - 1e-3..=20_000.0 + 1e-3).contains(&h), "h {h}");
    }
    simulate_and_compare(&oc, segments);
    explicit_simulation_reproduces_final_states(&oc);
}

/// `OptimalControlProblem::simulate` (adaptive Dormand-Prince through the phase's own ODE
/// model and control interpolation) lands on the collocation's final states within the
/// tolerances of the RK4 check above, for the same reason: the transcription's
/// discretization error, amplified over 320 s by the lightly damped exchange between h, v
/// and gamma.
fn explicit_simulation_reproduces_final_states(oc: &dymos::OptimalControlProblem) {
    let sim = oc.simulate(&SimulateOptions::default()).unwrap();
    let ph = &sim.phases[0];
    assert_eq!(ph.status, SimStatus::Completed, "{:?}", ph.status);
    let last = |n: &str| {
        *ph.states
            .iter()
            .find(|s| s.0 == n)
            .unwrap()
            .1
            .last()
            .unwrap()
    };
    for (n, rel) in [("r", 5e-3), ("h", 1e-3), ("v", 2e-3), ("m", 5e-4)] {
        let (y, c) = (last(n), final_of(oc, n));
        println!("simulate {n}: {y} vs collocation {c}");
        assert!((y - c).abs() <= rel * c.abs(), "{n}: simulated {y} vs {c}");
    }
    let (y, c) = (last("gam"), final_of(oc, "gam"));
    assert!((y - c).abs() < 0.02, "gam: simulated {y} vs {c}");
}

#[test]
fn gauss_lobatto_15x3_reaches_the_known_time_to_climb() {
    check(Transcription::GaussLobatto, 15);
}

#[test]
fn radau_50x3_reaches_the_known_time_to_climb() {
    check(Transcription::Radau, 50);
}

/// The right-hand side `[r, h, v, gam, m]' ` with `alpha` in rad, from the disciplines'
/// public functions (not through the phase or the model).
fn rhs(y: &[f64; 5], alpha: f64) -> [f64; 5] {
    let table = thrust_table();
    let atm = UsAtmosphere1976::standard().eval(y[1]);
    let mach = y[2] / atm.sos;
    let (l, d) = lift_drag(mach, atm.rho, y[2], alpha);
    let t = max_thrust(&table, mach, y[1]);
    let [r, h, v, g] = flight_path_rates(t, d, l, y[4], y[2], y[3], alpha);
    [r, h, v, g, mass_rate(t)]
}

/// Integrate the ODE from the fixed initial state with the optimal control by classical
/// RK4 with a 0.01 s step, and compare the final state with the collocation solution.
///
/// The control between nodes is each segment's Lagrange polynomial through its nodes'
/// values, which is the transcription's own control polynomial (degree `order - 1` on the
/// control nodes; the other nodes' values lie on it). Tolerances are loose by design: the
/// transcription's state polynomials carry a discretization error, and the climb's
/// open-loop dynamics (the lightly damped exchange between h, v and gamma) amplify it over
/// 320 s. Measured: GL 15x3 within 0.15% in range, 0.03% in altitude, 0.05% in speed,
/// 0.007 rad in flight-path angle; Radau 50x3 about ten times closer. Asserted: range 0.5%,
/// altitude 0.1%, speed 0.2%, flight-path angle 0.02 rad, mass 0.05%.
fn simulate_and_compare(oc: &dymos::OptimalControlProblem, segments: usize) {
    let ts = oc.timeseries("phase0", "time").unwrap();
    let alpha: Vec<f64> = oc
        .timeseries("phase0", "alpha")
        .unwrap()
        .iter()
        .map(|a| a.to_radians())
        .collect();
    assert_eq!(ts.len() % segments, 0, "nodes per segment");
    let per = ts.len() / segments;
    let seg_t: Vec<&[f64]> = ts.chunks(per).collect();
    let seg_a: Vec<&[f64]> = alpha.chunks(per).collect();
    let alpha_at = |t: f64| {
        let k = seg_t.partition_point(|s| s[per - 1] <= t).min(segments - 1);
        let (x, y) = (seg_t[k], seg_a[k]);
        (0..per)
            .map(|i| {
                let li: f64 = (0..per)
                    .filter(|&j| j != i)
                    .map(|j| (t - x[j]) / (x[i] - x[j]))
                    .product();
                li * y[i]
            })
            .sum::<f64>()
    };
    let t_f = *ts.last().unwrap();
    let mut y = [0.0, 100.0, 135.964, 0.0, 19030.468];
    let n = (t_f / 0.01).ceil() as usize;
    let dt = t_f / n as f64;
    for k in 0..n {
        let t = k as f64 * dt;
        let add = |y: &[f64; 5], k: &[f64; 5], s: f64| {
            let mut z = *y;
            for i in 0..5 {
                z[i] += s * k[i];
            }
            z
        };
        let k1 = rhs(&y, alpha_at(t));
        let k2 = rhs(&add(&y, &k1, dt / 2.0), alpha_at(t + dt / 2.0));
        let k3 = rhs(&add(&y, &k2, dt / 2.0), alpha_at(t + dt / 2.0));
        let k4 = rhs(&add(&y, &k3, dt), alpha_at(t + dt));
        for i in 0..5 {
            y[i] += dt / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
        }
    }
    let names = ["r", "h", "v", "gam", "m"];
    let coll: Vec<f64> = names.iter().map(|n| final_of(oc, n)).collect();
    println!("simulated {y:?}\ncollocation {coll:?}");
    let rel = |k: usize| (y[k] - coll[k]).abs() / coll[k].abs();
    assert!(rel(0) < 5e-3, "r: {} vs {}", y[0], coll[0]);
    assert!(rel(1) < 1e-3, "h: {} vs {}", y[1], coll[1]);
    assert!(rel(2) < 2e-3, "v: {} vs {}", y[2], coll[2]);
    assert!(
        (y[3] - coll[3]).abs() < 0.02,
        "gam: {} vs {}",
        y[3],
        coll[3]
    );
    assert!(rel(4) < 5e-4, "m: {} vs {}", y[4], coll[4]);
}

/// The disciplines as separate components (atmosphere, Mach, aero, propulsion, EOM) pass
/// check_partials at points across the envelope (subsonic, transonic, supersonic, above
/// 50,000 ft where the thrust table is extrapolated).
#[test]
fn discipline_components_pass_check_partials() {
    let n = 5;
    let mut p = Problem::new(xdsm_group(n));
    for d in ["h", "v", "gam", "m", "alpha"] {
        p.add_design_var(d, DesignVar::new());
    }
    p.add_objective("v_dot", Objective::new().index(0));
    p.setup().unwrap();
    p.set_val("h", &[100.0, 3_000.0, 11_000.0, 16_000.0, 19_500.0])
        .unwrap();
    p.set_val("v", &[136.0, 250.0, 290.0, 560.0, 300.0])
        .unwrap();
    p.set_val("gam", &[0.0, 0.3, -0.1, 0.05, 0.2]).unwrap();
    p.set_val("m", &[19_030.0, 18_500.0, 17_800.0, 17_200.0, 16_900.0])
        .unwrap();
    p.set_val("alpha", &[0.02, 0.05, -0.03, 0.01, 0.12])
        .unwrap();
    p.run_model().unwrap();
    let c = p.check_partials(1e-6).unwrap();
    assert!(c.worst_rel() < 1e-5, "{c}");
    assert!(c.rows.iter().all(|r| r.declared), "{c}");
    for comp in ["atmos", "mach_comp", "aero", "prop", "eom"] {
        assert!(
            c.rows.iter().any(|r| r.component.contains(comp)),
            "{comp}: {c}"
        );
    }
}

/// The composed ODE (one `Ode`) and the component group give the same outputs, and the
/// transcribed problem's partials (ODE included) match finite differences.
#[test]
fn composed_ode_matches_the_component_group() {
    let mut oc = problem(
        GridSpec::new(Transcription::GaussLobatto, 3, 3),
        DerivMode::Auto,
    )
    .unwrap();
    oc.problem_mut().run_model().unwrap();
    let ts = |n: &str| oc.timeseries("phase0", n).unwrap();
    let (h, v, gam, m) = (ts("h"), ts("v"), ts("gam"), ts("m"));
    let alpha: Vec<f64> = ts("alpha").iter().map(|a| a.to_radians()).collect();
    let n = h.len();
    let mut p = Problem::new(xdsm_group(n));
    p.add_design_var("h", DesignVar::new());
    p.add_objective("v_dot", Objective::new().index(0));
    p.setup().unwrap();
    for (name, val) in [
        ("h", &h),
        ("v", &v),
        ("gam", &gam),
        ("m", &m),
        ("alpha", &alpha),
    ] {
        p.set_val(name, val).unwrap();
    }
    p.run_model().unwrap();
    for out in [
        "h_dot", "v_dot", "gam_dot", "m_dot", "mach", "thrust", "f_drag",
    ] {
        let a = ts(out);
        let b = p.get_val(out).unwrap();
        for (x, y) in a.iter().zip(&b) {
            assert!(
                (x - y).abs() <= 1e-9 * y.abs().max(1.0),
                "{out}: {x} vs {y}"
            );
        }
    }
    let c = oc.problem_mut().check_partials(1e-6).unwrap();
    assert!(c.worst_rel() < 1e-5, "{c}");
}

/// The energy-state climb's trim (paper III.B, Figure 7): alpha converged by Newton so that
/// L = m g; its value against the closed form alpha = m g / (q S CLalpha) (the aero model is
/// linear in alpha), and the totals through the Newton solver against central finite
/// differences of the converged model to 1e-5 (and the exact Hessian of a Lagrangian).
#[test]
fn steady_flight_trim_by_newton_and_its_totals() {
    use dymos_model::{Constraint, Group};
    use dymos_problems::min_time_climb::aero::{S_REF, cl_alpha};
    use dymos_problems::min_time_climb::steady_flight::steady_flight_group;
    let n = 4;
    let mut model = Group::new();
    model.add_group("trim", steady_flight_group(n), &["*"]);
    let mut p = Problem::new(model);
    for d in ["h", "v", "m"] {
        p.add_design_var(d, DesignVar::new());
    }
    p.add_objective("f_drag", Objective::new().index(2));
    p.add_constraint("alpha", Constraint::new().upper(0.2));
    p.add_constraint("f_drag", Constraint::new().lower(0.0));
    p.setup().unwrap();
    let (h, v, m) = (
        [1_000.0, 6_000.0, 11_000.0, 17_000.0],
        [200.0, 260.0, 420.0, 500.0],
        [19_000.0, 18_500.0, 17_500.0, 17_000.0],
    );
    p.set_val("h", &h).unwrap();
    p.set_val("v", &v).unwrap();
    p.set_val("m", &m).unwrap();
    p.run_model().unwrap();
    let alpha = p.get_val("alpha").unwrap();
    let lift = p.get_val("f_lift").unwrap();
    for k in 0..n {
        let atm = UsAtmosphere1976::standard().eval(h[k]);
        let q = 0.5 * atm.rho * v[k] * v[k];
        let expect = m[k] * 9.80665 / (q * S_REF * cl_alpha(v[k] / atm.sos));
        assert!(
            (alpha[k] - expect).abs() < 1e-9 * expect.abs(),
            "alpha {k}: {} vs {expect}",
            alpha[k]
        );
        assert!((lift[k] - m[k] * 9.80665).abs() < 1e-6, "L = m g at {k}");
    }
    let c = p.check_totals(1e-6).unwrap();
    assert!(
        c.max_rel_err < 1e-5,
        "rel err {}: {:?} vs {:?}",
        c.max_rel_err,
        c.computed,
        c.fd
    );
}

/// The registered built-in runs with its options and reports the named values.
#[test]
fn builtin_reports_the_named_values() {
    let b = dymos_problems::by_name("min-time-climb").unwrap();
    let mut opts = dymos_problems::RunOptions::default();
    opts.extra.insert("transcription".into(), "radau".into());
    opts.extra.insert("segments".into(), "20".into());
    let s = b.run(&opts).unwrap();
    assert_eq!(s.status, Status::Optimal);
    let v = |k: &str| s.values.iter().find(|(n, _)| n == k).map(|x| x.1).unwrap();
    assert!(
        v("t_f") > T_F_RANGE.0 && v("t_f") < T_F_RANGE.1,
        "{}",
        v("t_f")
    );
    assert!((v("h_f") - 20_000.0).abs() < 1e-2 && (v("mach_f") - 1.0).abs() < 1e-6);
    assert!(
        v("m_f") < 19_030.468 && v("m_f") > 16_000.0,
        "fuel burned: m_f = {}",
        v("m_f")
    );
    assert!((s.objective - v("t_f")).abs() < 1e-9);
    opts.extra
        .insert("transcription".into(), "trapezoid".into());
    assert!(b.run(&opts).is_err());
}
