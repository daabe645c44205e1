//! The HTML report of `dymos run brachistochrone --report FILE --plot DIR`, rendered in
//! headless Chromium: the screenshot is a real picture (large, many colours) and the rendered
//! DOM holds the report's sections and inline SVG plots. Also the plots' files for x, y, v
//! and theta (issue 7's acceptance).
//!
//! Without Chromium the test prints why it skips; with `DYMOS_REQUIRE_CHROMIUM=1` (CI) a
//! missing Chromium is a failure.

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

use crate::common;
use common::scratch;

fn text(b: &[u8]) -> String {
    String::from_utf8_lossy(b).into_owned()
}

/// The Chromium binary: `$CHROMIUM`, else the first of the usual names on the PATH.
fn chromium() -> Option<PathBuf> {
    if let Some(p) = std::env::var_os("CHROMIUM") {
        return Some(PathBuf::from(p));
    }
    let path = std::env::var_os("PATH")?;
    ["chromium", "chromium-browser", "google-chrome"]
        .iter()
        .flat_map(|n| std::env::split_paths(&path).map(move |d| d.join(n)))
        .find(|p| p.is_file())
}

/// Headless Chromium with the flags a container needs, on `url`.
fn headless(bin: &Path, profile: &Path, extra: &[&str], url: &str) -> Output {
    Command::new(bin)
        .args([
            "--headless",
            "--no-sandbox",
            "--disable-gpu",
            "--disable-dev-shm-usage",
            "--no-first-run",
            "--hide-scrollbars",
        ])
        .arg(format!("--user-data-dir={}", profile.display()))
        .args(extra)
        .arg(url)
        .output()
        .expect("chromium runs")
}

/// Distinct colours among the pixels of an 8-bit PNG, and its size.
fn png_colours(path: &Path) -> (u32, u32, usize) {
    let decoder = png::Decoder::new(std::fs::File::open(path).expect("the screenshot opens"));
    let mut reader = decoder.read_info().expect("a PNG header");
    let mut buf = vec![0; reader.output_buffer_size()];
    let info = reader.next_frame(&mut buf).expect("a PNG frame");
    let channels = info.color_type.samples();
    assert_eq!(info.bit_depth, png::BitDepth::Eight, "8-bit screenshot");
    let mut seen = std::collections::HashSet::new();
    for px in buf[..info.buffer_size()].chunks(channels) {
        seen.insert(px.to_vec());
        if seen.len() > 10_000 {
            break;
        }
    }
    (info.width, info.height, seen.len())
}

