//! Bad grids and misbehaving ODEs through the library (issue 14, "Bad input, found by
//! trying"): a grid with no segments, too low, too high or even orders, segment ends that do not
//! increase or span the phase are refused naming the phase and the option; a panic in a
//! user ODE's `setup` or `compute` and an ODE that returns NaN at the guess end in an
//! error or a failed status, never in a panic that escapes.
//!
//! Cases: 13 (grids: 9; faulty ODEs: 3; a healthy solve to the closed form: 1).

use crate::common;
use common::bad::{Cart, message, names, refused, traj};
use dymos::prelude::*;

/// The cart on `grid`, maximizing the distance in 1 s.
fn on(grid: GridSpec) -> Phase<Cart> {
    let mut ph = Phase::new("go", Cart, grid);
    ph.set_time_options(TimeOptions::new().fix_duration(true).duration(1.0));
    ph.add_state("x", StateOptions::new("xdot").fix_initial(true));
    ph.add_state("v", StateOptions::new("vdot").fix_initial(true));
    ph.add_control("u", ControlOptions::new().bounds(-1.0, 1.0));
    ph.add_objective("x", Loc::Final, -1.0);
    ph
}

#[test]
fn bad_grids_are_refused_naming_the_phase() {
    let cases: Vec<(&str, GridSpec, &[&str])> = vec![
        (
            "zero segments",
            GridSpec::radau(0, 3),
            &["'go'", "num_segments is 0"],
        ),
        (
            "radau order 0",
            GridSpec::radau(3, 0),
            &["'go'", "order 0", "minimum 1"],
        ),
        (
            "gauss-lobatto order 1",
            GridSpec::gauss_lobatto(3, 1),
            &["'go'", "order 1", ">= 3"],
        ),
        (
            "gauss-lobatto even order",
            GridSpec::gauss_lobatto(3, 4),
            &["'go'", "order 4", "use 5"],
        ),
        (
            "radau order 99999 (used to hang)",
            GridSpec::radau(10, 99999),
            &[
                "'go'",
                "order 99999",
                "maximum 100",
                "'order'",
                "more segments",
            ],
        ),
        (
            "gauss-lobatto order 101",
            GridSpec::gauss_lobatto(3, 101),
            &["'go'", "Gauss-Lobatto order 101", "maximum 100"],
        ),
        (
            "ends not increasing",
            GridSpec::radau(3, 3).with_segment_ends(vec![-1.0, 0.5, 0.0, 1.0]),
            &["'go'", "not strictly increasing", "index 2"],
        ),
        (
            "ends not spanning",
            GridSpec::radau(2, 3).with_segment_ends(vec![0.0, 0.5, 1.0]),
            &["'go'", "from 0 to 1", "starting at -1"],
        ),
        (
            "orders length",
            GridSpec::radau(3, 3).with_orders(vec![3, 3]),
            &["'go'", "2 segment orders", "3 segments"],
        ),
    ];
    for (case, grid, parts) in cases {
        names(case, &refused(case, traj(on(grid))), parts);
    }
}

/// The cart with a fault: a panic in `setup`, a panic in `compute`, or NaN from `compute`.
#[derive(Clone, Copy)]
enum Fault {
    SetupPanic,
    ComputePanic,
    NanOutput,
}

#[derive(Clone)]
struct Faulty(Fault);

impl Ode for Faulty {
    fn setup(&mut self, s: &mut AdSetup) {
        if let Fault::SetupPanic = self.0 {
            panic!("the user's setup failed");
        }
        Cart.setup(s);
    }
    fn compute<D: Scalar>(&self, i: &AdVals<D>, o: &mut AdValsMut<D>) {
        match self.0 {
            Fault::ComputePanic => panic!("the user's compute failed"),
            Fault::NanOutput => {
                o.set("xdot", i["v"][0]);
                o.set("vdot", i["u"][0] * D::from(f64::NAN));
            }
            _ => Cart.compute(i, o),
        }
    }
}

fn faulty(f: Fault) -> Trajectory {
    let mut ph = Phase::new("go", Faulty(f), GridSpec::radau(3, 3));
    ph.set_time_options(TimeOptions::new().fix_duration(true).duration(1.0));
    ph.add_state("x", StateOptions::new("xdot").fix_initial(true));
    ph.add_state("v", StateOptions::new("vdot").fix_initial(true));
    ph.add_control("u", ControlOptions::new().bounds(-1.0, 1.0));
    ph.add_objective("x", Loc::Final, -1.0);
    traj(ph)
}

#[test]
fn a_panic_in_the_odes_setup_is_an_error_naming_the_phase() {
    let msg = message(
        "setup panic",
        OptimalControlProblem::new(faulty(Fault::SetupPanic), DerivMode::Auto),
    );
    names(
        "setup panic",
        &msg,
        &["'go'", "setup", "the user's setup failed"],
    );
}

#[test]
fn a_panic_in_the_odes_compute_is_an_error_or_a_failed_status() {
    let r = OptimalControlProblem::new(faulty(Fault::ComputePanic), DerivMode::Auto).and_then(
        |mut p| {
            p.run_driver(&*default_solver(), &NlpSettings::default())
                .map(|r| r.solution.status)
        },
    );
    match r {
        Err(e) => names(
            "compute panic",
            &e.to_string(),
            &["the user's compute failed"],
        ),
        Ok(s) => assert_ne!(s, Status::Optimal, "a panicking ODE solved to {s:?}"),
    }
}

#[test]
fn an_ode_returning_nan_at_the_guess_is_not_solved() {
    let r =
        OptimalControlProblem::new(faulty(Fault::NanOutput), DerivMode::Auto).and_then(|mut p| {
            p.run_driver(&*default_solver(), &NlpSettings::default())
                .map(|r| r.solution.status)
        });
    match r {
        Err(e) => names("NaN output", &e.to_string(), &["NaN"]),
        Ok(s) => assert_ne!(s, Status::Optimal, "an ODE returning NaN solved to {s:?}"),
    }
}

#[test]
fn a_healthy_cart_on_a_good_grid_solves_to_the_closed_form() {
    // Maximize x(1) with |u| <= 1 from rest: u = 1 throughout, x(1) = 1/2.
    let mut p =
        OptimalControlProblem::new(traj(on(GridSpec::radau(3, 3))), DerivMode::Auto).unwrap();
    let r = p
        .run_driver(&*default_solver(), &NlpSettings::default())
        .unwrap();
    assert_eq!(r.solution.status, Status::Optimal);
    let x = p.final_value("go", "x").unwrap();
    assert!((x - 0.5).abs() < 1e-7, "x(1) = {x}");
}
