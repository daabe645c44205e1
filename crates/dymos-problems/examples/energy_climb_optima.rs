//! Why the energy climb (Radau 50x3) has many local optima from random guesses: a probe of
//! the convergence benchmark's draws (the same guesses, `benches/convergence/cases.rs`).
//!
//! For each draw it solves the problem with the library's defaults, then:
//! - (a) checks the implicit trim: alpha at every node against the closed form
//!   `m g / (q S CLalpha(M))` (the lift is linear in alpha, so the root is unique), and
//!   re-solves the steady-flight group at the solution's `h, v, m` from several cold and
//!   warm starts of alpha, giving the largest change of drag;
//! - (b) counts the nodes near the aero fits' kink at Mach 1.15 and writes the trajectory
//!   (`/tmp/energy_climb_optima/draw-K.csv`) to compare optima;
//! - (c) restarts the problem on a finer grid (`--refine N` segments) from the solution and
//!   reports the objective there.
//!
//! `cargo run --release -p dymos-problems --example energy_climb_optima -- [--draws 0-19]
//! [--refine 100] [--segments 50]`

#[allow(dead_code)]
#[path = "../benches/convergence/cases.rs"]
mod cases;

use dymos::run::{RestartGuess, RunSettings};
use dymos_components::atmosphere::UsAtmosphere1976;
use dymos_model::{DesignVar, Group, Objective, Problem};
use dymos_problems::min_time_climb::aero::{S_REF, cl_alpha};
use dymos_problems::min_time_climb::propulsion::G0;
use dymos_problems::min_time_climb::steady_flight::steady_flight_group;
use std::fmt::Write as _;

/// The steady-flight group at `h, v, m` with alpha started at `alpha0`: the converged
/// alpha and drag.
fn trim(h: &[f64], v: &[f64], m: &[f64], alpha0: &[f64]) -> Result<(Vec<f64>, Vec<f64>), String> {
    let n = h.len();
    let mut g = Group::new();
    g.add_group("trim", steady_flight_group(n), &["*"]);
    let mut p = Problem::new(g);
    for d in ["h", "v", "m"] {
        p.add_design_var(d, DesignVar::new());
    }
    p.add_objective("f_drag", Objective::new().index(0));
    p.setup().map_err(|e| e.to_string())?;
    let s = |e: dymos_model::ModelError| e.to_string();
    p.set_val("h", h).map_err(s)?;
    p.set_val("v", v).map_err(s)?;
    p.set_val("m", m).map_err(s)?;
    p.set_val("alpha", alpha0).map_err(s)?;
    p.run_model().map_err(s)?;
    Ok((
        p.get_val("alpha").map_err(s)?,
        p.get_val("f_drag").map_err(s)?,
    ))
}

fn parse_range(s: &str) -> Vec<usize> {
    s.split(',')
        .flat_map(|p| match p.split_once('-') {
            Some((a, b)) => (a.parse().unwrap()..=b.parse().unwrap()).collect::<Vec<_>>(),
            None => vec![p.parse().unwrap()],
        })
        .collect()
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let argv: Vec<String> = std::env::args().skip(1).collect();
    let arg = |f: &str| {
        argv.iter()
            .position(|a| a == f)
            .map(|i| argv[i + 1].clone())
    };
    let draws = parse_range(&arg("--draws").unwrap_or("0-19".into()));
    let refine: Option<usize> = arg("--refine").map(|s| s.parse().unwrap());
    let segments: Option<usize> = arg("--segments").map(|s| s.parse().unwrap());
    let case = cases::all()
        .into_iter()
        .find(|c| c.name == "energy-climb")
        .unwrap();
    let dir = "/tmp/energy_climb_optima";
    std::fs::create_dir_all(dir)?;
    let atm = UsAtmosphere1976::standard();
    for &k in &draws {
        let mut rng = cases::Rng::for_draw(14, case.name, k);
        let (mut p, guess) = (case.build)(Some(&mut rng), segments)?;
        let r = dymos::run_problem(&mut p, &RunSettings::new())?;
        let ts = |n: &str| p.timeseries("phase0", n).unwrap();
        let (t, h, v, m, mach, alpha) = (
            ts("time"),
            ts("h"),
            ts("v"),
            ts("m"),
            ts("mach"),
            ts("alpha"),
        );
        // (a) closed form and restarts of the trim
        let mut cf_err = 0.0_f64;
        for i in 0..h.len() {
            let a = atm.eval(h[i]);
            let q = 0.5 * a.rho * v[i] * v[i];
            let cf = m[i] * G0 / (q * S_REF * cl_alpha(v[i] / a.sos));
            cf_err = cf_err.max(((alpha[i] - cf) / cf).abs());
        }
        let (_, d_ref) = trim(&h, &v, &m, &alpha)?;
        let mut d_err = 0.0_f64;
        for a0 in [0.05, -0.3, 0.0, 0.5, 1.0] {
            let (_, d) = trim(&h, &v, &m, &vec![a0; h.len()])?;
            for (x, y) in d.iter().zip(&d_ref) {
                d_err = d_err.max(((x - y) / y).abs());
            }
        }
        // (b) nodes near the kink at Mach 1.15, the transonic crossing
        let near = mach.iter().filter(|x| (**x - 1.15).abs() < 1e-3).count();
        let pinned = mach.iter().filter(|x| (**x - 1.15).abs() < 1e-6).count();
        let i_max = (0..mach.len())
            .max_by(|a, b| mach[*a].total_cmp(&mach[*b]))
            .unwrap();
        let first_super = mach.iter().position(|x| *x > 1.0).unwrap_or(0);
        let mut csv = String::from("time,h,v,mach,alpha,m\n");
        for i in 0..t.len() {
            writeln!(
                csv,
                "{},{},{},{},{},{}",
                t[i], h[i], v[i], mach[i], alpha[i], m[i]
            )?;
        }
        std::fs::write(format!("{dir}/draw-{k}.csv"), csv)?;
        // (c) refinement
        let fine = match refine {
            Some(n) => {
                let (mut pf, _) = (case.build)(None, Some(n))?;
                let mut s = RunSettings::new();
                s.restart = Some(RestartGuess {
                    columns: p.timeseries_table()?,
                });
                let rf = dymos::run_problem(&mut pf, &s)?;
                let ts = |n: &str| pf.timeseries("phase0", n).unwrap();
                std::fs::write(
                    format!("{dir}/draw-{k}-fine{n}.csv"),
                    (0..ts("time").len()).fold(String::from("time,h,v,mach\n"), |mut c, i| {
                        let _ = writeln!(
                            c,
                            "{},{},{},{}",
                            ts("time")[i],
                            ts("h")[i],
                            ts("v")[i],
                            ts("mach")[i]
                        );
                        c
                    }),
                )?;
                format!("{} {:.4} ({} it.)", rf.status, rf.objective, rf.iterations)
            }
            None => "-".into(),
        };
        println!(
            "draw {k:2}: {} {:.4} ({} it.) | alpha vs closed form {cf_err:.1e}, drag over restarts {d_err:.1e} | \
             nodes |M-1.15|<1e-3: {near}, <1e-6: {pinned} | M>1 from t={:.1} s, M_max {:.3} at t={:.1} s h={:.0} | fine: {fine} | {guess}",
            r.status, r.objective, r.iterations, t[first_super], mach[i_max], t[i_max], h[i_max],
        );
    }
    Ok(())
}
