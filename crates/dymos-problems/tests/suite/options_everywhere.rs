//! The phase API's options under every transcription (issue 16: "every option of the phase
//! API works under every transcription where Dymos supports it there, and an option that a
//! transcription cannot honour is a set-up error naming both").
//!
//! Each option is applied to Dymos' brachistochrone phase on each grid. Where it is
//! supported the problem sets up and its model runs to finite values at the guess; where
//! it is not, set-up fails with `DymosError::UnsupportedByTranscription` whose message names
//! the option and the transcription (never another error, never silently accepted). The
//! expected outcome of each pair is written down from Dymos 1.16's transcriptions
//! (dymos/transcriptions/*: `ExplicitShooting` raises on `fix_final`; a forward solve cannot
//! fix or bound the final value, a backward one the initial value, pseudospectral_base.py),
//! with the pairs Dymos supports and dymos-rs refuses marked as such (gaps, refused by
//! name).

use dymos::grid::{GridSpec, PicardDirection, SolveSegments};
use dymos::{
    Bound, ControlOptions, DymosError, Loc, ParameterOptions, Phase, PolynomialControlOptions,
};
use dymos_model::DerivMode;
use dymos_problems::brachistochrone::{BrachistochroneOde, phase, problem_of};

/// The grids, by a short name.
fn grids() -> Vec<(&'static str, GridSpec)> {
    vec![
        ("radau", GridSpec::radau(4, 3)),
        ("gauss-lobatto", GridSpec::gauss_lobatto(4, 3)),
        ("birkhoff", GridSpec::birkhoff(12)),
        (
            "explicit-shooting",
            GridSpec::explicit_shooting(4, 3).into(),
        ),
        ("picard-forward", GridSpec::picard_shooting(4, 5).into()),
        (
            "picard-backward",
            GridSpec::picard_shooting(4, 5)
                .with_direction(PicardDirection::Backward)
                .into(),
        ),
        (
            "radau-solve-forward",
            GridSpec::radau(4, 3).with_solve_segments(SolveSegments::Forward),
        ),
        (
            "gl-solve-backward",
            GridSpec::gauss_lobatto(4, 3).with_solve_segments(SolveSegments::Backward),
        ),
    ]
}

type Modify = fn(&mut Phase<BrachistochroneOde>);

/// The options: a name, how to apply it, the words its refusal must contain, and the grids
/// that refuse it.
struct Opt {
    name: &'static str,
    apply: Modify,
    names: &'static str,
    refused_by: &'static [&'static str],
}

