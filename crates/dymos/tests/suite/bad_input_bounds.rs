//! Bad bounds and scaling of constraints, objectives, parameters, linkages, states and
//! controls through the library (issue 14, "Bad input, found by trying"): NaN or infinite
//! values, lower > upper, `ref == ref0`, zero scalers and a parameter optimized with no
//! value are refused at set-up with a message naming the phase, the variable and the
//! option. (The time, state and control options of the brachistochrone have their own table
//! in `dymos-problems/tests/suite/validation.rs`; these are the rest.)
//!
//! Cases: 31 (constraints and objectives: 12; parameters: 7; linkages: 3; state and
//! control scaling: 5; polynomial controls: 4).

use crate::common;
use common::bad::{Cart, cart, names, refused, traj};
use dymos::prelude::*;

const NAN: f64 = f64::NAN;
const INF: f64 = f64::INFINITY;

type Edit = Box<dyn Fn(&mut Phase<Cart>)>;

fn check(cases: Vec<(&str, Edit, &[&str])>) -> usize {
    let n = cases.len();
    for (case, edit, parts) in cases {
        let mut ph = cart("go");
        edit(&mut ph);
        names(case, &refused(case, traj(ph)), parts);
    }
    n
}

#[test]
fn bad_constraint_and_objective_bounds_and_scaling_are_refused() {
    let cases: Vec<(&str, Edit, &[&str])> = vec![
        (
            "boundary NaN",
            Box::new(|p| {
                p.add_boundary_constraint("xdot", Loc::Final, Bound::lower(NAN), None);
            }),
            &["'go'", "'xdot'", "boundary constraint", "NaN"],
        ),
        (
            "boundary equals NaN",
            Box::new(|p| {
                p.add_boundary_constraint("u", Loc::Initial, Bound::equals(NAN), None);
            }),
            &["'go'", "'u'", "boundary constraint", "NaN"],
        ),
        (
            "boundary swapped",
            Box::new(|p| {
                p.add_boundary_constraint("u", Loc::Final, Bound::between(1.0, -1.0), None);
            }),
            &["'go'", "'u'", "lower 1 > upper -1", "swap"],
        ),
        (
            "boundary ref == ref0",
            Box::new(|p| {
                p.add_boundary_constraint("u", Loc::Final, Bound::upper(1.0).refs(2.0, 2.0), None);
            }),
            &["'go'", "'u'", "Bound::refs", "ref != ref0"],
        ),
        (
            "boundary scaler 0",
            Box::new(|p| {
                p.add_boundary_constraint(
                    "u",
                    Loc::Final,
                    Bound::upper(1.0).scaler(0.0, 0.0),
                    None,
                );
            }),
            &["'go'", "'u'", "Bound::scaler", "nonzero scaler"],
        ),
        (
            "path NaN",
            Box::new(|p| {
                p.add_path_constraint("v", Bound::between(0.0, NAN));
            }),
            &["'go'", "'v'", "path constraint", "NaN"],
        ),
        (
            "path swapped",
            Box::new(|p| {
                p.add_path_constraint("v", Bound::between(2.0, 0.0));
            }),
            &["'go'", "'v'", "path constraint", "swap"],
        ),
        (
            "path scaler inf",
            Box::new(|p| {
                p.add_path_constraint("v", Bound::upper(2.0).scaler(INF, 0.0));
            }),
            &["'go'", "'v'", "Bound::scaler", "finite"],
        ),
        (
            "path ref 0 (= ref0)",
            Box::new(|p| {
                p.add_path_constraint("xdot", Bound::upper(2.0).scaled(0.0));
            }),
            &["'go'", "'xdot'", "ref != ref0"],
        ),
        (
            "objective ref == ref0",
            Box::new(|p| {
                *p = objective(ObjectiveOptions::new().refs(3.0, 3.0));
            }),
            &["'go'", "'time'", "objective's scaling", "ref != ref0"],
        ),
        (
            "objective scaler 0",
            Box::new(|p| {
                *p = objective(ObjectiveOptions::new().scaler(0.0, 0.0));
            }),
            &["'go'", "'time'", "objective's scaling", "nonzero scaler"],
        ),
        (
            "objective scaler NaN",
            Box::new(|p| {
                *p = objective(ObjectiveOptions::new().scaler(NAN, 0.0));
            }),
            &["'go'", "'time'", "objective's scaling", "finite"],
        ),
    ];
    assert_eq!(check(cases), 12);
}

/// The cart phase with its objective (minimum time) scaled by `o`.
fn objective(o: ObjectiveOptions) -> Phase<Cart> {
    let mut ph = Phase::new("go", Cart, GridSpec::radau(3, 3));
    ph.set_time_options(TimeOptions::new().duration_bounds(0.1, 10.0).duration(1.0));
    ph.add_state("x", StateOptions::new("xdot").fix_initial(true));
    ph.add_state("v", StateOptions::new("vdot").fix_initial(true));
    ph.add_control("u", ControlOptions::new().bounds(-1.0, 1.0));
    ph.add_objective_with("time", Loc::Final, o);
    ph
}

