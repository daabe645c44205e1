//! Execution order of a group's children from their data dependencies.

use crate::model::ChildRef;

/// The child of group `g` that contains component `c`, if any.
fn child_of(
    g: usize,
    c: usize,
    comp_parent: &[usize],
    group_parent: &[Option<usize>],
) -> Option<ChildRef> {
    let mut cur = comp_parent[c];
    if cur == g {
        return Some(ChildRef::Comp(c));
    }
    loop {
        match group_parent[cur] {
            Some(p) if p == g => return Some(ChildRef::Group(cur)),
            Some(p) => cur = p,
            None => return None,
        }
    }
}

/// Sort `children` of group `g` so that every child runs after the children it reads from
/// (stable: ties keep the order of addition). Strongly connected children stay together in
/// their order of addition; the second value lists the members of the first cycle found.
pub(crate) fn order_children(
    g: usize,
    children: &[ChildRef],
    edges: &[(usize, usize)],
    comp_parent: &[usize],
    group_parent: &[Option<usize>],
    skip_comp: usize,
) -> (Vec<ChildRef>, Option<Vec<ChildRef>>) {
    let n = children.len();
    let pos = |ch: ChildRef| children.iter().position(|&c| c == ch);
    let mut adj: Vec<Vec<usize>> = vec![Vec::new(); n];
    let mut self_loop = vec![false; n];
    for &(a, b) in edges {
        if a == skip_comp || b == skip_comp {
            continue;
        }
        let (Some(ca), Some(cb)) = (
            child_of(g, a, comp_parent, group_parent),
            child_of(g, b, comp_parent, group_parent),
        ) else {
            continue;
        };
        let (Some(ia), Some(ib)) = (pos(ca), pos(cb)) else {
            continue;
        };
        if ia == ib {
            if a == b {
                self_loop[ia] = true;
            }
        } else if !adj[ia].contains(&ib) {
            adj[ia].push(ib);
        }
    }
    let scc = tarjan(&adj);
    let n_scc = scc.iter().copied().max().map_or(0, |m| m + 1);
    // Members of each SCC in order of addition.
    let mut members: Vec<Vec<usize>> = vec![Vec::new(); n_scc];
    for (i, &s) in scc.iter().enumerate() {
        members[s].push(i);
    }
    let mut cycle = None;
    for (i, m) in members.iter().enumerate() {
        if m.len() > 1 || (m.len() == 1 && self_loop[m[0]]) {
            cycle = Some(members[i].iter().map(|&k| children[k]).collect());
            break;
        }
    }
    // Kahn's algorithm on the condensation, smallest first member first.
    let mut indeg = vec![0usize; n_scc];
    let mut sadj: Vec<Vec<usize>> = vec![Vec::new(); n_scc];
    for (a, outs) in adj.iter().enumerate() {
        for &b in outs {
            let (sa, sb) = (scc[a], scc[b]);
            if sa != sb && !sadj[sa].contains(&sb) {
                sadj[sa].push(sb);
                indeg[sb] += 1;
            }
        }
    }
    let mut ready: std::collections::BTreeSet<(usize, usize)> = (0..n_scc)
        .filter(|&s| indeg[s] == 0)
        .map(|s| (members[s][0], s))
        .collect();
    let mut out = Vec::with_capacity(n);
    while let Some(&(first, s)) = ready.iter().next() {
        ready.remove(&(first, s));
        out.extend(members[s].iter().map(|&k| children[k]));
        for &t in &sadj[s] {
            indeg[t] -= 1;
            if indeg[t] == 0 {
                ready.insert((members[t][0], t));
            }
        }
    }
    (out, cycle)
}

/// Tarjan's strongly connected components (iterative); returns the component of each node.
pub(crate) fn tarjan(adj: &[Vec<usize>]) -> Vec<usize> {
    let n = adj.len();
    let (mut index, mut low, mut comp) = (vec![usize::MAX; n], vec![0; n], vec![usize::MAX; n]);
    let (mut on_stack, mut stack) = (vec![false; n], Vec::new());
    let (mut next, mut n_comp) = (0, 0);
    for root in 0..n {
        if index[root] != usize::MAX {
            continue;
        }
        let mut work: Vec<(usize, usize)> = vec![(root, 0)];
        while let Some(&mut (v, ref mut ei)) = work.last_mut() {
            if *ei == 0 && index[v] == usize::MAX {
                index[v] = next;
                low[v] = next;
                next += 1;
                stack.push(v);
                on_stack[v] = true;
            }
            if *ei < adj[v].len() {
                let w = adj[v][*ei];
                *ei += 1;
                if index[w] == usize::MAX {
                    work.push((w, 0));
                } else if on_stack[w] {
                    low[v] = low[v].min(index[w]);
                }
            } else {
                work.pop();
                if let Some(&(p, _)) = work.last() {
                    low[p] = low[p].min(low[v]);
                }
                if low[v] == index[v] {
                    while let Some(w) = stack.pop() {
                        on_stack[w] = false;
                        comp[w] = n_comp;
                        if w == v {
                            break;
                        }
                    }
                    n_comp += 1;
                }
            }
        }
    }
    comp
}

#[cfg(test)]
mod tests {
    use super::tarjan;
    #[test]
    fn scc() {
        let adj = vec![vec![1], vec![2], vec![0], vec![2]];
        let c = tarjan(&adj);
        assert_eq!(c[0], c[1]);
        assert_eq!(c[1], c[2]);
        assert_ne!(c[3], c[0]);
    }
}
