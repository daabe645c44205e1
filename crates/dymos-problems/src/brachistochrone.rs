//! The brachistochrone (Dymos' first example): a bead slides without friction from
//! `(0, 10)` to `(10, 5)` under gravity; find the wire shape (the angle `theta`) that
//! minimizes the time. Known answer `t_f = 1.8016 s`, `v_f = 9.902 m/s`,
//! `theta_f = 100.12 deg` (known-answers.md).

use crate::run::{BuiltinProblem, ProblemError, RunOptions, RunSummary};
use dymos::grid::{
    GridSpec, PicardDirection, RungeKutta, ShootingOptions, SolveSegments, Transcription,
};
use dymos::{
    Bound, ControlOptions, DymosError, Loc, Ode, OdeSystem, OptimalControlProblem,
    ParameterOptions, Phase, StateOptions, TimeOptions, Trajectory,
};
use dymos_model::{AdSetup, AdVals, AdValsMut, DerivMode, In, Out, Scalar};

/// The brachistochrone ODE. Its variables are reached through the typed handles its
/// `setup` stores (`BrachistochroneOde::default()` before).
#[derive(Clone, Copy, Debug, Default)]
pub struct BrachistochroneOde {
    v: In,
    theta: In,
    g: In,
    xdot: Out,
    ydot: Out,
    vdot: Out,
}

impl Ode for BrachistochroneOde {
    fn setup(&mut self, s: &mut AdSetup) {
        self.v = s.input("v", "m/s");
        self.theta = s.input("theta", "rad");
        self.g = s.input_val("g", "m/s**2", 9.80665);
        self.xdot = s.output("xdot", "m/s");
        self.ydot = s.output("ydot", "m/s");
        self.vdot = s.output("vdot", "m/s**2");
        s.depends("xdot", &["v", "theta"])
            .depends("ydot", &["v", "theta"])
            .depends("vdot", &["theta", "g"]);
    }
    fn compute<D: Scalar>(&self, i: &AdVals<D>, o: &mut AdValsMut<D>) {
        let (v, th, g) = (i[self.v], i[self.theta], i[self.g]);
        o[self.xdot] = v * th.sin();
        o[self.ydot] = -v * th.cos();
        o[self.vdot] = g * th.cos();
    }
}

/// The brachistochrone phase on this grid, with Dymos' options.
pub fn phase(grid: GridSpec) -> Phase<BrachistochroneOde> {
    phase_with(BrachistochroneOde::default(), grid)
}

/// The brachistochrone phase with any ODE of the same variables (`v`, `theta`, `g` in;
/// `xdot`, `ydot`, `vdot` out), e.g. an [`OdeModel`](dymos::OdeModel) group.
///
/// Under explicit shooting, forward Picard shooting and `solve_segments` forward the final
/// `x` and `y` are integrated or solved, not design values, so they are final boundary
/// constraints instead of `fix_final` (as Dymos' shooting and solve-segments examples pose
/// them); under backward Picard shooting and `solve_segments` backward the initial values
/// are solved, so they are initial boundary constraints instead of `fix_initial`.
pub fn phase_with<O: OdeSystem>(ode: O, grid: GridSpec) -> Phase<O> {
    phase_ending_at(ode, grid, X_F)
}

/// Dymos' final `x` of the bead, m.
pub const X_F: f64 = 10.0;

/// [`phase_with`] with the final `x` at `x_f` instead of 10 m. Under collocation the fixed
/// final value is the guess's ([`problem_ending_at`] sets it); where the final state is
/// integrated or solved it is the boundary constraint set here.
pub fn phase_ending_at<O: OdeSystem>(ode: O, grid: GridSpec, x_f: f64) -> Phase<O> {
    let backward = grid.solve_segments == SolveSegments::Backward
        || matches!(
            grid.transcription,
            Transcription::PicardShooting(o) if o.direction == PicardDirection::Backward
        );
    let shooting = !backward
        && (grid.solve_segments == SolveSegments::Forward
            || matches!(
                grid.transcription,
                Transcription::ExplicitShooting(_) | Transcription::PicardShooting(_)
            ));
    let mut p = Phase::new("phase0", ode, grid);
    p.set_time_options(
        TimeOptions::new()
            .fix_initial(true)
            .duration_bounds(0.5, 10.0)
            .duration(2.0),
    );
    p.add_state(
        "x",
        StateOptions::new("xdot")
            .units("m")
            .fix_initial(!backward)
            .fix_final(!shooting),
    );
    p.add_state(
        "y",
        StateOptions::new("ydot")
            .units("m")
            .fix_initial(!backward)
            .fix_final(!shooting),
    );
    if shooting {
        p.add_boundary_constraint("x", Loc::Final, Bound::equals(x_f), None);
        p.add_boundary_constraint("y", Loc::Final, Bound::equals(5.0), None);
    }
    p.add_state(
        "v",
        StateOptions::new("vdot")
            .units("m/s")
            .fix_initial(!backward),
    );
    if backward {
        for (s, v) in [("x", 0.0), ("y", 10.0), ("v", 0.0)] {
            p.add_boundary_constraint(s, Loc::Initial, Bound::equals(v), None);
        }
    }
    p.add_control(
        "theta",
        ControlOptions::new()
            .units("deg")
            .bounds(0.01, 179.9)
            .continuity(true, true),
    );
    p.add_parameter("g", ParameterOptions::new(&[9.80665]).units("m/s**2"));
    p.add_objective("time", Loc::Final, 1.0);
    p
}

