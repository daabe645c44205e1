//! The test problems' derivatives against central finite differences.

use dymos_nlp::Nlp;
use dymos_nlp::test_problems::{
    Brachistochrone, Hs035, Hs040, Hs065, Hs071, Hs076, InfeasibleDisk, LogDomain, TestProblem,
};

/// A deterministic pseudo-random sequence in [-1, 1].
struct Lcg(u64);
impl Lcg {
    fn next(&mut self) -> f64 {
        self.0 = self
            .0
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        ((self.0 >> 11) as f64 / (1u64 << 53) as f64) * 2.0 - 1.0
    }
}

fn close(a: f64, b: f64, what: &str) {
    let tol = 1e-5 * (1.0 + a.abs().max(b.abs()));
    assert!(
        (a - b).abs() <= tol,
        "{what}: analytic {a} vs finite difference {b}"
    );
}

/// Check gradient, Jacobian and Hessian of `p` at `x` (a point inside its domain).
fn check(p: &mut dyn TestProblem, x: &[f64]) {
    let name = p.name();
    let (n, m) = (p.n_vars(), p.n_cons());
    let h = 1e-6;
    let mut rng = Lcg(42);
    let lambda: Vec<f64> = (0..m).map(|_| rng.next()).collect();
    let sigma = 0.7;

    let mut grad = vec![0.0; n];
    p.gradient(x, &mut grad).unwrap();
    let jac_s = p.jacobian_structure();
    let mut jac = vec![0.0; jac_s.len()];
    p.jacobian_values(x, &mut jac).unwrap();
    let mut dense_j = vec![0.0; m * n];
    for (&(r, c), v) in jac_s.iter().zip(&jac) {
        dense_j[r * n + c] += v;
    }
    // grad of the Lagrangian sigma f + lambda^T g, analytic.
    let lag_grad = |p: &mut dyn TestProblem, x: &[f64]| -> Vec<f64> {
        let mut gr = vec![0.0; n];
        p.gradient(x, &mut gr).unwrap();
        let s = p.jacobian_structure();
        let mut v = vec![0.0; s.len()];
        p.jacobian_values(x, &mut v).unwrap();
        let mut out: Vec<f64> = gr.iter().map(|g| sigma * g).collect();
        for (&(r, c), val) in s.iter().zip(&v) {
            out[c] += lambda[r] * val;
        }
        out
    };
    let mut hess_dense = vec![0.0; n * n];
    let hs = p.hessian_structure().expect("test problems have a Hessian");
    let mut hv = vec![0.0; hs.len()];
    p.hessian_values(x, sigma, &lambda, &mut hv).unwrap();
    for (&(r, c), v) in hs.iter().zip(&hv) {
        assert!(
            r >= c,
            "{name}: Hessian entry ({r}, {c}) above the diagonal"
        );
        hess_dense[r * n + c] += v;
    }

    for j in 0..n {
        let mut xp = x.to_vec();
        let mut xm = x.to_vec();
        xp[j] += h;
        xm[j] -= h;
        let fd = (p.objective(&xp).unwrap() - p.objective(&xm).unwrap()) / (2.0 * h);
        close(grad[j], fd, &format!("{name}: df/dx{j}"));
        let mut gp = vec![0.0; m];
        let mut gm = vec![0.0; m];
        p.constraints(&xp, &mut gp).unwrap();
        p.constraints(&xm, &mut gm).unwrap();
        for i in 0..m {
            let fd = (gp[i] - gm[i]) / (2.0 * h);
            close(dense_j[i * n + j], fd, &format!("{name}: dg{i}/dx{j}"));
        }
        let lp = lag_grad(p, &xp);
        let lm = lag_grad(p, &xm);
        for i in j..n {
            let fd = (lp[i] - lm[i]) / (2.0 * h);
            close(
                hess_dense[i * n + j],
                fd,
                &format!("{name}: d2L/dx{i}dx{j}"),
            );
        }
    }
}

fn x0_of(p: &dyn TestProblem) -> Vec<f64> {
    let mut x = vec![0.0; p.n_vars()];
    p.initial_point(&mut x);
    x
}

fn jittered(p: &dyn TestProblem, seed: u64) -> Vec<f64> {
    let mut rng = Lcg(seed);
    x0_of(p).iter().map(|v| v + 0.1 * rng.next()).collect()
}

#[test]
fn hock_schittkowski_derivatives() {
    for mut p in dymos_nlp::test_problems::hock_schittkowski() {
        let x0 = x0_of(&*p);
        check(&mut *p, &x0);
        let xj = jittered(&*p, 7);
        check(&mut *p, &xj);
    }
}

#[test]
fn other_problem_derivatives() {
    let mut problems: Vec<Box<dyn TestProblem>> = vec![
        Box::new(InfeasibleDisk),
        Box::new(LogDomain::default()),
        Box::new(Brachistochrone::new(5)),
    ];
    for p in &mut problems {
        let xj = jittered(&**p, 3);
        let mut xj = xj;
        if p.name() == "log_domain" {
            xj = vec![0.7, 1.9];
        }
        check(&mut **p, &xj);
    }
}

#[test]
fn sizes_and_names() {
    let b = Brachistochrone::with_vars(100_000);
    assert_eq!(b.n_vars(), 100_001);
    assert_eq!(b.n_cons(), 3 * b.n_segments);
    assert_eq!(b.jacobian_structure().len(), 19 * b.n_segments);
    assert_eq!(Brachistochrone::with_vars(1000).n_vars(), 1001);
    let names: Vec<_> = dymos_nlp::test_problems::hock_schittkowski()
        .iter()
        .map(|p| p.name())
        .collect();
    assert_eq!(names, ["hs035", "hs040", "hs065", "hs071", "hs076"]);
    for p in [&Hs035 as &dyn TestProblem, &Hs040, &Hs065, &Hs071, &Hs076] {
        assert!(p.known_solution().unwrap().source.contains("Hock"));
    }
}

#[test]
fn known_optima_are_feasible_and_match_objective() {
    for mut p in dymos_nlp::test_problems::hock_schittkowski() {
        let k = p.known_solution().unwrap();
        let x = k.x.unwrap();
        let f = p.objective(&x).unwrap();
        assert!(
            (f - k.objective).abs() <= 1e-6 * k.objective.abs().max(1.0),
            "{}: f(x*) = {f}",
            p.name()
        );
        let (mut gl, mut gu) = (vec![0.0; p.n_cons()], vec![0.0; p.n_cons()]);
        p.con_bounds(&mut gl, &mut gu);
        let mut g = vec![0.0; p.n_cons()];
        p.constraints(&x, &mut g).unwrap();
        for i in 0..g.len() {
            assert!(
                g[i] >= gl[i] - 1e-6 && g[i] <= gu[i] + 1e-6,
                "{}: g{i}(x*) = {}",
                p.name(),
                g[i]
            );
        }
    }
}
