//! `dymos sweep` never writes over its own inputs or results: the CSV summary is `--out`
//! with the extension `.csv`, so `--cases s.csv --out s.db` would have replaced the user's
//! case table with the summary, and `--out s.csv` the results file itself. Both are refused
//! before anything runs, and the files are left as they were.

use crate::common::{refused_naming, scratch};

const CASES: &str = "x_f\n5\n10\n";

#[test]
fn a_summary_that_would_overwrite_the_case_table_is_refused() {
    let dir = scratch("sweep-paths-cases");
    std::fs::write(dir.join("s.csv"), CASES).unwrap();
    refused_naming(
        &dir,
        &[
            "sweep",
            "brachistochrone",
            "--cases",
            "s.csv",
            "--out",
            "s.db",
            "-q",
        ],
        &["--cases s.csv", "--out s.db", "overwrite the case table"],
    );
    assert_eq!(std::fs::read_to_string(dir.join("s.csv")).unwrap(), CASES);
    assert!(!dir.join("s.db").exists(), "no results file is created");
    // The same file reached by another spelling of its path is the same file.
    std::fs::create_dir_all(dir.join("sub")).unwrap();
    refused_naming(
        &dir,
        &[
            "sweep",
            "brachistochrone",
            "--cases",
            "sub/../s.csv",
            "--out",
            "s.db",
            "-q",
        ],
        &["overwrite the case table"],
    );
    assert_eq!(std::fs::read_to_string(dir.join("s.csv")).unwrap(), CASES);
}

#[test]
fn a_results_file_named_like_its_summary_is_refused() {
    let dir = scratch("sweep-paths-out");
    refused_naming(
        &dir,
        &[
            "sweep",
            "brachistochrone",
            "--grid",
            "x_f=5:15:3",
            "--out",
            "s.csv",
            "-q",
        ],
        &["--out s.csv", "ending in .db"],
    );
    assert!(!dir.join("s.csv").exists(), "nothing is written");
}
