//! The interpolation and atmosphere components' partials against finite differences.

use dymos_components::atmosphere::AtmosphereComp;
use dymos_components::interp::{GridInterp, InterpComp, Method};
use dymos_model::{DesignVar, Group, Objective, Problem};

/// A problem around `g` with design variables `dvs` and objective `obj[0]` (check_partials
/// needs a set-up problem).
fn problem(g: Group, dvs: &[&str], obj: &str) -> Problem {
    let mut p = Problem::new(g);
    for d in dvs {
        p.add_design_var(d, DesignVar::new());
    }
    p.add_objective(obj, Objective::new().index(0));
    p.setup().unwrap();
    p
}

#[test]
fn interp_component_partials_match_finite_differences() {
    let xs: Vec<f64> = vec![0.0, 0.4, 1.0, 1.5, 2.0];
    let ys = vec![0.0, 1.0, 3.0, 4.0];
    let vals: Vec<f64> = xs
        .iter()
        .flat_map(|&x| ys.iter().map(move |&y| (x * 1.3).sin() * (1.0 + y * y)))
        .collect();
    for m in [
        Method::Linear,
        Method::Cubic,
        Method::NaturalCubic,
        Method::Akima,
    ] {
        let t = GridInterp::new(vec![xs.clone(), ys.clone()], &vals, m).unwrap();
        let comp = InterpComp::new(t, 4, &[("x", Some("m")), ("y", None)], ("f", None)).unwrap();
        let mut g = Group::new();
        g.add_ad("table", comp, &["*"]);
        let mut p = problem(g, &["x", "y"], "f");
        p.set_val("x", &[0.1, 0.7, 1.7, 2.4]).unwrap();
        p.set_val("y", &[0.5, 2.2, 3.5, -0.3]).unwrap();
        p.run_model().unwrap();
        let c = p.check_partials(1e-6).unwrap();
        assert!(c.worst_rel() < 1e-6, "{m:?}\n{c}");
        assert!(c.rows.iter().all(|r| r.declared), "{c}");
    }
}

#[test]
fn interp_component_rejects_wrong_number_of_inputs() {
    let t = GridInterp::new(vec![vec![0.0, 1.0]], &[0.0, 1.0], Method::Linear).unwrap();
    assert!(InterpComp::new(t, 3, &[("x", None), ("y", None)], ("f", None)).is_err());
}

#[test]
fn atmosphere_component_partials_match_finite_differences() {
    let mut g = Group::new();
    g.add_ad("atmos", AtmosphereComp::new(5), &["*"]);
    let mut p = problem(g, &["h"], "rho");
    p.set_val("h", &[100.0, 3333.0, 11_100.0, 15_250.0, 19_900.0])
        .unwrap();
    p.run_model().unwrap();
    let c = p.check_partials(1e-6).unwrap();
    assert!(c.worst_rel() < 1e-5, "{c}");
}
