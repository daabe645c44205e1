//! What a sweep shows while it runs: on a terminal, a progress bar (cases done, failed,
//! rate, time left) with one line per finished case above it; elsewhere (a log, a pipe)
//! the lines only; with `-q` nothing.

use super::CaseResult;
use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};
use std::io::IsTerminal;
use std::time::Instant;

/// The progress of one batch.
pub struct Progress {
    bar: Option<ProgressBar>,
    quiet: bool,
    total: usize,
    /// Cases finished, including those of the results file being resumed.
    finished: usize,
    /// Cases finished in this run (the rate counts these only).
    this_run: usize,
    failed: usize,
    t0: Instant,
}

impl Progress {
    /// The progress of a batch of `total` cases, `done` of which were finished before (a
    /// resume); a bar only when stderr is a terminal and not `quiet`.
    pub fn new(total: usize, done: usize, quiet: bool) -> Self {
        let bar = (!quiet && std::io::stderr().is_terminal()).then(|| {
            let bar =
                ProgressBar::with_draw_target(Some(total as u64), ProgressDrawTarget::stderr());
            // The template is fixed text, checked by the unit test below.
            if let Ok(style) = ProgressStyle::with_template(TEMPLATE) {
                bar.set_style(style.progress_chars("=> "));
            }
            bar.set_position(done as u64);
            bar
        });
        let mut p = Progress {
            bar,
            quiet,
            total,
            finished: done,
            this_run: 0,
            failed: 0,
            t0: Instant::now(),
        };
        p.set_message();
        p
    }

    /// Show one finished case (`label`: its values).
    pub fn record(&mut self, r: &CaseResult, label: &str) {
        self.finished += 1;
        self.this_run += 1;
        if !r.success {
            self.failed += 1;
        }
        if self.quiet {
            return;
        }
        let line = line(r, label, self.finished, self.total);
        match &self.bar {
            Some(bar) => {
                bar.println(line);
                bar.set_position(self.finished as u64);
                self.set_message();
            }
            None => eprintln!("{line}"),
        }
    }

    /// Remove the bar (the summary line follows on stdout).
    pub fn finish(&self) {
        if let Some(bar) = &self.bar {
            bar.finish_and_clear();
        }
    }

    fn set_message(&mut self) {
        if let Some(bar) = &self.bar {
            bar.set_message(status(
                self.failed,
                self.this_run,
                self.total - self.finished,
                self.t0.elapsed().as_secs_f64(),
            ));
        }
    }
}

/// The bar: elapsed time, the bar, done/total, then [`status`].
const TEMPLATE: &str = "{elapsed_precise} [{bar:30}] {pos}/{len} {msg}";

/// `F failed, R cases/s, T left` from this run's rate.
fn status(failed: usize, this_run: usize, left: usize, seconds: f64) -> String {
    if this_run == 0 || seconds <= 0.0 {
        return format!("{failed} failed");
    }
    let rate = this_run as f64 / seconds;
    let eta = left as f64 / rate;
    format!("{failed} failed, {rate:.2} cases/s, {} left", duration(eta))
}

/// Seconds as `1h02m03s`, `2m03s` or `3s`.
fn duration(s: f64) -> String {
    let s = s.round() as u64;
    match (s / 3600, s / 60 % 60, s % 60) {
        (0, 0, sec) => format!("{sec}s"),
        (0, m, sec) => format!("{m}m{sec:02}s"),
        (h, m, sec) => format!("{h}h{m:02}m{sec:02}s"),
    }
}

/// The line of one finished case.
fn line(r: &CaseResult, label: &str, finished: usize, total: usize) -> String {
    let obj = r.objective.map_or("-".to_string(), |o| format!("{o:.6}"));
    format!(
        "[{finished}/{total}] case {} {label}: {} objective {obj} ({} iterations, {:.2} s){}{}",
        r.index,
        r.status,
        r.iterations.map_or("-".to_string(), |n| n.to_string()),
        r.seconds,
        r.warm_from
            .map_or(String::new(), |k| format!(", warm from case {k}")),
        if r.success || r.message.is_empty() {
            String::new()
        } else {
            format!(": {}", r.message)
        }
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_status_gives_the_rate_and_the_time_left() {
        // 10 cases in 4 s: 2.5 cases/s; 150 left: 60 s.
        assert_eq!(
            status(1, 10, 150, 4.0),
            "1 failed, 2.50 cases/s, 1m00s left"
        );
        assert_eq!(status(0, 0, 5, 0.0), "0 failed");
        assert_eq!(duration(3.4), "3s");
        assert_eq!(duration(3725.0), "1h02m05s");
        assert!(ProgressStyle::with_template(TEMPLATE).is_ok());
    }
}
