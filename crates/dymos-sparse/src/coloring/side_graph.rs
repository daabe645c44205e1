//! The implicit conflict graph of one side (columns or rows) of a partial coloring.
//!
//! Every nonzero is assigned to one direction: forward (recovered from the product of its
//! column's forward color) or reverse (from the product of its row's reverse color). To color
//! the columns, the *vertices* are the columns and the *others* are the rows; an entry is
//! *mine* if it is recovered forward. Rows are colored the same way with the roles swapped.
//!
//! A vertex is *active* (needs a color) if it has at least one mine entry. Two active
//! vertices `u != v` conflict iff some other `o` has nonzeros `(u, o)` and `(v, o)` of which at
//! least one is mine: seeding `u` and `v` together would then add the other's nonzero to the
//! product entry that a mine entry is read from. Coloring without conflicts is exactly the
//! condition for direct recovery of all mine entries, so the graph is never stored: the
//! neighbours of `v` are enumerated through the others it touches.

use crate::Pattern;
use crate::row_index::RowIndex;

/// Which side of the pattern is colored.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Side {
    /// Color columns (forward seeding); mine entries are the forward ones.
    Columns,
    /// Color rows (reverse seeding); mine entries are the reverse ones.
    Rows,
}

/// The conflict graph of one side, see the module docs.
#[derive(Clone, Debug)]
pub(crate) struct SideGraph {
    /// Vertex `v` touches `vert_other[vert_ptr[v]..vert_ptr[v + 1]]`.
    vert_ptr: Vec<usize>,
    vert_other: Vec<usize>,
    vert_mine: Vec<bool>,
    /// Active vertices touching other `o`: `all_vert[all_ptr[o]..all_ptr[o + 1]]`.
    all_ptr: Vec<usize>,
    all_vert: Vec<usize>,
    /// Vertices whose entry in other `o` is mine: `mine_vert[mine_ptr[o]..mine_ptr[o + 1]]`.
    mine_ptr: Vec<usize>,
    mine_vert: Vec<usize>,
    active: Vec<bool>,
    /// The distinct neighbours of each vertex, listed once in the order the implicit
    /// enumeration first meets them (`adj_list[adj_ptr[v]..adj_ptr[v + 1]]`), when the graph
    /// is small enough to store ([`ADJ_MAX_VISITS`]); empty otherwise. Every greedy pass,
    /// degree count and ordering then walks each edge once instead of once per shared other.
    adj_ptr: Vec<usize>,
    adj_list: Vec<usize>,
}

/// Most neighbour visits of one implicit pass ([`SideGraph::work`]) for which the explicit
/// adjacency is stored: it has at most that many entries (8 MB at this bound), while a
/// dense line on a large pattern makes the conflict graph quadratic and stays implicit.
const ADJ_MAX_VISITS: usize = 1 << 20;

impl SideGraph {
    /// Builds the graph of `side` for the split `fwd` (per CSC entry: recovered forward).
    pub(crate) fn new(p: &Pattern, rows: &RowIndex, fwd: &[bool], side: Side) -> SideGraph {
        let (vert_ptr, vert_other, vert_mine, n_other) = match side {
            Side::Columns => (
                p.col_ptr().to_vec(),
                p.row_idx().to_vec(),
                fwd.to_vec(),
                p.nrows(),
            ),
            Side::Rows => (
                rows.row_ptr.clone(),
                rows.col.clone(),
                rows.entry.iter().map(|&k| !fwd[k]).collect(),
                p.ncols(),
            ),
        };
        let n = vert_ptr.len() - 1;
        let active: Vec<bool> = (0..n)
            .map(|v| vert_mine[vert_ptr[v]..vert_ptr[v + 1]].iter().any(|&m| m))
            .collect();
        let mut all_ptr = vec![0usize; n_other + 1];
        let mut mine_ptr = vec![0usize; n_other + 1];
        for v in (0..n).filter(|&v| active[v]) {
            for q in vert_ptr[v]..vert_ptr[v + 1] {
                all_ptr[vert_other[q] + 1] += 1;
                if vert_mine[q] {
                    mine_ptr[vert_other[q] + 1] += 1;
                }
            }
        }
        for o in 0..n_other {
            all_ptr[o + 1] += all_ptr[o];
            mine_ptr[o + 1] += mine_ptr[o];
        }
        let (mut all_next, mut mine_next) = (all_ptr.clone(), mine_ptr.clone());
        let mut all_vert = vec![0usize; all_ptr[n_other]];
        let mut mine_vert = vec![0usize; mine_ptr[n_other]];
        for v in (0..n).filter(|&v| active[v]) {
            for q in vert_ptr[v]..vert_ptr[v + 1] {
                let o = vert_other[q];
                all_vert[all_next[o]] = v;
                all_next[o] += 1;
                if vert_mine[q] {
                    mine_vert[mine_next[o]] = v;
                    mine_next[o] += 1;
                }
            }
        }
        let mut g = SideGraph {
            vert_ptr,
            vert_other,
            vert_mine,
            all_ptr,
            all_vert,
            mine_ptr,
            mine_vert,
            active,
            adj_ptr: Vec::new(),
            adj_list: Vec::new(),
        };
        if g.work() <= ADJ_MAX_VISITS {
            let mut mark = vec![usize::MAX; n];
            let (mut adj_ptr, mut adj_list) = (Vec::with_capacity(n + 1), Vec::new());
            adj_ptr.push(0);
            for v in 0..n {
                if g.active[v] {
                    g.implicit_distinct_neighbors(v, &mut mark, |u| adj_list.push(u));
                }
                adj_ptr.push(adj_list.len());
            }
            g.adj_ptr = adj_ptr;
            g.adj_list = adj_list;
        }
        g
    }

