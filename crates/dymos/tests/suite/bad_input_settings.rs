//! Bad solver settings through the library (issue 14, "Bad input, found by trying"): a
//! non-finite or non-positive tolerance, a NaN time limit, a NaN backend option, an unknown
//! backend; each is an error naming the setting, never a solve with it. An integer for a
//! numeric backend option is that number, and solves to the closed form.
//!
//! Cases: 7 (refused: 6; accepted: 1).

use crate::common;
use common::bad::{Cart, message, names, traj};
use dymos::nlp::OptionValue;
use dymos::prelude::*;

/// Maximize x(1) of the cart from rest with |u| <= 1 on [0, 1]: u = 1, x(1) = 1/2.
fn far() -> OptimalControlProblem {
    let mut ph = Phase::new("go", Cart, GridSpec::radau(3, 3));
    ph.set_time_options(TimeOptions::new().fix_duration(true).duration(1.0));
    ph.add_state("x", StateOptions::new("xdot").fix_initial(true));
    ph.add_state("v", StateOptions::new("vdot").fix_initial(true));
    ph.add_control("u", ControlOptions::new().bounds(-1.0, 1.0));
    ph.add_objective("x", Loc::Final, -1.0);
    OptimalControlProblem::new(traj(ph), DerivMode::Auto).unwrap()
}

fn solve(s: &NlpSettings) -> Result<(Status, f64), DymosError> {
    let mut p = far();
    let r = p.run_driver(&*default_solver(), s)?;
    Ok((r.solution.status, p.final_value("go", "x")?))
}

#[test]
fn bad_solver_settings_are_refused_naming_the_setting() {
    type Edit = Box<dyn Fn(&mut NlpSettings)>;
    let cases: Vec<(&str, Edit, &[&str])> = vec![
        ("tol NaN", Box::new(|s| s.tol = f64::NAN), &["tol", "NaN"]),
        ("tol negative", Box::new(|s| s.tol = -1.0), &["tol", "-1"]),
        ("tol 0", Box::new(|s| s.tol = 0.0), &["tol", "0"]),
        (
            "wall time NaN",
            Box::new(|s| s.max_wall_time_s = Some(f64::NAN)),
            &["max_wall_time", "NaN"],
        ),
        (
            "option NaN",
            Box::new(|s| {
                s.options
                    .push(("mu_init".into(), OptionValue::Num(f64::NAN)))
            }),
            &["mu_init", "NaN"],
        ),
    ];
    for (case, edit, parts) in cases {
        let mut s = NlpSettings::default();
        edit(&mut s);
        let r = solve(&s);
        if let Ok((status, x)) = &r {
            panic!("{case}: solved with it ({status:?}, x(1) = {x})");
        }
        names(case, &message(case, r), parts);
    }
    // An unknown backend is named, with the ones there are.
    let settings = RunSettings::new().solver("nosuch");
    let msg = message("unknown solver", run_problem(&mut far(), &settings));
    names("unknown solver", &msg, &["'nosuch'", "pounce"]);
}

#[test]
fn an_integer_for_a_numeric_backend_option_solves() {
    let s = NlpSettings {
        options: vec![("mu_init".into(), OptionValue::Int(1))],
        ..NlpSettings::default()
    };
    let (status, x) = solve(&s).unwrap();
    assert_eq!(status, Status::Optimal);
    assert!((x - 0.5).abs() < 1e-7, "x(1) = {x}");
}
