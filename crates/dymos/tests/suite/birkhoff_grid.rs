//! The Birkhoff grids (LGL and CGL nodes, quadrature weights, scaled barycentric weights and the
//! Birkhoff matrix) at 10, 100 and 1,000 nodes, against 40-digit values computed by
//! `data/birkhoff_reference.py` (mpmath; its docstring says how, independently of the Rust
//! algorithms), and the matrix identities.
//!
//! Tolerances (`eps` = 2.2e-16; the test prints the worst error over tolerance per kind, all
//! below 0.65 at the last run):
//! * nodes: absolute `8 eps` (Newton on `P'_N` polishes to rounding; CGL are sines);
//! * quadrature weights: relative `4 n eps` (the LGL closed form squares `P_N(tau)`, whose
//!   rounding grows with the recurrence length: 0.64 of it at n = 1000; Clenshaw-Curtis sums
//!   `n/2` cosines);
//! * barycentric ratios `w_j / w_0`: relative `n^2 eps / 4`: the ratio's condition number in
//!   the nodes is `sum_k 1/|x_j - x_k|`, about `n^2` near the ends, times the nodes' own
//!   rounding (the reference uses the exact nodes);
//! * Birkhoff entries: absolute `16 eps` (the orthogonal expansions keep every entry to
//!   rounding, below 1e-16 even at n = 1000);
//! * identities: `B 1 = tau + 1` and the last row equal to `w` to `n eps`; `B D = I - 1 e_0^T`
//!   to `8 n^2 eps` relative to the size of `D` (whose entries reach `n^2/4`); `D B p = p` for
//!   Legendre polynomials of degree below `N` to `8 n^2 eps` for the same reason (4.2 n^2 eps
//!   measured at n = 1000).

use dymos::grid::{
    BirkhoffGrid, BirkhoffNodes, Matrix, differentiation_matrix, legendre,
    scaled_barycentric_weights,
};
use std::collections::HashMap;

const EPS: f64 = f64::EPSILON;

fn family(name: &str) -> BirkhoffNodes {
    match name {
        "lgl" => BirkhoffNodes::Lgl,
        "cgl" => BirkhoffNodes::Cgl,
        other => panic!("unknown family {other}"),
    }
}

fn reference() -> Vec<(String, usize, String, usize, usize, f64)> {
    let text = include_str!("../data/birkhoff_reference.txt");
    text.lines()
        .filter(|l| !l.trim().is_empty())
        .map(|l| {
            let f: Vec<&str> = l.split_whitespace().collect();
            (
                f[0].to_string(),
                f[1].parse().unwrap(),
                f[2].to_string(),
                f[3].parse().unwrap(),
                f[4].parse().unwrap(),
                f[5].parse().unwrap(),
            )
        })
        .collect()
}

#[test]
fn nodes_weights_and_b_entries_match_the_extended_precision_reference() {
    let mut grids: HashMap<(String, usize), (BirkhoffGrid, Vec<f64>)> = HashMap::new();
    let mut worst: HashMap<(String, usize, String), f64> = HashMap::new();
    let data = reference();
    assert!(
        data.len() >= 150,
        "reference file truncated: {} lines",
        data.len()
    );
    for (fam, n, kind, i, j, value) in data {
        let (g, bary) = grids.entry((fam.clone(), n)).or_insert_with(|| {
            let g = BirkhoffGrid::new(family(&fam), n).unwrap();
            let w = scaled_barycentric_weights(&g.nodes);
            (g, w)
        });
        let nf = n as f64;
        let (err, tol) = match kind.as_str() {
            "node" => ((g.nodes[i] - value).abs(), 8.0 * EPS),
            "weight" => ((g.weights[i] - value).abs() / value.abs(), 4.0 * nf * EPS),
            "bary" => (
                ((bary[i] / bary[0]) - value).abs() / value.abs(),
                0.25 * nf * nf * EPS,
            ),
            "B" => ((g.b[(i, j)] - value).abs(), 16.0 * EPS),
            other => panic!("unknown kind {other}"),
        };
        let w = worst.entry((fam.clone(), n, kind.clone())).or_insert(0.0);
        *w = w.max(err / tol);
        assert!(
            err <= tol,
            "{fam} n={n} {kind}[{i}][{j}]: error {err:e} above {tol:e} (reference {value})"
        );
    }
    let mut keys: Vec<_> = worst.into_iter().collect();
    keys.sort_by(|a, b| a.0.partial_cmp(&b.0).unwrap());
    for (k, v) in keys {
        eprintln!("{k:?}: worst error / tolerance = {v:.3}");
    }
}