    /// The stored distinct neighbours of `v`, if the adjacency is stored.
    #[inline]
    fn stored_neighbors(&self, v: usize) -> Option<&[usize]> {
        if self.adj_ptr.is_empty() {
            None
        } else {
            Some(&self.adj_list[self.adj_ptr[v]..self.adj_ptr[v + 1]])
        }
    }

    /// Number of vertices (active or not).
    pub(crate) fn n_vertices(&self) -> usize {
        self.active.len()
    }

    /// The active vertices in increasing order.
    pub(crate) fn active_vertices(&self) -> Vec<usize> {
        (0..self.n_vertices()).filter(|&v| self.active[v]).collect()
    }

    /// Calls `f(u)` for every neighbour `u` of `v` (possibly more than once per neighbour).
    pub(crate) fn for_each_neighbor(&self, v: usize, mut f: impl FnMut(usize)) {
        match self.stored_neighbors(v) {
            Some(list) => list.iter().for_each(|&u| f(u)),
            None => self.implicit_neighbors(v, f),
        }
    }

    /// [`SideGraph::for_each_neighbor`] through the others `v` touches.
    fn implicit_neighbors(&self, v: usize, mut f: impl FnMut(usize)) {
        for q in self.vert_ptr[v]..self.vert_ptr[v + 1] {
            let o = self.vert_other[q];
            let list = if self.vert_mine[q] {
                &self.all_vert[self.all_ptr[o]..self.all_ptr[o + 1]]
            } else {
                &self.mine_vert[self.mine_ptr[o]..self.mine_ptr[o + 1]]
            };
            for &u in list {
                if u != v {
                    f(u);
                }
            }
        }
    }

    /// Calls `f(u)` exactly once for every neighbour `u` of `v`, in the order the implicit
    /// enumeration first meets them, using `mark` (length `n_vertices()`, initialised to
    /// `usize::MAX`, not read by the caller) as scratch.
    pub(crate) fn for_each_distinct_neighbor(
        &self,
        v: usize,
        mark: &mut [usize],
        mut f: impl FnMut(usize),
    ) {
        match self.stored_neighbors(v) {
            Some(list) => list.iter().for_each(|&u| f(u)),
            None => self.implicit_distinct_neighbors(v, mark, f),
        }
    }

    /// [`SideGraph::for_each_distinct_neighbor`] through the others `v` touches (entries of
    /// `mark` are set to `v`).
    fn implicit_distinct_neighbors(&self, v: usize, mark: &mut [usize], mut f: impl FnMut(usize)) {
        mark[v] = v;
        self.implicit_neighbors(v, |u| {
            if mark[u] != v {
                mark[u] = v;
                f(u);
            }
        });
    }

    /// The number of neighbour visits of one greedy pass over all vertices.
    pub(crate) fn work(&self) -> usize {
        (0..self.all_ptr.len() - 1)
            .map(|o| {
                let mine = self.mine_ptr[o + 1] - self.mine_ptr[o];
                let all = self.all_ptr[o + 1] - self.all_ptr[o];
                mine * all + (all - mine) * mine
            })
            .sum()
    }

    /// [`SideGraph::lower_bound`] of the graph [`SideGraph::new`] would build, computed from
    /// the pattern with two counters per other instead of the graph's eight arrays: the
    /// bidirectional search bounds every candidate split and colors only those the bound
    /// does not rule out (on a 10-segment brachistochrone 24 of 48 graphs were built only for
    /// their bound).
    pub(crate) fn lower_bound_of(p: &Pattern, rows: &RowIndex, fwd: &[bool], side: Side) -> usize {
        match side {
            Side::Columns => clique_bound(p.col_ptr(), p.row_idx(), p.nrows(), |q| fwd[q]),
            Side::Rows => {
                clique_bound(&rows.row_ptr, &rows.col, p.ncols(), |q| !fwd[rows.entry[q]])
            }
        }
    }

    /// A lower bound on the number of colors: the largest clique formed at one other `o`
    /// (all mine vertices there, plus one non-mine active vertex if there is a mine one).
    pub(crate) fn lower_bound(&self) -> usize {
        let any_active = self.active.iter().any(|&a| a);
        let mut lb = usize::from(any_active);
        for o in 0..self.all_ptr.len() - 1 {
            let mine = self.mine_ptr[o + 1] - self.mine_ptr[o];
            let all = self.all_ptr[o + 1] - self.all_ptr[o];
            if mine > 0 {
                lb = lb.max(mine + usize::from(all > mine));
            }
        }
        lb
    }
}

