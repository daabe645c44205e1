//! Guesses set on the phase before the problem is built (`Phase::set_time_guess`,
//! `set_linear_guess`, `set_guess` with linear or cubic interpolation), the cubic kind of
//! `OptimalControlProblem::set_guess_with`, and refused guesses. Expected starting points
//! come from interpolations written out here, independent of the library's.

use dymos::grid::{GridSpec, Transcription};
use dymos::{Interp, OptimalControlProblem, PolynomialControlOptions, Trajectory};
use dymos_model::DerivMode;
use dymos_nlp::{NlpSettings, Status, default_solver};
use dymos_problems::brachistochrone::{BrachistochroneOde, phase};

const BOTH: [Transcription; 2] = [Transcription::Radau, Transcription::GaussLobatto];

fn build(ph: dymos::Phase<BrachistochroneOde>) -> Result<OptimalControlProblem, String> {
    let mut traj = Trajectory::new();
    traj.add_phase(ph);
    OptimalControlProblem::new(traj, DerivMode::Auto).map_err(|e| e.to_string())
}

/// The Lagrange cubic through four points, at `t`.
fn lagrange4(ts: &[f64; 4], vs: &[f64; 4], t: f64) -> f64 {
    (0..4)
        .map(|i| {
            let w: f64 = (0..4)
                .filter(|&j| j != i)
                .map(|j| (t - ts[j]) / (ts[i] - ts[j]))
                .product();
            w * vs[i]
        })
        .sum()
}

#[test]
fn brachistochrone_posed_with_phase_guesses_only() {
    for t in BOTH {
        let mut ph = phase(GridSpec::new(t, 10, 3));
        ph.set_time_guess(0.0, 2.0)
            .set_linear_guess("x", &[0.0], &[10.0])
            .set_linear_guess("y", &[10.0], &[5.0])
            .set_linear_guess("v", &[0.0], &[9.9])
            .set_linear_guess("theta", &[5.0], &[100.5]);
        let mut p = build(ph).unwrap();
        // The guesses are the starting point: a straight line in time over [0, 2].
        p.problem_mut().run_model().unwrap();
        let time = p.timeseries("phase0", "time").unwrap();
        assert!((time[time.len() - 1] - 2.0).abs() < 1e-15, "{t:?}");
        let th = p.timeseries("phase0", "theta").unwrap();
        for (k, &tk) in time.iter().enumerate() {
            let want = 5.0 + (100.5 - 5.0) * tk / 2.0;
            assert!((th[k] - want).abs() < 1e-12, "{t:?}: {} vs {want}", th[k]);
        }
        let r = p
            .run_driver(&*default_solver(), &NlpSettings::default())
            .unwrap();
        assert_eq!(r.solution.status, Status::Optimal);
        let tf = p.final_value("phase0", "time").unwrap();
        assert!(((tf - 1.8016) / 1.8016).abs() < 1e-3, "{t:?}: t_f = {tf}");
    }
}

#[test]
fn sampled_phase_guesses_reach_the_starting_point() {
    // Radau: every node holds a state design value, so the state guess is seen at every node.
    let mut ph = phase(GridSpec::new(Transcription::Radau, 4, 3));
    let cubic = |t: f64| 1.0 + 2.0 * t - t * t + 0.5 * t * t * t;
    let ts = [0.0, 0.3, 0.7, 1.2, 1.6, 2.0];
    let xs: Vec<f64> = ts.iter().map(|&t| cubic(t)).collect();
    // Four samples of a non-polynomial: the cubic spline is the cubic through them.
    let t4 = [0.1, 0.5, 1.1, 1.9];
    let y4 = t4.map(|t: f64| 10.0 - 3.0 * t.sin());
    let (tl, vl) = ([0.0, 0.5, 2.0], [0.0, 4.0, 10.0]);
    ph.set_time_guess(0.0, 2.0)
        .set_guess("x", &ts, &xs, Interp::Cubic)
        .set_guess("y", &t4, &y4, Interp::Cubic)
        .set_guess("v", &tl, &vl, Interp::Linear);
    let mut p = build(ph).unwrap();
    p.problem_mut().run_model().unwrap();
    let time = p.timeseries("phase0", "time").unwrap();
    let (x, y, v) = (
        p.timeseries("phase0", "x").unwrap(),
        p.timeseries("phase0", "y").unwrap(),
        p.timeseries("phase0", "v").unwrap(),
    );
    for (k, &tk) in time.iter().enumerate() {
        assert!((x[k] - cubic(tk)).abs() < 1e-12, "x({tk}) = {}", x[k]);
        let want = lagrange4(&t4, &y4, tk);
        assert!((y[k] - want).abs() < 1e-12, "y({tk}) = {} vs {want}", y[k]);
        let want = if tk <= 0.5 {
            8.0 * tk
        } else {
            4.0 + 4.0 * (tk - 0.5)
        };
        assert!((v[k] - want).abs() < 1e-12, "v({tk}) = {} vs {want}", v[k]);
    }
}

