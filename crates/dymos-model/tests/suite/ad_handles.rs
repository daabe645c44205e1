//! Typed handles of an `AdFunction` (`In`, `InArray`, `Out`, `OutArray`) give the values and
//! exact derivatives of the string form; a name that `compute` uses but `setup` does not
//! declare, or a panic in `setup`, is a set-up error naming the component.

use dymos_model::*;

/// `speed = k |r|` and `dir = r / |r|` for a 3-vector `r`, over `n` nodes, by handles.
#[derive(Default)]
struct ByHandle {
    n: usize,
    r: InArray,
    k: In,
    speed: Out,
    dir: OutArray,
}

impl AdFunction for ByHandle {
    fn setup(&mut self, s: &mut AdSetup) {
        s.nodes(self.n);
        self.r = s.input_array("r", 3, "m");
        self.k = s.input_val("k", None, 2.0);
        self.speed = s.output("speed", "m");
        self.dir = s.output_array("dir", 3, None);
    }
    fn compute<D: Scalar>(&self, i: &AdVals<D>, o: &mut AdValsMut<D>) {
        let r = &i[self.r];
        let norm = (r[0] * r[0] + r[1] * r[1] + r[2] * r[2]).sqrt();
        o[self.speed] = i[self.k] * norm;
        for (d, x) in o[self.dir].iter_mut().zip(r) {
            *d = *x / norm;
        }
    }
}

/// The same function in the string form.
struct ByName {
    n: usize,
}

impl AdFunction for ByName {
    fn setup(&mut self, s: &mut AdSetup) {
        s.nodes(self.n);
        s.add_input("r", 3).units("m");
        s.add_input("k", 1).val(&[2.0]);
        s.add_output("speed", 1).units("m");
        s.add_output("dir", 3);
    }
    fn compute<D: Scalar>(&self, i: &AdVals<D>, o: &mut AdValsMut<D>) {
        let r = &i["r"];
        let norm = (r[0] * r[0] + r[1] * r[1] + r[2] * r[2]).sqrt();
        o.set("speed", i.scalar("k") * norm);
        for (d, x) in o["dir"].iter_mut().zip(r) {
            *d = *x / norm;
        }
    }
}

const R: [f64; 6] = [1.0, -2.0, 0.5, 3.0, 0.25, -1.5];

/// Values of `speed`, `dir` and the total Jacobian of both wrt `r` and `k` (2 nodes).
fn evaluate(f: impl AdFunction) -> (Vec<f64>, Vec<f64>, Vec<Vec<f64>>) {
    let mut model = Group::new();
    let mut ivc = IndepVarComp::new();
    ivc.add_output("r", [2, 3]).val(&R).units("m");
    ivc.add_output("k", 2).val(&[1.5, 0.75]);
    model.add_ivc("ivc", ivc, &["*"]).add_ad("f", f, &["*"]);
    let mut p = Problem::new(model);
    p.add_design_var("r", DesignVar::new())
        .add_design_var("k", DesignVar::new())
        .add_objective("speed", Objective::new().index(1))
        .add_constraint("dir", Constraint::equals(0.0));
    p.setup().expect("set up");
    p.run_model().expect("runs");
    let speed = p.get_val("speed").expect("speed");
    let dir = p.get_val("dir").expect("dir");
    (speed, dir, p.compute_totals().expect("totals"))
}

#[test]
fn array_and_scalar_handles_match_the_string_form() {
    let (s_h, d_h, j_h) = evaluate(ByHandle {
        n: 2,
        ..Default::default()
    });
    let (s_n, d_n, j_n) = evaluate(ByName { n: 2 });
    // Closed form at node 1: r = (3, 0.25, -1.5), |r| = sqrt(11.3125), k = 0.75.
    let norm1 = 11.3125f64.sqrt();
    assert!((s_h[1] - 0.75 * norm1).abs() < 1e-14, "{s_h:?}");
    assert!((d_h[3] - 3.0 / norm1).abs() < 1e-15, "{d_h:?}");
    assert_eq!((s_h, d_h), (s_n, d_n));
    // d speed_1 / d k_1 = |r_1| (last column; the objective is row 0).
    assert!((j_h[0][7] - norm1).abs() < 1e-14, "{:?}", j_h[0]);
    assert_eq!(j_h, j_n);
}

/// Reads `x` but declares `xx`.
struct Misspelt;

impl AdFunction for Misspelt {
    fn setup(&mut self, s: &mut AdSetup) {
        s.add_input("xx", 1);
        s.add_output("y", 1);
    }
    fn compute<D: Scalar>(&self, i: &AdVals<D>, o: &mut AdValsMut<D>) {
        o.set("y", i.scalar("x"));
    }
}

fn setup_error(f: impl AdFunction) -> ModelError {
    let mut model = Group::new();
    model.add_ad("comp", f, &["*"]);
    let mut p = Problem::new(model);
    p.setup().expect_err("set-up fails")
}

#[test]
fn a_misspelt_name_is_a_set_up_error() {
    let e = setup_error(Misspelt);
    assert!(matches!(e, ModelError::ComponentSetup { .. }), "{e:?}");
    let msg = e.to_string();
    for word in [
        "'comp'",
        "input 'x'",
        "(declared inputs: xx)",
        "declare it in setup",
    ] {
        assert!(msg.contains(word), "'{word}' not in: {msg}");
    }
}

struct PanicsInSetup;

impl AdFunction for PanicsInSetup {
    fn setup(&mut self, _s: &mut AdSetup) {
        panic!("no such table");
    }
    fn compute<D: Scalar>(&self, _i: &AdVals<D>, _o: &mut AdValsMut<D>) {}
}

#[test]
fn a_panic_in_setup_is_a_set_up_error() {
    let msg = setup_error(PanicsInSetup).to_string();
    assert!(
        msg.contains("'comp'") && msg.contains("no such table"),
        "{msg}"
    );
}

#[test]
fn array_handles_know_their_size() {
    let mut s = AdSetup::default();
    let a = s.input_array("a", (2, 3), "m");
    let b = s.output_array("b", [4], None);
    assert_eq!((a.size(), b.size()), (6, 4));
    assert_eq!(s.inputs()[0].units.as_deref(), Some("m"));
    assert_eq!(s.outputs()[0].units, None);
}
