//! `solve_segments` (Dymos' option): the states inside each segment solved by Newton from
//! the segment's first (forward) or last (backward) value. The brachistochrone reaches its
//! known answer under Radau and Gauss-Lobatto, both directions, compressed and not; the
//! NLP's answer is the plain transcription's on the same grid (the solved defects are the
//! same equations, only moved from the optimizer into Newton); the optimizer sees only
//! the segment ends; the totals and Hessian through the Newton solve match finite
//! differences; simulation confirms the solution; options it cannot honour are refused.

use crate::common;
use common::move_to_random_point;
use dymos::grid::{GridSpec, SolveSegments, Transcription};
use dymos::refine::{RefineOptions, RefineStatus, SolveInfo, refine};
use dymos::{
    Bound, DymosError, Loc, OptimalControlProblem, SimStatus, SimulateOptions, StateOptions,
};
use dymos_model::DerivMode;
use dymos_nlp::{NlpSettings, Status, default_solver};
use dymos_problems::brachistochrone::{phase, problem, problem_of};

/// The known answer (known-answers.md: IPOPT at tight tolerance).
const T_F: f64 = 1.801603;

/// A tight optimizer tolerance, for comparing two formulations' answers node by node.
const TIGHT: f64 = 1e-10;

fn solve(p: &mut OptimalControlProblem) -> usize {
    solve_to(p, NlpSettings::default().tol)
}

fn solve_to(p: &mut OptimalControlProblem, tol: f64) -> usize {
    let settings = NlpSettings {
        tol,
        ..NlpSettings::default()
    };
    let r = p.run_driver(&*default_solver(), &settings).unwrap();
    assert_eq!(r.solution.status, Status::Optimal);
    r.solution.iterations
}

fn final_time(p: &OptimalControlProblem) -> f64 {
    *p.timeseries("phase0", "time").unwrap().last().unwrap()
}

fn grid(t: Transcription, compressed: bool, solve: SolveSegments) -> GridSpec {
    GridSpec::new(t, 10, 3)
        .with_compressed(compressed)
        .with_solve_segments(solve)
}

/// Both directions, both transcriptions, compressed and uncompressed: t_f within 1e-6
/// (Radau) and 5e-6 (Gauss-Lobatto) of the known 1.801603 (the issue asks 1e-3), the end
/// point reached, and the defects of the solved states (no longer constraints) converged
/// by Newton.
#[test]
fn brachistochrone_reaches_the_known_final_time() {
    // Gauss-Lobatto 10x3's own discretization error is 1.3e-6 in t_f (the plain
    // transcription on this grid gives the same 1.8016043: see the next test).
    for (t, tol) in [
        (Transcription::Radau, 1e-6),
        (Transcription::GaussLobatto, 5e-6),
    ] {
        for compressed in [true, false] {
            for solve in [SolveSegments::Forward, SolveSegments::Backward] {
                let case = format!("{} compressed={compressed} {}", t.name(), solve.key());
                let mut p = problem(grid(t, compressed, solve), DerivMode::Auto).unwrap();
                solve_and_check(&mut p, &case, tol);
            }
        }
    }
}

fn solve_and_check(p: &mut OptimalControlProblem, case: &str, tol: f64) {
    solve(p);
    let tf = final_time(p);
    assert!((tf - T_F).abs() < tol, "{case}: t_f = {tf}");
    let end = |s: &str, k: usize| p.timeseries("phase0", s).unwrap()[k];
    let last = p.timeseries("phase0", "time").unwrap().len() - 1;
    for (s, at0, at1) in [("x", 0.0, 10.0), ("y", 10.0, 5.0)] {
        assert!((end(s, 0) - at0).abs() < 1e-8, "{case}: {s}(0)");
        assert!((end(s, last) - at1).abs() < 1e-8, "{case}: {s}(t_f)");
    }
    assert!(end("v", 0).abs() < 1e-8, "{case}: v(0)");
    for s in ["x", "y", "v"] {
        let d = p
            .problem()
            .get_val(&format!("phase0.collocation_{s}.defect"))
            .unwrap();
        let worst = d.iter().fold(0.0f64, |m, v| m.max(v.abs()));
        assert!(worst < 1e-9, "{case}: defect of {s} {worst:e}");
    }
}

