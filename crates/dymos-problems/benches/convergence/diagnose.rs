//! `--diagnose` of the convergence benchmark: what a returned point is, beyond its status.

/// `--diagnose`: what the returned point is, beyond its status: the consistency check per
/// phase and state, the grid refinement's error estimate per segment, the largest
/// violation of each constraint and bound (unscaled and scaled), and the phases' times.
pub fn diagnose(p: &mut dymos::OptimalControlProblem, r: &dymos::RunResult) {
    println!("diagnosis: status {}, objective {}", r.status, r.objective);
    for ph in p.phase_names() {
        if let Ok(t) = p.timeseries(&ph, "time") {
            let (a, b) = (t[0], t[t.len() - 1]);
            println!("  phase {ph}: t {a:.6} -> {b:.6} (duration {:.6})", b - a);
        }
    }
    let check = dymos::run::ConsistencyCheck::new().simulate_with(dymos::SimulateOptions {
        rtol: 1e-10,
        atol: 1e-10,
        ..dymos::SimulateOptions::default()
    });
    let (c, _) = dymos::run::check_consistency(p, &check);
    println!(
        "  simulation (rtol 1e-10): {:.3} s, {} evaluations, failed {:?}, skipped {:?}",
        c.seconds, c.evaluations, c.failed, c.skipped
    );
    for s in &c.states {
        println!(
            "    {}.{}: error {:.3e} at t = {:.4} (simulated {:.6}, collocated {:.6})",
            s.phase, s.state, s.error, s.time, s.simulated, s.collocated
        );
    }
    match dymos::refine::estimate_errors(p) {
        Ok(e) => {
            for ph in e {
                let segs: Vec<String> = ph.segments.iter().map(|v| format!("{v:.1e}")).collect();
                println!("  refine estimate {}: {}", ph.phase, segs.join(" "));
            }
        }
        Err(e) => println!("  refine estimate failed: {e}"),
    }
    let problem = p.problem_mut();
    let _ = problem.run_model();
    let over = |v: f64, lo: f64, hi: f64| (lo - v).max(v - hi).max(0.0);
    for (name, con) in problem.constraints().to_vec() {
        let Ok(v) = problem.get_val(&name) else {
            continue;
        };
        let idx: Vec<usize> = con
            .indices
            .clone()
            .unwrap_or_else(|| (0..v.len()).collect());
        let worst = idx
            .iter()
            .map(|&i| over(v[i], con.lower, con.upper))
            .fold(0.0, f64::max);
        let scaled = worst * con.scaling.scaler.abs();
        if worst > 1e-9 || scaled > 1e-9 {
            println!("  constraint {name}: violation {worst:.3e} (scaled {scaled:.3e})");
        }
    }
    for (name, dv) in problem.design_vars().to_vec() {
        let Ok(v) = problem.get_val(&name) else {
            continue;
        };
        let idx: Vec<usize> = dv.indices.clone().unwrap_or_else(|| (0..v.len()).collect());
        let mut worst = 0.0_f64;
        for (j, &i) in idx.iter().enumerate() {
            let (lo, hi) = dv
                .bounds_per_index
                .as_ref()
                .map_or((dv.lower, dv.upper), |b| b[j]);
            worst = worst.max(over(v[i], lo, hi));
        }
        if worst > 1e-9 {
            println!("  design variable {name}: bound violation {worst:.3e}");
        }
    }
    println!("  (constraints and bounds not listed are met within 1e-9)");
}
