//! Unknown and duplicate names, and indices out of range, through the library (issue 14,
//! "Bad input, found by trying"): each is refused at set-up with a message naming the
//! phase, the variable or the name that is wrong, and the fix.
//!
//! Cases: 23 (unknown names: 10; duplicates: 6; indices and sizes: 4; linkages of
//! incompatible units and shapes: 2; a second objective on time: 1).

use crate::common;
use common::bad::{Cart, cart, names, planar, refused, traj};
use dymos::prelude::*;

type Case = (
    &'static str,
    Box<dyn Fn() -> Trajectory>,
    &'static [&'static str],
);

fn run_table(cases: Vec<Case>) -> usize {
    let n = cases.len();
    for (case, make, parts) in cases {
        let msg = refused(case, make());
        names(case, &msg, parts);
    }
    n
}

fn with(edit: impl Fn(&mut Phase<Cart>) + 'static) -> Box<dyn Fn() -> Trajectory> {
    Box::new(move || {
        let mut ph = cart("go");
        edit(&mut ph);
        traj(ph)
    })
}

/// Two cart phases `a` then `b`, edited by `edit`.
fn two(edit: impl Fn(&mut Trajectory) + 'static) -> Box<dyn Fn() -> Trajectory> {
    Box::new(move || {
        let mut t = Trajectory::new();
        t.add_phase(cart("a"));
        t.add_phase(free_start("b"));
        edit(&mut t);
        t
    })
}

/// A cart phase whose start (time and states) is free, to be linked to another's end, and
/// with no objective of its own.
fn free_start(name: &str) -> Phase<Cart> {
    let mut b = Phase::new(name, Cart, GridSpec::radau(5, 3));
    b.set_time_options(TimeOptions::new().duration_bounds(0.1, 10.0).duration(1.0));
    b.add_state("x", StateOptions::new("xdot").units("m").fix_final(true));
    b.add_state("v", StateOptions::new("vdot").units("m/s").fix_final(true));
    b.add_control("u", ControlOptions::new().units("m/s**2").bounds(-1.0, 1.0));
    b
}

#[test]
fn unknown_names_are_refused_by_name() {
    let cases: Vec<Case> = vec![
        (
            "rate source",
            with(|p| {
                p.add_state("y", StateOptions::new("ydot"));
            }),
            &["'go'", "'y'", "rate source 'ydot'", "xdot, vdot"],
        ),
        (
            "boundary constraint",
            with(|p| {
                p.add_boundary_constraint("speed", Loc::Final, Bound::upper(1.0), None);
            }),
            &["'go'", "'speed'"],
        ),
        (
            "path constraint",
            with(|p| {
                p.add_path_constraint("accel", Bound::upper(1.0));
            }),
            &["'go'", "'accel'"],
        ),
        (
            "objective",
            Box::new(|| {
                let mut ph = cart("go");
                ph.add_objective("tme", Loc::Final, 1.0);
                traj(ph)
            }),
            &["'go'", "'tme'"],
        ),
        (
            "control target",
            with(|p| {
                *p.control_mut("u").unwrap() = ControlOptions::new().targets(&["acc"]);
            }),
            &["'go'", "'u'", "'targets'", "'acc'", "v, u"],
        ),
        (
            "linkage phase",
            two(|t| {
                t.link_phases(&["a", "c"], &["x"]);
            }),
            &["'c'", "link_phases", "its phases: a, b"],
        ),
        (
            "linkage variable",
            two(|t| {
                t.link_phases(&["a", "b"], &["y"]);
            }),
            &["'y'"],
        ),
        (
            "linkage constraint phase",
            two(|t| {
                t.add_linkage_constraint(LinkageConstraint::continuity("a", "x", "bb", "x"));
            }),
            &["'bb'", "add_linkage_constraint", "its phases: a, b"],
        ),
        (
            "linkage constraint variable",
            two(|t| {
                t.add_linkage_constraint(LinkageConstraint::continuity("a", "x", "b", "xx"));
            }),
            &["'b'", "'xx'"],
        ),
        (
            "ode input without a source",
            Box::new(|| {
                let mut ph = Phase::new("go", Cart, GridSpec::radau(3, 3));
                ph.add_state("x", StateOptions::new("xdot").fix_initial(true));
                ph.add_state("v", StateOptions::new("vdot").fix_initial(true));
                ph.add_objective("x", Loc::Final, -1.0);
                traj(ph)
            }),
            &["'go'", "'u'", "add a parameter"],
        ),
    ];
    assert_eq!(run_table(cases), 10);
}