fn identities(fam: BirkhoffNodes, n: usize) {
    let w = identities_worst(fam, n);
    eprintln!(
        "{fam:?} n={n}: worst B D and D B errors / (n^2 eps) = {:.3}, {:.3}",
        w.0, w.1
    );
}

fn identities_worst(fam: BirkhoffNodes, n: usize) -> (f64, f64) {
    let g = BirkhoffGrid::new(fam, n).unwrap();
    let nf = n as f64;
    let b: &Matrix = &g.b;
    // the last row is the quadrature weights; the first is zero
    for j in 0..n {
        assert!(
            (b[(n - 1, j)] - g.weights[j]).abs() <= nf * EPS * g.weights[j].abs().max(1.0 / nf)
        );
        assert_eq!(b[(0, j)], 0.0);
    }
    // B 1 = tau + 1
    let ones = b.mul_vec(&vec![1.0; n]);
    for (i, (&got, &tau)) in ones.iter().zip(&g.nodes).enumerate() {
        assert!(
            (got - (tau + 1.0)).abs() <= nf * EPS,
            "{fam:?} n={n} (B 1)[{i}] = {got} vs {}",
            tau + 1.0
        );
    }
    let d = differentiation_matrix(&g.nodes, &g.nodes).unwrap();
    let tol = 8.0 * nf * nf * EPS;
    let mut worst = (0.0f64, 0.0f64);
    // B D x = x - x_0 for any x (here: a few vectors of mixed signs and sizes)
    for seed in 0..3 {
        let x: Vec<f64> = (0..n)
            .map(|i| ((i * 7 + seed * 13) as f64 * 0.37).sin() + 0.1 * seed as f64)
            .collect();
        let bdx = b.mul_vec(&d.mul_vec(&x));
        for i in 0..n {
            let want = x[i] - x[0];
            worst.0 = worst.0.max((bdx[i] - want).abs() / (nf * nf * EPS));
            assert!(
                (bdx[i] - want).abs() <= tol,
                "{fam:?} n={n} seed {seed}: (B D x)[{i}] = {} vs {want}",
                bdx[i]
            );
        }
    }
    // D B p = p for polynomials of degree <= N - 1 (Legendre, so they stay of size 1)
    for deg in [0, 1, 2, n / 2, n - 2].into_iter().filter(|&d| d + 2 <= n) {
        let p: Vec<f64> = g.nodes.iter().map(|&t| legendre(deg, t)).collect();
        let dbp = d.mul_vec(&b.mul_vec(&p));
        for i in 0..n {
            worst.1 = worst.1.max((dbp[i] - p[i]).abs() / (nf * nf * EPS));
            assert!(
                (dbp[i] - p[i]).abs() <= tol,
                "{fam:?} n={n} degree {deg}: (D B p)[{i}] = {} vs {}",
                dbp[i],
                p[i]
            );
        }
    }
    worst
}

#[test]
fn birkhoff_identities_at_10_and_100_nodes() {
    for fam in [BirkhoffNodes::Lgl, BirkhoffNodes::Cgl] {
        for n in [3, 10, 100] {
            identities(fam, n);
        }
    }
}

#[test]
fn birkhoff_identities_at_1000_nodes() {
    for fam in [BirkhoffNodes::Lgl, BirkhoffNodes::Cgl] {
        identities(fam, 1000);
    }
}

#[test]
fn too_few_nodes_is_an_error() {
    assert!(BirkhoffGrid::new(BirkhoffNodes::Lgl, 1).is_err());
    assert!(BirkhoffGrid::new(BirkhoffNodes::Cgl, 0).is_err());
}
