//! One Birkhoff segment of many nodes (issue 16: "set-up plus coloring of a 1,000-node
//! phase well under a second"): the total-Jacobian colors of the brachistochrone do not grow
//! from 50 to 200 to 1,000 nodes, and the linear rows of the dense Birkhoff block, computed
//! once by sparse transposed solves, are the Birkhoff matrix's closed-form identities.

use dymos::grid::{GridSpec, lgl};
use dymos_model::DerivMode;
use dymos_problems::brachistochrone::problem;

#[test]
fn colors_of_one_segment_do_not_grow_from_50_to_1000_nodes() {
    let mut counts = Vec::new();
    for n in [50, 200, 1000] {
        let p = problem(GridSpec::birkhoff(n), DerivMode::Auto).unwrap();
        let (fwd, rev) = p.problem().colors().unwrap();
        eprintln!("Birkhoff 1 x {n} nodes: {fwd} forward + {rev} reverse colors");
        counts.push(fwd + rev);
    }
    assert!(counts.iter().all(|&c| c == counts[0]), "colors {counts:?}");
}

/// The state defect `X - x_a - B V` of `x` at 1,000 LGL nodes, from the totals: its
/// derivative in `V` is `-B`, and `B` integrates polynomials from -1, so (closed forms) row
/// `i` sums to `-(tau_i + 1)` and its product with the nodes is `-(tau_i^2 - 1) / 2`; the
/// last row (`x_b - x_a - w^T V`) sums to `-2`; the derivative in `X_i` is 1 and in `x_a`
/// -1. Each row is one sparse transposed solve through the model.
#[test]
fn linear_rows_of_a_1000_node_segment_are_the_birkhoff_identities() {
    let n = 1000;
    let mut oc = problem(GridSpec::birkhoff(n), DerivMode::Auto).unwrap();
    let t = oc.problem_mut().compute_totals_sparse().unwrap();
    let (xs, gs) = oc.problem().nlp_names().unwrap();
    // Per column: the node of a `V` column, and of an `X` column.
    let (mut v_node, mut x_node) = (vec![None; xs.len()], vec![None; xs.len()]);
    let mut xa = None;
    for (c, (v, k)) in xs.iter().enumerate() {
        match v.as_str() {
            "phase0.state_rates:x" => v_node[c] = Some(*k),
            "phase0.states:x" => x_node[c] = Some(*k),
            "phase0.initial_states:x" => xa = Some(c),
            _ => {}
        }
    }
    let first_row = gs
        .iter()
        .position(|(c, _)| c == "phase0.birkhoff_x.defect")
        .unwrap();
    let tau = lgl(n).unwrap().nodes;
    let mut sum = vec![0.0; n + 1];
    let mut moment = vec![0.0; n + 1];
    let mut dx = vec![f64::NAN; n + 1];
    let mut dxa = vec![f64::NAN; n + 1];
    for k in 0..t.values.len() {
        // row 0 is the objective
        let Some(i) = t.rows[k].checked_sub(1 + first_row).filter(|&i| i <= n) else {
            continue;
        };
        let (c, v) = (t.cols[k], t.values[k]);
        if let Some(j) = v_node[c] {
            sum[i] += v;
            moment[i] += v * tau[j];
        } else if Some(c) == xa {
            dxa[i] = v;
        } else if x_node[c] == Some(i) {
            dx[i] = v;
        }
    }
    for i in 0..n {
        assert!((sum[i] + tau[i] + 1.0).abs() < 1e-11, "row {i}: {}", sum[i]);
        let m = -(tau[i] * tau[i] - 1.0) / 2.0;
        assert!((moment[i] - m).abs() < 1e-11, "row {i}: {}", moment[i]);
        assert_eq!(dxa[i], -1.0, "row {i}");
        // X_0 and X_{n-1} are fixed (fix_initial, fix_final): no columns
        if 0 < i && i < n - 1 {
            assert_eq!(dx[i], 1.0, "row {i}");
        }
    }
    assert!((sum[n] + 2.0).abs() < 1e-11, "final row: {}", sum[n]);
    assert_eq!(dxa[n], -1.0, "final row");
}
