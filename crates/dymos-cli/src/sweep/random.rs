//! Monte Carlo case tables: `--random NAME=uniform(LO,HI)` or `NAME=normal(MEAN,SIGMA)`,
//! `--cases N` draws, `--seed S`.
//!
//! The draws come from ChaCha8 (`rand_chacha`) seeded with `S`: its output is specified
//! bit for bit, independent of the platform, and the versions of `rand`, `rand_chacha`
//! and `rand_distr` are pinned, so the same seed gives the same table on any machine. The
//! whole table is drawn before any solve (case by case, each case's names in the order
//! given), so it does not depend on the number of threads either; and because the table
//! is part of what `--resume` checks, a resumed Monte Carlo continues the same draws.

use super::cases::{CaseTable, MAX_CASES};
use anyhow::{Result, bail};
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use rand_distr::{Distribution, Normal, Uniform};

/// A distribution of one drawn option.
#[derive(Debug, Clone, Copy, PartialEq)]
enum Dist {
    /// Uniform on `[lo, hi)`.
    Uniform(f64, f64),
    /// Normal with this mean and standard deviation.
    Normal(f64, f64),
}

/// The table of `n` cases drawn from the distributions `specs` with `seed` (0 when none).
pub fn from_random(specs: &[String], n: usize, seed: Option<u64>) -> Result<CaseTable> {
    if n > MAX_CASES {
        bail!("--cases {n}: more than {MAX_CASES} cases");
    }
    let mut names: Vec<String> = Vec::new();
    let mut dists = Vec::new();
    for spec in specs {
        let (name, dist) = parse(spec)?;
        if names.contains(&name) {
            bail!("--random {spec}: option '{name}' is drawn twice");
        }
        names.push(name);
        dists.push(dist);
    }
    let mut rng = ChaCha8Rng::seed_from_u64(seed.unwrap_or(0));
    let samplers: Vec<Sampler> = dists.iter().map(|d| Sampler::new(*d)).collect();
    let rows = (0..n)
        .map(|_| {
            samplers
                .iter()
                .map(|s| format!("{}", s.draw(&mut rng)))
                .collect()
        })
        .collect();
    Ok(CaseTable { names, rows })
}

/// A distribution ready to draw from.
enum Sampler {
    Uniform(Uniform<f64>),
    Normal(Normal<f64>),
}

impl Sampler {
    fn new(d: Dist) -> Self {
        match d {
            Dist::Uniform(lo, hi) => Sampler::Uniform(Uniform::new(lo, hi)),
            // `parse` checked that sigma is finite and positive, so this cannot fail.
            Dist::Normal(mu, sigma) => {
                Sampler::Normal(Normal::new(mu, sigma).unwrap_or_else(|_| unreachable!()))
            }
        }
    }

    fn draw(&self, rng: &mut ChaCha8Rng) -> f64 {
        match self {
            Sampler::Uniform(u) => u.sample(rng),
            Sampler::Normal(n) => n.sample(rng),
        }
    }
}

