//! The Sellar MDA: objective 3.18339 at z = (1.9776, 0), x = 0, with each nonlinear solver.

use dymos_model::*;
use dymos_nlp::{NlpSettings, Status, default_solver};

fn check_optimum(mut p: Problem, expect_exact: bool) {
    p.setup().unwrap();
    // Limited-memory quasi-Newton cannot reach IPOPT's default 1e-8 dual tolerance on this
    // problem reliably (the dual infeasibility stalls near 1e-6), so it gets 1e-6.
    let tol = if expect_exact { 1e-8 } else { 1e-6 };
    let settings = NlpSettings {
        tol,
        ..Default::default()
    };
    let r = p.run_driver(&*default_solver(), &settings).unwrap();
    assert_eq!(r.status(), Status::Optimal, "{:?}", r.solution.message);
    assert_eq!(
        r.hessian == HessianSource::Exact,
        expect_exact,
        "{:?}",
        r.hessian
    );
    assert!(
        (r.objective - 3.18339).abs() < 1e-4,
        "objective {}",
        r.objective
    );
    let z = p.get_val("z").unwrap();
    assert!(
        (z[0] - 1.9776).abs() < 1e-4 && z[1].abs() < 1e-4,
        "z = {z:?}"
    );
    assert!(p.get_val("x").unwrap()[0].abs() < 1e-4);
}

#[test]
fn sellar_newton_hand_partials() {
    check_optimum(
        dymos_problems::sellar::sellar(NonlinearSolver::newton(), false),
        false,
    );
}

#[test]
fn sellar_nlbgs_hand_partials() {
    check_optimum(
        dymos_problems::sellar::sellar(NonlinearSolver::nlbgs(), false),
        false,
    );
}

#[test]
fn sellar_newton_dual_numbers_exact_hessian() {
    check_optimum(
        dymos_problems::sellar::sellar(NonlinearSolver::newton(), true),
        true,
    );
}

#[test]
fn sellar_nlbgs_without_aitken() {
    let o = NlbgsOptions {
        aitken: false,
        ..Default::default()
    };
    check_optimum(
        dymos_problems::sellar::sellar(NonlinearSolver::Nlbgs(o), true),
        true,
    );
}

#[test]
fn sellar_mda_values() {
    // At the start point z = (5, 2), x = 1 the coupled solution is y1 = 25.5883, y2 = 12.0585
    // (OpenMDAO's Sellar tests assert these values).
    let mut p = dymos_problems::sellar::sellar(NonlinearSolver::newton(), false);
    p.setup().unwrap();
    p.run_model().unwrap();
    assert!((p.get_val("y1").unwrap()[0] - 25.58830237).abs() < 1e-6);
    assert!((p.get_val("y2").unwrap()[0] - 12.05848815).abs() < 1e-6);
}

#[test]
fn sellar_totals_match_fd() {
    for ad in [false, true] {
        for s in [NonlinearSolver::newton(), NonlinearSolver::nlbgs()] {
            let mut p = dymos_problems::sellar::sellar(s, ad);
            p.setup().unwrap();
            p.run_model().unwrap();
            let c = p.check_totals(1e-6).unwrap();
            assert!(
                c.max_rel_err < 1e-5,
                "rel err {} ({:?} vs {:?})",
                c.max_rel_err,
                c.computed,
                c.fd
            );
        }
    }
}

#[test]
fn sellar_partials_check() {
    let mut p = dymos_problems::sellar::sellar(NonlinearSolver::newton(), false);
    p.setup().unwrap();
    p.run_model().unwrap();
    let c = p.check_partials(1e-6).unwrap();
    assert!(c.worst_rel() < 1e-6, "{c}");
    assert!(c.rows.iter().all(|r| r.declared), "{c}");
}

#[test]
fn sellar_exact_hessian_through_newton_matches_fd() {
    let mut p = dymos_problems::sellar::sellar(NonlinearSolver::newton(), true);
    p.setup().unwrap();
    p.run_model().unwrap();
    let c = p.check_hessian(1.0, &[0.7, -0.3], 1e-5).unwrap();
    assert!(c.max_rel_err < 1e-6, "{c:?}");
}

#[test]
fn sellar_hand_partials_fall_back_to_limited_memory_with_a_reason() {
    let mut p = dymos_problems::sellar::sellar(NonlinearSolver::newton(), false);
    p.setup().unwrap();
    let e = p
        .check_hessian(1.0, &[0.0, 0.0], 1e-5)
        .unwrap_err()
        .to_string();
    assert!(e.contains("no exact Hessian"), "{e}");
    let r = p
        .run_driver(
            &*default_solver(),
            &NlpSettings {
                tol: 1e-6,
                ..Default::default()
            },
        )
        .unwrap();
    match r.hessian {
        HessianSource::LimitedMemory(why) => assert!(
            why.contains("d1") && why.contains("second derivatives"),
            "{why}"
        ),
        HessianSource::Exact => panic!("expected limited memory"),
    }
}
