//! Greedy coloring of one side's conflict graph, trying several orderings.

use super::iterated::iterated_greedy;
use super::ordering::{Ordering, degrees};
use super::side_graph::SideGraph;

/// A conflict-free coloring of one side: `colors[v]` is `Some` exactly for active vertices.
#[derive(Clone, Debug)]
pub(crate) struct SideColoring {
    pub(crate) colors: Vec<Option<usize>>,
    pub(crate) n_colors: usize,
}

/// Greedy (first-fit) coloring of `g` in `order`; `None` as soon as it would need `limit`
/// colors or more (so the work is bounded by about `limit` per neighbour visited).
pub(crate) fn greedy(g: &SideGraph, order: &[usize], limit: usize) -> Option<SideColoring> {
    let mut colors: Vec<Option<usize>> = vec![None; g.n_vertices()];
    let mut forbidden = vec![usize::MAX; order.len() + 1];
    let mut n_colors = 0;
    for &v in order {
        g.for_each_neighbor(v, |u| {
            if let Some(c) = colors[u] {
                forbidden[c] = v;
            }
        });
        let c = (0..).find(|&c| forbidden[c] != v).expect("a free color");
        if c + 1 >= limit {
            return None;
        }
        colors[v] = Some(c);
        n_colors = n_colors.max(c + 1);
    }
    Some(SideColoring { colors, n_colors })
}

/// The best greedy coloring of `g` over all [`Ordering`]s that uses fewer than `limit`
/// colors, or `None` if there is none (including when the clique bound rules it out).
pub(crate) fn color_side(g: &SideGraph, limit: usize) -> Option<SideColoring> {
    let lb = g.lower_bound();
    if lb >= limit {
        return None;
    }
    if lb == 0 {
        return Some(SideColoring {
            colors: vec![None; g.n_vertices()],
            n_colors: 0,
        });
    }
    let degrees = degrees(g);
    let mut best: Option<SideColoring> = None;
    let mut limit = limit;
    for ordering in Ordering::ALL {
        let order = ordering.order(g, &degrees);
        if let Some(c) = greedy(g, &order, limit) {
            limit = c.n_colors;
            best = Some(c);
            if limit == lb {
                break;
            }
        }
    }
    best
}

/// [`color_side`], then improved by iterated greedy recoloring.
pub(crate) fn color_side_polished(g: &SideGraph, limit: usize) -> Option<SideColoring> {
    let c = color_side(g, limit)?;
    Some(polish(g, c))
}

/// Iterated greedy recoloring of a valid coloring of `g` (never more colors).
pub(crate) fn polish(g: &SideGraph, c: SideColoring) -> SideColoring {
    let lb = g.lower_bound();
    if c.n_colors <= lb {
        c
    } else {
        iterated_greedy(g, c, lb)
    }
}

#[cfg(test)]
mod tests {
    use super::super::ordering::{Ordering, degrees};
    use super::super::side_graph::{Side, SideGraph};
    use super::{color_side, greedy};
    use crate::Pattern;
    use crate::row_index::RowIndex;

    fn tridiagonal(n: usize) -> Pattern {
        let e = (0..n).flat_map(|i| [(i, i), (i, i.saturating_sub(1)), (i, (i + 1).min(n - 1))]);
        Pattern::new(n, n, e).unwrap()
    }

    fn column_graph(p: &Pattern) -> SideGraph {
        SideGraph::new(p, &RowIndex::new(p), &vec![true; p.nnz()], Side::Columns)
    }

    #[test]
    fn orderings_are_permutations_of_active_vertices() {
        let p = Pattern::new(4, 5, [(0, 0), (0, 1), (1, 1), (2, 3), (3, 3), (3, 0)]).unwrap();
        let g = column_graph(&p);
        let deg = degrees(&g);
        assert_eq!(deg, vec![2, 1, 0, 1, 0]);
        for ordering in Ordering::ALL {
            let mut order = ordering.order(&g, &deg);
            order.sort_unstable();
            assert_eq!(order, vec![0, 1, 3], "{ordering:?}");
        }
    }

    #[test]
    fn limit_is_strict() {
        let p = tridiagonal(10);
        let g = column_graph(&p);
        assert_eq!(g.lower_bound(), 3);
        let order: Vec<usize> = (0..10).collect();
        assert!(greedy(&g, &order, 3).is_none());
        assert_eq!(greedy(&g, &order, 4).unwrap().n_colors, 3);
        assert!(color_side(&g, 3).is_none());
        assert_eq!(color_side(&g, usize::MAX).unwrap().n_colors, 3);
    }

    #[test]
    fn reverse_entries_do_not_conflict_with_each_other() {
        // A dense row whose entries are all reverse does not couple the columns.
        let n = 6;
        let p = Pattern::new(n, n, (0..n).flat_map(|i| [(i, i), (n - 1, i)])).unwrap();
        let rows = RowIndex::new(&p);
        let fwd: Vec<bool> = p.entries().map(|(i, j)| i != n - 1 || j == n - 1).collect();
        let gc = SideGraph::new(&p, &rows, &fwd, Side::Columns);
        assert_eq!(color_side(&gc, usize::MAX).unwrap().n_colors, 2);
        let gr = SideGraph::new(&p, &rows, &fwd, Side::Rows);
        assert_eq!(color_side(&gr, usize::MAX).unwrap().n_colors, 1);
    }
}
