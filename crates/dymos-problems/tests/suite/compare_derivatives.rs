//! The paper's Table 2 on the length-constrained brachistochrone (Radau 50x3,
//! uncompressed): every derivative mode reaches the same optimum (t_f = 1.8768 s,
//! known-answers.md) with the same total Jacobian to 1e-8 relative; forward colored needs at
//! most the paper's 349 solves, bidirectional at most its 14.

use dymos_model::DerivMode;
use dymos_nlp::Status;
use dymos_problems::RunOptions;
use dymos_problems::length_constrained::compare;

#[test]
fn every_mode_agrees() {
    let rows = compare(&RunOptions::default()).unwrap();
    assert_eq!(rows.len(), 6);
    print!("{}", dymos_problems::compare::table(&rows));
    for r in &rows {
        assert_eq!(r.status, Status::Optimal, "{:?}", r.mode);
        assert!(
            (r.objective - 1.8768).abs() < 2e-3,
            "{:?}: {}",
            r.mode,
            r.objective
        );
        assert!(
            (r.objective - rows[0].objective).abs() < 1e-6,
            "{:?}",
            r.mode
        );
        assert!(r.max_rel_diff < 1e-8, "{:?}: {}", r.mode, r.max_rel_diff);
    }
    let by = |m: DerivMode| rows.iter().find(|r| r.mode == m).unwrap();
    // Uncolored: one solve per design variable (746) or per constraint row plus objective.
    assert_eq!(by(DerivMode::FwdUncolored).colors.0, 746);
    assert!(by(DerivMode::Fwd).colors.0 <= 349);
    let bi = by(DerivMode::Bidirectional).colors;
    assert!(bi.0 + bi.1 <= 14, "{bi:?}");
}
