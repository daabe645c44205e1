//! Bad input gets a clear error that names the variable and the fix.

use dymos_model::*;

struct Square;
impl AdFunction for Square {
    fn setup(&mut self, s: &mut AdSetup) {
        s.add_input("x", 1).units("m");
        s.add_output("y", 1).units("m**2");
    }
    fn compute<D: Scalar>(&self, i: &AdVals<D>, o: &mut AdValsMut<D>) {
        o.set("y", i.scalar("x") * i.scalar("x"));
    }
}

struct Vec3;
impl AdFunction for Vec3 {
    fn setup(&mut self, s: &mut AdSetup) {
        s.add_input("x", 3);
        s.add_output("y", 3);
    }
    fn compute<D: Scalar>(&self, i: &AdVals<D>, o: &mut AdValsMut<D>) {
        for k in 0..3 {
            o["y"][k] = i["x"][k] * 2.0;
        }
    }
}

fn setup_err(model: Group) -> String {
    let mut p = Problem::new(model);
    p.add_design_var("x", DesignVar::new());
    p.add_objective("y", Objective::new());
    p.setup().unwrap_err().to_string()
}

#[test]
fn unknown_design_variable_suggests_a_name() {
    let mut model = Group::new();
    model.add_ad("sq", Square, &["*"]);
    let mut p = Problem::new(model);
    p.add_design_var("xx", DesignVar::new());
    p.add_objective("y", Objective::new());
    let e = p.setup().unwrap_err().to_string();
    assert!(e.contains("'xx'") && e.contains("did you mean 'x'"), "{e}");
}

#[test]
fn connection_to_a_missing_variable() {
    let mut model = Group::new();
    model.add_ad("a", Square, &[]).add_ad("b", Square, &[]);
    model.connect("a.yy", "b.x");
    let e = setup_err(model);
    assert!(
        e.contains("no output named 'a.yy'") && e.contains("did you mean 'a.y'"),
        "{e}"
    );
}

#[test]
fn connecting_an_input_as_a_source() {
    let mut model = Group::new();
    model.add_ad("a", Square, &[]).add_ad("b", Square, &[]);
    model.connect("a.x", "b.x");
    let e = setup_err(model);
    assert!(e.contains("'a.x' is an input, not an output"), "{e}");
}

#[test]
fn input_with_two_sources() {
    let mut model = Group::new();
    model
        .add_ad("a", Square, &[])
        .add_ad("b", Square, &[])
        .add_ad("c", Square, &[]);
    model.connect("a.y", "c.x").connect("b.y", "c.x");
    let e = setup_err(model);
    assert!(e.contains("input 'c.x' has two sources"), "{e}");
}

#[test]
fn shape_mismatch_names_both_sides() {
    let mut model = Group::new();
    model.add_ad("a", Vec3, &[]).add_ad("b", Square, &[]);
    model.connect("a.y", "b.x");
    let e = setup_err(model);
    assert!(
        e.contains("b.x") && e.contains("a.y") && e.contains("src_indices"),
        "{e}"
    );
}

#[test]
fn incompatible_units() {
    struct Time;
    impl AdFunction for Time {
        fn setup(&mut self, s: &mut AdSetup) {
            s.add_input("t", 1).units("s");
            s.add_output("z", 1);
        }
        fn compute<D: Scalar>(&self, i: &AdVals<D>, o: &mut AdValsMut<D>) {
            o.set("z", i.scalar("t"));
        }
    }
    let mut model = Group::new();
    model.add_ad("a", Square, &[]).add_ad("b", Time, &[]);
    model.connect("a.y", "b.t");
    let e = setup_err(model);
    assert!(
        e.contains("a.y") && e.contains("b.t") && e.contains("cannot convert"),
        "{e}"
    );
}

#[test]
fn units_convert_on_connections() {
    struct Feet;
    impl AdFunction for Feet {
        fn setup(&mut self, s: &mut AdSetup) {
            s.add_input("len", 1).units("ft");
            s.add_output("twice", 1).units("ft");
        }
        fn compute<D: Scalar>(&self, i: &AdVals<D>, o: &mut AdValsMut<D>) {
            o.set("twice", i.scalar("len") * 2.0);
        }
    }
    let mut model = Group::new();
    model.add_ivc(
        "ivc",
        IndepVarComp::new().with_output("x", &[0.3048], Some("m")),
        &["*"],
    );
    model.add_ad("f", Feet, &[]);
    model.connect("x", "f.len");
    let mut p = Problem::new(model);
    p.add_design_var("x", DesignVar::new());
    p.add_objective("f.twice", Objective::new());
    p.setup().unwrap();
    p.run_model().unwrap();
    // 0.3048 m is exactly 1 ft.
    assert!((p.get_val("f.len").unwrap()[0] - 1.0).abs() < 1e-14);
    assert!((p.get_val("f.twice").unwrap()[0] - 2.0).abs() < 1e-14);
    // d twice[ft] / d x[m] = 2 / 0.3048.
    let t = p.compute_totals().unwrap();
    assert!((t[0][0] - 2.0 / 0.3048).abs() < 1e-12);
}

