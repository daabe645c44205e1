//! The recovery plan: what a retry changes ([`Change`]), where it starts ([`Start`]),
//! the order of the retries ([`Recovery`], also parsed from the command line's
//! `--recovery`), and when a run goes on to the next retry ([`Plan`]).

/// What a retry changes against the first attempt (one thing at a time).
#[derive(Debug, Clone, PartialEq, Eq)]
#[non_exhaustive]
pub enum Change {
    /// The other Hessian: exact <-> limited-memory (L-BFGS).
    Hessian,
    /// The other barrier-parameter update: `mu_strategy` adaptive <-> monotone.
    Barrier,
    /// This backend (`"pounce"`, `"ripopt"`, `"ipopt"`) instead of the first one.
    Backend(String),
    /// Not a retry of the plan: the grid of these phases was refined after the explicit
    /// simulation refuted a successful solve, and the problem, now of `nodes` nodes over
    /// all phases, solved again from the refined interpolation of that solution
    /// ([`RunSettings::consistency_passes`](crate::run::RunSettings::consistency_passes)).
    /// Recorded in [`RunResult::attempts`](crate::run::RunResult::attempts); a
    /// [`Recovery::Custom`] plan that lists it gets it refused.
    Refine {
        /// The refuted phases whose grids were refined.
        phases: Vec<String>,
        /// The nodes of the refined problem, over all phases.
        nodes: usize,
    },
    // HOOK(scaling): when RunSettings gains automatic scaling, a `Scaled` change that
    // toggles it goes here, and `Recovery::plan` puts it after the backends.
}

/// Where a retry starts.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Start {
    /// The problem's own initial guess (what the first attempt started from).
    Guess,
    /// The best point of the attempts so far (lowest infeasibility, then objective).
    Best,
}

impl Start {
    /// `"guess"` or `"best"`.
    pub fn as_str(self) -> &'static str {
        match self {
            Start::Guess => "guess",
            Start::Best => "best",
        }
    }
}

/// One retry of a recovery plan: a change and a start point.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Retry {
    /// What is changed against the first attempt.
    pub change: Change,
    /// Where it starts.
    pub start: Start,
}

impl Retry {
    /// `change` from `start`.
    pub fn new(change: Change, start: Start) -> Self {
        Retry { change, start }
    }
}

/// Whether and how [`run_problem`](super::run_problem) retries a failed solve (see the
/// module docs for the default order).
///
/// The command line's `--recovery` takes the same choices as text:
///
/// ```
/// use dymos::run::{Change, Recovery, Retry, Start};
/// assert_eq!("off".parse::<Recovery>(), Ok(Recovery::Off));
/// assert_eq!("default".parse::<Recovery>(), Ok(Recovery::Default));
/// // A custom order: L-BFGS from the guess only, then ripopt from the guess and the best point.
/// let r: Recovery = "hessian@guess,backend=ripopt".parse().unwrap();
/// assert_eq!(r, Recovery::Custom(vec![
///     Retry::new(Change::Hessian, Start::Guess),
///     Retry::new(Change::Backend("ripopt".into()), Start::Guess),
///     Retry::new(Change::Backend("ripopt".into()), Start::Best),
/// ]));
/// assert!("lbfgs".parse::<Recovery>().is_err());
/// ```
#[derive(Debug, Clone, PartialEq, Eq, Default)]
pub enum Recovery {
    /// One attempt; a failure is returned as it is.
    Off,
    /// The default order of the module docs.
    #[default]
    Default,
    /// These retries, in this order.
    Custom(Vec<Retry>),
}

impl Recovery {
    /// The retries for a run whose first attempt used `backend` (the default order
    /// depends on which backends are compiled in).
    pub fn plan(&self, backend: &str) -> Vec<Retry> {
        match self {
            Recovery::Off => Vec::new(),
            Recovery::Custom(v) => v.clone(),
            Recovery::Default => {
                let mut changes = vec![Change::Barrier, Change::Hessian];
                changes.extend(
                    dymos_nlp::available_solvers()
                        .into_iter()
                        .filter(|b| *b != backend)
                        .map(|b| Change::Backend(b.to_string())),
                );
                // HOOK(scaling): push the scaled-problem change here.
                changes
                    .into_iter()
                    .flat_map(|c| [Start::Guess, Start::Best].map(|s| Retry::new(c.clone(), s)))
                    .collect()
            }
        }
    }
}

/// Successful retries after which a run stops: the first success and the one that
/// confirms it (see [`Plan::next`]).
const SUCCESSES_TO_STOP: usize = 2;

/// How a finished attempt ended, as the plan sees it.
#[derive(Debug, Clone, PartialEq)]
pub(super) struct Outcome {
    /// What the attempt changed (`None` for the first attempt).
    pub change: Option<Change>,
    /// Whether it ended in a success (optimal or acceptable).
    pub success: bool,
}

/// The retries of one run and the rule that decides whether the run goes on: the one
/// place where recovery decides what to try next (the module docs of
/// `recover` give the reasons).
#[derive(Debug, Clone)]
pub(super) struct Plan {
    retries: std::vec::IntoIter<Retry>,
}

