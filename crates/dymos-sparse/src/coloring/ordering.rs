//! Vertex orderings for greedy coloring (Coleman & Moré 1983): largest-first, smallest-last
//! and incidence-degree, all on the implicit conflict graph of a [`SideGraph`].

use super::side_graph::SideGraph;
use crate::buckets::Buckets;

/// The vertex orderings tried by the greedy coloring.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Ordering {
    /// Decreasing degree.
    LargestFirst,
    /// Reverse of repeatedly removing a vertex of minimum remaining degree.
    SmallestLast,
    /// Repeatedly pick the vertex with the most already-ordered neighbours.
    IncidenceDegree,
}

impl Ordering {
    /// Every ordering, in the order they are tried.
    pub(crate) const ALL: [Ordering; 3] = [
        Ordering::SmallestLast,
        Ordering::IncidenceDegree,
        Ordering::LargestFirst,
    ];

    /// The active vertices of `g` in this ordering; `degrees` comes from [`degrees`].
    pub(crate) fn order(self, g: &SideGraph, degrees: &[usize]) -> Vec<usize> {
        match self {
            Ordering::LargestFirst => largest_first(g, degrees),
            Ordering::SmallestLast => smallest_last(g, degrees),
            Ordering::IncidenceDegree => incidence_degree(g, degrees),
        }
    }
}

/// The exact degree of every vertex in the conflict graph (0 for inactive vertices).
pub(crate) fn degrees(g: &SideGraph) -> Vec<usize> {
    let mut mark = vec![usize::MAX; g.n_vertices()];
    let mut deg = vec![0usize; g.n_vertices()];
    for v in g.active_vertices() {
        let mut d = 0;
        g.for_each_distinct_neighbor(v, &mut mark, |_| d += 1);
        deg[v] = d;
    }
    deg
}

fn largest_first(g: &SideGraph, degrees: &[usize]) -> Vec<usize> {
    let mut order = g.active_vertices();
    order.sort_by_key(|&v| std::cmp::Reverse(degrees[v]));
    order
}

fn smallest_last(g: &SideGraph, degrees: &[usize]) -> Vec<usize> {
    let active = g.active_vertices();
    let max_deg = active.iter().map(|&v| degrees[v]).max().unwrap_or(0);
    let mut buckets = Buckets::new(g.n_vertices(), max_deg);
    for &v in active.iter().rev() {
        buckets.insert(v, degrees[v]);
    }
    let mut mark = vec![usize::MAX; g.n_vertices()];
    let mut order = Vec::with_capacity(active.len());
    let mut min_d = 0;
    for _ in 0..active.len() {
        while buckets.front(min_d).is_none() {
            min_d += 1;
        }
        let v = buckets.front(min_d).expect("a non-empty bucket");
        buckets.remove(v);
        order.push(v);
        g.for_each_distinct_neighbor(v, &mut mark, |u| {
            if let Some(d) = buckets.key(u) {
                buckets.rekey(u, d - 1);
                min_d = min_d.min(d - 1);
            }
        });
    }
    order.reverse();
    order
}

fn incidence_degree(g: &SideGraph, degrees: &[usize]) -> Vec<usize> {
    let mut active = g.active_vertices();
    // Insert by increasing degree so that, among equal incidence, the front has max degree.
    active.sort_by_key(|&v| degrees[v]);
    let mut buckets = Buckets::new(g.n_vertices(), active.len());
    for &v in &active {
        buckets.insert(v, 0);
    }
    let mut mark = vec![usize::MAX; g.n_vertices()];
    let mut order = Vec::with_capacity(active.len());
    let mut max_i = 0;
    for _ in 0..active.len() {
        while buckets.front(max_i).is_none() {
            max_i -= 1;
        }
        let v = buckets.front(max_i).expect("a non-empty bucket");
        buckets.remove(v);
        order.push(v);
        g.for_each_distinct_neighbor(v, &mut mark, |u| {
            if let Some(d) = buckets.key(u) {
                buckets.rekey(u, d + 1);
                max_i = max_i.max(d + 1);
            }
        });
    }
    order
}