/// The problem set up with Dymos' initial guesses.
pub fn problem(grid: GridSpec, mode: DerivMode) -> Result<OptimalControlProblem, DymosError> {
    problem_of(phase(grid), mode)
}

/// A brachistochrone phase (from [`phase`] or [`phase_with`], possibly modified) set up
/// with Dymos' initial guesses.
pub fn problem_of<O: OdeSystem>(
    ph: Phase<O>,
    mode: DerivMode,
) -> Result<OptimalControlProblem, DymosError> {
    problem_ending_at(ph, mode, X_F)
}

/// [`problem_of`] for a phase whose final `x` is `x_f` (from [`phase_ending_at`]): the guess
/// of `x` runs from 0 to `x_f`, and is what a collocation phase's `fix_final` holds.
pub fn problem_ending_at<O: OdeSystem>(
    ph: Phase<O>,
    mode: DerivMode,
    x_f: f64,
) -> Result<OptimalControlProblem, DymosError> {
    let mut traj = Trajectory::new();
    traj.add_phase(ph);
    let mut p = OptimalControlProblem::new(traj, mode)?;
    p.set_time("phase0", 0.0, 2.0)?;
    p.set_linear_guess("phase0", "x", &[0.0], &[x_f])?;
    p.set_linear_guess("phase0", "y", &[10.0], &[5.0])?;
    p.set_linear_guess("phase0", "v", &[0.0], &[9.9])?;
    p.set_linear_guess("phase0", "theta", &[5.0], &[100.5])?;
    Ok(p)
}

/// The grid from CLI options: `transcription` (radau), `segments` (10), `order` (3), `compressed` (true).
pub fn grid_from(opts: &RunOptions) -> Result<GridSpec, ProblemError> {
    grid_with_defaults(opts, 10, true)
}

/// [`grid_from`] with other defaults for the number of segments and compression.
pub fn grid_with_defaults(
    opts: &RunOptions,
    default_segments: usize,
    default_compressed: bool,
) -> Result<GridSpec, ProblemError> {
    let chosen: String = opts.get("transcription", "radau".to_string())?;
    check_transcription_options(opts, &chosen)?;
    let t = match chosen.as_str() {
        "radau" => Transcription::Radau,
        "gauss-lobatto" => Transcription::GaussLobatto,
        "birkhoff" => return birkhoff_grid(opts, 25),
        "explicit-shooting" => shooting_transcription(opts)?,
        "picard-shooting" => return picard_grid(opts, default_segments, 5),
        other => {
            return Err(ProblemError::BadOption {
                option: "transcription".into(),
                value: other.into(),
            });
        }
    };
    let segments: usize = opts.get("segments", default_segments)?;
    let order: usize = opts.get("order", 3)?;
    let compressed: bool = opts.get("compressed", default_compressed)?;
    Ok(GridSpec::new(t, segments, order)
        .with_compressed(compressed)
        .with_solve_segments(solve_segments_from(opts)?))
}

/// `solve_segments` from the option `solve-segments` (`forward|backward|off`, default off).
pub fn solve_segments_from(opts: &RunOptions) -> Result<SolveSegments, ProblemError> {
    let key: String = opts.get("solve-segments", "off".to_string())?;
    SolveSegments::from_key(&key).ok_or(ProblemError::BadOption {
        option: "solve-segments".into(),
        value: key,
    })
}