/// The clique bound of [`SideGraph::lower_bound`] for vertices `v` touching
/// `vert_other[vert_ptr[v]..vert_ptr[v + 1]]`, entry `q` being mine when `mine(q)`.
fn clique_bound(
    vert_ptr: &[usize],
    vert_other: &[usize],
    n_other: usize,
    mine: impl Fn(usize) -> bool,
) -> usize {
    let (mut all, mut mine_at) = (vec![0usize; n_other], vec![0usize; n_other]);
    let mut any_active = false;
    for v in 0..vert_ptr.len() - 1 {
        let range = vert_ptr[v]..vert_ptr[v + 1];
        if !range.clone().any(&mine) {
            continue;
        }
        any_active = true;
        for q in range {
            let o = vert_other[q];
            all[o] += 1;
            mine_at[o] += usize::from(mine(q));
        }
    }
    let mut lb = usize::from(any_active);
    for (&a, &m) in all.iter().zip(&mine_at) {
        if m > 0 {
            lb = lb.max(m + usize::from(a > m));
        }
    }
    lb
}

#[cfg(test)]
mod tests {
    use super::{Side, SideGraph};
    use crate::Pattern;
    use crate::coloring::iterated::SplitMix;
    use crate::row_index::RowIndex;

    /// The stored adjacency lists exactly the neighbours the implicit enumeration meets, each
    /// once and in the order it first meets them (the orderings and greedy passes depend on
    /// that order), on random patterns and splits; and the bound keeps a graph with a dense
    /// line implicit.
    #[test]
    fn stored_adjacency_is_the_implicit_enumeration() {
        let mut rng = SplitMix(29);
        for case in 0..200 {
            let (m, n) = (1 + rng.below(15), 1 + rng.below(15));
            let density = 1 + rng.below(6);
            let entries: Vec<(usize, usize)> = (0..m)
                .flat_map(|i| (0..n).map(move |j| (i, j)))
                .filter(|_| rng.below(8) < density)
                .collect();
            let p = Pattern::new(m, n, entries).unwrap();
            let rows = RowIndex::new(&p);
            let fwd: Vec<bool> = (0..p.nnz()).map(|_| rng.below(3) != 0).collect();
            for side in [Side::Columns, Side::Rows] {
                let g = SideGraph::new(&p, &rows, &fwd, side);
                assert!(
                    !g.adj_ptr.is_empty(),
                    "case {case}: small graphs are stored"
                );
                let mut mark = vec![usize::MAX; g.n_vertices()];
                for v in g.active_vertices() {
                    let (mut stored, mut implicit, mut all) = (vec![], vec![], vec![]);
                    g.for_each_distinct_neighbor(v, &mut [], |u| stored.push(u));
                    g.implicit_distinct_neighbors(v, &mut mark, |u| implicit.push(u));
                    g.implicit_neighbors(v, |u| all.push(u));
                    assert_eq!(stored, implicit, "case {case}, {side:?}, vertex {v}");
                    all.sort_unstable();
                    all.dedup();
                    let mut sorted = stored.clone();
                    sorted.sort_unstable();
                    assert_eq!(sorted, all, "case {case}, {side:?}, vertex {v}");
                    assert!(!stored.contains(&v));
                }
            }
        }
        // A dense forward row over 2,000 columns: 4e6 visits per pass, kept implicit.
        let n = 2000;
        let p = Pattern::new(2, n, (0..n).flat_map(|j| [(0, j), (1, j)])).unwrap();
        let g = SideGraph::new(&p, &RowIndex::new(&p), &vec![true; p.nnz()], Side::Columns);
        assert!(g.work() > super::ADJ_MAX_VISITS && g.adj_ptr.is_empty());
    }

    /// The bound from the pattern equals the built graph's on random patterns and random
    /// forward/reverse splits (both sides, empty sides included).
    #[test]
    fn lower_bound_of_matches_the_graph() {
        let mut rng = SplitMix(17);
        for case in 0..200 {
            let (m, n) = (1 + rng.below(12), 1 + rng.below(12));
            let density = 1 + rng.below(6);
            let entries: Vec<(usize, usize)> = (0..m)
                .flat_map(|i| (0..n).map(move |j| (i, j)))
                .filter(|_| rng.below(8) < density)
                .collect();
            let p = Pattern::new(m, n, entries).unwrap();
            let rows = RowIndex::new(&p);
            let fwd: Vec<bool> = (0..p.nnz())
                .map(|_| match case % 4 {
                    0 => true,
                    1 => false,
                    _ => rng.below(2) == 0,
                })
                .collect();
            for side in [Side::Columns, Side::Rows] {
                let graph = SideGraph::new(&p, &rows, &fwd, side).lower_bound();
                let direct = SideGraph::lower_bound_of(&p, &rows, &fwd, side);
                assert_eq!(direct, graph, "case {case}, {side:?}");
            }
        }
    }
}