/// The same NLP answer as the plain transcription on the same grid: the collocation
/// equations are the same, so the solutions agree to the solver's tolerance at every node.
#[test]
fn the_answer_is_the_plain_transcriptions() {
    for t in [Transcription::Radau, Transcription::GaussLobatto] {
        let mut plain = problem(grid(t, true, SolveSegments::Off), DerivMode::Auto).unwrap();
        solve_to(&mut plain, TIGHT);
        for solve_dir in [SolveSegments::Forward, SolveSegments::Backward] {
            let mut p = problem(grid(t, true, solve_dir), DerivMode::Auto).unwrap();
            solve_to(&mut p, TIGHT);
            let case = format!("{} {}", t.name(), solve_dir.key());
            assert!(
                (final_time(&p) - final_time(&plain)).abs() < 1e-9,
                "{case}: t_f {} vs {}",
                final_time(&p),
                final_time(&plain)
            );
            // Measured at tol 1e-10: states within 6e-9, theta within 5e-5 deg (its value
            // at the end node is extrapolated and weakly determined).
            for (s, tol) in [("x", 1e-7), ("y", 1e-7), ("v", 1e-7), ("theta", 2e-4)] {
                let a = p.timeseries("phase0", s).unwrap();
                let b = plain.timeseries("phase0", s).unwrap();
                let worst = a
                    .iter()
                    .zip(&b)
                    .fold(0.0f64, |m, (u, v)| m.max((u - v).abs()));
                assert!(worst < tol, "{case}: {s} differs by {worst:e}");
            }
        }
    }
}

/// The optimizer sees only the segment ends. Counted by hand for 10 Radau segments of
/// order 3: the duration and the 30 control values always, with 9 x 2 control value and
/// rate continuity constraints; compressed forward, no state value (the initial ones are
/// fixed) and the x(t_f), y(t_f) boundary constraints; uncompressed forward, also the first
/// value of segments 2-10 for 3 states (27), tied by 27 state continuity constraints.
#[test]
fn the_optimizer_sees_only_the_segment_ends() {
    let size = |g: GridSpec| {
        let p = problem(g, DerivMode::Auto).unwrap();
        p.problem().nlp_size().unwrap()
    };
    let f = SolveSegments::Forward;
    assert_eq!(size(grid(Transcription::Radau, true, f)), (31, 2 + 9 * 2));
    assert_eq!(
        size(grid(Transcription::Radau, false, f)),
        (31 + 27, 2 + 27 + 9 * 2)
    );
    // The plain grid: 3 states at 31 inputs, x, y fixed at both ends and v at the first.
    let plain = size(grid(Transcription::Radau, true, SolveSegments::Off));
    assert_eq!(plain.0, 31 + 3 * 31 - 5);
    // Backward: the final x, y are fixed, v(t_f) is the one state design value; the
    // initial values are constrained.
    assert_eq!(
        size(grid(Transcription::Radau, true, SolveSegments::Backward)),
        (32, 3 + 9 * 2)
    );
}

/// A state's own option overrides the grid's: only `v` solved on a plain grid, or every
/// state but `v` on a solved one, reach the same answer.
#[test]
fn a_states_option_overrides_the_grids() {
    let mut ph = phase(grid(Transcription::Radau, true, SolveSegments::Off));
    let v = ph.state_mut("v").unwrap();
    *v = v.clone().solve_segments(SolveSegments::Forward);
    let mut p = problem_of(ph, DerivMode::Auto).unwrap();
    // v's 30 values after the fixed first leave the optimizer.
    assert_eq!(p.problem().nlp_size().unwrap().0, 31 + 3 * 31 - 5 - 30);
    solve(&mut p);
    assert!((final_time(&p) - T_F).abs() < 1e-5);

    let mut ph = phase(grid(Transcription::Radau, true, SolveSegments::Forward));
    let v = ph.state_mut("v").unwrap();
    *v = v.clone().solve_segments(SolveSegments::Off);
    let mut p = problem_of(ph, DerivMode::Auto).unwrap();
    assert_eq!(p.problem().nlp_size().unwrap().0, 31 + 30);
    solve(&mut p);
    assert!((final_time(&p) - T_F).abs() < 1e-5);
}