impl Plan {
    /// The plan of `recovery` for a run whose first attempt used `backend`.
    pub(super) fn new(recovery: &Recovery, backend: &str) -> Self {
        Plan {
            retries: recovery.plan(backend).into_iter(),
        }
    }

    /// The next retry after the attempts `done` (the first attempt included), or `None`
    /// when the run should stop.
    ///
    /// Until a retry succeeds, the retries come in the plan's order. A success after a
    /// failed first attempt is not trusted alone (a retry's "optimal" can be a worse
    /// local optimum): it must be confirmed by another success with another change,
    /// started from the guess, so the retries of a change that already succeeded and the
    /// retries from the best point (which is then that success's own point) are passed
    /// over. A retry that fails confirms nothing, so the run goes on until a second
    /// success or the end of the plan.
    pub(super) fn next(&mut self, done: &[Outcome]) -> Option<Retry> {
        let succeeded: Vec<&Change> = done
            .iter()
            .filter(|o| o.success)
            .filter_map(|o| o.change.as_ref())
            .collect();
        if succeeded.len() >= SUCCESSES_TO_STOP {
            return None;
        }
        self.retries.by_ref().find(|r| {
            succeeded.is_empty() || (r.start == Start::Guess && !succeeded.contains(&&r.change))
        })
    }
}

impl std::str::FromStr for Recovery {
    type Err = String;
    /// `off`, `default`, or a comma-separated list of `hessian`, `barrier`,
    /// `backend=<name>`, each optionally followed by `@guess` or `@best` (without one:
    /// both, the guess first).
    fn from_str(s: &str) -> Result<Self, String> {
        match s.trim() {
            "off" | "none" => return Ok(Recovery::Off),
            "default" | "on" => return Ok(Recovery::Default),
            _ => {}
        }
        let mut out = Vec::new();
        for item in s.split(',').map(str::trim) {
            let (what, starts) = match item.split_once('@') {
                None => (item, vec![Start::Guess, Start::Best]),
                Some((w, "guess")) => (w, vec![Start::Guess]),
                Some((w, "best")) => (w, vec![Start::Best]),
                Some((_, other)) => {
                    return Err(format!(
                        "recovery step '{item}': unknown start '{other}' (use @guess or @best)"
                    ));
                }
            };
            let change = match what.split_once('=') {
                None if what == "hessian" => Change::Hessian,
                None if what == "barrier" => Change::Barrier,
                Some(("backend", name)) if !name.is_empty() => Change::Backend(name.into()),
                _ => {
                    return Err(format!(
                        "unknown recovery step '{item}': use off, default, or a list of hessian, barrier, backend=<name> (each optionally @guess or @best)"
                    ));
                }
            };
            out.extend(starts.into_iter().map(|st| Retry::new(change.clone(), st)));
        }
        Ok(Recovery::Custom(out))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn order() -> Recovery {
        "barrier,hessian,backend=ripopt".parse().unwrap()
    }

    fn outcome(change: Option<Change>, success: bool) -> Outcome {
        Outcome { change, success }
    }

    /// Without a success every retry runs, in order.
    #[test]
    fn failures_run_the_whole_plan_in_order() {
        let mut plan = Plan::new(&order(), "pounce");
        let mut done = vec![outcome(None, false)];
        let mut seen = Vec::new();
        while let Some(r) = plan.next(&done) {
            done.push(outcome(Some(r.change.clone()), false));
            seen.push(r);
        }
        assert_eq!(seen, order().plan("pounce"));
    }

    /// After a success, the best-point retries and the successful change are passed over;
    /// a failed confirmation does not stop the run, a second success does.
    #[test]
    fn a_success_is_confirmed_by_a_second_success_from_the_guess() {
        let mut plan = Plan::new(&order(), "pounce");
        let mut done = vec![outcome(None, false)];
        let r = plan.next(&done).unwrap();
        assert_eq!(r, Retry::new(Change::Barrier, Start::Guess));
        done.push(outcome(Some(r.change), true));
        // barrier@best is passed over: the next is the Hessian from the guess.
        let r = plan.next(&done).unwrap();
        assert_eq!(r, Retry::new(Change::Hessian, Start::Guess));
        done.push(outcome(Some(r.change), false));
        // The failed confirmation confirms nothing: on to the next change from the guess.
        let r = plan.next(&done).unwrap();
        assert_eq!(
            r,
            Retry::new(Change::Backend("ripopt".into()), Start::Guess)
        );
        done.push(outcome(Some(r.change), true));
        assert_eq!(plan.next(&done), None);
    }

    /// A plan that ends before a confirmation simply ends.
    #[test]
    fn an_unconfirmed_success_ends_with_the_plan() {
        let mut plan = Plan::new(&"hessian@guess".parse().unwrap(), "pounce");
        let mut done = vec![outcome(None, false)];
        let r = plan.next(&done).unwrap();
        done.push(outcome(Some(r.change), true));
        assert_eq!(plan.next(&done), None);
    }
}
