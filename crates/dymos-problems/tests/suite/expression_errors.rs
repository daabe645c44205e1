//! Phase expressions (`"q = 0.5 * v**2"` in constraints, the objective and the timeseries):
//! the derivatives of a problem that uses them against finite differences (totals in every
//! mode, the components' partials, the exact Hessian), and every mistake refused with a
//! typed error naming the phase, the expression and the fix.

use dymos::grid::{GridSpec, Transcription};
use dymos::{Bound, DymosError, ExpressionProblem, Loc, OptimalControlProblem, Phase, Trajectory};
use dymos_model::DerivMode;
use dymos_problems::brachistochrone::{BrachistochroneOde, phase, problem_of};

const BOTH: [Transcription; 2] = [Transcription::Radau, Transcription::GaussLobatto];

/// The brachistochrone with expressions in a boundary constraint and two path constraints,
/// one reading a parameter, a control rate, `time_phase`, ODE outputs and the other
/// quantity.
fn with_expressions(t: Transcription, mode: DerivMode) -> OptimalControlProblem {
    let mut ph = phase(GridSpec::new(t, 3, 3));
    ph.add_boundary_constraint("r = sqrt(x**2 + y**2)", Loc::Final, Bound::lower(1.0), None);
    ph.add_path_constraint("q = 0.5 * v**2 * sin(theta * pi / 180)", Bound::upper(80.0));
    ph.add_path_constraint(
        "w = g * theta_rate + time_phase * q + xdot * vdot",
        Bound::upper(1e4),
    );
    let mut p = problem_of(ph, mode).unwrap();
    // Away from the guess's straight lines, so that second derivatives are not zero.
    p.set_linear_guess("phase0", "v", &[1.0], &[9.0]).unwrap();
    p.problem_mut().run_model().unwrap();
    p
}

#[test]
fn derivatives_match_finite_differences() {
    for t in BOTH {
        for mode in [DerivMode::Fwd, DerivMode::Rev] {
            let mut oc = with_expressions(t, mode);
            let c = oc.problem_mut().check_totals(1e-6).unwrap();
            assert!(c.max_rel_err < 1e-5, "{t:?} {mode:?}: {}", c.max_rel_err);
        }
        let mut oc = with_expressions(t, DerivMode::Auto);
        let p = oc.problem_mut();
        let c = p.check_partials(1e-6).unwrap();
        assert!(c.worst_rel() < 1e-6, "{t:?}: {c}");
        let m = p.nlp_size().unwrap().1;
        let lambda: Vec<f64> = (0..m).map(|k| ((k * 7 % 11) as f64 - 5.0) / 5.0).collect();
        let h = p.check_hessian(1.0, &lambda, 1e-5).unwrap();
        assert!(h.max_rel_err < 1e-6, "{t:?}: {}", h.max_rel_err);
    }
}

/// The error of building a problem of this phase.
fn refused(ph: Phase<BrachistochroneOde>) -> DymosError {
    let mut traj = Trajectory::new();
    traj.add_phase(ph);
    OptimalControlProblem::new(traj, DerivMode::Auto)
        .err()
        .expect("the problem should be refused")
}

/// The expression problem of the error, after checking that the message names the phase
/// and the expression.
fn problem(e: DymosError, expression: &str) -> ExpressionProblem {
    let msg = e.to_string();
    assert!(msg.contains("phase 'phase0'"), "{msg}");
    assert!(msg.contains(&format!("'{expression}'")), "{msg}");
    match e {
        DymosError::PhaseExpression {
            phase, problem: p, ..
        } => {
            assert_eq!(phase, "phase0");
            *p
        }
        other => panic!("not an expression error: {other}"),
    }
}

fn brachistochrone() -> Phase<BrachistochroneOde> {
    phase(GridSpec::new(Transcription::Radau, 3, 3))
}

#[test]
fn an_unknown_name_is_refused_with_the_nearest_names() {
    let mut ph = brachistochrone();
    ph.add_path_constraint("c = v / sin(thta)", Bound::upper(1.0));
    let e = refused(ph);
    let msg = e.to_string();
    match problem(e, "c = v / sin(thta)") {
        ExpressionProblem::UnknownName { name, nearest } => {
            assert_eq!(name, "thta");
            assert_eq!(
                nearest.first().map(String::as_str),
                Some("theta"),
                "{nearest:?}"
            );
        }
        p => panic!("{p:?}"),
    }
    assert!(
        msg.contains("nearest: 'theta'") && msg.contains("fix the name"),
        "{msg}"
    );
}

#[test]
fn a_syntax_error_gives_its_column_in_the_whole_equation() {
    let mut ph = brachistochrone();
    ph.add_timeseries_output("q = 0.5 * * v", None);
    let e = refused(ph);
    let msg = e.to_string();
    match problem(e, "q = 0.5 * * v") {
        // The second `*` is the 11th character of the equation.
        ExpressionProblem::Parse(err) => assert_eq!((err.line, err.column), (1, 11), "{msg}"),
        p => panic!("{p:?}"),
    }
    assert!(
        msg.contains("column 11") && msg.contains("fix the expression"),
        "{msg}"
    );
}

