//! Grid refinement: the hyper-sensitive problem against its closed form, the brachistochrone
//! through the runner, and the error estimate on cases with known answers.

use dymos::refine::{RefineOptions, RefineStatus, SolveInfo, estimate_errors, refine};
use dymos_model::DerivMode;
use dymos_problems::{RunOptions, RunSummary};

/// The hyper-sensitive problem's closed form. The Euler-Lagrange equations of
/// `min integral (x^2 + u^2)/2, x' = -x + u` give `u = -lambda`, `lambda' = -x + lambda`,
/// so `x'' = 2x`: `x = A e^(rt) + B e^(-rt)` with `r = sqrt 2`, `A + B = 1.5`,
/// `A e^(10r) + B e^(-10r) = 1`; `u = x + x'`. Returns `(J, u(0), u(10))`.
fn closed_form() -> (f64, f64, f64) {
    let r = 2f64.sqrt();
    let t = 10.0;
    let (ep, em) = ((r * t).exp(), (-r * t).exp());
    // A + B = 1.5, A ep + B em = 1.
    let a = (1.0 - 1.5 * em) / (ep - em);
    let b = 1.5 - a;
    let u = |t: f64| a * (1.0 + r) * (r * t).exp() + b * (1.0 - r) * (-r * t).exp();
    // x^2 + u^2 = A^2 (4 + 2r) e^(2rt) + B^2 (4 - 2r) e^(-2rt) (the cross terms cancel).
    let j = 0.5
        * (a * a * (4.0 + 2.0 * r) * ((2.0 * r * t).exp() - 1.0) / (2.0 * r)
            + b * b * (4.0 - 2.0 * r) * (1.0 - (-2.0 * r * t).exp()) / (2.0 * r));
    (j, u(0.0), u(t))
}

fn run(name: &str, refine: Option<RefineOptions>, extra: &[(&str, &str)]) -> RunSummary {
    let opts = RunOptions {
        refine,
        extra: extra
            .iter()
            .map(|(k, v)| (k.to_string(), v.to_string()))
            .collect(),
        ..RunOptions::default()
    };
    dymos_problems::by_name(name).unwrap().run(&opts).unwrap()
}

fn value(s: &RunSummary, name: &str) -> f64 {
    s.values.iter().find(|v| v.0 == name).unwrap().1
}

#[test]
fn the_closed_form_matches_the_published_values() {
    let (j, u0, uf) = closed_form();
    assert!((j - 1.67309).abs() < 1e-5, "J = {j}");
    assert!((u0 + 0.62132).abs() < 1e-5, "u(0) = {u0}");
    assert!((uf - 2.41421).abs() < 1e-5, "u(10) = {uf}");
}

#[test]
fn hyper_sensitive_refined_from_radau_10x3_matches_the_closed_form() {
    let s = run("hyper-sensitive", Some(RefineOptions::default()), &[]);
    let r = s.refine.as_ref().unwrap();
    println!("{}", r.table());
    assert_eq!(r.status, RefineStatus::Converged, "{}", r.table());
    // The coarse start misses the tolerance; the kept pass meets it.
    assert!(r.passes[0].max_error > 1e-6, "{}", r.table());
    assert!(r.passes[r.best_pass].max_error <= 1e-6);
    assert!(value(&s, "refine_max_err") <= 1e-6);
    let (j, u0, uf) = closed_form();
    for (name, want) in [("J", j), ("u_0", u0), ("u_f", uf)] {
        let got = value(&s, name);
        assert!(
            (got - want).abs() < 1e-4,
            "{name} = {got}, closed form {want}"
        );
    }
}

#[test]
fn every_method_converges_on_the_hyper_sensitive_problem() {
    for method in ["p", "h", "ph"] {
        let opts = RefineOptions {
            method: method.parse().unwrap(),
            max_order: 12,
            ..RefineOptions::default()
        };
        let s = run("hyper-sensitive", Some(opts), &[]);
        let r = s.refine.as_ref().unwrap();
        println!("{method}\n{}", r.table());
        let (j, _, _) = closed_form();
        assert!(
            (value(&s, "J") - j).abs() < 1e-3,
            "{method}: J = {}",
            value(&s, "J")
        );
        assert!(r.passes.last().unwrap().max_error < r.passes[0].max_error);
    }
}

