//! The registry of compiled-in backends: look one up by name, or take the default.

use crate::{Nlp, NlpError, NlpSettings, NlpSolution, NlpSolver};

/// The name of the default backend (used when nothing else is asked for), chosen from
/// the benchmark in `BENCH_NOTES.md` (also in the crate docs): pounce-rs. On the banded
/// collocation problem it is 2.1-2.4x faster than ripopt at 1e3-1e4 variables with the
/// default settings and 2.6-4.9x faster at every size with `mu_strategy = adaptive`; it
/// takes IPOPT's iterates (same iteration counts as system IPOPT), and it reports
/// infeasibility where ripopt 0.8.2 runs to the iteration limit. Its weak spot is IPOPT's
/// own: with the default monotone barrier update it needs ~100 iterations at 1e5
/// variables (ripopt: 32), so ripopt is 3.1x faster there unless `mu_strategy = adaptive`
/// is set.
///
/// When the default backend's feature is off, [`default_solver`] falls back to the
/// first entry of [`available_solvers`].
pub const DEFAULT_SOLVER: &str = "pounce";

/// Every backend that could exist, in preference order after the default, and whether
/// it is compiled in.
const ALL: &[(&str, bool)] = &[
    ("pounce", cfg!(feature = "pounce")),
    ("ripopt", cfg!(feature = "ripopt")),
    ("ipopt", cfg!(feature = "ipopt")),
];

/// The names of the compiled-in backends, the default first.
///
/// ```
/// let names = dymos_nlp::available_solvers();
/// assert!(names.contains(&"pounce") && names.contains(&"ripopt"));
/// assert_eq!(names[0], dymos_nlp::DEFAULT_SOLVER);
/// ```
pub fn available_solvers() -> Vec<&'static str> {
    let compiled = |name: &str| ALL.iter().any(|&(n, on)| on && n == name);
    let mut names: Vec<&'static str> = Vec::new();
    if compiled(DEFAULT_SOLVER) {
        names.push(DEFAULT_SOLVER);
    }
    for &(n, on) in ALL {
        if on && !names.contains(&n) {
            names.push(n);
        }
    }
    names
}

/// The backend called `name` (`"pounce"`, `"ripopt"`, `"ipopt"`; case-insensitive;
/// `"default"` and `"auto"` mean [`DEFAULT_SOLVER`]).
///
/// # Errors
/// [`NlpError::UnknownSolver`] when no backend of that name is compiled in.
///
/// ```
/// let s = dymos_nlp::solver_by_name("pounce").unwrap();
/// assert_eq!(s.name(), "pounce");
/// assert!(dymos_nlp::solver_by_name("snopt").is_err());
/// ```
pub fn solver_by_name(name: &str) -> Result<Box<dyn NlpSolver>, NlpError> {
    let lower = name.trim().to_ascii_lowercase();
    let wanted = match lower.as_str() {
        "default" | "auto" => DEFAULT_SOLVER,
        other => other,
    };
    match wanted {
        #[cfg(feature = "pounce")]
        "pounce" | "pounce-rs" => Ok(Box::new(crate::backends::PounceSolver)),
        #[cfg(feature = "ripopt")]
        "ripopt" => Ok(Box::new(crate::backends::RipoptSolver)),
        #[cfg(feature = "ipopt")]
        "ipopt" => Ok(Box::new(crate::backends::IpoptSolver)),
        _ => Err(NlpError::UnknownSolver {
            name: name.to_string(),
            available: available_solvers().join(", "),
        }),
    }
}

/// The default backend ([`DEFAULT_SOLVER`], or the first compiled-in one). With no
/// backend compiled in, a stand-in whose `solve` returns [`NlpError::UnknownSolver`].
///
/// ```
/// use dymos_nlp::{default_solver, NlpSettings, test_problems::Hs071};
/// let sol = default_solver().solve(&mut Hs071, &NlpSettings::default()).unwrap();
/// assert!(sol.status.is_success());
/// ```
pub fn default_solver() -> Box<dyn NlpSolver> {
    available_solvers()
        .first()
        .and_then(|n| solver_by_name(n).ok())
        .unwrap_or_else(|| Box::new(NoSolver))
}

/// Stands in for a backend when none is compiled in.
struct NoSolver;

impl NlpSolver for NoSolver {
    fn name(&self) -> &'static str {
        "none"
    }

    fn solve(&self, _nlp: &mut dyn Nlp, _settings: &NlpSettings) -> Result<NlpSolution, NlpError> {
        Err(NlpError::UnknownSolver {
            name: DEFAULT_SOLVER.to_string(),
            available: "(none: enable the pounce, ripopt or ipopt feature)".to_string(),
        })
    }
}