/// Refuse the options of one transcription given with another (`nodes` belongs to Birkhoff,
/// `grid-type` to Birkhoff and Picard shooting, `nodes-per-seg` to Picard shooting,
/// `solve-segments` to Radau, Gauss-Lobatto and Picard shooting, `steps`/`method` to
/// explicit shooting, `order` and `segments` to the transcriptions that have them), which
/// would otherwise be ignored.
pub fn check_transcription_options(opts: &RunOptions, chosen: &str) -> Result<(), ProblemError> {
    for (option, applies_to) in [
        ("nodes", "birkhoff"),
        ("grid-type", "birkhoff or picard-shooting"),
        ("nodes-per-seg", "picard-shooting"),
        (
            "solve-segments",
            "radau or gauss-lobatto or picard-shooting",
        ),
        // Birkhoff's order is its nodes and Picard's is nodes-per-seg: --order would be ignored.
        ("order", "radau or gauss-lobatto or explicit-shooting"),
        (
            "segments",
            "radau or gauss-lobatto or explicit-shooting or picard-shooting or birkhoff",
        ),
        ("steps", "explicit-shooting"),
        ("method", "explicit-shooting"),
    ] {
        let applies = applies_to.split(" or ").any(|t| t == chosen);
        if !applies && opts.extra.contains_key(option) {
            return Err(ProblemError::OptionNotApplicable {
                option: option.into(),
                transcription: chosen.into(),
                applies_to,
            });
        }
    }
    Ok(())
}

/// The node family of the option `grid-type` (`lgl` or `cgl`, default `default`).
fn grid_type(opts: &RunOptions, default: &str) -> Result<dymos::grid::BirkhoffNodes, ProblemError> {
    match opts.get("grid-type", default.to_string())?.as_str() {
        "lgl" => Ok(dymos::grid::BirkhoffNodes::Lgl),
        "cgl" => Ok(dymos::grid::BirkhoffNodes::Cgl),
        other => Err(ProblemError::BadOption {
            option: "grid-type".into(),
            value: other.into(),
        }),
    }
}

/// A Picard-shooting grid from the options `segments` (default `default_segments`),
/// `nodes-per-seg` (default `default_nodes`), `grid-type` (`cgl`, Dymos' default, or
/// `lgl`) and `solve-segments` (`forward`, the default, or `backward`).
pub fn picard_grid(
    opts: &RunOptions,
    default_segments: usize,
    default_nodes: usize,
) -> Result<GridSpec, ProblemError> {
    let direction: String = opts.get("solve-segments", "forward".to_string())?;
    let direction =
        dymos::grid::PicardDirection::from_key(&direction).ok_or(ProblemError::BadOption {
            option: "solve-segments".into(),
            value: direction,
        })?;
    let segments: usize = opts.get("segments", default_segments)?;
    let nodes: usize = opts.get("nodes-per-seg", default_nodes)?;
    let compressed: bool = opts.get("compressed", true)?;
    Ok(GridSpec::picard_shooting(segments, nodes)
        .with_grid_type(grid_type(opts, "cgl")?)
        .with_direction(direction)
        .with_compressed(compressed)
        .into())
}

/// Explicit shooting from the options `steps` (default 10 per segment) and `method`
/// (`euler|midpoint|ralston|rk3|rk4`, default `rk4`).
pub fn shooting_transcription(opts: &RunOptions) -> Result<Transcription, ProblemError> {
    let method: String = opts.get("method", "rk4".to_string())?;
    let method = RungeKutta::from_key(&method).ok_or(ProblemError::BadOption {
        option: "method".into(),
        value: method,
    })?;
    Ok(Transcription::ExplicitShooting(
        ShootingOptions::new()
            .steps(opts.get("steps", 10)?)
            .method(method),
    ))
}

/// A Birkhoff grid from the options `segments` (default 1), `nodes` (per segment, default
/// `default_nodes`), `grid-type` (`lgl`, the default here; Dymos' default is `cgl`) and
/// `compressed` (default true).
pub fn birkhoff_grid(opts: &RunOptions, default_nodes: usize) -> Result<GridSpec, ProblemError> {
    let nodes: usize = opts.get("nodes", default_nodes)?;
    let segments: usize = opts.get("segments", 1)?;
    let compressed: bool = opts.get("compressed", true)?;
    let kind = match opts.get("grid-type", "lgl".to_string())?.as_str() {
        "lgl" => dymos::grid::BirkhoffNodes::Lgl,
        "cgl" => dymos::grid::BirkhoffNodes::Cgl,
        other => {
            return Err(ProblemError::BadOption {
                option: "grid-type".into(),
                value: other.into(),
            });
        }
    };
    Ok(GridSpec::birkhoff_segments(segments, nodes)
        .with_birkhoff_nodes(kind)
        .with_compressed(compressed))
}

