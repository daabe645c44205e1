//! pounce refuses some options only when the solve starts (after accepting each one as it
//! was set); the error must still name the option and carry pounce's reason.
#![cfg(feature = "pounce")]

use dymos_nlp::{
    NlpError, NlpSettings, NlpSolver, OptionValue, PounceSolver, test_problems::Hs071,
};

fn refusal(name: &str, value: &str) -> (String, String) {
    let settings = NlpSettings {
        options: vec![
            ("mu_strategy".into(), OptionValue::Str("adaptive".into())),
            (name.into(), OptionValue::Str(value.into())),
        ],
        ..NlpSettings::default()
    };
    match PounceSolver.solve(&mut Hs071, &settings) {
        Err(NlpError::InvalidSetting { name, reason }) => (name, reason),
        Err(e) => panic!("{name}={value}: another error: {e}"),
        Ok(sol) => panic!("{name}={value}: solved ({})", sol.status),
    }
}

#[test]
fn an_unimplemented_linear_solver_is_named_with_the_reason() {
    // `mumps` is in the option's registered list (so setting it succeeds) but pounce
    // implements only FERAL and MA57.
    let (name, reason) = refusal("linear_solver", "mumps");
    assert_eq!(name, "linear_solver");
    assert!(
        reason.contains("mumps") && reason.contains("not implemented"),
        "{reason}"
    );
}

#[test]
fn an_unimplemented_option_value_is_named_with_the_reason() {
    // A registered value of an option pounce reads, whose mode it does not implement.
    let (name, reason) = refusal("bound_mult_init_method", "mu-based");
    assert_eq!(name, "bound_mult_init_method");
    assert!(
        reason.contains("bound_mult_init_method=mu-based"),
        "{reason}"
    );
}

#[test]
fn an_unknown_option_is_named() {
    let (name, reason) = refusal("foo", "bar");
    assert_eq!(name, "foo");
    assert!(reason.contains("Unknown option"), "{reason}");
}