#[test]
fn duplicate_names_are_refused_by_name() {
    let cases: Vec<Case> = vec![
        (
            "state twice",
            with(|p| {
                p.add_state("x", StateOptions::new("xdot"));
            }),
            &["'go'", "'x'", "twice"],
        ),
        (
            "control twice",
            with(|p| {
                p.add_control("u", ControlOptions::new());
            }),
            &["'go'", "'u'", "twice"],
        ),
        (
            "parameter named as a control",
            with(|p| {
                p.add_parameter("u", ParameterOptions::new(&[1.0]));
            }),
            &["'go'", "'u'", "twice"],
        ),
        (
            "parameter twice",
            with(|p| {
                p.add_parameter("k", ParameterOptions::new(&[1.0]));
                p.add_parameter("k", ParameterOptions::new(&[2.0]));
            }),
            &["'go'", "'k'", "twice"],
        ),
        (
            "state named time",
            with(|p| {
                p.add_state("time", StateOptions::new("xdot"));
            }),
            &["'go'", "'time'", "twice"],
        ),
        (
            "phase twice",
            Box::new(|| {
                let mut t = Trajectory::new();
                t.add_phase(cart("go"));
                t.add_phase(cart("go"));
                t
            }),
            &["'go'", "share this name", "rename"],
        ),
    ];
    assert_eq!(run_table(cases), 6);
}

#[test]
fn indices_out_of_range_on_a_shaped_variable_are_refused() {
    let cases: Vec<Case> = vec![
        (
            "boundary constraint index",
            Box::new(|| {
                let mut ph = planar("fly");
                ph.add_boundary_constraint("r", Loc::Final, Bound::upper(0.5), Some(2));
                traj(ph)
            }),
            &["'fly'", "'r'", "index 2"],
        ),
        (
            "path constraint indices",
            Box::new(|| {
                let mut ph = planar("fly");
                ph.add_path_constraint("w", Bound::upper(0.5).indices(&[0, 5]));
                traj(ph)
            }),
            &["'fly'", "'w'", "5"],
        ),
        (
            "objective index",
            Box::new(|| {
                let mut ph = planar("fly");
                ph.add_objective_with("r", Loc::Final, ObjectiveOptions::new().index(3));
                traj(ph)
            }),
            &["'fly'", "'r'", "3"],
        ),
        (
            "guess of the wrong size",
            Box::new(|| {
                let mut ph = planar("fly");
                ph.set_linear_guess("r", &[0.0], &[1.0]);
                traj(ph)
            }),
            &["'fly'", "'r'", "2"],
        ),
    ];
    assert_eq!(run_table(cases), 4);
}

#[test]
fn linkages_of_incompatible_variables_are_refused() {
    let cases: Vec<Case> = vec![
        (
            "units",
            Box::new(|| {
                let mut t = Trajectory::new();
                t.add_phase(cart("a"));
                t.add_phase(free_start("b"));
                t.add_linkage_constraint(LinkageConstraint::continuity("a", "x", "b", "v"));
                t
            }),
            &["'a'", "'x'", "'b'", "'v'", "units"],
        ),
        (
            "shapes",
            Box::new(|| {
                let mut t = Trajectory::new();
                let mut a = planar("a");
                a.add_state("x", StateOptions::new("time"));
                t.add_phase(a);
                t.add_phase(planar("b"));
                t.add_linkage_constraint(LinkageConstraint::continuity("a", "x", "b", "r"));
                t
            }),
            &["'a'", "'x'", "'b'", "'r'", "size"],
        ),
    ];
    assert_eq!(run_table(cases), 2);
}

#[test]
fn a_second_objective_on_time_names_time_not_its_internal_path() {
    let mut t = Trajectory::new();
    t.add_phase(cart("a"));
    t.add_phase(cart("b"));
    let msg = refused("two objectives", t);
    names(
        "two objectives",
        &msg,
        &[
            "phase 'b'",
            "variable 'time'",
            "second objective",
            "remove one",
        ],
    );
    assert!(!msg.contains("variable 't'"), "{msg}");
}