#[test]
fn brachistochrone_refined_through_the_runner() {
    let s = run(
        "brachistochrone",
        Some(RefineOptions::default()),
        &[("segments", "5")],
    );
    let r = s.refine.as_ref().unwrap();
    println!("{}", r.table());
    assert_eq!(r.status, RefineStatus::Converged, "{}", r.table());
    assert!(
        (value(&s, "t_f") - 1.8016).abs() < 1e-3,
        "t_f = {}",
        value(&s, "t_f")
    );
    assert!(value(&s, "refine_max_err") <= 1e-6);
    assert_eq!(value(&s, "refine_passes") as usize, r.passes.len());
}

/// `x' = u`, `J' = u^2`, minimize J with x(0) = 0, x(1) = 1: u = 1, x = t, J = t, all
/// polynomials the collocation represents exactly, so the estimate is at rounding level.
#[test]
fn the_estimate_vanishes_on_a_polynomial_solution() {
    use dymos::grid::{GridSpec, Transcription};
    use dymos::{ControlOptions, Loc, Ode, Phase, StateOptions, TimeOptions, Trajectory};
    use dymos_model::{AdSetup, AdVals, AdValsMut, Scalar};
    #[derive(Clone)]
    struct Lin;
    impl Ode for Lin {
        fn setup(&mut self, s: &mut AdSetup) {
            s.add_input("u", 1);
            s.add_output("usq", 1);
            s.depends("usq", &["u"]);
        }
        fn compute<D: Scalar>(&self, i: &AdVals<D>, o: &mut AdValsMut<D>) {
            let u = i.scalar("u");
            o.set("usq", u * u);
        }
    }
    for t in [Transcription::Radau, Transcription::GaussLobatto] {
        let mut p = Phase::new("p", Lin, GridSpec::new(t, 4, 3));
        p.set_time_options(
            TimeOptions::new()
                .fix_initial(true)
                .fix_duration(true)
                .duration(1.0),
        );
        p.add_state(
            "x",
            StateOptions::new("u").fix_initial(true).fix_final(true),
        );
        p.add_state("J", StateOptions::new("usq").fix_initial(true));
        p.add_control("u", ControlOptions::new());
        p.add_objective("J", Loc::Final, 1.0);
        let mut traj = Trajectory::new();
        traj.add_phase(p);
        let mut oc = dymos::OptimalControlProblem::new(traj, DerivMode::Auto).unwrap();
        oc.set_time("p", 0.0, 1.0).unwrap();
        oc.set_linear_guess("p", "x", &[0.0], &[1.0]).unwrap();
        oc.set_linear_guess("p", "u", &[0.5], &[1.5]).unwrap();
        let solver = dymos_nlp::solver_by_name("default").unwrap();
        let r = oc
            .run_driver(&*solver, &dymos_nlp::NlpSettings::default())
            .unwrap();
        assert!(r.solution.status.is_success());
        let e = estimate_errors(&oc).unwrap();
        assert!(e[0].max() < 1e-9, "{t:?}: {:?}", e[0].segments);
        // And refinement stops at once.
        let rep = refine(
            &mut oc,
            |p| {
                Ok(SolveInfo::from(&p.run_driver(
                    &*solver,
                    &dymos_nlp::NlpSettings::default(),
                )?))
            },
            &RefineOptions::default(),
        )
        .unwrap();
        assert_eq!(rep.status, RefineStatus::Converged);
        assert_eq!(rep.passes.len(), 1);
    }
}

