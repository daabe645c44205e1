//! The new grid of a phase from its segment errors: p-, h-, ph- (Patterson, Hager and Rao
//! 2015) and hp-refinement (after Liu, Hager and Rao 2015, which also merges segments and
//! lowers orders where the error is well below the tolerance).

use super::{RefineMethod, RefineOptions};
use crate::grid::{GridSpec, SegmentOrders, Transcription};

/// What is predicted to be met after coarsening: this fraction of the tolerance (a margin so
/// that a merged or lowered segment does not need refining again at the next pass).
const COARSEN_MARGIN: f64 = 0.1;

/// A phase's segments: ends in phase tau (`orders.len() + 1`) and orders.
#[derive(Debug, Clone, PartialEq)]
pub struct Segments {
    /// The segment ends, from -1 to 1.
    pub ends: Vec<f64>,
    /// The order of each segment.
    pub orders: Vec<usize>,
}

impl Segments {
    /// The segments of a grid specification.
    pub fn of(spec: &GridSpec) -> Self {
        let n = spec.num_segments;
        let orders = match &spec.orders {
            SegmentOrders::Uniform(k) => vec![*k; n],
            SegmentOrders::PerSegment(v) => v.clone(),
        };
        let ends = spec.segment_ends.clone().unwrap_or_else(|| {
            let mut e: Vec<f64> = (0..=n).map(|i| -1.0 + 2.0 * i as f64 / n as f64).collect();
            e[n] = 1.0;
            e
        });
        Segments { ends, orders }
    }

    /// The grid specification with these segments (transcription, compression and
    /// `solve_segments` of `like`).
    pub fn to_spec(&self, like: &GridSpec) -> GridSpec {
        GridSpec {
            transcription: like.transcription,
            num_segments: self.orders.len(),
            orders: SegmentOrders::PerSegment(self.orders.clone()),
            segment_ends: Some(self.ends.clone()),
            compressed: like.compressed,
            solve_segments: like.solve_segments,
        }
    }
}

/// The smallest valid order of the transcription at least `n` (Gauss-Lobatto orders are odd).
fn valid_order(t: Transcription, n: usize) -> usize {
    let n = n.max(t.min_order());
    if t == Transcription::GaussLobatto && n.is_multiple_of(2) {
        n + 1
    } else {
        n
    }
}

/// The order increase that the error law $e_{new} = e / N^P$ predicts meets `tol`:
/// $P = \lceil \log(e/tol) / \log N \rceil$ (at least 1; $N \ge 2$ in the logarithm).
pub fn order_increase(e: f64, tol: f64, n: usize) -> usize {
    let p = ((e / tol).ln() / (n.max(2) as f64).ln()).ceil();
    if p.is_finite() {
        (p as usize).max(1)
    } else {
        1
    }
}