/// The totals and the Hessian of the Lagrangian through the Newton solve match finite
/// differences (each finite-difference evaluation re-converges Newton) at a random point.
#[test]
fn totals_and_hessian_match_finite_differences_at_a_random_point() {
    for t in [Transcription::Radau, Transcription::GaussLobatto] {
        for (compressed, solve) in [
            (true, SolveSegments::Forward),
            (false, SolveSegments::Forward),
            (false, SolveSegments::Backward),
        ] {
            let case = format!("{} compressed={compressed} {}", t.name(), solve.key());
            let g = GridSpec::new(t, 3, 3)
                .with_compressed(compressed)
                .with_solve_segments(solve);
            let mut oc = problem(g, DerivMode::Auto).unwrap();
            move_to_random_point(&mut oc);
            let p = oc.problem_mut();
            p.run_model().unwrap();
            let c = p.check_totals(1e-6).unwrap();
            assert!(c.max_rel_err < 1e-5, "{case} totals: {}", c.max_rel_err);
            let m = p.nlp_size().unwrap().1;
            let lambda: Vec<f64> = (0..m).map(|k| ((k * 7 % 11) as f64 - 5.0) / 5.0).collect();
            let h = p.check_hessian(1.0, &lambda, 1e-5).unwrap();
            assert!(h.max_rel_err < 1e-5, "{case} Hessian: {}", h.max_rel_err);
        }
    }
}

/// Simulating the solved-segments solution from its initial state with its control lands
/// on the collocation solution as closely as simulating the plain solution does.
#[test]
fn simulation_confirms_the_solution() {
    let mut plain = problem(
        grid(Transcription::Radau, true, SolveSegments::Off),
        DerivMode::Auto,
    )
    .unwrap();
    solve(&mut plain);
    let reference = plain
        .simulate(&SimulateOptions::default())
        .unwrap()
        .max_error();
    for solve_dir in [SolveSegments::Forward, SolveSegments::Backward] {
        let g = grid(Transcription::Radau, true, solve_dir);
        let mut p = problem(g, DerivMode::Auto).unwrap();
        solve(&mut p);
        let sim = p.simulate(&SimulateOptions::default()).unwrap();
        assert_eq!(sim.phases[0].status, SimStatus::Completed);
        let err = sim.max_error();
        assert!(
            err < 1e-3 && (err - reference).abs() < 1e-5,
            "{}: {err:e} vs plain {reference:e}",
            solve_dir.key()
        );
    }
}

/// The typed refusal: the phase, the option and the transcription named.
fn assert_refused(e: DymosError, option: &str, transcription: &str) {
    match &e {
        DymosError::UnsupportedByTranscription {
            phase,
            option: o,
            transcription: t,
            ..
        } => {
            assert_eq!(phase, "phase0");
            assert!(o.contains(option), "{o}");
            assert_eq!(*t, transcription);
        }
        other => panic!("expected UnsupportedByTranscription, got {other:?}"),
    }
}