fn options() -> Vec<Opt> {
    vec![
        Opt {
            name: "path constraint on a control rate",
            apply: |p| {
                p.add_path_constraint("theta_rate", Bound::between(-1e4, 1e4));
            },
            names: "",
            refused_by: &[],
        },
        Opt {
            name: "boundary constraint on an ODE output",
            apply: |p| {
                p.add_boundary_constraint("xdot", Loc::Final, Bound::between(-1e3, 1e3), None);
            },
            names: "",
            refused_by: &[],
        },
        Opt {
            name: "timeseries output of an ODE output",
            apply: |p| {
                p.add_timeseries_output("vdot", None);
            },
            names: "",
            refused_by: &[],
        },
        Opt {
            name: "an optimized parameter",
            apply: |p| {
                p.add_parameter("q", ParameterOptions::new(&[1.0]).optimize(0.0, 2.0));
            },
            names: "",
            refused_by: &[],
        },
        Opt {
            name: "a static parameter",
            apply: |p| {
                p.add_parameter("q", ParameterOptions::new(&[1.0]).static_target(true));
            },
            names: "",
            refused_by: &[],
        },
        Opt {
            name: "initial and final time bounds",
            apply: |p| {
                p.add_boundary_constraint("time", Loc::Final, Bound::between(0.5, 10.0), None);
            },
            names: "",
            refused_by: &[],
        },
        Opt {
            // Dymos: ExplicitShooting raises on fix_final; a forward solve (Picard,
            // solve_segments) computes the final value.
            name: "fix_final on a state",
            apply: |p| {
                let o = p.state_mut("v").unwrap();
                *o = o.clone().fix_final(true);
            },
            names: "fix_final",
            refused_by: &["explicit-shooting", "picard-forward", "radau-solve-forward"],
        },
        Opt {
            name: "final_bounds on a state",
            apply: |p| {
                let o = p.state_mut("v").unwrap();
                *o = o.clone().final_bounds(0.0, 100.0);
            },
            names: "final_bounds",
            refused_by: &["explicit-shooting", "picard-forward", "radau-solve-forward"],
        },
        Opt {
            // A backward solve computes the initial value (Dymos refuses fix_initial there).
            name: "initial_bounds on a state",
            apply: |p| {
                let o = p.state_mut("v").unwrap();
                *o = o.clone().fix_initial(false).initial_bounds(-1.0, 1.0);
            },
            names: "initial_bounds",
            refused_by: &["picard-backward", "gl-solve-backward"],
        },
        Opt {
            // Dymos supports polynomial controls under every transcription: refused here
            // under Birkhoff and shooting (a gap, refused by name).
            name: "a polynomial control",
            apply: |p| {
                p.add_polynomial_control("p", PolynomialControlOptions::new(2));
            },
            names: "polynomial control 'p'",
            refused_by: &[
                "birkhoff",
                "explicit-shooting",
                "picard-forward",
                "picard-backward",
            ],
        },
        Opt {
            // Dymos computes control_rate2 under shooting too: refused here (a gap).
            name: "path constraint on a control's second rate",
            apply: |p| {
                p.add_path_constraint("theta_rate2", Bound::between(-1e6, 1e6));
            },
            names: "second rate of control 'theta'",
            refused_by: &["explicit-shooting", "picard-forward", "picard-backward"],
        },
        Opt {
            name: "second-rate continuity of a control",
            apply: |p| {
                let o = p.control_mut("theta").unwrap();
                *o = o.clone().rate2_continuity(true);
            },
            names: "rate2_continuity",
            refused_by: &["explicit-shooting", "picard-forward", "picard-backward"],
        },
        Opt {
            name: "a control without rate continuity",
            apply: |p| {
                let o = p.control_mut("theta").unwrap();
                *o = o.clone().continuity(true, false);
            },
            names: "",
            refused_by: &[],
        },
        Opt {
            name: "a second control",
            apply: |p| {
                p.add_control("u", ControlOptions::new().bounds(-1.0, 1.0));
            },
            names: "",
            refused_by: &[],
        },
    ]
}

/// Every option on every grid: set up and run, or refused naming the option and the
/// transcription, as the table says.
#[test]
fn every_option_works_or_is_refused_naming_it_and_the_transcription() {
    let mut failures = Vec::new();
    for opt in options() {
        for (g, grid) in grids() {
            let transcription = grid.transcription.name();
            let mut ph = phase(grid);
            (opt.apply)(&mut ph);
            let expect_refusal = opt.refused_by.contains(&g);
            match problem_of(ph, DerivMode::Auto) {
                Ok(mut p) => {
                    if expect_refusal {
                        failures.push(format!(
                            "{} under {g}: accepted, expected a refusal",
                            opt.name
                        ));
                        continue;
                    }
                    if let Err(e) = p.problem_mut().run_model() {
                        failures.push(format!("{} under {g}: the model fails: {e}", opt.name));
                    }
                }
                Err(e @ DymosError::UnsupportedByTranscription { .. }) if expect_refusal => {
                    let msg = e.to_string();
                    if !(msg.contains(opt.names) && msg.contains(transcription)) {
                        failures.push(format!(
                            "{} under {g}: the refusal does not name '{}' and '{transcription}': {msg}",
                            opt.name, opt.names
                        ));
                    }
                    if let DymosError::UnsupportedByTranscription {
                        phase,
                        transcription: t,
                        fix,
                        ..
                    } = &e
                        && (phase != "phase0" || *t != transcription || fix.is_empty())
                    {
                        failures.push(format!("{} under {g}: {e:?}", opt.name));
                    }
                }
                Err(e) => failures.push(format!(
                    "{} under {g}: {} {e}",
                    opt.name,
                    if expect_refusal {
                        "expected UnsupportedByTranscription, got"
                    } else {
                        "expected to work, got"
                    }
                )),
            }
        }
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}
