//! Warm start: the solved case nearest to a case in the table.

use super::Case;
use crate::run::RestartGuess;
use std::sync::Arc;

/// The solved neighbour a warm-started case starts from.
#[derive(Debug, Clone, Copy)]
pub struct Neighbour<'a> {
    /// The neighbour's case index.
    pub index: usize,
    /// Its solution, as a restart guess (the timeseries of its solve).
    pub solution: &'a RestartGuess,
}

/// The solved cases so far, and the scale of each name in the table.
pub(super) struct Solved {
    /// Per name (in the first case's order): the range of its numeric values over the
    /// table (1 where it has none or one value).
    scale: Vec<(String, f64)>,
    /// The solved cases: their values and solutions.
    done: Vec<(Case, Arc<RestartGuess>)>,
}

impl Solved {
    /// No case solved yet, with the scales of `cases`.
    pub(super) fn new(cases: &[Case]) -> Self {
        let mut scale: Vec<(String, f64, f64)> = Vec::new();
        for c in cases {
            for (n, v) in c.values() {
                let x = v.trim().parse::<f64>().ok().filter(|x| x.is_finite());
                match scale.iter_mut().find(|(m, _, _)| m == n) {
                    Some((_, lo, hi)) => {
                        if let Some(x) = x {
                            *lo = lo.min(x);
                            *hi = hi.max(x);
                        }
                    }
                    None => scale.push((
                        n.clone(),
                        x.unwrap_or(f64::INFINITY),
                        x.unwrap_or(f64::NEG_INFINITY),
                    )),
                }
            }
        }
        Solved {
            scale: scale
                .into_iter()
                .map(|(n, lo, hi)| (n, if hi > lo { hi - lo } else { 1.0 }))
                .collect(),
            done: Vec::new(),
        }
    }

    /// Record `case` as solved with `solution`.
    pub(super) fn add(&mut self, case: &Case, solution: RestartGuess) {
        self.done.push((case.clone(), Arc::new(solution)));
    }

    /// The solved case nearest to `case` (the lowest index among equally near ones).
    pub(super) fn nearest(&self, case: &Case) -> Option<(usize, Arc<RestartGuess>)> {
        self.done
            .iter()
            .map(|(c, s)| (self.distance(case, c), c.index(), s))
            .min_by(|a, b| a.0.total_cmp(&b.0).then(a.1.cmp(&b.1)))
            .map(|(_, i, s)| (i, Arc::clone(s)))
    }

    /// The squared scaled distance between two cases.
    fn distance(&self, a: &Case, b: &Case) -> f64 {
        self.scale
            .iter()
            .map(|(n, scale)| match (a.text(n), b.text(n)) {
                (Some(x), Some(y)) if x == y => 0.0,
                (Some(x), Some(y)) => match (x.trim().parse::<f64>(), y.trim().parse::<f64>()) {
                    (Ok(x), Ok(y)) if x.is_finite() && y.is_finite() => ((x - y) / scale).powi(2),
                    _ => 1.0,
                },
                _ => 1.0,
            })
            .sum()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_nearest_solved_case_is_found_by_scaled_distance() {
        // a spans 0..10, b spans 0..1: a step of 1 in b is as far as a step of 10 in a.
        let cases: Vec<Case> = [(0.0, 0.0), (10.0, 0.0), (0.0, 1.0), (4.0, 0.3)]
            .iter()
            .enumerate()
            .map(|(i, (a, b))| Case::new(i, [("a", a), ("b", b)]))
            .collect();
        let mut s = Solved::new(&cases);
        assert!(s.nearest(&cases[3]).is_none());
        for c in &cases[..3] {
            s.add(c, RestartGuess::default());
        }
        // Case 3 (0.4, 0.3) scaled: to case 0 0.16 + 0.09, to 1 0.36 + 0.09, to 2 0.16 + 0.49.
        assert_eq!(s.nearest(&cases[3]).map(|(i, _)| i), Some(0));
        // A tie goes to the lowest index: (5, 0) is as near to case 0 as to case 1.
        let mid = Case::new(9, [("a", 5.0), ("b", 0.0)]);
        assert_eq!(s.nearest(&mid).map(|(i, _)| i), Some(0));
    }
}
