//! Reachability in the graph of `dR/du` (column `j` lists the `u` indices that depend on
//! `u_j` directly): the structure of the total Jacobian and of the Hessian's `Z = du/dx`.

use dymos_sparse::Pattern;

/// Per `u` index: whether one of `targets` is reachable from it in the graph of `dR/du`
/// (itself included). One sweep from the last column down when the pattern is lower
/// triangular (a model without coupling, in execution order: every edge goes to a later
/// `u`), else sweeps until nothing changes.
pub(crate) fn can_reach(p: &Pattern, targets: impl Iterator<Item = usize>) -> Vec<bool> {
    let n = p.ncols();
    let mut yes = vec![false; n];
    for t in targets {
        yes[t] = true;
    }
    let lower = (0..n).all(|j| p.col(j).first().is_none_or(|&i| i >= j));
    loop {
        let mut changed = false;
        for j in (0..n).rev() {
            if !yes[j] && p.col(j).iter().any(|&i| yes[i]) {
                yes[j] = true;
                changed = true;
            }
        }
        if lower || !changed {
            return yes;
        }
    }
}

/// Into `out`: the `u` indices reachable from `start` in the graph of `dR/du` (itself
/// included), entering only those marked in `within` (from [`can_reach`]: the others lead
/// to nothing wanted); nothing when `start` itself is unmarked. `stamp` marks the indices
/// seen with `tag`, distinct per search.
pub(crate) fn reach_within(
    p: &Pattern,
    start: usize,
    within: &[bool],
    stamp: &mut [usize],
    tag: usize,
    out: &mut Vec<usize>,
) {
    out.clear();
    if !within[start] {
        return;
    }
    stamp[start] = tag;
    out.push(start);
    let mut k = 0;
    while k < out.len() {
        let j = out[k];
        for &i in p.col(j) {
            if within[i] && stamp[i] != tag {
                stamp[i] = tag;
                out.push(i);
            }
        }
        k += 1;
    }
}
