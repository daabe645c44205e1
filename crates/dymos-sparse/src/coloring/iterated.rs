//! Iterated greedy recoloring (Culberson 1992): re-running first-fit with the vertices
//! grouped by their current color classes never needs more colors, and often fewer.
//!
//! Each pass lists the classes in some order (reverse, largest first, smallest first, or a
//! seeded shuffle) and colors their members first-fit in that order. Since every class is
//! independent, a vertex never gets a color beyond the number of classes listed before and
//! including its own, so the count cannot grow. Passes stop after a budget of rounds without
//! improvement or when the clique lower bound is reached.

use super::greedy::{SideColoring, greedy};
use super::side_graph::SideGraph;

/// Passes without improvement before giving up.
const PATIENCE: usize = 12;

/// Neighbour visits allowed over all passes (at least two passes are made).
const WORK: usize = 20_000_000;

/// A small deterministic generator (SplitMix64) for the shuffled class orders.
pub(crate) struct SplitMix(pub(crate) u64);

impl SplitMix {
    pub(crate) fn next(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }

    /// A uniform index in `0..n` (`n > 0`).
    pub(crate) fn below(&mut self, n: usize) -> usize {
        (self.next() % n as u64) as usize
    }

    /// Shuffles `v` in place (Fisher-Yates).
    pub(crate) fn shuffle<T>(&mut self, v: &mut [T]) {
        for i in (1..v.len()).rev() {
            v.swap(i, self.below(i + 1));
        }
    }
}

/// Improves `start` (a valid coloring of `g`) by iterated greedy; never returns more colors.
pub(crate) fn iterated_greedy(g: &SideGraph, start: SideColoring, lb: usize) -> SideColoring {
    let mut best = start;
    let mut rng = SplitMix(0x5EED ^ best.n_colors as u64);
    let mut current = best.clone();
    let mut stale = 0;
    let mut pass = 0usize;
    let max_passes = (WORK / g.work().max(1)).max(2);
    while stale < PATIENCE && pass < max_passes && best.n_colors > lb {
        let mut classes: Vec<Vec<usize>> = vec![Vec::new(); current.n_colors];
        for (v, c) in current.colors.iter().enumerate() {
            if let Some(c) = *c {
                classes[c].push(v);
            }
        }
        match pass % 4 {
            0 => classes.reverse(),
            1 => classes.sort_by_key(|c| std::cmp::Reverse(c.len())),
            2 => classes.sort_by_key(Vec::len),
            _ => rng.shuffle(&mut classes),
        }
        pass += 1;
        let order: Vec<usize> = classes.into_iter().flatten().collect();
        let next = greedy(g, &order, usize::MAX).expect("no limit");
        if next.n_colors < best.n_colors {
            best = next.clone();
            stale = 0;
        } else {
            stale += 1;
        }
        current = next;
    }
    best
}
