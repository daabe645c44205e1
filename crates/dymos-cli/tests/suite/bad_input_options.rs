//! Bad options and values on the `dymos run` and `dymos cases` command lines (issue 14,
//! "Bad input, found by trying"): each is refused with exit code 1, no panic, and a message
//! naming the option, the value and (where there is one) the phase or the valid values;
//! an integer given to a numeric backend option is that number, and solves.
//!
//! Cases: 36 (grids: 9; tolerances: 6; backend options: 7; conflicts and misuse: 10;
//! `dymos cases`: 3; accepted: 1).

use crate::common;
use common::{dymos_in, refused_naming, scratch};

type Case = (&'static [&'static str], &'static [&'static str]);

fn table(name: &str, cases: &[Case]) -> usize {
    let dir = scratch(name);
    for (args, parts) in cases {
        refused_naming(&dir, args, parts);
    }
    cases.len()
}

const B: &str = "brachistochrone";

#[test]
fn bad_grids_are_refused_naming_the_phase_and_the_value() {
    let n = table(
        "bad-grid",
        &[
            (
                &["run", B, "--no-files", "--segments", "0"],
                &["phase 'phase0'", "num_segments is 0", ">= 1"],
            ),
            (
                &["run", B, "--no-files", "--segments", "-3"],
                &["'segments'", "'-3'", "number of segments"],
            ),
            (
                &["run", B, "--no-files", "--segments", "1e9"],
                &["'segments'", "'1e9'"],
            ),
            (
                &["run", B, "--no-files", "--order", "0"],
                &["phase 'phase0'", "Radau order 0", "minimum 1"],
            ),
            // Used to run for ever (dense segment matrices of 99999^2 entries).
            (
                &["run", B, "--no-files", "--order", "99999"],
                &[
                    "phase 'phase0'",
                    "Radau order 99999",
                    "maximum 100",
                    "'order'",
                ],
            ),
            (
                &[
                    "run",
                    B,
                    "--no-files",
                    "--transcription",
                    "gauss-lobatto",
                    "--order",
                    "4",
                ],
                &["phase 'phase0'", "Gauss-Lobatto order 4", "use 5"],
            ),
            (
                &[
                    "run",
                    "double-integrator",
                    "--no-files",
                    "--transcription",
                    "gauss-lobatto",
                    "--order",
                    "2",
                ],
                &["phase 'phase0'", "order 2", "minimum 3"],
            ),
            (
                &["run", B, "--no-files", "--transcription", "Radau"],
                &["'transcription'", "'Radau'", "radau|gauss-lobatto"],
            ),
            (
                &["run", B, "--no-files", "--compressed", "maybe"],
                &["'compressed'", "'maybe'", "true|false"],
            ),
        ],
    );
    assert_eq!(n, 9);
}

#[test]
fn bad_tolerances_are_refused_naming_the_option() {
    let n = table(
        "bad-tol",
        &[
            (
                &["run", "hs071", "--no-files", "--tol", "nan"],
                &["--tol", "positive", "NaN"],
            ),
            (
                &["run", "hs071", "--no-files", "--tol", "1e400"],
                &["--tol", "positive", "inf"],
            ),
            (
                &["run", "hs071", "--no-files", "--tol", "0"],
                &["--tol", "positive", "got 0"],
            ),
            (
                &["run", B, "--no-files", "--refine", "--refine-tol", "nan"],
                &["--refine-tol", "positive", "NaN"],
            ),
            (
                &["run", B, "--no-files", "--refine", "--refine-method", "q"],
                &["--refine-method", "'q'", "hp"],
            ),
            (
                &["run", B, "--no-files", "--refine-tol", "1e-3"],
                &["--refine"],
            ),
        ],
    );
    assert_eq!(n, 6);
}

