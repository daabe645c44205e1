//! The front door: `dymos::prelude`, the phase handle `Trajectory::add_phase` returns, the
//! scalar and vector end-value getters, and the labelled grid constructors.

use dymos::prelude::*;

/// A phase with a scalar state `s` and a 2-vector state `pos`, both driven by controls.
#[derive(Clone)]
struct Rhs;

impl Ode for Rhs {
    fn setup(&mut self, s: &mut AdSetup) {
        s.add_input("u", 2);
        s.add_output("speed_sq", 1);
    }
    fn compute<D: Scalar>(&self, i: &AdVals<D>, o: &mut AdValsMut<D>) {
        let u = &i["u"];
        o.set("speed_sq", u[0] * u[0] + u[1] * u[1]);
    }
}

/// The problem with linear guesses `pos`: (1, 2) -> (3, 5), `s`: 4 -> -1, on `[0.5, 2.5]`.
fn problem(grid: GridSpec) -> (OptimalControlProblem, PhaseHandle) {
    let mut phase = Phase::new("cruise", Rhs, grid);
    phase.add_state("pos", StateOptions::new("u").shape(&[2]));
    phase.add_state("s", StateOptions::new("w"));
    phase.add_control("u", ControlOptions::new().size(2));
    phase.add_control("w", ControlOptions::new());
    phase.add_objective("s", Loc::Final, 1.0);
    let mut traj = Trajectory::new();
    let ph = traj.add_phase(phase);
    let mut p = OptimalControlProblem::new(traj, DerivMode::Auto).unwrap();
    p.set_time(&ph, 0.5, 2.0).unwrap();
    p.set_linear_guess(&ph, "pos", &[1.0, 2.0], &[3.0, 5.0])
        .unwrap();
    p.set_linear_guess(&ph, "s", &[4.0], &[-1.0]).unwrap();
    (p, ph)
}

#[test]
fn end_values_of_scalar_and_shaped_variables() {
    for grid in [GridSpec::radau(3, 3), GridSpec::gauss_lobatto(3, 3)] {
        let (mut p, ph) = problem(grid.clone());
        // The getters read the last evaluation of the model (time and the Gauss-Lobatto
        // states are computed), so run it on the guess.
        p.problem_mut().run_model().unwrap();
        // The ends of a linear guess are its end values, exactly.
        let t = grid.transcription;
        assert_eq!(p.initial_values(&ph, "pos").unwrap(), [1.0, 2.0], "{t:?}");
        assert_eq!(p.final_values(&ph, "pos").unwrap(), [3.0, 5.0], "{t:?}");
        assert_eq!(p.initial_value(&ph, "s").unwrap(), 4.0, "{t:?}");
        assert_eq!(p.final_value(&ph, "s").unwrap(), -1.0, "{t:?}");
        assert_eq!(p.final_values(&ph, "s").unwrap(), [-1.0], "{t:?}");
        // Time: t0 and t0 + duration.
        assert_eq!(p.initial_value(&ph, "time").unwrap(), 0.5, "{t:?}");
        assert_eq!(p.final_value(&ph, "time").unwrap(), 2.5, "{t:?}");
    }
}

#[test]
fn a_scalar_getter_on_a_shaped_variable_names_it_and_the_vector_getter() {
    let (p, ph) = problem(GridSpec::radau(3, 3));
    for (got, getter) in [
        (p.final_value(&ph, "pos"), "final_values"),
        (p.initial_value(&ph, "pos"), "initial_values"),
    ] {
        let msg = got.unwrap_err().to_string();
        for part in ["cruise", "pos", "2 values per node", getter] {
            assert!(msg.contains(part), "'{msg}' lacks '{part}'");
        }
    }
    let e = p.final_value("nowhere", "s").unwrap_err();
    assert!(
        matches!(e, DymosError::UnknownPhase(ref n) if n == "nowhere"),
        "{e}"
    );
    let msg = p.final_value(&ph, "nothing").unwrap_err().to_string();
    assert!(
        msg.contains("nothing") && msg.contains("timeseries"),
        "{msg}"
    );
}

#[test]
fn add_phase_returns_a_handle_holding_the_name() {
    let (p, ph) = problem(GridSpec::radau(3, 3));
    assert_eq!(ph.name(), "cruise");
    assert_eq!(ph.to_string(), "cruise");
    assert_eq!(format!("{ph:?}"), r#"PhaseHandle { name: "cruise" }"#);
    assert_eq!(p.phase_names(), [ph.name()]);
    // It stands in for the name wherever a `&str` is taken, including slices of names.
    let mut traj = Trajectory::new();
    let a = traj.add_phase(Phase::new("a", Rhs, GridSpec::radau(2, 3)));
    let b = traj.add_phase(Phase::new("b", Rhs, GridSpec::radau(2, 3)));
    traj.link_phases(&[&a, &b], &["pos"]);
    let names: Vec<String> = [a.clone(), b].into_iter().map(String::from).collect();
    assert_eq!(names, ["a", "b"]);
    assert_eq!(a.as_ref(), "a");
    assert!(a == "a");
}

#[test]
fn labelled_grid_constructors_are_the_unlabelled_ones() {
    assert_eq!(
        GridSpec::radau(10, 3),
        GridSpec::new(Transcription::Radau, 10, 3)
    );
    assert_eq!(
        GridSpec::gauss_lobatto(7, 5),
        GridSpec::new(Transcription::GaussLobatto, 7, 5)
    );
    // Dymos' sizes (known-answers.md): Radau 10x3 has 40 nodes, Gauss-Lobatto 10x3 30.
    assert_eq!(GridSpec::radau(10, 3).build().unwrap().num_nodes(), 40);
    assert_eq!(
        GridSpec::gauss_lobatto(10, 3).build().unwrap().num_nodes(),
        30
    );
}