#[test]
fn options_it_cannot_honour_are_refused() {
    // Forward solves the final value: fix_final (every element or one) and final bounds.
    let fwd = || phase(grid(Transcription::Radau, true, SolveSegments::Forward));
    let mut ph = fwd();
    let v = ph.state_mut("v").unwrap();
    *v = v.clone().fix_final(true);
    let e = problem_of(ph, DerivMode::Auto).err().unwrap();
    assert_refused(
        e,
        "fix_final of state 'v' with solve_segments forward",
        "Radau",
    );

    let mut ph = fwd();
    let v = ph.state_mut("v").unwrap();
    *v = v.clone().final_bounds(0.0, 20.0);
    let e = problem_of(ph, DerivMode::Auto).err().unwrap();
    assert_refused(e, "final_bounds of state 'v'", "Radau");

    // Backward solves the initial value: fix_initial, initial bounds, a connected initial.
    let bwd = || {
        phase(grid(
            Transcription::GaussLobatto,
            true,
            SolveSegments::Backward,
        ))
    };
    let mut ph = bwd();
    let v = ph.state_mut("v").unwrap();
    *v = v.clone().fix_initial(true);
    let e = problem_of(ph, DerivMode::Auto).err().unwrap();
    assert_refused(
        e,
        "fix_initial of state 'v' with solve_segments backward",
        "Gauss-Lobatto",
    );

    let mut ph = bwd();
    ph.add_state(
        "w",
        StateOptions::new("vdot")
            .initial_bounds(0.0, 1.0)
            .solve_segments(SolveSegments::Backward),
    );
    let e = problem_of(ph, DerivMode::Auto).err().unwrap();
    assert_refused(e, "initial_bounds of state 'w'", "Gauss-Lobatto");

    let mut ph = fwd();
    ph.add_state("w", StateOptions::new("vdot").input_initial(true));
    let e = problem_of(ph, DerivMode::Auto).err().unwrap();
    assert_refused(e, "input_initial of state 'w'", "Radau");

    // Transcriptions without collocation defects to solve.
    let g = GridSpec::birkhoff(20).with_solve_segments(SolveSegments::Forward);
    let e = problem(g, DerivMode::Auto).err().unwrap();
    assert_refused(e, "solve_segments forward", "Birkhoff");
    let mut ph = phase(GridSpec::explicit_shooting(4, 3).with_steps(4).into());
    ph.add_state(
        "w",
        StateOptions::new("vdot").solve_segments(SolveSegments::Forward),
    );
    let e = problem_of(ph, DerivMode::Auto).err().unwrap();
    assert_refused(e, "solve_segments of state 'w'", "explicit shooting");

    // Costates come from defect multipliers, which solved defects do not have.
    let mut p = problem(
        grid(Transcription::Radau, true, SolveSegments::Forward),
        DerivMode::Auto,
    )
    .unwrap();
    solve(&mut p);
    let e = p.costates("phase0").err().unwrap();
    assert_refused(e, "costate estimates of state 'x'", "Radau");
}

/// Bounds at the solved nodes cannot be enforced by Newton: the set-up says so (as Dymos
/// warns), and a path constraint is the remedy it names.
#[test]
fn bounds_at_solved_nodes_are_reported() {
    let mut ph = phase(grid(Transcription::Radau, true, SolveSegments::Forward));
    let v = ph.state_mut("v").unwrap();
    *v = v.clone().bounds(0.0, 20.0);
    let p = problem_of(ph, DerivMode::Auto).unwrap();
    let w = p.warnings().join("\n");
    assert!(
        w.contains("'v'") && w.contains("solve_segments") && w.contains("path constraint"),
        "{w}"
    );
    // A path constraint on the solved state is accepted and honoured.
    let mut ph = phase(grid(Transcription::Radau, true, SolveSegments::Forward));
    ph.add_path_constraint("v", Bound::upper(9.0));
    ph.add_boundary_constraint("v", Loc::Final, Bound::upper(9.0), None);
    let mut p = problem_of(ph, DerivMode::Auto).unwrap();
    solve(&mut p);
    let v = p.timeseries("phase0", "v").unwrap();
    assert!(v.iter().all(|&x| x <= 9.0 + 1e-6), "{v:?}");
    assert!(final_time(&p) > T_F + 1e-3, "the bound costs time");
}

/// Grid refinement keeps `solve_segments` on every new grid and warm-starts the solved
/// states: from Radau 4x3 forward (the p-h method, tolerance 1e-5) it converges in at
/// least one regrid, every kept grid still solves forward, and t_f reaches the known value.
#[test]
fn grid_refinement_keeps_solved_segments() {
    let g = GridSpec::radau(4, 3).with_solve_segments(SolveSegments::Forward);
    let mut p = problem(g, DerivMode::Auto).unwrap();
    let opts = RefineOptions {
        tol: 1e-5,
        method: "ph".parse().unwrap(),
        ..RefineOptions::default()
    };
    let rep = refine(
        &mut p,
        |p| {
            let r = p.run_driver(&*default_solver(), &NlpSettings::default())?;
            Ok(SolveInfo::from(&r))
        },
        &opts,
    )
    .unwrap();
    assert_eq!(rep.status, RefineStatus::Converged, "{}", rep.table());
    assert!(rep.passes.len() >= 2, "{}", rep.table());
    for (name, spec) in &rep.grids {
        assert_eq!(spec.solve_segments, SolveSegments::Forward, "{name}");
    }
    let tf = final_time(&p);
    assert!((tf - T_F).abs() < 1e-5, "t_f = {tf}");
}