/// The grid options [`grid_from`] reads, for `dymos list`.
pub const GRID_OPTIONS: &[(&str, &str)] = &[
    (
        "transcription",
        "radau|gauss-lobatto|birkhoff|explicit-shooting|picard-shooting (default radau)",
    ),
    (
        "nodes",
        "number of nodes of each Birkhoff segment (default 25; --segments, default 1)",
    ),
    (
        "grid-type",
        "lgl|cgl: the nodes of a Birkhoff grid (default lgl) or of Picard segments (default cgl)",
    ),
    (
        "nodes-per-seg",
        "nodes of each segment under Picard shooting (default 5)",
    ),
    (
        "solve-segments",
        "forward|backward under Picard shooting (default forward)",
    ),
    (
        "steps",
        "Runge-Kutta steps per segment under explicit shooting (default 10)",
    ),
    (
        "method",
        "euler|midpoint|ralston|rk3|rk4 under explicit shooting (default rk4)",
    ),
    (
        "solve-segments",
        "forward|backward|off: solve the states inside each segment by Newton (Radau, Gauss-Lobatto; default off)",
    ),
    ("segments", "number of segments (default 10)"),
    ("order", "order of each segment (default 3)"),
    ("compressed", "true|false (default true)"),
];

/// The options of the built-in `brachistochrone`: `x_f`, then the grid options.
const OPTIONS: [(&str, &str); GRID_OPTIONS.len() + 1] = {
    let mut all = [(
        "x_f",
        "the fixed final x of the bead, m, a positive number (default 10; y_f stays 5)",
    ); GRID_OPTIONS.len() + 1];
    let mut i = 0;
    while i < GRID_OPTIONS.len() {
        all[i + 1] = GRID_OPTIONS[i];
        i += 1;
    }
    all
};

/// The option `x_f` (default [`X_F`]): a positive finite number, since the bead only moves
/// to larger x (theta is bounded to (0, 180) deg), so any other end would be infeasible.
fn final_x(opts: &RunOptions) -> Result<f64, ProblemError> {
    let x_f: f64 = opts.get("x_f", X_F)?;
    if !(x_f.is_finite() && x_f > 0.0) {
        return Err(ProblemError::BadOption {
            option: "x_f".into(),
            value: opts.extra.get("x_f").cloned().unwrap_or_default(),
        });
    }
    Ok(x_f)
}

/// The built-in `brachistochrone`.
pub struct BrachistochroneProblem;

impl BuiltinProblem for BrachistochroneProblem {
    fn name(&self) -> &'static str {
        "brachistochrone"
    }
    fn description(&self) -> &'static str {
        "minimum-time bead on a wire (Dymos' first example); t_f = 1.8016 s"
    }
    fn options(&self) -> &'static [(&'static str, &'static str)] {
        &OPTIONS
    }
    fn run(&self, opts: &RunOptions) -> Result<RunSummary, ProblemError> {
        let t0 = std::time::Instant::now();
        let x_f = final_x(opts)?;
        let ph = phase_ending_at(BrachistochroneOde::default(), grid_from(opts)?, x_f);
        let oc = problem_ending_at(ph, opts.deriv_mode, x_f)
            .map_err(|e| ProblemError::Dymos(e.to_string()))?;
        crate::run::solve_oc(self.name(), oc, opts, t0, |p| {
            let f = |n: &str| p.final_value("phase0", n);
            Ok(vec![
                ("t_f".into(), f("time")?),
                ("x_f".into(), f("x")?),
                ("y_f".into(), f("y")?),
                ("v_f".into(), f("v")?),
                ("theta_f_deg".into(), f("theta")?),
            ])
        })
    }
}

/// Table 2 of the paper on the brachistochrone (see
/// [`compare_derivatives`](crate::compare::compare_derivatives)).
pub fn compare(opts: &RunOptions) -> Result<Vec<crate::compare::ModeRow>, ProblemError> {
    let grid = grid_from(opts)?;
    let x_f = final_x(opts)?;
    let build = move |mode: DerivMode| {
        let ph = phase_ending_at(BrachistochroneOde::default(), grid.clone(), x_f);
        problem_ending_at(ph, mode, x_f)
            .map(OptimalControlProblem::into_problem)
            .map_err(|e| ProblemError::Dymos(e.to_string()))
    };
    crate::compare::compare_derivatives(&BrachistochroneProblem, opts, &build)
}
