//! The README's table of Dymos' options against ours stays true: every builder method the
//! table names in its dymos-rs column is called here (so it exists with that shape), and a
//! phase using a representative set of them sets up.

use dymos::prelude::*;
use dymos::refine::RefineOptions;

/// x' = v, v' = u: a double integrator (for the phases below).
#[derive(Clone)]
struct Rhs;

/// The double integrator with the position and the control rate as (unused) inputs, so
/// that explicit `targets` and `rate_targets` name real ODE inputs.
#[derive(Clone)]
struct RhsWithTargets;

impl Ode for RhsWithTargets {
    fn setup(&mut self, s: &mut AdSetup) {
        s.add_input("x", 1);
        s.add_input("v", 1);
        s.add_input("u", 1);
        s.add_input("u_rate", 1);
        s.add_output("vdot", 1);
    }
    fn compute<D: Scalar>(&self, i: &AdVals<D>, o: &mut AdValsMut<D>) {
        o.set("vdot", i.scalar("u"));
    }
}

impl Ode for Rhs {
    fn setup(&mut self, s: &mut AdSetup) {
        s.add_input("v", 1);
        s.add_input("u", 1);
        s.add_output("vdot", 1);
    }
    fn compute<D: Scalar>(&self, i: &AdVals<D>, o: &mut AdValsMut<D>) {
        o.set("vdot", i.scalar("u"));
    }
}

#[test]
fn every_option_the_table_names_exists_and_a_phase_using_them_sets_up() {
    let time = TimeOptions::new()
        .fix_initial(true)
        .fix_duration(false)
        .initial(0.0)
        .duration(2.0)
        .initial_bounds(-1.0, 1.0)
        .duration_bounds(0.5, 10.0)
        .initial_ref(1.0)
        .initial_ref0(0.0)
        .duration_ref(2.0)
        .duration_ref0(0.0)
        .units("s")
        .target("time")
        .input_initial(false);
    let x = StateOptions::new("v")
        .units("m")
        .shape(&[1])
        .targets(&["x"])
        .fix_initial(false)
        .fix_final(false)
        .fix_initial_elements(&[false])
        .fix_final_elements(&[false])
        .bounds(-10.0, 10.0)
        .bounds_per_element(&[-10.0], &[10.0])
        .initial_bounds(-1.0, 1.0)
        .final_bounds(0.5, 2.0)
        .initial_bounds_per_element(&[-1.0], &[1.0])
        .final_bounds_per_element(&[0.5], &[2.0])
        .refs(0.0, 1.0)
        .defect_ref(1.0)
        .input_initial(false);
    // scaler/adder are the alternative to refs (both at once is refused).
    let v = StateOptions::new("vdot")
        .scaler(1.0)
        .adder(0.0)
        .defect_scaler(1.0)
        .fix_initial(true)
        .fix_final(true);
    let u = ControlOptions::new()
        .units("m/s**2")
        .shape(&[1])
        .opt(true)
        .fix_initial(false)
        .fix_final(false)
        .targets(&["u"])
        .rate_targets(&["u_rate"])
        .bounds(-1.0, 1.0)
        .bounds_per_element(&[-1.0], &[1.0])
        .refs(0.0, 1.0)
        .scaler(1.0)
        .adder(0.0)
        .continuity(true, true)
        .rate2_continuity(false)
        .continuity_scaler(1.0)
        .rate_continuity_scaler(1.0)
        .rate2_continuity_scaler(1.0);
    let poly = PolynomialControlOptions::new(3)
        .units("m")
        .shape(&[1])
        .bounds(-5.0, 5.0)
        .opt(true)
        .fix_initial(false)
        .fix_final(false)
        .refs(0.0, 1.0)
        .targets(&["w"])
        .rate_targets(&["w_rate"])
        .rate2_targets(&["w_rate2"]);
    let k = ParameterOptions::new(&[2.0])
        .units("s")
        .opt(false)
        .bounds(0.0, 5.0)
        .refs(0.0, 1.0)
        .scaler(1.0, 0.0)
        .targets(&["k"])
        .static_target(false)
        .include_timeseries(true);
    let _ = (poly, k);

    let mut ph = Phase::new("phase0", RhsWithTargets, GridSpec::radau(5, 3));
    ph.set_time_options(time);
    ph.add_state("x", x);
    ph.add_state("v", v);
    ph.add_control("u", u);
    ph.add_boundary_constraint(
        "x",
        Loc::Final,
        Bound::equals(1.0).indices(&[0]).refs(0.0, 1.0).linear(),
        None,
    );
    ph.add_path_constraint(
        "u",
        Bound::between(-1.0, 1.0).indices(&[0]).scaler(1.0, 0.0),
    );
    ph.add_objective_with(
        "time",
        Loc::Final,
        ObjectiveOptions::new().index(0).refs(0.0, 1.0),
    );
    ph.set_time_guess(0.0, 2.0)
        .set_linear_guess("x", &[0.0], &[1.0])
        .set_guess("u", &[0.0, 2.0], &[1.0, -1.0], Interp::Linear);

    let mut traj = Trajectory::new();
    let h = traj.add_phase(ph);
    let link = LinkageConstraint::continuity(&h, "x", &h, "x")
        .at(Loc::Initial, Loc::Final)
        .mults(1.0, -1.0)
        .bound(Bound::lower(-10.0));
    let restart = dymos::run::RestartGuess {
        columns: Vec::new(),
    };
    let run = RunSettings::new()
        .refine(RefineOptions::default())
        .simulate(true)
        .restart(restart);
    let _ = (link, run);
    // A trajectory parameter that no phase uses is refused by name.
    let mut unused = traj.clone();
    unused.add_parameter("unused_by_the_ode", ParameterOptions::new(&[1.0]));
    let err = OptimalControlProblem::new(unused, DerivMode::Auto)
        .err()
        .expect("an unused trajectory parameter is refused");
    assert!(err.to_string().contains("unused_by_the_ode"), "{err}");
    // The phase with all of the options above sets up.
    let p = OptimalControlProblem::new(traj, DerivMode::Auto);
    assert!(p.is_ok(), "{:?}", p.err());
}