#[test]
fn the_brachistochrone_report_renders_in_headless_chromium() {
    let dir = scratch("report-brachistochrone");
    let report = dir.join("report.html");
    let plots = dir.join("plots");
    let o = Command::new(env!("CARGO_BIN_EXE_dymos"))
        .args(["run", "brachistochrone", "-q", "--no-files", "--simulate"])
        .arg("--plot")
        .arg(&plots)
        .arg("--report")
        .arg(&report)
        .output()
        .expect("the dymos binary runs");
    assert_eq!(o.status.code(), Some(0), "{}", text(&o.stderr));
    for var in ["x", "y", "v", "theta"] {
        for ext in ["png", "svg"] {
            let f = plots.join(format!("{var}.{ext}"));
            let len = std::fs::metadata(&f).map_or(0, |m| m.len());
            assert!(len > 5_000, "{} is {len} bytes", f.display());
        }
    }
    // theta's bounds as the problem declares them (0.01 and 179.9 deg, Dymos' example), and
    // the simulated states as lines.
    let theta = std::fs::read_to_string(plots.join("theta.svg")).expect("theta.svg");
    assert!(
        theta.contains("lower bound = 0.01"),
        "theta's lower bound drawn"
    );
    assert!(
        theta.contains("upper bound = 179.9"),
        "theta's upper bound listed"
    );
    let x = std::fs::read_to_string(plots.join("x.svg")).expect("x.svg");
    assert!(
        x.contains("phase0 (simulation)") && x.contains("x [m]"),
        "x.svg"
    );
    let html = std::fs::read_to_string(&report).expect("the report is written");
    // Self-contained: nothing loaded from elsewhere (the SVG namespace URI is a name, not a
    // fetch).
    for fetch in [
        "src=\"http",
        "href=\"http",
        "<link",
        "<script",
        "@import",
        "url(",
    ] {
        assert!(
            !html.contains(fetch),
            "the report must be self-contained, but has {fetch}"
        );
    }

    let Some(bin) = chromium() else {
        if std::env::var("DYMOS_REQUIRE_CHROMIUM").as_deref() == Ok("1") {
            panic!(
                "DYMOS_REQUIRE_CHROMIUM=1 but no chromium on the PATH (apt-get install chromium)"
            );
        }
        eprintln!(
            "SKIPPED: headless Chromium not found (install Debian's `chromium`, or set CHROMIUM=/path); the report was written and checked without rendering"
        );
        return;
    };
    let url = format!("file://{}", report.display());
    let profile = dir.join("profile");
    let shot = dir.join("report.png");
    let o = headless(
        &bin,
        &profile,
        &[
            &format!("--screenshot={}", shot.display()),
            "--window-size=1200,3000",
        ],
        &url,
    );
    assert!(
        shot.is_file(),
        "no screenshot written:\n{}",
        text(&o.stderr)
    );
    let len = std::fs::metadata(&shot).map_or(0, |m| m.len());
    assert!(len > 50_000, "the screenshot is only {len} bytes");
    let (w, h, colours) = png_colours(&shot);
    assert_eq!((w, h), (1200, 3000), "the screenshot has the window's size");
    // Text, plot lines in five phase colours with antialiasing, the time bar: far more than
    // the one or two colours of a blank or error page.
    assert!(
        colours > 100,
        "only {colours} distinct colours in the screenshot"
    );

    let o = headless(&bin, &profile, &["--dump-dom"], &url);
    let dom = text(&o.stdout);
    for heading in [
        "<h1>dymos run brachistochrone</h1>",
        "<h2>Summary</h2>",
        "<h2>Phases</h2>",
        "<h2>Active constraints</h2>",
        "<h2>Time</h2>",
        "<h2>Iterations</h2>",
        "<h2>Timeseries</h2>",
    ] {
        assert!(dom.contains(heading), "the rendered DOM lacks {heading}");
    }
    let svgs = dom.matches("<svg").count();
    // The iteration history and one figure per timeseries variable (x, y, v, theta,
    // theta_rate, check, at least).
    assert!(svgs >= 6, "{svgs} inline SVG plots in the rendered DOM");
}

/// The length-constrained brachistochrone (paper Example 3) ends on its wire-length limit
/// S <= 11.4 m: the report lists that constraint as active on its upper side, with a
/// positive multiplier (KKT: relaxing the limit can only shorten the optimal time).
#[test]
fn the_report_lists_the_active_length_constraint() {
    let dir = scratch("report-length");
    let report = dir.join("report.html");
    let o = Command::new(env!("CARGO_BIN_EXE_dymos"))
        .args([
            "run",
            "length-constrained-brachistochrone",
            "-q",
            "--no-files",
        ])
        .arg("--report")
        .arg(&report)
        .output()
        .expect("the dymos binary runs");
    assert_eq!(o.status.code(), Some(0), "{}", text(&o.stderr));
    let html = std::fs::read_to_string(&report).expect("the report is written");
    let section = html
        .split("<h2>Active constraints</h2>")
        .nth(1)
        .and_then(|s| s.split("<h2>").next())
        .expect("an active-constraints section");
    let row = section
        .lines()
        .find(|l| l.contains("<td>length.S</td>"))
        .unwrap_or_else(|| panic!("length.S is not listed as active:\n{section}"));
    let cells: Vec<&str> = row
        .split("<td>")
        .skip(1)
        .map(|c| c.trim_end_matches("</tr>").trim_end_matches("</td>"))
        .collect();
    assert_eq!(cells[3], "upper", "{row}");
    let value: f64 = cells[4].parse().unwrap();
    let bound: f64 = cells[5].parse().unwrap();
    let multiplier: f64 = cells[6].parse().unwrap();
    assert!((bound - 11.4).abs() < 1e-12, "{row}");
    assert!((value - 11.4).abs() < 1e-5, "{row}");
    assert!(multiplier > 0.0, "{row}");
}
