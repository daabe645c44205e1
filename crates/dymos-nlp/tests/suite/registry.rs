//! The backend registry.
#![cfg(any(feature = "pounce", feature = "ripopt", feature = "ipopt"))]

use dymos_nlp::test_problems::{Brachistochrone, Hs071};
use dymos_nlp::{
    DEFAULT_SOLVER, NlpError, NlpSettings, available_solvers, default_solver, solver_by_name,
};

#[test]
fn available_lists_compiled_backends_default_first() {
    let names = available_solvers();
    assert_eq!(names[0], DEFAULT_SOLVER);
    assert_eq!(names.contains(&"pounce"), cfg!(feature = "pounce"));
    assert_eq!(names.contains(&"ripopt"), cfg!(feature = "ripopt"));
    assert_eq!(names.contains(&"ipopt"), cfg!(feature = "ipopt"));
    for n in &names {
        assert_eq!(solver_by_name(n).unwrap().name(), *n);
    }
}

#[test]
fn lookup_is_case_insensitive_and_knows_default() {
    let first = available_solvers()[0];
    assert_eq!(solver_by_name(&first.to_uppercase()).unwrap().name(), first);
    assert_eq!(solver_by_name("default").unwrap().name(), DEFAULT_SOLVER);
    assert_eq!(solver_by_name("auto").unwrap().name(), DEFAULT_SOLVER);
    assert_eq!(default_solver().name(), DEFAULT_SOLVER);
}

#[test]
fn unknown_backend_is_an_error() {
    match solver_by_name("snopt") {
        Err(NlpError::UnknownSolver { name, available }) => {
            assert_eq!(name, "snopt");
            assert!(available.contains(available_solvers()[0]));
        }
        Err(e) => panic!("wrong error {e}"),
        Ok(_) => panic!("snopt is not a backend"),
    }
    #[cfg(not(feature = "ipopt"))]
    assert!(solver_by_name("ipopt").is_err());
}

#[test]
fn default_solves_hs071() {
    let sol = default_solver()
        .solve(&mut Hs071, &NlpSettings::default())
        .unwrap();
    assert!(sol.status.is_success());
}

/// All compiled-in backends find the same transcribed optimum.
#[test]
fn backends_agree_on_brachistochrone() {
    let mut tfs = Vec::new();
    for name in available_solvers() {
        let mut p = Brachistochrone::new(60);
        let sol = solver_by_name(name)
            .unwrap()
            .solve(&mut p, &NlpSettings::default())
            .unwrap();
        assert!(sol.status.is_success(), "{name}: {}", sol.status);
        tfs.push((name, sol.objective));
    }
    let (_, tf0) = tfs[0];
    for (name, tf) in &tfs {
        assert!(
            (tf - tf0).abs() <= 1e-6 * tf0,
            "{name}: tf = {tf} vs {tf0} ({tfs:?})"
        );
    }
}