#[test]
fn bad_backend_options_are_refused_naming_the_option_and_the_backend() {
    let n = table(
        "bad-backend-option",
        &[
            (
                &["run", "hs071", "--no-files", "--option", "tol"],
                &["--option tol", "NAME=VALUE"],
            ),
            (
                &["run", "hs071", "--no-files", "--option", "=3"],
                &["--option =3", "both parts"],
            ),
            (
                &["run", "hs071", "--no-files", "--option", "tol=abc"],
                &["'tol'", "pounce", "not a string option"],
            ),
            (
                &["run", "hs071", "--no-files", "--option", "nosuch_opt=3"],
                &["'nosuch_opt'", "pounce", "Unknown option"],
            ),
            (
                &["run", "hs071", "--no-files", "--option", "max_iter=2.5"],
                &["'max_iter'", "pounce", "not a numeric option"],
            ),
            (
                &[
                    "run",
                    "hs071",
                    "--no-files",
                    "--solver",
                    "ripopt",
                    "--option",
                    "nosuch=1",
                ],
                &["'nosuch'", "ripopt has no option"],
            ),
            (
                &["run", "hs071", "--no-files", "--hessian", "maybe"],
                &["'maybe'", "--hessian", "exact, lbfgs"],
            ),
        ],
    );
    assert_eq!(n, 7);
}

#[test]
fn conflicting_and_misplaced_flags_are_refused_naming_both() {
    let n = table(
        "bad-conflicts",
        &[
            (
                &["run", "hs071", "--no-files", "-q", "-v"],
                &["--quiet", "--verbose"],
            ),
            (
                &["run", "hs071", "--no-files", "--solver", ""],
                &["unknown NLP solver ''", "pounce"],
            ),
            (
                &["run", "hs071", "--no-files", "--refine"],
                &["'refine'", "optimal-control problems only", "--refine"],
            ),
            (
                &["run", "hs071", "--no-files", "--simulate"],
                &["'simulate'", "optimal-control problems only", "--simulate"],
            ),
            (
                &["run", "hs071", "--no-files", "--plot", "plots"],
                &["--plot", "'hs071'", "no timeseries"],
            ),
            (
                &["run", B, "--no-files", "--segments", "3", "--segments", "4"],
                &["'--segments'", "twice"],
            ),
            (
                &["run", B, "--no-files", "--nodes", "10"],
                &["'--nodes'", "birkhoff", "'radau'"],
            ),
            (
                &["run", B, "--no-files", "--json", "-", "--json", "out.json"],
                &["--json", "multiple times"],
            ),
            (
                &["run", B, "--no-files", "--out", "x"],
                &["--no-files", "--out"],
            ),
            (
                &["run", B, "--no-files", "--order", "1"],
                &[
                    "phase 'phase0'",
                    "'theta'",
                    "rate_continuity",
                    "continuity(true, false)",
                ],
            ),
        ],
    );
    assert_eq!(n, 10);
}

#[test]
fn bad_case_selections_are_refused_naming_the_case() {
    let dir = scratch("bad-case-number");
    let o = dymos_in(
        &dir,
        &["run", "hs071", "--no-files", "-q", "--record", "h.db"],
    );
    assert_eq!(
        o.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&o.stderr)
    );
    let cases: &[Case] = &[
        // A negative number is read as a case (not clap's `-- -1` tip, which does not work).
        (
            &["cases", "h.db", "--case", "-1"],
            &["case '-1'", "iteration number or 'final'"],
        ),
        (
            &["cases", "h.db", "--case", "abc"],
            &["case 'abc'", "iteration number or 'final'"],
        ),
        (
            &["cases", "h.db", "--case", "99999"],
            &["h.db", "no iteration 99999", "--iterations"],
        ),
    ];
    for (args, parts) in cases {
        let err = refused_naming(&dir, args, parts);
        assert!(!err.contains("-- -1"), "{err}");
    }
}

#[test]
fn an_integer_for_a_numeric_backend_option_is_that_number() {
    // `mu_init=1` used to be refused as "not an integer option"; IPOPT's options file reads it
    // as the number 1 (a valid initial barrier parameter), and HS071's optimum
    // f = 17.0140173 (Hock and Schittkowski) is still reached.
    let dir = scratch("int-for-numeric");
    for solver in ["pounce", "ripopt"] {
        let o = dymos_in(
            &dir,
            &[
                "run",
                "hs071",
                "--no-files",
                "--solver",
                solver,
                "--option",
                "mu_init=1",
                "--json",
                "-",
            ],
        );
        let err = String::from_utf8_lossy(&o.stderr);
        assert_eq!(o.status.code(), Some(0), "{solver}: {err}");
        let v: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
        let f = v["objective"].as_f64().unwrap();
        assert!((f - 17.0140173).abs() < 1e-6, "{solver}: f = {f}");
    }
}