#[test]
fn the_table_names_only_methods_called_here() {
    let readme = include_str!("../../../../README.md");
    let me = include_str!("readme_options.rs");
    let start = readme
        .find("## Dymos' phase and trajectory options and ours")
        .expect("the README has the options table");
    let table = &readme[start..];
    let table = &table[..table[3..].find("\n## ").map_or(table.len(), |k| k + 3)];
    let mut missing = Vec::new();
    for row in table.lines().filter(|l| l.starts_with("| `")) {
        let cols: Vec<&str> = row.split(" | ").collect();
        let (Some(ours), Some(kind)) = (cols.get(1), cols.get(2)) else {
            continue;
        };
        if kind.contains("absent") && !kind.contains("other name") {
            continue;
        }
        // Every `.method(` the row names on our side.
        for piece in ours.split('.').skip(1) {
            let Some(name) = piece.split('(').next() else {
                continue;
            };
            let plain = name.chars().all(|c| c.is_ascii_lowercase() || c == '_');
            if plain && !name.is_empty() && piece.contains('(') {
                let call = format!(".{name}(");
                if !me.contains(&call) {
                    missing.push(call);
                }
            }
        }
    }
    assert!(
        missing.is_empty(),
        "README options table names methods this test does not call: {missing:?}"
    );
}

#[test]
fn a_phase_with_a_plain_objective_and_a_polynomial_control_sets_up() {
    let mut ph = Phase::new("phase0", Rhs, GridSpec::gauss_lobatto(4, 3));
    ph.set_time_options(TimeOptions::new().fix_duration(true).duration(1.0));
    ph.add_state("v", StateOptions::new("vdot").fix_initial(true));
    ph.add_control("u", ControlOptions::new().bounds(-1.0, 1.0));
    // Not fed to the ODE: an extra design polynomial, constrained at the end.
    ph.add_polynomial_control("w", PolynomialControlOptions::new(2).bounds(-2.0, 2.0));
    ph.add_boundary_constraint("w", Loc::Final, Bound::equals(1.0), None);
    ph.add_objective("v", Loc::Final, -1.0);
    let mut traj = Trajectory::new();
    let h = traj.add_phase(ph);
    let mut p = OptimalControlProblem::new(traj, DerivMode::Auto).expect("sets up");
    let r = p
        .run_driver(&*default_solver(), &NlpSettings::default())
        .expect("solves");
    assert!(r.solution.status.is_success(), "{}", r.solution.status);
    // v(1) is maximized with |u| <= 1 over one second: v(1) = 1; w ends at 1.
    assert!((p.final_value(&h, "v").unwrap() - 1.0).abs() < 1e-6);
    assert!((p.final_value(&h, "w").unwrap() - 1.0).abs() < 1e-6);
}
