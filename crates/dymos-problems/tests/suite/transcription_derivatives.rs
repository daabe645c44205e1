//! The transcribed problem's derivatives: totals against finite differences of the converged
//! model, in every derivative mode, and the exact Hessian of the Lagrangian.

use dymos::grid::{GridSpec, Transcription};
use dymos_model::DerivMode;
use dymos_problems::brachistochrone::problem;

#[test]
fn radau_totals_match_finite_differences_in_every_mode() {
    let mut reference: Option<Vec<Vec<f64>>> = None;
    for mode in [
        DerivMode::Fwd,
        DerivMode::Rev,
        DerivMode::Bidirectional,
        DerivMode::Auto,
    ] {
        let mut oc = problem(GridSpec::new(Transcription::Radau, 4, 3), mode).unwrap();
        let p = oc.problem_mut();
        p.run_model().unwrap();
        let c = p.check_totals(1e-6).unwrap();
        assert!(c.max_rel_err < 1e-5, "{mode:?}: {}", c.max_rel_err);
        if let Some(r) = &reference {
            for (a, b) in c.computed.iter().flatten().zip(r.iter().flatten()) {
                assert!(
                    (a - b).abs() <= 1e-8 * b.abs().max(1.0),
                    "{mode:?}: {a} vs {b}"
                );
            }
        } else {
            reference = Some(c.computed);
        }
    }
}

#[test]
fn radau_exact_hessian_matches_finite_differences() {
    let mut oc = problem(GridSpec::new(Transcription::Radau, 3, 3), DerivMode::Auto).unwrap();
    let p = oc.problem_mut();
    p.run_model().unwrap();
    let m = p.nlp_size().unwrap().1;
    let lambda: Vec<f64> = (0..m).map(|k| ((k * 7 % 11) as f64 - 5.0) / 5.0).collect();
    let c = p.check_hessian(1.0, &lambda, 1e-5).unwrap();
    assert!(c.max_rel_err < 1e-6, "{}", c.max_rel_err);
}

#[test]
fn radau_component_partials_match_finite_differences() {
    let mut oc = problem(GridSpec::new(Transcription::Radau, 3, 3), DerivMode::Auto).unwrap();
    let p = oc.problem_mut();
    p.run_model().unwrap();
    let c = p.check_partials(1e-6).unwrap();
    assert!(c.worst_rel() < 1e-6, "{c}");
}
