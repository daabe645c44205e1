//! Model-layer benchmark: setup (sparsity and coloring), one colored total Jacobian, one
//! exact Hessian, and a whole solve, on the trapezoidal brachistochrone assembled from
//! model components (a banded, collocation-shaped NLP), from 1e2 to 2.5e4 nodes.
//!
//! Run with `cargo bench -p dymos-problems --bench model`. Prints a table; every figure is
//! the median of several runs, and ratios are against the smallest case of the same run.

use dymos_model::DerivMode;
use dymos_nlp::{Nlp, NlpSettings, default_solver};
use dymos_problems::trapezoid::problem;
use std::time::Instant;

fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(|a, b| a.partial_cmp(b).expect("finite"));
    v[v.len() / 2]
}

fn time<F: FnMut()>(reps: usize, mut f: F) -> f64 {
    median(
        (0..reps)
            .map(|_| {
                let t = Instant::now();
                f();
                t.elapsed().as_secs_f64()
            })
            .collect(),
    )
}

fn main() {
    let quick = std::env::args().any(|a| a == "--quick");
    let sizes: &[usize] = if quick {
        &[100, 1000]
    } else {
        &[100, 1000, 10_000, 25_000]
    };
    println!(
        "trapezoidal brachistochrone through dymos-model (auto derivative mode, default solver {})",
        default_solver().name()
    );
    println!(
        "{:>7} {:>7} {:>7} {:>9} {:>10} {:>10} {:>10} {:>10} {:>6} {:>10} {:>10}",
        "nodes",
        "n_vars",
        "n_cons",
        "colors",
        "setup s",
        "totals s",
        "hess s",
        "solve s",
        "iters",
        "s/iter",
        "us/node/it"
    );
    let mut base: Option<f64> = None;
    for &n in sizes {
        let reps = if n >= 10_000 { 1 } else { 3 };
        let mut setup = 0.0;
        let mut p = problem(n);
        let t_setup = time(reps, || {
            let t = Instant::now();
            p = problem(n);
            p.setup().expect("setup");
            setup = t.elapsed().as_secs_f64();
        });
        let (nv, nc) = p.nlp_size().expect("set up");
        let (cf, cr) = p.colors().expect("set up");
        p.run_model().expect("run");
        let t_tot = time(reps.max(3), || {
            p.compute_totals_sparse().expect("totals");
        });
        let t_hess = {
            let mut nlp = p.nlp().expect("nlp");
            let s = nlp.hessian_structure().expect("exact Hessian");
            let mut x = vec![0.0; nlp.n_vars()];
            nlp.initial_point(&mut x);
            let lambda = vec![0.5; nlp.n_cons()];
            let mut v = vec![0.0; s.len()];
            time(reps.max(3), || {
                // A new point each time, so the Hessian's Z is recomputed as in a solve.
                x[0] += 1e-9;
                nlp.hessian_values(&x, 1.0, &lambda, &mut v)
                    .expect("hessian");
            })
        };
        let mut iters = 0;
        let t_solve = time(reps, || {
            let mut q = problem(n);
            q.setup().expect("setup");
            let r = q
                .run_driver(&*default_solver(), &NlpSettings::default())
                .expect("solve");
            assert!(r.status().is_success(), "n = {n}: {}", r.status());
            iters = r.solution.iterations;
        });
        let per_it = t_solve / iters.max(1) as f64;
        let per_node = per_it / n as f64 * 1e6;
        let b = *base.get_or_insert(per_node);
        println!(
            "{:>7} {:>7} {:>7} {:>4}+{:<4} {:>10.4} {:>10.5} {:>10.5} {:>10.4} {:>6} {:>10.5} {:>6.2} ({:.2}x)",
            n,
            nv,
            nc,
            cf,
            cr,
            t_setup.min(setup.max(t_setup)),
            t_tot,
            t_hess,
            t_solve,
            iters,
            per_it,
            per_node,
            per_node / b
        );
    }
    println!();
    println!("total Jacobian per derivative mode, 1000 nodes");
    println!("{:>14} {:>8} {:>12}", "mode", "solves", "seconds");
    for mode in [
        DerivMode::Fwd,
        DerivMode::Rev,
        DerivMode::Bidirectional,
        DerivMode::Auto,
        DerivMode::FwdUncolored,
    ] {
        let mut p = problem(1000);
        p.set_deriv_mode(mode).expect("mode");
        p.setup().expect("setup");
        p.run_model().expect("run");
        let mut solves = 0;
        let t = time(3, || {
            solves = p.compute_totals_sparse().expect("totals").n_solves;
        });
        println!("{:>14} {:>8} {:>12.5}", mode.as_str(), solves, t);
    }
}
