//! Helpers shared by the derivative checks of the transcription tests.

use dymos::OptimalControlProblem;

/// Every design variable moved to a deterministic pseudo-random point near the guess.
pub fn move_to_random_point(p: &mut OptimalControlProblem) {
    let (names, _) = p.problem().nlp_names().unwrap();
    let names: Vec<(String, usize)> = names.to_vec();
    let mut seed = 12345u64;
    let mut next = || {
        seed = seed
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        ((seed >> 33) as f64 / (1u64 << 31) as f64) - 0.5
    };
    let mut vars: Vec<String> = names.iter().map(|n| n.0.clone()).collect();
    vars.dedup();
    for var in vars {
        let mut v = p.problem().get_val(&var).unwrap();
        for (_, k) in names.iter().filter(|n| n.0 == var) {
            v[*k] *= 1.0 + 0.1 * next();
            v[*k] += 0.05 * next();
        }
        p.problem_mut().set_val(&var, &v).unwrap();
    }
}