#[test]
fn cycle_without_a_solver() {
    let mut model = Group::new();
    model.add_ad("a", Square, &[]).add_ad("b", Square, &[]);
    model.connect("a.y", "b.x");
    // Units m**2 -> m are incompatible, so use a unitless pair for the cycle.
    struct P;
    impl AdFunction for P {
        fn setup(&mut self, s: &mut AdSetup) {
            s.add_input("u", 1);
            s.add_output("v", 1);
        }
        fn compute<D: Scalar>(&self, i: &AdVals<D>, o: &mut AdValsMut<D>) {
            o.set("v", i.scalar("u") * 0.5);
        }
    }
    let mut model = Group::new();
    model.add_ad("p", P, &[]).add_ad("q", P, &[]);
    model.connect("p.v", "q.u").connect("q.v", "p.u");
    let mut pr = Problem::new(model);
    pr.add_design_var("p.u", DesignVar::new());
    pr.add_objective("q.v", Objective::new());
    let e = pr.setup().unwrap_err().to_string();
    assert!(
        e.contains("coupled cycle")
            && e.contains("p")
            && e.contains("q")
            && e.contains("nonlinear_solver"),
        "{e}"
    );
}

#[test]
fn empty_problem_and_missing_objective() {
    let mut model = Group::new();
    model.add_ad("sq", Square, &["*"]);
    let mut p = Problem::new(model);
    let e = p.setup().unwrap_err().to_string();
    assert!(
        e.contains("no design variables") && e.contains("add_design_var"),
        "{e}"
    );
    let mut model = Group::new();
    model.add_ad("sq", Square, &["*"]);
    let mut p = Problem::new(model);
    p.add_design_var("x", DesignVar::new());
    let e = p.setup().unwrap_err().to_string();
    assert!(e.contains("no objective"), "{e}");
}

#[test]
fn design_variable_that_is_computed() {
    let mut model = Group::new();
    model.add_ad("sq", Square, &["*"]);
    let mut p = Problem::new(model);
    p.add_design_var("y", DesignVar::new());
    p.add_objective("y", Objective::new());
    let e = p.setup().unwrap_err().to_string();
    assert!(e.contains("'y' is computed by component 'sq'"), "{e}");
}

#[test]
fn bad_bounds_and_duplicates() {
    let mut model = Group::new();
    model.add_ad("sq", Square, &["*"]).add_ad("sq", Square, &[]);
    let e = setup_err(model);
    assert!(e.contains("already has a subsystem named 'sq'"), "{e}");
    let mut model = Group::new();
    model.add_ad("sq", Square, &["*"]);
    let mut p = Problem::new(model);
    p.add_design_var("x", DesignVar::new().bounds(2.0, 1.0));
    p.add_objective("y", Objective::new());
    let e = p.setup().unwrap_err().to_string();
    assert!(e.contains("lower 2 > upper 1"), "{e}");
}

#[test]
fn failing_component_is_reported_not_panicked() {
    struct Sqrt;
    impl AdFunction for Sqrt {
        fn setup(&mut self, s: &mut AdSetup) {
            s.add_input("x", 1).val(&[-1.0]);
            s.add_output("y", 1);
        }
        fn compute<D: Scalar>(&self, i: &AdVals<D>, o: &mut AdValsMut<D>) {
            o.set("y", i.scalar("x").sqrt());
        }
    }
    let mut model = Group::new();
    model.add_ad("r", Sqrt, &["*"]);
    let mut p = Problem::new(model);
    p.add_design_var("x", DesignVar::new());
    p.add_objective("y", Objective::new());
    p.setup().unwrap();
    let e = p.run_model().unwrap_err().to_string();
    assert!(
        e.contains("component 'r'") && e.contains("output 'y' is NaN at node 0"),
        "{e}"
    );
}

#[test]
fn promotion_clash() {
    let mut model = Group::new();
    model
        .add_ad("a", Square, &["*"])
        .add_ad("b", Square, &["y"]);
    let e = setup_err(model);
    assert!(
        e.contains("'a.y' and 'b.y' are both promoted to 'y'"),
        "{e}"
    );
}
