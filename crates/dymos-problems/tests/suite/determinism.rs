//! The same problem set up twice gives the same NLP, entry for entry, and the same solve,
//! bit for bit. (The exact Hessian's structure once followed the iteration order of std's
//! randomized hash maps, so the backend's KKT matrix, and with it the iteration count,
//! changed from one run to the next: energy-climb took 28 or 37 iterations.)

use dymos::grid::{GridSpec, Transcription};
use dymos_model::DerivMode;
use dymos_nlp::{Nlp, NlpSettings, default_solver};

/// A sparsity structure: `(row, column)` entries in the NLP's order.
type Entries = Vec<(usize, usize)>;

fn structures(oc: &mut dymos::OptimalControlProblem) -> (Entries, Entries) {
    let nlp = oc.problem_mut().nlp().unwrap();
    (
        nlp.jacobian_structure(),
        nlp.hessian_structure().expect("an exact Hessian"),
    )
}

#[test]
fn two_setups_give_the_same_nlp_and_the_same_solve() {
    let build = || {
        dymos_problems::energy_climb::problem(
            GridSpec::new(Transcription::Radau, 50, 3),
            DerivMode::Auto,
        )
        .unwrap()
    };
    let (mut a, mut b) = (build(), build());
    let (sa, sb) = (structures(&mut a), structures(&mut b));
    let differ = |x: &[(usize, usize)], y: &[(usize, usize)]| {
        x.len() != y.len() || x.iter().zip(y).any(|(a, b)| a != b)
    };
    assert!(!differ(&sa.0, &sb.0), "the Jacobian structures differ");
    assert!(!differ(&sa.1, &sb.1), "the Hessian structures differ");
    let settings = NlpSettings::default();
    let ra = a.run_driver(&*default_solver(), &settings).unwrap();
    let rb = b.run_driver(&*default_solver(), &settings).unwrap();
    assert_eq!(ra.solution.iterations, rb.solution.iterations);
    assert_eq!(
        ra.solution.objective.to_bits(),
        rb.solution.objective.to_bits()
    );
}