/// On the coarse grid the estimate finds the boundary layers: the worst segments are the
/// first and the last, and the estimate is of the size of the true error there (the
/// difference from the closed form, relative to 1 + max |x|).
#[test]
fn the_estimate_finds_the_boundary_layers_and_has_the_true_errors_size() {
    let grid = dymos::grid::GridSpec::new(dymos::grid::Transcription::Radau, 10, 3);
    let mut oc = dymos_problems::hyper_sensitive::problem(grid, DerivMode::Auto).unwrap();
    let solver = dymos_nlp::solver_by_name("default").unwrap();
    let r = oc
        .run_driver(&*solver, &dymos_nlp::NlpSettings::default())
        .unwrap();
    assert!(r.solution.status.is_success());
    let e = estimate_errors(&oc).unwrap();
    let seg = &e[0].segments;
    println!("{seg:?}");
    let worst = seg.iter().cloned().fold(0.0, f64::max);
    assert!(seg[0] == worst || seg[9] == worst, "{seg:?}");
    // True relative error of x at the nodes, against the closed form.
    let r2 = 2f64.sqrt();
    let (ep, em) = ((10.0 * r2).exp(), (-10.0 * r2).exp());
    let a = (1.0 - 1.5 * em) / (ep - em);
    let b = 1.5 - a;
    let t = oc.timeseries("phase0", "time").unwrap();
    let x = oc.timeseries("phase0", "x").unwrap();
    let truth = t
        .iter()
        .zip(&x)
        .map(|(t, x)| (x - (a * (r2 * t).exp() + b * (-r2 * t).exp())).abs() / 2.5)
        .fold(0.0, f64::max);
    println!("estimate {worst:e}, true {truth:e}");
    assert!(
        worst > truth / 10.0 && worst < truth * 10.0,
        "estimate {worst:e}, true {truth:e}"
    );
}

#[test]
fn a_problem_with_systems_beside_the_trajectory_cannot_be_regridded() {
    let mut oc = dymos_problems::length_constrained::problem(
        dymos::grid::GridSpec::new(dymos::grid::Transcription::Radau, 10, 3),
        DerivMode::Auto,
    )
    .unwrap();
    let err = refine(
        &mut oc,
        |_| panic!("no solve before the check"),
        &RefineOptions::default(),
    )
    .unwrap_err();
    assert!(err.to_string().contains("add_system"), "{err}");
}

#[test]
fn gauss_lobatto_brachistochrone_is_regridded_and_warm_started() {
    let opts = RefineOptions {
        tol: 1e-5,
        method: "ph".parse().unwrap(),
        ..RefineOptions::default()
    };
    let s = run(
        "brachistochrone",
        Some(opts),
        &[("transcription", "gauss-lobatto"), ("segments", "4")],
    );
    let r = s.refine.as_ref().unwrap();
    println!("{}", r.table());
    assert_eq!(r.status, RefineStatus::Converged, "{}", r.table());
    assert!(r.passes.len() >= 2, "{}", r.table());
    assert!(
        (value(&s, "t_f") - 1.8016).abs() < 1e-3,
        "t_f = {}",
        value(&s, "t_f")
    );
}

/// Issue 6's acceptance for the minimum-time climb: on the paper's grids the simulation
/// differs from the collocation by the transcription's discretization error, amplified
/// over 320 s (0.01-0.5%, tests/suite/min_time_climb.rs); refined until every segment's error
/// estimate is below 1e-6, the explicit simulation (Dopri5, rtol = atol = 1e-10) lands on
/// the solution at every node to the same order. Measured: 6 passes from Radau 50x3,
/// largest state mismatch 1.9e-6 relative to each state's magnitude.
#[test]
fn min_time_climb_refined_is_confirmed_by_simulation() {
    let opts = RunOptions {
        refine: Some(RefineOptions::default()),
        simulate: true,
        extra: [("transcription", "radau"), ("segments", "50")]
            .iter()
            .map(|(k, v)| (k.to_string(), v.to_string()))
            .collect(),
        ..RunOptions::default()
    };
    let s = dymos_problems::by_name("min-time-climb")
        .unwrap()
        .run(&opts)
        .unwrap();
    let r = s.refine.as_ref().unwrap();
    println!("{}", r.table());
    assert_eq!(r.status, RefineStatus::Converged, "{}", r.table());
    assert!(value(&s, "refine_max_err") <= 1e-6);
    let t_f = value(&s, "t_f");
    assert!((318.0..=327.0).contains(&t_f), "t_f = {t_f}");
    let sim = value(&s, "sim_max_err");
    assert!(sim <= 1e-5, "sim_max_err = {sim}");
}