#[test]
fn problem_set_guess_with_cubic() {
    // Where the guess is a design value at every node: the Radau states, the
    // Gauss-Lobatto controls.
    for (t, var) in [
        (Transcription::Radau, "x"),
        (Transcription::GaussLobatto, "theta"),
    ] {
        let mut p = build(phase(GridSpec::new(t, 5, 3))).unwrap();
        p.set_time("phase0", 0.5, 2.0).unwrap();
        let t4 = [0.5, 1.0, 1.5, 2.5];
        let v4 = [5.0, 30.0, 60.0, 100.0];
        p.set_guess_with("phase0", var, &t4, &v4, Interp::Cubic)
            .unwrap();
        p.problem_mut().run_model().unwrap();
        let time = p.timeseries("phase0", "time").unwrap();
        let got = p.timeseries("phase0", var).unwrap();
        for (k, &tk) in time.iter().enumerate() {
            let want = lagrange4(&t4, &v4, tk);
            assert!((got[k] - want).abs() < 1e-10, "{t:?}: {} vs {want}", got[k]);
        }
        let e = p
            .set_guess_with("phase0", var, &t4[..3], &v4[..3], Interp::Cubic)
            .unwrap_err()
            .to_string();
        assert!(
            e.contains(&format!("'{var}'")) && e.contains("at least 4"),
            "{e}"
        );
    }
}

#[test]
fn polynomial_control_guesses() {
    // A polynomial control's design values sit at its LGL nodes: a line guessed on the
    // phase is the line at every node of the phase.
    let mut ph = dymos::Phase::new(
        "phase0",
        BrachistochroneOde::default(),
        GridSpec::new(Transcription::GaussLobatto, 3, 3),
    );
    ph.add_state("v", dymos::StateOptions::new("vdot").fix_initial(true));
    ph.add_polynomial_control("theta", PolynomialControlOptions::new(4));
    ph.add_parameter("g", dymos::ParameterOptions::new(&[9.80665]));
    ph.add_objective("v", dymos::Loc::Final, -1.0);
    ph.set_time_guess(1.0, 3.0)
        .set_linear_guess("theta", &[0.2], &[1.4]);
    let mut p = build(ph).unwrap();
    p.problem_mut().run_model().unwrap();
    let time = p.timeseries("phase0", "time").unwrap();
    let th = p.timeseries("phase0", "theta").unwrap();
    let rate = p.timeseries("phase0", "theta_rate").unwrap();
    for (k, &tk) in time.iter().enumerate() {
        let want = 0.2 + 1.2 * (tk - 1.0) / 3.0;
        assert!((th[k] - want).abs() < 1e-12, "{} vs {want}", th[k]);
        assert!((rate[k] - 0.4).abs() < 1e-12, "rate {}", rate[k]);
    }
    let names: Vec<String> = p
        .guess_variables("phase0")
        .unwrap()
        .into_iter()
        .map(|v| v.0)
        .collect();
    assert_eq!(names, ["v", "theta"]);
}

#[test]
fn bad_phase_guesses_are_refused() {
    let g = || phase(GridSpec::new(Transcription::Radau, 3, 3));
    let mut ph = g();
    ph.set_linear_guess("x", &[0.0], &[f64::NAN]);
    let e = build(ph).err().unwrap();
    assert!(
        e.contains("'phase0'") && e.contains("'x'") && e.contains("finite"),
        "{e}"
    );
    let mut ph = g();
    ph.set_guess("theta", &[0.0, f64::INFINITY], &[1.0, 2.0], Interp::Linear);
    let e = build(ph).err().unwrap();
    assert!(e.contains("'theta'") && e.contains("finite"), "{e}");
    let mut ph = g();
    ph.set_guess("y", &[0.0, 1.0], &[1.0, f64::NAN], Interp::Linear);
    let e = build(ph).err().unwrap();
    assert!(e.contains("'y'") && e.contains("finite values"), "{e}");
    let mut ph = g();
    ph.set_time_guess(0.0, f64::NAN);
    let e = build(ph).err().unwrap();
    assert!(e.contains("'time'") && e.contains("not finite"), "{e}");
    let mut ph = g();
    ph.set_linear_guess("z", &[0.0], &[1.0]);
    let e = build(ph).err().unwrap();
    assert!(
        e.contains("'z'") && e.contains("guess one of: x, y, v, theta"),
        "{e}"
    );
    let mut ph = g();
    ph.set_linear_guess("x", &[0.0, 1.0], &[1.0]);
    let e = build(ph).err().unwrap();
    assert!(
        e.contains("'x'") && e.contains("needs 1 at each end"),
        "{e}"
    );
    // The problem's own guesses refuse the same.
    let mut p = build(g()).unwrap();
    let e = p
        .set_linear_guess("phase0", "x", &[f64::NAN], &[1.0])
        .unwrap_err()
        .to_string();
    assert!(e.contains("'x'") && e.contains("finite"), "{e}");
    let e = p
        .set_guess("phase0", "w", &[0.0], &[1.0])
        .unwrap_err()
        .to_string();
    assert!(e.contains("guess one of: x, y, v, theta"), "{e}");
}