/// `NAME=uniform(LO,HI)` or `NAME=normal(MEAN,SIGMA)`.
fn parse(spec: &str) -> Result<(String, Dist)> {
    let usage =
        "expected NAME=uniform(LO,HI) or NAME=normal(MEAN,SIGMA), e.g. --random x_f=uniform(5,15)";
    let Some((name, dist)) = spec.split_once('=') else {
        bail!("--random {spec}: {usage}");
    };
    let name = name.trim();
    if name.is_empty() || name.contains([' ', '\t']) {
        bail!("--random {spec}: '{name}' is not an option name; {usage}");
    }
    let dist = dist.trim();
    let Some((kind, rest)) = dist.split_once('(') else {
        bail!("--random {spec}: {usage}");
    };
    let Some(inner) = rest.strip_suffix(')') else {
        bail!("--random {spec}: no closing ')'; {usage}");
    };
    let args: Vec<&str> = inner.split(',').map(str::trim).collect();
    let [a, b] = args[..] else {
        bail!(
            "--random {spec}: {} takes two numbers, got {}; {usage}",
            kind.trim(),
            args.len()
        );
    };
    let number = |s: &str| -> Result<f64> {
        match s.parse::<f64>() {
            Ok(x) if x.is_finite() => Ok(x),
            _ => bail!("--random {spec}: '{s}' is not a finite number; {usage}"),
        }
    };
    let (a, b) = (number(a)?, number(b)?);
    let dist = match kind.trim() {
        "uniform" if a < b => Dist::Uniform(a, b),
        "uniform" => bail!("--random {spec}: uniform(LO,HI) needs LO < HI"),
        "normal" if b > 0.0 => Dist::Normal(a, b),
        "normal" => bail!("--random {spec}: normal(MEAN,SIGMA) needs SIGMA > 0"),
        other => bail!("--random {spec}: unknown distribution '{other}'; {usage}"),
    };
    Ok((name.to_string(), dist))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn column(t: &CaseTable, j: usize) -> Vec<f64> {
        t.rows.iter().map(|r| r[j].parse().unwrap()).collect()
    }

    #[test]
    fn the_same_seed_draws_the_same_table_and_another_seed_another() {
        let specs = ["a=uniform(0,1)".to_string(), "b=normal(0,1)".to_string()];
        let t1 = from_random(&specs, 50, Some(7)).unwrap();
        let t2 = from_random(&specs, 50, Some(7)).unwrap();
        let t3 = from_random(&specs, 50, Some(8)).unwrap();
        assert_eq!(t1, t2);
        assert_eq!(t1.names, ["a", "b"]);
        assert!(t1.rows.iter().zip(&t3.rows).all(|(x, y)| x != y));
        // A longer table starts with the shorter one's cases (draws are case by case).
        let t4 = from_random(&specs, 80, Some(7)).unwrap();
        assert_eq!(t4.rows[..50], t1.rows[..]);
    }

    #[test]
    fn the_draws_follow_their_distributions() {
        // 20,000 draws: the sample mean of uniform(2,5) is 3.5 with standard error
        // 3/sqrt(12 * 20000) = 0.0061, of normal(10, 2) is 10 with 2/sqrt(20000) = 0.014;
        // the sample sd of the normal has standard error about 2/sqrt(40000) = 0.01.
        // Bounds at 5 standard errors.
        let n = 20_000;
        let specs = ["u=uniform(2,5)".to_string(), "g=normal(10,2)".to_string()];
        let t = from_random(&specs, n, Some(1)).unwrap();
        let u = column(&t, 0);
        let g = column(&t, 1);
        assert!(u.iter().all(|x| (2.0..5.0).contains(x)));
        let mean = |v: &[f64]| v.iter().sum::<f64>() / v.len() as f64;
        assert!((mean(&u) - 3.5).abs() < 5.0 * 0.0061, "{}", mean(&u));
        assert!((mean(&g) - 10.0).abs() < 5.0 * 0.014, "{}", mean(&g));
        let m = mean(&g);
        let sd = (g.iter().map(|x| (x - m).powi(2)).sum::<f64>() / (n - 1) as f64).sqrt();
        assert!((sd - 2.0).abs() < 5.0 * 0.01, "{sd}");
        // Kolmogorov-Smirnov on the uniform: sup |F_n - F| below 1.63 / sqrt(n), the
        // asymptotic 1% critical value (0.0115 here).
        let mut sorted = u.clone();
        sorted.sort_by(f64::total_cmp);
        let ks = sorted
            .iter()
            .enumerate()
            .map(|(k, x)| {
                let f = (x - 2.0) / 3.0;
                (f - k as f64 / n as f64)
                    .abs()
                    .max(((k + 1) as f64 / n as f64 - f).abs())
            })
            .fold(0.0, f64::max);
        assert!(ks < 1.63 / (n as f64).sqrt(), "KS {ks}");
        // The normal's mass within one sigma is erf(1/sqrt 2) = 0.682689; the fraction's
        // standard error is sqrt(p (1 - p) / n) = 0.0033, bound at 5 of them.
        let inside = g.iter().filter(|x| (*x - 10.0).abs() < 2.0).count() as f64 / n as f64;
        assert!((inside - 0.682689).abs() < 5.0 * 0.0033, "{inside}");
        // The text of each value reads back as the same number (cases run exactly as drawn).
        assert!(
            t.rows
                .iter()
                .all(|r| r[0].parse::<f64>().unwrap().to_string() == r[0])
        );
    }

    #[test]
    fn bad_distributions_are_refused_with_the_reason() {
        for (spec, says) in [
            ("x_f", "expected NAME=uniform"),
            ("x_f=uniform(5)", "takes two numbers, got 1"),
            ("x_f=uniform(5,15", "no closing ')'"),
            ("x_f=uniform(15,5)", "needs LO < HI"),
            ("x_f=normal(1,0)", "needs SIGMA > 0"),
            ("x_f=normal(1,nan)", "'nan' is not a finite number"),
            ("x_f=beta(1,2)", "unknown distribution 'beta'"),
            ("=uniform(0,1)", "is not an option name"),
        ] {
            let e = from_random(&[spec.into()], 3, None)
                .unwrap_err()
                .to_string();
            assert!(e.contains(says), "{spec}: {e}");
        }
        let e =
            from_random(&["a=uniform(0,1)".into(), "a=normal(0,1)".into()], 3, None).unwrap_err();
        assert!(e.to_string().contains("drawn twice"), "{e}");
    }
}