/// The new segments of a phase from its segment errors, under `opts`.
///
/// A segment of order $N$ with error $e$ above the tolerance gets
/// $P = \lceil \log(e/tol)/\log N \rceil$ more nodes (`p`, capped at the maximum order), is
/// split into $B = \max(\lceil (N+P)/N \rceil, 2)$ segments of order $N$ (`h`), or either
/// (`ph`, `hp`): the order is raised when $N + P$ is at most the maximum order, otherwise
/// the segment is split into $B = \max(\lceil (N+P)/N_{min} \rceil, 2)$ segments of the
/// minimum order. `hp` also coarsens where the error is met: two adjacent segments whose
/// errors, grown by the width ratio to the power $N+1$, stay below a tenth of the tolerance
/// are merged (at the larger order), and a segment lowers its order by the largest $d$ with
/// $e N^d$ below a tenth of the tolerance.
pub fn refine_segments(
    t: Transcription,
    cur: &Segments,
    errors: &[f64],
    opts: &RefineOptions,
) -> Segments {
    let (min_o, max_o) = (
        valid_order(t, opts.min_order),
        valid_order(t, opts.max_order),
    );
    let target = COARSEN_MARGIN * opts.tol;
    let n_seg = cur.orders.len();
    let mut ends = vec![cur.ends[0]];
    let mut orders = Vec::new();
    let mut s = 0;
    while s < n_seg {
        let (n, e) = (cur.orders[s], errors[s]);
        let (a, b) = (cur.ends[s], cur.ends[s + 1]);
        let hp = opts.method == RefineMethod::Hp;
        if hp && e <= opts.tol && s + 1 < n_seg && errors[s + 1] <= opts.tol {
            // Merge with the next segment when the merged one is predicted to stay well
            // within the tolerance (the error of order N scales as h^(N+1)).
            let (n2, e2, c) = (cur.orders[s + 1], errors[s + 1], cur.ends[s + 2]);
            let h = c - a;
            let grow = |err: f64, w: f64, k: usize| err * (h / w).powi(k as i32 + 1);
            if grow(e, b - a, n).max(grow(e2, c - b, n2)) <= target {
                orders.push(n.max(n2));
                ends.push(c);
                s += 2;
                continue;
            }
        }
        s += 1;
        if e <= opts.tol {
            let lowered = if hp && e > 0.0 {
                let d = ((target / e).ln() / (n.max(2) as f64).ln())
                    .floor()
                    .max(0.0) as usize;
                valid_order(t, n.saturating_sub(d).max(min_o)).min(n)
            } else if hp {
                min_o.min(n)
            } else {
                n
            };
            orders.push(lowered);
            ends.push(b);
            continue;
        }
        let p = order_increase(e, opts.tol, n);
        let mut split = |parts: usize, order: usize| {
            for k in 1..=parts {
                ends.push(if k == parts {
                    b
                } else {
                    a + (b - a) * k as f64 / parts as f64
                });
                orders.push(order);
            }
        };
        match opts.method {
            RefineMethod::P => split(1, valid_order(t, (n + p).min(max_o)).max(n)),
            RefineMethod::H => split((n + p).div_ceil(n.max(1)).max(2), n),
            RefineMethod::Ph | RefineMethod::Hp if n + p <= max_o => {
                split(1, valid_order(t, n + p))
            }
            RefineMethod::Ph | RefineMethod::Hp => split((n + p).div_ceil(min_o).max(2), min_o),
        }
    }
    Segments { ends, orders }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn opts(method: RefineMethod) -> RefineOptions {
        RefineOptions {
            tol: 1e-6,
            method,
            min_order: 3,
            max_order: 8,
            ..RefineOptions::default()
        }
    }

    #[test]
    fn p_raises_the_order_by_the_error_law_and_caps_it() {
        // e = 1e-3, tol = 1e-6, N = 3: P = ceil(ln(1000)/ln(3)) = ceil(6.29) = 7 -> capped at 8.
        assert_eq!(order_increase(1e-3, 1e-6, 3), 7);
        let cur = Segments {
            ends: vec![-1.0, 0.0, 1.0],
            orders: vec![3, 3],
        };
        let new = refine_segments(
            Transcription::Radau,
            &cur,
            &[1e-3, 1e-7],
            &opts(RefineMethod::P),
        );
        assert_eq!(new.orders, vec![8, 3]);
        assert_eq!(new.ends, cur.ends);
        // e = 1e-5: P = ceil(ln(10)/ln(3)) = 3 -> order 6.
        let new = refine_segments(
            Transcription::Radau,
            &cur,
            &[1e-5, 1e-7],
            &opts(RefineMethod::P),
        );
        assert_eq!(new.orders, vec![6, 3]);
    }

    #[test]
    fn ph_splits_when_the_order_would_pass_the_maximum() {
        let cur = Segments {
            ends: vec![-1.0, 1.0],
            orders: vec![3],
        };
        let new = refine_segments(Transcription::Radau, &cur, &[1e-3], &opts(RefineMethod::Ph));
        // N + P = 10 > 8: B = max(ceil(10/3), 2) = 4 segments of order 3.
        assert_eq!(new.orders, vec![3; 4]);
        assert_eq!(new.ends, vec![-1.0, -0.5, 0.0, 0.5, 1.0]);
    }

    #[test]
    fn hp_merges_and_lowers_where_the_error_is_far_below_the_tolerance() {
        let cur = Segments {
            ends: vec![-1.0, -0.5, 0.0, 0.5, 1.0],
            orders: vec![6, 6, 6, 6],
        };
        // The first two far below (merged: 1e-12 * 2^7 = 1.3e-10 <= 1e-7), the third far
        // below but next to a refined one (lowered), the last refined.
        let e = [1e-12, 1e-12, 1e-10, 1e-5];
        let new = refine_segments(Transcription::Radau, &cur, &e, &opts(RefineMethod::Hp));
        assert_eq!(new.ends[..3], [-1.0, 0.0, 0.5]);
        assert_eq!(new.orders[0], 6);
        // Lowered by d = floor(ln(1e-7/1e-10)/ln 6) = floor(3.86) = 3: order 3.
        assert_eq!(new.orders[1], 3);
        // e = 1e-5, N = 6: P = ceil(ln(10)/ln(6)) = 2 -> 8.
        assert_eq!(new.orders[2], 8);
    }

    #[test]
    fn gauss_lobatto_orders_stay_odd() {
        let cur = Segments {
            ends: vec![-1.0, 1.0],
            orders: vec![3],
        };
        let new = refine_segments(
            Transcription::GaussLobatto,
            &cur,
            &[1e-5],
            &opts(RefineMethod::P),
        );
        // P = ceil(ln 10 / ln 3) = 3: 6 -> 7.
        assert_eq!(new.orders, vec![7]);
    }
}
