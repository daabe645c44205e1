//! The energy-state minimum time to climb (paper III.B): the solve on the paper's grid
//! (Radau 50x3) reaches 278.6 s within 2% with the final conditions and path constraints
//! met; the angle of attack solved by Newton inside the ODE balances lift and weight at
//! every node; the totals and the exact Hessian through the Newton solver match finite
//! differences of the converged model; and an explicit simulation reproduces the final
//! states.

use dymos::grid::{GridSpec, Transcription};
use dymos::{OptimalControlProblem, SimStatus, SimulateOptions};
use dymos_model::{DerivMode, HessianSource};
use dymos_nlp::{NlpSettings, Status, default_solver};
use dymos_problems::energy_climb::problem;
use dymos_problems::min_time_climb::propulsion::G0;

/// The paper's result (Radau 50x3), and the acceptance window of the issue (2%).
const T_F_PAPER: f64 = 278.6;

fn final_of(oc: &OptimalControlProblem, n: &str) -> f64 {
    oc.final_value("phase0", n).unwrap()
}

#[test]
fn radau_50x3_reaches_the_papers_time_and_simulates() {
    let mut oc = problem(GridSpec::new(Transcription::Radau, 50, 3), DerivMode::Auto).unwrap();
    let r = oc
        .run_driver(&*default_solver(), &NlpSettings::default())
        .unwrap();
    assert_eq!(r.status(), Status::Optimal, "{:?}", r.solution.message);
    println!(
        "energy-climb Radau 50x3: {} iterations, Hessian {:?}",
        r.solution.iterations, r.hessian
    );
    assert_eq!(r.hessian, HessianSource::Exact);
    let t_f = final_of(&oc, "time");
    println!("t_f = {t_f:.3} s");
    assert!(
        (t_f - T_F_PAPER).abs() <= 0.02 * T_F_PAPER,
        "t_f = {t_f} s, paper {T_F_PAPER} s"
    );
    let (h, mach) = (final_of(&oc, "h"), final_of(&oc, "mach"));
    assert!((h - 20_000.0).abs() <= 1e-6 * 20_000.0, "h_f = {h}");
    assert!((mach - 1.0).abs() <= 1e-6, "mach_f = {mach}");
    let ts = |n: &str| oc.timeseries("phase0", n).unwrap();
    for h in ts("h") {
        assert!((100.0 - 1e-3..=20_000.0 + 1e-3).contains(&h), "h {h}");
    }
    for a in ts("v_rate") {
        assert!(a.abs() <= 3.0 * G0 * (1.0 + 1e-6), "v_rate {a}");
    }
    // The implicit variable is converged: lift equals weight at every node.
    for (l, m) in ts("f_lift").iter().zip(ts("m")) {
        assert!(
            (l - m * G0).abs() <= 1e-6 * m * G0,
            "L = {l}, m g = {}",
            m * G0
        );
    }
    // Explicit simulation from the solved initial states with the solved control lands on
    // the collocation's final states to the transcription's accuracy. Measured (Radau 50x3):
    // E within 4e-4 relative, m within 3e-5; the energy rate is sensitive to the control's
    // near-corners at the zoom dive and climb, where a 3rd-order segment's polynomial carries
    // most of the collocation error. Asserted with a 5x margin: E 2e-3, m 2e-4.
    let sim = oc.simulate(&SimulateOptions::default()).unwrap();
    let ph = &sim.phases[0];
    assert_eq!(ph.status, SimStatus::Completed, "{:?}", ph.status);
    for (name, rel) in [("E", 2e-3), ("m", 2e-4)] {
        let s = &ph.states.iter().find(|s| s.0 == name).unwrap().1;
        let (sim_f, coll_f) = (*s.last().unwrap(), final_of(&oc, name));
        println!("{name}: simulated {sim_f}, collocation {coll_f}");
        assert!(
            (sim_f - coll_f).abs() <= rel * coll_f.abs(),
            "{name}: simulated {sim_f} vs {coll_f}"
        );
    }
    println!("max simulation error {:?}", ph.max_error);
}

/// Totals of the transcribed problem (the ODE's Newton solver included) from the unified
/// derivative equations match finite differences of the converged model, its components
/// pass check partials, and the exact Hessian of the Lagrangian matches central differences
/// of the gradient, on both transcriptions at a small grid and the initial guess.
#[test]
fn derivatives_through_newton_match_finite_differences() {
    for t in [Transcription::Radau, Transcription::GaussLobatto] {
        let mut oc = problem(GridSpec::new(t, 4, 3), DerivMode::Auto).unwrap();
        let p = oc.problem_mut();
        p.run_model().unwrap();
        let c = p.check_totals(1e-6).unwrap();
        assert!(c.max_rel_err < 1e-5, "{t:?}: totals {}", c.max_rel_err);
        let pc = p.check_partials(1e-6).unwrap();
        assert!(pc.worst_rel() < 1e-5, "{t:?}: {:?}", pc.mismatches(1e-5));
        let (_, m) = p.nlp_size().unwrap();
        let lambda: Vec<f64> = (0..m).map(|k| 0.3 - 0.05 * (k % 13) as f64).collect();
        let h = p.check_hessian(1.0, &lambda, 1e-5).unwrap();
        assert!(h.max_rel_err < 1e-5, "{t:?}: Hessian {}", h.max_rel_err);
    }
}