#[test]
fn bad_parameter_options_are_refused() {
    let p = |o: ParameterOptions| -> Edit {
        Box::new(move |ph| {
            ph.add_parameter("k", o.clone());
        })
    };
    let cases: Vec<(&str, Edit, &[&str])> = vec![
        (
            "value NaN",
            p(ParameterOptions::new(&[NAN])),
            &["'go'", "'k'", "NaN"],
        ),
        (
            "bounds NaN",
            p(ParameterOptions::new(&[1.0]).optimize(NAN, 2.0)),
            &["'go'", "'k'", "NaN"],
        ),
        (
            "bounds swapped",
            p(ParameterOptions::new(&[1.0]).optimize(2.0, 0.0)),
            &["'go'", "'k'", "swap"],
        ),
        (
            "ref == ref0",
            p(ParameterOptions::new(&[1.0]).opt(true).refs(1.0, 1.0)),
            &["'go'", "'k'", "ref"],
        ),
        (
            "scaler 0",
            p(ParameterOptions::new(&[1.0]).opt(true).scaler(0.0, 0.0)),
            &["'go'", "'k'", "scaler"],
        ),
        (
            "opt without a value",
            p(ParameterOptions::new(&[]).opt(true)),
            &["'go'", "'k'", "value"],
        ),
        (
            "value inf",
            p(ParameterOptions::new(&[1.0, f64::NEG_INFINITY])),
            &["'go'", "'k'", "inf"],
        ),
    ];
    assert_eq!(check(cases), 7);
}

#[test]
fn bad_linkage_bounds_and_multipliers_are_refused() {
    let cases: Vec<(&str, LinkageConstraint, &[&str])> = vec![
        (
            "bound NaN",
            LinkageConstraint::continuity("a", "x", "b", "x").bound(Bound::equals(NAN)),
            &["'b'", "'x'", "linkage", "NaN"],
        ),
        (
            "bound swapped",
            LinkageConstraint::continuity("a", "x", "b", "x").bound(Bound::between(1.0, 0.0)),
            &["'b'", "'x'", "linkage", "swap"],
        ),
        (
            "multiplier NaN",
            LinkageConstraint::continuity("a", "x", "b", "x").mults(1.0, NAN),
            &["'b'", "'x'", "b_mult", "LinkageConstraint::mults"],
        ),
    ];
    let n = cases.len();
    for (case, link, parts) in cases {
        let mut t = Trajectory::new();
        t.add_phase(cart("a"));
        let mut b = Phase::new("b", Cart, GridSpec::radau(3, 3));
        b.set_time_options(TimeOptions::new().duration_bounds(0.1, 10.0).duration(1.0));
        b.add_state("x", StateOptions::new("xdot").units("m"));
        b.add_state("v", StateOptions::new("vdot").units("m/s"));
        b.add_control("u", ControlOptions::new().units("m/s**2"));
        t.add_phase(b);
        t.add_linkage_constraint(link);
        names(case, &refused(case, t), parts);
    }
    assert_eq!(n, 3);
}

#[test]
fn non_finite_state_and_control_scaling_is_refused() {
    let x = || StateOptions::new("xdot").fix_initial(true).fix_final(true);
    let state =
        |o: StateOptions| -> Edit { Box::new(move |p| *p.state_mut("x").unwrap() = o.clone()) };
    let cases: Vec<(&str, Edit, &[&str])> = vec![
        (
            "state ref inf",
            state(x().refs(0.0, INF)),
            &["'go'", "'x'", "'ref'", "finite"],
        ),
        (
            "state adder inf",
            state(x().scaler(1.0).adder(INF)),
            &["'go'", "'x'", "'adder'", "finite"],
        ),
        (
            "state scaler NaN",
            state(x().scaler(NAN)),
            &["'go'", "'x'", "'scaler'", "non-zero"],
        ),
        (
            "state ref 0 = ref0",
            state(x().refs(0.0, 0.0)),
            &["'go'", "'x'", "'ref'", "ref0"],
        ),
        (
            "control ref0 inf",
            Box::new(|p| {
                *p.control_mut("u").unwrap() = ControlOptions::new().refs(-INF, 1.0);
            }),
            &["'go'", "'u'", "'ref0'", "finite"],
        ),
    ];
    assert_eq!(check(cases), 5);
}

#[test]
fn bad_polynomial_control_options_are_refused() {
    let cases: Vec<(&str, PolynomialControlOptions, &[&str])> = vec![
        (
            "order 0",
            PolynomialControlOptions::new(0),
            &["'go'", "'u'", "order 0", "parameter"],
        ),
        (
            "bounds NaN",
            PolynomialControlOptions::new(3).bounds(NAN, 1.0),
            &["'go'", "'u'", "NaN"],
        ),
        (
            "bounds swapped",
            PolynomialControlOptions::new(3).bounds(1.0, -1.0),
            &["'go'", "'u'", "lower > upper"],
        ),
        (
            "ref == ref0",
            PolynomialControlOptions::new(3).refs(2.0, 2.0),
            &["'go'", "'u'", "ref != ref0"],
        ),
    ];
    let n = cases.len();
    for (case, o, parts) in cases {
        let mut ph = Phase::new("go", Cart, GridSpec::radau(3, 3));
        ph.set_time_options(TimeOptions::new().fix_duration(true).duration(1.0));
        ph.add_state("x", StateOptions::new("xdot").fix_initial(true));
        ph.add_state("v", StateOptions::new("vdot").fix_initial(true));
        ph.add_polynomial_control("u", o);
        ph.add_objective("x", Loc::Final, -1.0);
        names(case, &refused(case, traj(ph)), parts);
    }
    assert_eq!(n, 4);
}