#[test]
fn a_quantity_named_like_a_variable_is_refused() {
    for (eq, kind) in [
        ("v = 2 * x", "a state"),
        ("theta = 1", "a control"),
        ("theta_rate = 1", "a control rate"),
        ("g = 9.8", "a parameter"),
        ("xdot = v", "an ODE output"),
        ("time = 2", "the time"),
        ("t_duration = 2", "a time variable"),
    ] {
        let mut ph = brachistochrone();
        ph.add_timeseries_output(eq, None);
        let e = refused(ph);
        let msg = e.to_string();
        match problem(e, eq) {
            ExpressionProblem::Collides { with, .. } => assert_eq!(with, kind),
            p => panic!("{p:?}"),
        }
        assert!(msg.contains("give the quantity another name"), "{msg}");
    }
}

#[test]
fn one_name_with_two_expressions_is_refused() {
    let mut ph = brachistochrone();
    ph.add_path_constraint("q = v**2", Bound::upper(100.0));
    ph.add_timeseries_output("q = 2 * v", None);
    match problem(refused(ph), "q = 2 * v") {
        ExpressionProblem::Redefined { name, other } => {
            assert_eq!((name.as_str(), other.as_str()), ("q", "q = v**2"));
        }
        p => panic!("{p:?}"),
    }
    // The same expression twice (spacing aside) is one quantity: accepted.
    let mut ph = brachistochrone();
    ph.add_path_constraint("q = v**2", Bound::upper(100.0));
    ph.add_timeseries_output("q = v ** 2", Some("m**2/s**2"));
    let mut traj = Trajectory::new();
    traj.add_phase(ph);
    assert!(OptimalControlProblem::new(traj, DerivMode::Auto).is_ok());
}

#[test]
fn other_mistakes_are_refused_by_kind() {
    // What to add to the phase, the expression the error names, its kind, the fix.
    type Add = fn(&mut Phase<BrachistochroneOde>);
    type Kind = fn(&ExpressionProblem) -> bool;
    let cases: [(Add, &str, Kind, &str); 8] = [
        (
            |p| {
                p.add_path_constraint("v / sin(theta)", Bound::upper(1.0));
            },
            "v / sin(theta)",
            |e| matches!(e, ExpressionProblem::NotAnEquation),
            "write it as an equation 'name = expression'",
        ),
        (
            |p| {
                p.add_timeseries_output("a = b + 1", None);
                p.add_timeseries_output("b = 2 * a", None);
            },
            "a = b + 1",
            |e| matches!(e, ExpressionProblem::Cycle { names } if names.len() == 2),
            "read each other in a cycle",
        ),
        (
            |p| {
                p.add_timeseries_output("q = v**2", Some("m**2/s**2"));
                p.add_timeseries_output("q = v**2", Some("ft**2/s**2"));
            },
            "q = v**2",
            |e| matches!(e, ExpressionProblem::UnitsConflict { .. }),
            "give one unit",
        ),
        (
            |p| {
                p.add_timeseries_output("q = v**2", Some("furlongz"));
            },
            "q = v**2",
            |e| matches!(e, ExpressionProblem::BadUnits { .. }),
            "fix the units",
        ),
        (
            |p| {
                p.add_timeseries_output("vv", None);
            },
            "vv",
            |e| matches!(e, ExpressionProblem::UnknownName { nearest, .. } if nearest[0] == "v"),
            "nearest: 'v'",
        ),
        (
            |p| {
                p.add_timeseries_output("v", Some("ft/s"));
            },
            "v",
            |e| matches!(e, ExpressionProblem::PlainUnits { .. }),
            "drop the units",
        ),
        (
            |p| {
                p.add_timeseries_output("2q = v", None);
            },
            "2q = v",
            |e| matches!(e, ExpressionProblem::NotAName { lhs } if lhs == "2q"),
            "write the equation as 'name = expression'",
        ),
        (
            |p| {
                p.add_path_constraint("s = sqrt(", Bound::upper(1.0));
            },
            "s = sqrt(",
            |e| matches!(e, ExpressionProblem::Parse(_)),
            "fix the expression",
        ),
    ];
    for (add, expression, kind, fix) in cases {
        let mut ph = brachistochrone();
        add(&mut ph);
        let e = refused(ph);
        let msg = e.to_string();
        assert!(msg.contains(fix), "{msg}");
        let p = problem(e, expression);
        assert!(kind(&p), "{expression}: {p:?}");
    }
}

/// An expression is not linear in the design variables: `Bound::linear` is refused.
#[test]
fn a_linear_expression_constraint_is_refused() {
    let mut ph = brachistochrone();
    ph.add_boundary_constraint("r = x + y", Loc::Final, Bound::upper(20.0).linear(), None);
    let msg = refused(ph).to_string();
    assert!(
        msg.contains("'r'") && msg.contains("drop Bound::linear"),
        "{msg}"
    );
}

/// An expression that is not finite where it is evaluated is an evaluation error naming
/// the quantity and the node, not a panic and not a NaN handed to the solver.
#[test]
fn a_non_finite_expression_is_reported_with_its_node() {
    let mut ph = brachistochrone();
    ph.add_timeseries_output("bad = sqrt(x - 100)", None);
    let mut p = problem_of(ph, DerivMode::Auto).unwrap();
    let msg = p.problem_mut().run_model().unwrap_err().to_string();
    assert!(msg.contains("'bad'") && msg.contains("node 0"), "{msg}");
}
